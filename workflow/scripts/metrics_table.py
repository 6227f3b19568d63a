"""Rules coupling_table and testbed_table (one script for the metric-table family): the per-case
metric rows -> results/tables/{coupling,testbed}_metrics.csv (columns case, metric, value, unit, book)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports.coupling import concat_metrics


def main(snakemake):
    with rule_log(snakemake) as log:
        table = concat_metrics(list(snakemake.input))
        log.info("\n%s", table.to_string())
        write_table(snakemake.output[0], table, config=snakemake.params.cases, inputs=list(snakemake.input))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
