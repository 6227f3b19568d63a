"""Rule coupling_study: the PPF gain trade-off figure (plant.h5) and the 6.4.3 attitude-law study
table (coupling_metrics.csv) -> results/figures/fig_coupling_ppf_tradeoff.png,
results/tables/coupling_attitude_law_study.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports import coupling as rep


def main(smk):
    with rule_log(smk) as log:
        art = load(smk.input.plant)
        rep.ppf_tradeoff_figure(art["ppf_tradeoff"], smk.params.limits, smk.output.figure,
                                config={"limits": smk.params.limits}, inputs=[smk.input.plant])
        table = pd.read_csv(smk.input.metrics, comment="#")
        study = rep.attitude_law_study(table, dict(smk.params.readings), smk.params.limits)
        log.info("\n%s", study.T.to_string())
        write_table(smk.output.table, study, config={"readings": smk.params.readings}, inputs=[smk.input.metrics])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
