"""Rule shaping_simulate: slews of one design on the nominal and perturbed plants
-> results/sim/slew_<shaper>.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import itertools

import numpy as np

from flexsc.stages import shaping as st
from flexsc.io.artefacts import load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.spacecraft import model_from_artefact


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = snakemake.params.cfg
        model = model_from_artefact(load(snakemake.input.system))
        table = np.asarray(load(snakemake.input.design)["torque_chebyshev"])
        r = cfg["robustness"]
        cases = list(itertools.product(r["freq_error_pct"], r["damping"]))
        sims = st.simulate_perturbations(model, cfg, table, cases)
        write_h5(snakemake.output[0], st.sim_data(sims, cfg["design"]["n_modes"]), config=cfg,
                 attrs={"shaper": snakemake.wildcards.shaper, "torque_model": cfg["torque"]})
        log.info("%d simulations, %d RHS evaluations", len(sims), sum(s["nfev"] for s in sims.values()))


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
