"""Rule shaping_sweep_chunk: residual vibration of every shaper on one chunk of the
(frequency error, damping) grid -> results/shaping/sweep/chunk_<chunk>.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import numpy as np

from flexsc.stages import shaping as st
from flexsc.io.artefacts import Q, load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.spacecraft import model_from_artefact


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = snakemake.params.cfg
        model = model_from_artefact(load(snakemake.input.system))
        tables = {s: np.asarray(load(p)["torque_chebyshev"]) for s, p in zip(cfg["shapers"], snakemake.input.designs)}
        df = st.sweep_chunk(model, cfg, tables, int(snakemake.wildcards.chunk))
        units = {"shaper": "1", "quantity": "1", "freq_error_pct": "%", "damping_ratio": "1",
                 "peak": "unit of the quantity (kg^0.5 m, m or deg)", "rms": "unit of the quantity"}
        write_h5(snakemake.output[0],
                 {c: Q(df[c].astype(str).to_list() if units[c] == "1" and c in ("shaper", "quantity")
                       else df[c].to_numpy(), units[c]) for c in df.columns},
                 config=cfg, attrs={"chunk": int(snakemake.wildcards.chunk)})
        log.info("%d rows", len(df))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
