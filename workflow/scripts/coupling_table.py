"""Rule coupling_table: the per-case metric rows -> results/tables/coupling_metrics.csv
(columns case, metric, value, unit, book)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports.coupling import concat_metrics


def main(smk):
    with rule_log(smk) as log:
        table = concat_metrics(list(smk.input))
        log.info("\n%s", table.to_string())
        write_table(smk.output[0], table, config=smk.params.cases, inputs=list(smk.input))


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
