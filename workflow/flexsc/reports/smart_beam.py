"""Tables and figures of the smart beam (book 4.3): PPF gains and responses (Figs 4.5-4.6), the
saturated cases (Figs 4.2-4.4), the spin ramp (Fig 4.7) and SMC against LQR."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..io.figures import plt, save_figure
from ..stages.smart_beam import SAT_CASES

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["ppf_gains_table", "fig_ppf_response", "saturated_table", "fig_saturated", "spin_ramp_table",
           "fig_spin_ramp", "smc_table", "fig_smc_vs_lqr"]

_TIP = (("y deflection (mm)", 1e3), ("z deflection (mm)", 1e3), ("torsion (deg)", 180 / np.pi))


def ppf_gains_table(ppf, book: dict) -> pd.DataFrame:
    """PPF filter stiffness Kc, damping Cc and gain G at rest and at the design speed, against the book."""
    import pandas as pd

    rows = []
    for label in ("rest", "design"):
        for q in ("Kc", "Cc", "G"):
            for i, v in enumerate(np.asarray(ppf[f"{label}/{q}"])):
                b = book["ppf"][label][q][i]
                rows.append({"speed": label, "Omega": float(np.asarray(ppf[f"{label}/Omega"])), "quantity": q,
                             "mode": i + 1, "value": v, "book": b, "rel_error": (v - b) / b})
    return pd.DataFrame(rows)


def fig_ppf_response(sim: dict, case: str, Omega: float, path) -> None:
    """Figs 4.5/4.6: open- and closed-loop tip response to the impulse or random tip load."""
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for k, (lab, sc) in enumerate(_TIP):
        axes[k].plot(sim["t"], sc * sim["open"][:, k], lw=0.8, label="open loop")
        axes[k].plot(sim["t"], sc * sim["closed"][:, k], lw=0.8, label="closed loop (PPF)")
        axes[k].set_ylabel(lab)
    axes[0].legend()
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"Tip response, {case} tip load in z, Omega = {Omega:.4g} rad/s")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


def saturated_table(sims: dict, names, limit: float) -> pd.DataFrame:
    """Settling time and voltages of the saturated Cases I-III."""
    import pandas as pd

    rows = []
    for c, (_, _, title) in SAT_CASES.items():
        s = sims[c]
        u = np.asarray(s["u"])
        rows.append({"case": c, "description": title, "settling_time_s": float(s["settling_time"]),
                     **{f"max_voltage_{n}_V": float(np.abs(u[:, j]).max()) for j, n in enumerate(names)},
                     "max_commanded_voltage_V": float(np.abs(np.asarray(s["u_unsat"])).max()),
                     "voltage_limit_V": limit, "alpha_max": float(np.asarray(s["alpha"]).max())})
    return pd.DataFrame(rows)


def fig_saturated(sims: dict, names, limit: float, paths: dict) -> None:
    """Fig 4.2 (alpha of Case III), Fig 4.3 (voltages), Fig 4.4 (tip deflections); ``paths`` by figure."""
    fig, ax = plt.subplots(figsize=(7, 3.5))
    s = sims["case_3"]
    ax.plot(s["t"], s["alpha"])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("alpha")
    ax.set_title("Time-varying parameter alpha (Case III)")
    fig.tight_layout()
    save_figure(fig, paths["fig_4_2"], dpi=110)
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 3 * len(names)), sharex=True)
    for j, n in enumerate(names):
        for c, (_, _, title) in SAT_CASES.items():
            axes[j].plot(sims[c]["t"], np.asarray(sims[c]["u"])[:, j], lw=0.8, label=title)
        axes[j].axhline(limit, color="k", ls=":", lw=0.6)
        axes[j].axhline(-limit, color="k", ls=":", lw=0.6)
        axes[j].set_ylabel(f"actuator #{j + 1} ({n}) (V)")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    save_figure(fig, paths["fig_4_3"], dpi=110)
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for k, lab in enumerate(("y", "z")):
        for c, (_, _, title) in SAT_CASES.items():
            axes[k].plot(sims[c]["t"], 1e3 * np.asarray(sims[c]["tip"])[:, k], lw=0.8, label=title)
        axes[k].set_ylabel(f"tip {lab} (mm)")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    save_figure(fig, paths["fig_4_4"], dpi=110)


def spin_ramp_table(s) -> pd.DataFrame:
    """Settling times and peaks of the open loop and the invariable/variable PPF on the spin ramp."""
    import pandas as pd

    rows = []
    for law in ("open", "invariable", "variable"):
        for k, q in enumerate(("y", "z", "torsion")):
            y = np.asarray(s[f"{law}/tip"])[:, k]
            rows.append({"controller": law, "quantity": q,
                         "settling_time_s": float(np.asarray(s[f"{law}/settling_time"])[k]),
                         "max_abs": float(np.abs(y).max() * (1e3 if k < 2 else 180 / np.pi)),
                         "units": "mm" if k < 2 else "deg"})
    return pd.DataFrame(rows)


def fig_spin_ramp(s, path) -> None:
    """Fig 4.7: tip response under the invariable and the variable (scheduled) PPF."""
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    t = np.asarray(s["t"])
    for k, (lab, sc) in enumerate(_TIP):
        for law, name in (("invariable", "Invariable controller"), ("variable", "Variable controller")):
            axes[k].plot(t, sc * np.asarray(s[f"{law}/tip"])[:, k], lw=0.8, label=name)
        axes[k].set_ylabel(lab)
    axes[0].legend()
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"Spin ramp 0 -> {np.asarray(s['Omega']).max():.4g} rad/s")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


def smc_table(s) -> pd.DataFrame:
    """Settling time, peaks and control energy of the smart-beam SMC against the LQR."""
    import pandas as pd

    rows = []
    for law in ("smc", "lqr"):
        tip, u = np.asarray(s[f"{law}/tip"]), np.asarray(s[f"{law}/u"])
        rows.append({"controller": law.upper(), "settling_time_s": float(s[f"{law}/settling_time"]),
                     "max_tip_y_mm": 1e3 * np.abs(tip[:, 0]).max(), "max_tip_z_mm": 1e3 * np.abs(tip[:, 1]).max(),
                     "max_voltage_V": float(np.abs(u).max()), "control_energy_V2s": float(s[f"{law}/control_energy"]),
                     "final_tip_mm": 1e3 * float(np.abs(tip[-1, :2]).max())})
    return pd.DataFrame(rows)


def fig_smc_vs_lqr(s, path) -> None:
    """Tip deflections and voltages of the smart-beam SMC and LQR under saturation."""
    t = np.asarray(s["t"])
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
    save_figure(fig, path, dpi=110)
