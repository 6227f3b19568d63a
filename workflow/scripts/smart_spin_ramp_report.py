"""Rule spin_ramp_report: Fig 4.7 and results/tables/spin_ramp_settling.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from flexsc.io.artefacts import atomic_output, load, write_table  # noqa: E402
from flexsc.io.rule_io import rule_log  # noqa: E402

with rule_log(snakemake) as log:
    s = load(snakemake.input[0])
    rows = []
    for law in ("open", "invariable", "variable"):
        for k, q in enumerate(("y", "z", "torsion")):
            y = np.asarray(s[f"{law}/tip"])[:, k]
            rows.append({"controller": law, "quantity": q, "settling_time_s": float(np.asarray(s[f"{law}/settling_time"])[k]),
                         "max_abs": float(np.abs(y).max() * (1e3 if k < 2 else 180 / np.pi)),
                         "units": "mm" if k < 2 else "deg"})
    table = pd.DataFrame(rows)
    write_table(snakemake.output.table, table)
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    t = np.asarray(s["t"])
    for k, (lab, sc) in enumerate((("y deflection (mm)", 1e3), ("z deflection (mm)", 1e3), ("torsion (deg)", 180 / np.pi))):
        for law, name in (("invariable", "Invariable controller"), ("variable", "Variable controller")):
            axes[k].plot(t, sc * np.asarray(s[f"{law}/tip"])[:, k], lw=0.8, label=name)
        axes[k].set_ylabel(lab)
    axes[0].legend()
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"Spin ramp 0 -> {np.asarray(s['Omega']).max():.4g} rad/s")
    fig.tight_layout()
    with atomic_output(snakemake.output.fig_4_7) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    log.info("\n%s", table.to_string())
