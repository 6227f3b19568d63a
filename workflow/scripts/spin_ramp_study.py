"""Rule spin_ramp_study (book 4.3.2.3): the per-damping-model parts of the spin-ramp study in one long table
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
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
