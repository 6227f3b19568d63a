"""Rule control_lqr: complex-mode LQR (book 4.2.1) -> results/control/lqr.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam import lqr_data


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = {**snakemake.params.model, "lqr": snakemake.params.lqr}
        data, attrs = lqr_data(cfg)
        if attrs["max_real_eig"] >= 0 or attrs["riccati_residual"] > 1e-8:
            raise RuntimeError(f"LQR design failed its checks: {attrs}")
        write_h5(snakemake.output[0], data, config=cfg, attrs=attrs)
        log.info("%s", attrs)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
