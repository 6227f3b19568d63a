"""Rule spin_ramp_study (issue 12, item 3): the per-damping-model parts in one long table
-> results/tables/spin_ramp_study.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import pandas as pd

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        df = pd.concat([pd.read_csv(f) for f in snakemake.input], ignore_index=True)
        write_table(snakemake.output[0], df)
        d = df[df.quantity.str.endswith("variable_minus_invariable_s")]
        log.info("variable - invariable settling (s):\n%s", d.to_string())


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
