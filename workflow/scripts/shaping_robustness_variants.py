"""Rule shaping_robustness_variants (docs/shaping.md): the variants' residuals beside the book
setting's (from shaping_residuals.csv) and the ZV/ZVD/ZVDD ordering per variant and frequency
error -> results/tables/shaping_robustness_variants.csv, results/tables/shaping_robustness_ordering.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np
import pandas as pd

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import shaping as st


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        s = p.study
        base = pd.read_csv(snakemake.input.residuals)
        base = base[base.shaper.isin(s["shapers"]) & base.freq_error_pct.isin(s["freq_error_pct"] + [0.0])
                    & np.isclose(base.damping_ratio, p.nominal_damping)].copy()
        base["variant"] = "book_setting"
        parts = [base[["variant"] + [c for c in base.columns if c != "variant"]]]
        parts += [pd.read_csv(f) for f in snakemake.input.variants]
        df = pd.concat(parts, ignore_index=True)
        write_table(snakemake.output.table, df)
        order = pd.concat([st.robustness_ordering(df, q, p.nominal_damping) for q in ("eta1", "attitude_error_deg")],
                          ignore_index=True)
        write_table(snakemake.output.ordering, order)
        log.info("\n%s", order.to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
