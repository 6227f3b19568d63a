"""Rule spin_ramp_study_part: invariable vs scheduled PPF on spin ramps for one
damping model, over ramp durations and filter damping ratios (book 4.3.2.3, Fig 4.7)
-> results/studies/spin_ramp_<damping_model>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports.smart_beam import ramp_gap_table
from flexsc.stages.smart_beam_ramp import ramp_gap_study


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = {**p.model, "ppf": p.ppf, "ramp": p.ramp, "studies": {"ramp": p.study}}
        art = load(snakemake.input.schedule)
        df = ramp_gap_table(ramp_gap_study(cfg, {k: art[k] for k in ("Omega", "frequency", "G")}))
        write_table(snakemake.output[0], df)
        log.info("\n%s", df[df.quantity.str.startswith("settling_z")].to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
