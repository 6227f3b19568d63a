"""Rule shaping_design: one (variable-amplitude) shaper -> results/shaping/<shaper>.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.stages import shaping as st
from flexsc.io.artefacts import Q, load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.spacecraft import model_from_artefact


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = snakemake.params.cfg
        model = model_from_artefact(load(snakemake.input.system))
        st.check_shaping_fe(cfg, model)   # fe set: its frequencies; the book set is checked at parse time
        chi, data, attrs = st.design(model, cfg, snakemake.wildcards.shaper)
        data["torque_chebyshev"] = Q(st.torque_table(model, cfg, chi), "N m",
                                     f"open-loop torque ({cfg['torque']} model): Chebyshev coefficients per interval")
        write_h5(snakemake.output[0], data, config=cfg, attrs=attrs)
        log.info("%s", attrs)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
