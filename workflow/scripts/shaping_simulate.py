"""Rule shaping_simulate: slews of one design on the nominal and perturbed plants
-> results/sim/slew_<shaper>.h5, and the nominal slew's metrics -> results/shaping/metrics/<shaper>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np
import pandas as pd

from flexsc.control.metrics import metric_rows
from flexsc.stages import shaping as st
from flexsc.io.artefacts import load, write_h5, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages.spacecraft import model_from_artefact


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = snakemake.params.cfg
        model = model_from_artefact(load(snakemake.input.system))
        table = np.asarray(load(snakemake.input.design)["torque_chebyshev"])
        cases = st.plant_cases(model, cfg["robustness"])
        sims = st.simulate_perturbations(model, cfg, table, cases)
        write_h5(snakemake.output.sim, st.sim_data(sims), config=cfg,
                 attrs={"shaper": snakemake.wildcards.shaper, "torque_model": cfg["torque"]})
        # the nominal slew's metrics (the reference of a Monte Carlo campaign of this design)
        rows = metric_rows(snakemake.wildcards.shaper, st.nominal_slew_metrics(model, cfg, table, sims), {})
        write_table(snakemake.output.metrics, pd.DataFrame(rows), config=cfg, inputs=[snakemake.input.design])
        log.info("%d simulations, %d RHS evaluations", len(sims), sum(s["nfev"] for s in sims.values()))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
