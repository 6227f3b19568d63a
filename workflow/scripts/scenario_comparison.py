"""Rule scenario_comparison: the computed value of every validation quantity for the default run
(scenario "book") and each scenario -> results/scenarios/comparison.csv (columns scenario, section,
item, quantity, unit, value, book) and results/scenarios/comparison.png (the quantities that move most)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports.scenarios import comparison_table, largest_changes, plot_largest_changes


def main(snakemake):
    with rule_log(snakemake) as log:
        runs = {"book": pd.read_csv(snakemake.input.book)}
        runs.update({name: pd.read_csv(path) for name, path in zip(snakemake.params.scenarios, snakemake.input.scenarios)})
        table = comparison_table(runs)
        write_table(snakemake.output.csv, table)
        changes = largest_changes(table)
        log.info("largest changes:\n%s", changes.to_string())
        plot_largest_changes(changes, snakemake.output.figure)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
