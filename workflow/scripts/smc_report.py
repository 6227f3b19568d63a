"""Rule smc_report: SMC against LQR, figure and table."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports import smart_beam as rep


def main(snakemake):
    with rule_log(snakemake) as log:
        s = load(snakemake.input[0])
        table = rep.smc_table(s)
        write_table(snakemake.output.table, table)
        rep.fig_smc_vs_lqr(s, snakemake.output.fig)
        log.info("\n%s", table.to_string())


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
