"""Rule ppf_gap_studies: the PPF impulse case under every damping model (book 4.3.2.1) and the
random-load readings (4.3.2.2) -> results/tables/ppf_damping_models.csv,
results/tables/ppf_random_readings.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import yaml

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports.smart_beam import ppf_gap_tables
from flexsc.stages.smart_beam import ppf_gap_study


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = {**p.model, "ppf": p.ppf, "sim": p.sim, "studies": p.studies}
        book = yaml.safe_load(open(snakemake.input.book))
        book = {"impulse": book["impulse"], "random_reduction_pct": book["random_reduction_pct"]}
        damping, random = ppf_gap_tables(ppf_gap_study(cfg), book, p.sim["envelope_window"])
        write_table(snakemake.output.damping, damping)
        write_table(snakemake.output.random, random)
        sel = damping[damping.quantity.isin(["reduction_50s_pct", "zeta_mode_1", "max_real_eig"])]
        log.info("\n%s", sel.to_string())
        log.info("\n%s", random[random.measure == "peak"].to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
