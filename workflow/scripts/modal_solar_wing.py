"""Rule modal_solar_wing: cantilever modes, mass properties and the spin sweep of the solar
wing -> results/modal/solar_wing.h5 and results/tables/wing_spin_sweep.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.stages import solar_wing as ws
from flexsc.io.artefacts import as_artefact, load, write_h5, write_table
from flexsc.io.config import load_yaml
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        mesh_art = load(snakemake.input.mesh)
        book = load_yaml(snakemake.input.book)
        mesh = ws.wing_from_mesh_artefact(mesh_art, p.wing)
        data, attrs = ws.modal_data(mesh, p.wing, p.solver)
        write_h5(snakemake.output.h5, data, config={"mesh": mesh_art.attrs["config_sha256"], "wing": p.wing,
                                                    "solver": p.solver}, attrs=attrs)
        table = ws.spin_table(as_artefact(data), book)     # the data just written, not re-read
        write_table(snakemake.output.table, table)
        log.info("omega_1,0 = %.5g rad/s, %d spin speeds", attrs["omega_10_rad_s"], len(data["spin"]["omega_star"].value))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
