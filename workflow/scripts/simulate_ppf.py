"""Rule simulate_ppf: impulse and random tip loads, open and closed loop (book 4.3.2)
-> results/sim/ppf_impulse.h5, results/sim/ppf_random.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np

from flexsc.io.artefacts import load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam import ppf_simulations


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = {**p.model, "ppf": p.ppf, "sim": p.sim}
        G = np.asarray(load(snakemake.input.ppf)["design/G"])
        sims, attrs = ppf_simulations(cfg, G)
        for case in ("impulse", "random"):
            write_h5(getattr(snakemake.output, case), sims[case], config=cfg, attrs=attrs)
            log.info("%s: max |imag| of outputs %.3g, max |u| %.6g V", case, sims[case]["max_imag"].value,
                     np.abs(sims[case]["voltage"].value).max())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
