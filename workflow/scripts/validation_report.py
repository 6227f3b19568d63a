"""Rule validation_report: results/validation/{validation.csv, index.md, index.html,
book_vs_computed.png} from the workflow's tables and workflow/reference/validation.yaml."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from pathlib import Path

import pandas as pd
import yaml

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports.validation import status_summary, validation_table, write_index


def main(snakemake):
    with rule_log(snakemake) as log:
        spec = yaml.safe_load(open(snakemake.input.spec))
        books = {Path(p).stem: yaml.safe_load(open(p)) for p in snakemake.input.books}
        tables = {name: pd.read_csv(path) for name, path in zip(snakemake.params.tables, snakemake.input.tables)}
        df = validation_table(spec, tables, books, differs=snakemake.params.differs)
        write_table(snakemake.output.csv, df)
        write_index(df, snakemake.output.md, snakemake.output.figure, html_path=snakemake.output.html)
        log.info("\n%s", status_summary(df).to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
