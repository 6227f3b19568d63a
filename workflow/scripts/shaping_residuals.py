"""Rule shaping_residuals: residual vibration after the slew, every shaper and perturbation."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.stages import shaping as st
from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = snakemake.params.cfg
        arts = {s: load(p) for s, p in zip(cfg["shapers"], snakemake.input)}
        T = cfg["maneuver"]["duration"]
        df = st.residual_table(arts, T, T + cfg["maneuver"]["settle"])
        df["variant"] = "book_setting"     # the book's setting; see shaping_robustness_variants.csv for the others
        write_table(snakemake.output[0], df)
        log.info("%d rows", len(df))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
