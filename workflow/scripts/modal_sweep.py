"""Rule modal_sweep: complex modes over the spin-speed sweep -> results/modal/beam_<case>.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import load, write_h5
from flexsc.stages.spinning_beam import modal_data
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        mesh = load(snakemake.input.mesh)
        data, attrs = modal_data(mesh, p.case, p.solver, p.extra_omega_star)
        attrs.update(case=snakemake.wildcards.case, beam=p.case["beam"])
        write_h5(snakemake.output[0], data, config={"mesh": mesh.attrs["config_sha256"], "case": p.case,
                                                    "solver": p.solver, "extra_omega_star": p.extra_omega_star},
                 attrs=attrs)
        log.info("%d spin speeds, critical Omega* = %.6g", len(data["spin"]["omega_star"].value),
                 attrs["critical_omega_star"])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
