"""Rule shaping_robustness_variant (docs/shaping.md): ZV/ZVD/ZVDD residuals on perturbed plants
with one cause of the unreproduced robustness ordering removed (book 5.3)
-> results/shaping/robustness_<variant>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import shaping as st
from flexsc.stages.spacecraft import model_from_artefact


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        model = model_from_artefact(load(snakemake.input.system))
        chi = {s: np.asarray(load(f)["chi"]) for s, f in zip(p.study["shapers"], snakemake.input.designs)}
        df = st.robustness_variant(model, p.cfg, snakemake.wildcards.variant, p.study["shapers"],
                                   p.study["freq_error_pct"], chi_by_shaper=chi)
        write_table(snakemake.output[0], df)
        log.info("\n%s", df[df.quantity == "eta1"].to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
