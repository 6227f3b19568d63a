"""Rule simulate_saturated: Cases I-III of 4.2.3.2 -> results/sim/saturated_case_{1,2,3}.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np

from flexsc.io.artefacts import write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam import saturated_simulations


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = {**snakemake.params.model, "saturated": snakemake.params.saturated}
        sims = saturated_simulations(cfg)
        for case, data in sims.items():
            umax = float(np.abs(data["u_unsat"].value).max())
            if umax > cfg["voltage_limit"] * (1 + 1e-9):
                log.warning("%s: commanded voltage %.6g V exceeds the limit (saturated)", case, umax)
            write_h5(getattr(snakemake.output, case), data, config=cfg,
                     attrs={"max_commanded_voltage": umax, "settling_time_s": data["settling_time"].value})
            log.info("%s: settling %.4g s, max commanded |u| %.6g V", case, data["settling_time"].value, umax)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
