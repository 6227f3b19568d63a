"""Rule shaping_sweep: the chunks of shaping_sweep_chunk -> the residual-vibration table
results/tables/shaping_sweep.csv and the sensitivity maps over (frequency error, damping)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.reports import shaping as rep
from flexsc.io.artefacts import atomic_output, load, write_table
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake):
        parts = []
        for path in snakemake.input:
            a = load(path)
            parts.append(pd.DataFrame({k: a[k] for k in a.data}))
        df = pd.concat(parts, ignore_index=True).sort_values(["shaper", "freq_error_pct", "damping_ratio", "quantity"])
        write_table(snakemake.output.table, df)
        with atomic_output(snakemake.output.figure) as tmp:
            rep.plot_sensitivity_maps(df, tmp)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
