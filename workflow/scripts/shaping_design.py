"""Rule shaping_design: one (variable-amplitude) shaper -> results/shaping/<shaper>.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.stages import shaping as st
from flexsc.io.artefacts import Q, load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.spacecraft import model_from_artefact

with rule_log(snakemake) as log:
    cfg = snakemake.params.cfg
    model = model_from_artefact(load(snakemake.input.system))
    st.check_config(cfg, model)
    chi, data, attrs = st.design(model, cfg, snakemake.wildcards.shaper)
    data["torque_chebyshev"] = Q(st.torque_table(model, cfg, chi), "N m",
                                 f"open-loop torque ({cfg['torque']} model): Chebyshev coefficients per interval")
    write_h5(snakemake.output[0], data, config=cfg, attrs=attrs)
    log.info("%s", attrs)
