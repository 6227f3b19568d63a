"""Rule shaping_tradeoff: residual vibration and peak torque against slew duration."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.reports import shaping as rep
from flexsc.stages import shaping as st
from flexsc.io.artefacts import atomic_output, load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages.spacecraft import model_from_artefact


def main(snakemake):
    with rule_log(snakemake):
        cfg = snakemake.params.cfg
        model = model_from_artefact(load(snakemake.input.system))
        st.check_shaping_fe(cfg, model)   # fe set: its frequencies; the book set is checked at parse time
        df = st.tradeoff_table(model, cfg)
        write_table(snakemake.output.table, df)
        with atomic_output(snakemake.output.figure) as tmp:
            rep.plot_tradeoff(df, tmp)


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
