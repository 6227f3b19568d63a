"""Rule testbed_sensitivity: the 7.3 sensitivity table (every case's grid plus the worst residual
strain per case and damping) and its figure -> results/tables/testbed_7_3_sensitivity.csv,
results/figures/testbed_7_3_sensitivity.png."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports import testbed as rep


def main(smk):
    with rule_log(smk) as log:
        grid = pd.concat([pd.read_csv(f, comment="#") for f in smk.input], ignore_index=True)
        table = rep.sensitivity_table(grid)
        log.info("\n%s", table[table["frequency_scale"].isna()].to_string())
        rep.sensitivity_figure(grid, smk.output.figure, config=dict(smk.params.sensitivity), inputs=list(smk.input))
        write_table(smk.output.table, table, config=dict(smk.params.sensitivity), inputs=list(smk.input))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
