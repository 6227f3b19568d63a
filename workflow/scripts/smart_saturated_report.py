"""Rule saturated_report: Figs 4.2-4.4 and results/tables/saturated_cases.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from flexsc.io.artefacts import atomic_output, load, write_table  # noqa: E402
from flexsc.io.rule_io import rule_log  # noqa: E402
from flexsc.stages.smart_beam import SAT_CASES  # noqa: E402


def save(fig, path):
    fig.tight_layout()
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


with rule_log(snakemake) as log:
    sims = {c: load(getattr(snakemake.input, c)) for c in SAT_CASES}
    names = snakemake.params.actuators
    limit = snakemake.params.voltage_limit
    rows = []
    for c, (_, _, title) in SAT_CASES.items():
        s = sims[c]
        u = np.asarray(s["u"])
        rows.append({"case": c, "description": title, "settling_time_s": float(s["settling_time"]),
                     **{f"max_voltage_{n}_V": float(np.abs(u[:, j]).max()) for j, n in enumerate(names)},
                     "max_commanded_voltage_V": float(np.abs(np.asarray(s["u_unsat"])).max()),
                     "voltage_limit_V": limit, "alpha_max": float(np.asarray(s["alpha"]).max())})
    write_table(snakemake.output.table, pd.DataFrame(rows))
    fig, ax = plt.subplots(figsize=(7, 3.5))
    s = sims["case_3"]
    ax.plot(s["t"], s["alpha"])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("alpha")
    ax.set_title("Time-varying parameter alpha (Case III)")
    save(fig, snakemake.output.fig_4_2)
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 3 * len(names)), sharex=True)
    for j, n in enumerate(names):
        for c, (_, _, title) in SAT_CASES.items():
            axes[j].plot(sims[c]["t"], np.asarray(sims[c]["u"])[:, j], lw=0.8, label=title)
        axes[j].axhline(limit, color="k", ls=":", lw=0.6)
        axes[j].axhline(-limit, color="k", ls=":", lw=0.6)
        axes[j].set_ylabel(f"actuator #{j + 1} ({n}) (V)")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    save(fig, snakemake.output.fig_4_3)
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for k, lab in enumerate(("y", "z")):
        for c, (_, _, title) in SAT_CASES.items():
            axes[k].plot(sims[c]["t"], 1e3 * np.asarray(sims[c]["tip"])[:, k], lw=0.8, label=title)
        axes[k].set_ylabel(f"tip {lab} (mm)")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    save(fig, snakemake.output.fig_4_4)
    log.info("\n%s", pd.DataFrame(rows).to_string())
