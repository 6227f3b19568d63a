"""Rule smc_report: SMC against LQR, figure and table."""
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
    t = np.asarray(s["t"])
    rows = []
    for law in ("smc", "lqr"):
        tip, u = np.asarray(s[f"{law}/tip"]), np.asarray(s[f"{law}/u"])
        rows.append({"controller": law.upper(), "settling_time_s": float(s[f"{law}/settling_time"]),
                     "max_tip_y_mm": 1e3 * np.abs(tip[:, 0]).max(), "max_tip_z_mm": 1e3 * np.abs(tip[:, 1]).max(),
                     "max_voltage_V": float(np.abs(u).max()), "control_energy_V2s": float(s[f"{law}/control_energy"]),
                     "final_tip_mm": 1e3 * float(np.abs(tip[-1, :2]).max())})
    table = pd.DataFrame(rows)
    write_table(snakemake.output.table, table)
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for law in ("smc", "lqr"):
        tip, u = np.asarray(s[f"{law}/tip"]), np.asarray(s[f"{law}/u"])
        axes[0].plot(t, 1e3 * tip[:, 0], lw=0.8, label=law.upper())
        axes[1].plot(t, 1e3 * tip[:, 1], lw=0.8, label=law.upper())
        axes[2].plot(t, u[:, 0], lw=0.8, label=f"{law.upper()} actuator 1")
        axes[2].plot(t, u[:, 1], lw=0.8, ls="--", label=f"{law.upper()} actuator 2")
    axes[0].set_ylabel("tip y (mm)")
    axes[1].set_ylabel("tip z (mm)")
    axes[2].set_ylabel("voltage (V)")
    axes[2].set_xlabel("time (s)")
    axes[0].legend()
    axes[2].legend(fontsize=7)
    fig.suptitle("Sliding-mode control vs LQR under +-1000 V saturation")
    fig.tight_layout()
    with atomic_output(snakemake.output.fig) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    log.info("\n%s", table.to_string())
