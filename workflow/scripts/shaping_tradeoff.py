"""Rule shaping_tradeoff: residual vibration and peak torque against slew duration."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.reports import shaping as rep
from flexsc.stages import shaping as st
from flexsc.io.artefacts import atomic_output, load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages.spacecraft import model_from_artefact

with rule_log(snakemake) as log:
    cfg = snakemake.params.cfg
    model = model_from_artefact(load(snakemake.input.system))
    st.check_config(cfg, model)
    df = st.tradeoff_table(model, cfg)
    write_table(snakemake.output.table, df)
    with atomic_output(snakemake.output.figure) as tmp:
        rep.plot_tradeoff(df, tmp)
