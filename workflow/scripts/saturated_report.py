"""Rule saturated_report: Figs 4.2-4.4 and results/tables/saturated_cases.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports import smart_beam as rep
from flexsc.stages.smart_beam import SAT_CASES


def main(snakemake):
    with rule_log(snakemake) as log:
        sims = {c: load(getattr(snakemake.input, c)) for c in SAT_CASES}
        names, limit = snakemake.params.actuators, snakemake.params.voltage_limit
        table = rep.saturated_table(sims, names, limit)
        write_table(snakemake.output.table, table)
        rep.fig_saturated(sims, names, limit, {f: getattr(snakemake.output, f) for f in ("fig_4_2", "fig_4_3", "fig_4_4")})
        log.info("\n%s", table.to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
