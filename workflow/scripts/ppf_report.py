"""Rule ppf_report: tables ppf_impulse.csv, ppf_random.csv, ppf_gains.csv and Figs 4.5-4.6."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import yaml

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports import smart_beam as rep


def main(snakemake):
    with rule_log(snakemake) as log:
        book = yaml.safe_load(open(snakemake.input.book))
        sims = {c: load(getattr(snakemake.input, c)).data for c in ("impulse", "random")}
        imp, ran = rep.ppf_tables(sims, snakemake.params.window,
                                  {**book["impulse"], "random_reduction_pct": book["random_reduction_pct"]})
        write_table(snakemake.output.impulse, imp)
        write_table(snakemake.output.random, ran)
        write_table(snakemake.output.gains, rep.ppf_gains_table(load(snakemake.input.ppf), book))
        Om = load(snakemake.input.impulse).attrs["Omega_run_rad_s"]
        for case, out in (("impulse", snakemake.output.fig_4_5), ("random", snakemake.output.fig_4_6)):
            rep.fig_ppf_response(sims[case], case, Om, out)
        log.info("\n%s\n%s", imp.to_string(), ran.to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
