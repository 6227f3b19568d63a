"""Rule montecarlo_figures: the CDF of each metric and the rank-correlation bars of a campaign
-> results/montecarlo/<campaign>/cdf.png, correlations.png."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.rule_io import rule_log
from flexsc.reports import montecarlo as rep


def main(smk):
    with rule_log(smk) as log:
        name = smk.wildcards.campaign
        samples = pd.read_csv(smk.input.samples, comment="#")
        summary = pd.read_csv(smk.input.summary, comment="#")
        corr = pd.read_csv(smk.input.correlations, comment="#")
        cfg = dict(smk.params.campaign)
        rep.cdf_figure(samples, summary, name, smk.output.cdf, config=cfg, inputs=list(smk.input))
        rep.correlation_figure(corr, name, smk.output.correlations, config=cfg, inputs=list(smk.input))
        log.info("%s: figures of %d samples", name, len(samples))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
