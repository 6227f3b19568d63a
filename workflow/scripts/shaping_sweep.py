"""Rules shaping_sweep_chunk / shaping_sweep: residual maps over (frequency error, damping)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import numpy as np
import pandas as pd

from flexsc.reports import shaping as rep
from flexsc.stages import shaping as st
from flexsc.io.artefacts import Q, atomic_output, load, write_h5, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages.spacecraft import model_from_artefact

with rule_log(snakemake) as log:
    cfg = snakemake.params.cfg
    if snakemake.rule == "shaping_sweep_chunk":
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
    else:
        parts = []
        for path in snakemake.input:
            a = load(path)
            parts.append(pd.DataFrame({k: a[k] for k in a.data}))
        df = pd.concat(parts, ignore_index=True).sort_values(["shaper", "freq_error_pct", "damping_ratio", "quantity"])
        write_table(snakemake.output.table, df)
        with atomic_output(snakemake.output.figure) as tmp:
            rep.plot_sensitivity_maps(df, tmp)
