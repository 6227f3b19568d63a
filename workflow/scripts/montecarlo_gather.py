"""Rule montecarlo_gather: the chunks of a campaign in index order -> samples.csv, summary.csv
(statistics and requirement shares with binomial intervals) and correlations.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import montecarlo as stage


def main(smk):
    with rule_log(smk) as log:
        campaign = dict(smk.params.campaign)
        samples = pd.concat([pd.read_csv(f, comment="#") for f in smk.input.chunks], ignore_index=True)
        samples = samples.sort_values("index", kind="stable").reset_index(drop=True)
        if list(samples["index"]) != list(range(int(campaign["samples"]))):
            raise ValueError(f"chunks of {smk.wildcards.campaign} do not hold samples 0..{campaign['samples'] - 1}")
        table = pd.read_csv(smk.input.nominal, comment="#")
        units = stage.metric_units(table)
        summary = stage.summary_table(samples, campaign, stage.nominal_metrics(table), units,
                                      float(smk.params.confidence), str(smk.params.interval))
        corr = stage.correlation_table(samples, campaign, units)
        log.info("%s: %d samples\n%s", smk.wildcards.campaign, len(samples), summary.to_string())
        cfg = {"campaign": campaign, "confidence": smk.params.confidence, "interval": smk.params.interval}
        inputs = [*smk.input.chunks, smk.input.nominal]
        write_table(smk.output.samples, samples, config=cfg, inputs=inputs)
        write_table(smk.output.summary, summary, config=cfg, inputs=inputs)
        write_table(smk.output.correlations, corr, config=cfg, inputs=inputs)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
