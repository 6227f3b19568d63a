"""Rule spin_ramp_report: Fig 4.7 and results/tables/spin_ramp_settling.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports import smart_beam as rep


def main(snakemake):
    with rule_log(snakemake) as log:
        s = load(snakemake.input[0])
        table = rep.spin_ramp_table(s)
        write_table(snakemake.output.table, table)
        rep.fig_spin_ramp(s, snakemake.output.fig_4_7)
        log.info("\n%s", table.to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
