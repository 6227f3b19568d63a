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
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
