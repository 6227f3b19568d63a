"""Rule mesh_solar_wing: the calibrated solar wing's mesh -> results/mesh/solar_wing.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.stages import solar_wing as ws
from flexsc.io.artefacts import load, write_h5
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = snakemake.params.wing
        cal = load(snakemake.input.calibration)
        geo = ws.geometry_from_calibration(cal)
        data, attrs, mesh = ws.mesh_data(cfg, geo)
        write_h5(snakemake.output[0], data, config={"wing": cfg, "calibration": cal.attrs["config_sha256"]},
                 attrs=attrs)
        log.info("%d nodes, %d plates, %d beams, %d free DOFs", mesh.n_nodes, len(mesh.plates), len(mesh.beams),
                 mesh.n_free)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
