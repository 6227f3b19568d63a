"""Rule simulate_smc: SMC and LQR under saturation from the 4.2.3.2 initial state
-> results/sim/smc_vs_lqr.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np

from flexsc.io.artefacts import load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam import smc_simulations


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = {**p.model, "saturated": p.saturated, "smc": p.smc}
        K = np.asarray(load(snakemake.input.design)["lqr/K"])
        out = smc_simulations(cfg, K)
        write_h5(snakemake.output[0], out, config=cfg)
        for k in ("smc", "lqr"):
            log.info("%s: settling %.4g s, control energy %.6g V^2 s", k, out[k]["settling_time"].value,
                     out[k]["control_energy"].value)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
