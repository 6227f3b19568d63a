"""Figures 6.22-6.32 (coupling control, book 6.4.3-6.4.4) and the metric-table gathering shared
with the testbed."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..io.figures import plt, save_figure

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["concat_metrics", "overlay", "figures", "ppf_tradeoff_figure", "attitude_law_study"]

COLUMNS = ["case", "metric", "value", "unit", "book"]


def concat_metrics(paths) -> pd.DataFrame:
    """One long table (case, metric, value, unit, book) from per-case CSVs, in the given order."""
    import pandas as pd

    tab = pd.concat([pd.read_csv(p) for p in paths], ignore_index=True)
    missing = [c for c in COLUMNS if c not in tab.columns]
    if missing:
        raise ValueError(f"metric tables lack columns {missing}")
    return tab[COLUMNS]


def overlay(path, series, ylabel, title, *, xlabel="time (s)", zoom=None, config=None, inputs=None,
            ylim=None):
    """One figure: ``series`` = [(t, y, label, style)]; with ``zoom`` = (t0, t1) a second panel
    (b) shows that window (the book's 'zoomed portion')."""
    n = 2 if zoom else 1
    fig, axes = plt.subplots(n, 1, figsize=(6.4, 3.2 * n), squeeze=False)
    for i, ax in enumerate(axes[:, 0]):
        for t, y, label, style in series:
            m = slice(None) if i == 0 else (t >= zoom[0]) & (t <= zoom[1])
            ax.plot(t[m], y[m], style, label=label, lw=1.1)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        if ylim is not None and i == 0:
            ax.set_ylim(*ylim)
        if any(s[2] for s in series):
            ax.legend(loc="best", fontsize=8)
        if n == 2:
            ax.set_title(["(a) complete time history", "(b) zoomed portion"][i], fontsize=9)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, config=config, inputs=inputs)


def figures(sims: dict, out: dict, config=None, inputs=None) -> None:
    """Figs 6.22-6.32 from the loaded sims {case: Artefact}; ``out`` {fig_6_nn: path}."""
    g = lambda c, k: np.asarray(sims[c][k])  # noqa: E731
    t10p, t60p = g("slew_10deg_ppf", "t"), g("slew_60deg_ppf", "t")
    kw = dict(config=config, inputs=inputs)

    def pair(c, key, scale=1.0, col=None):
        y0, y1 = g(c, key), g(c + "_ppf", key)
        if col is not None:
            y0, y1 = y0[:, col], y1[:, col]
        return [(g(c, "t"), scale * y0, "SMC", "-"), (g(c + "_ppf", "t"), scale * y1, "coupling control", "--")]

    overlay(out["fig_6_22"], [(t10p, g("slew_10deg_ppf", "V")[:, 0], "", "-")], "voltage (V)",
            "Fig 6.22 Piezoelectric actuation voltage (10 deg, coupling control)", **kw)
    overlay(out["fig_6_23"], pair("slew_10deg", "tip", 1e3), "tip z-displacement (mm)",
            "Fig 6.23 Flexural vibration of the plate tip (10 deg)", **kw)
    overlay(out["fig_6_24"], pair("slew_10deg", "tau"), "torque (N m)", "Fig 6.24 Control torque (10 deg)", **kw)
    overlay(out["fig_6_25"], pair("slew_10deg", "angle", 180 / np.pi), "attitude angle (deg)",
            "Fig 6.25 Hub attitude angle (10 deg)", **kw)
    overlay(out["fig_6_26"], pair("slew_10deg", "omega", 180 / np.pi), "angular velocity (deg/s)",
            "Fig 6.26 Hub angular velocity (10 deg)", zoom=(4.0, 12.0), **kw)
    overlay(out["fig_6_27"], pair("slew_60deg", "tau"), "torque (N m)", "Fig 6.27 Control torque (60 deg)", **kw)
    overlay(out["fig_6_28"], [(t60p, g("slew_60deg_ppf", "V")[:, 0], "", "-")], "voltage (V)",
            "Fig 6.28 Piezoelectric actuation voltage (60 deg)", **kw)
    overlay(out["fig_6_29"], pair("slew_60deg", "omega", 180 / np.pi), "angular velocity (deg/s)",
            "Fig 6.29 Hub angular velocity (60 deg)", **kw)
    overlay(out["fig_6_30"], pair("slew_60deg", "angle", 180 / np.pi), "attitude angle (deg)",
            "Fig 6.30 Hub attitude angle (60 deg)", **kw)
    overlay(out["fig_6_31"], pair("slew_60deg", "eta", 1.0, col=0), "eta_1 (kg^0.5 m)",
            "Fig 6.31 First modal coordinate (60 deg)", **kw)
    overlay(out["fig_6_32"], pair("slew_60deg", "tip", 1e3), "tip z-displacement (mm)",
            "Fig 6.32 Flexural vibration of the plate tip (60 deg)", **kw)


def ppf_tradeoff_figure(tr, limits, path, config=None, inputs=None) -> None:
    """The PPF gain trade-off (plant.h5 ``ppf_tradeoff``): the plate's vibration energy under a hub
    torque (the free-hub criterion), slowest decay rate and mode damping,
    static softening, and the design slew's voltage range over the scanned kappa_s; the chosen
    design marked, the infeasible points open."""
    k = np.asarray(tr["kappa"], float)
    ch = int(np.asarray(tr["chosen"]))
    feas = np.asarray(tr["feasible"]).astype(bool)
    fig, ax = plt.subplots(3, 1, figsize=(6.4, 7.6), sharex=True)
    z = np.asarray(tr["zeta_modes"], float)
    ax[0].plot(k, tr["free_hub_energy_ratio"], "c-D", label="plate energy under a hub torque, hub free (6.65), / no PPF")
    ax[0].plot(k, tr["decay_rate"], "k-o", label="slowest decay rate of 6.61 (1/s)")
    for j in range(min(z.shape[1], 2)):
        ax[0].plot(k, 10 * z[:, j], "--", label=f"10 x damping ratio, mode {j + 1}")
    ax[1].plot(k, 1.0 / (1.0 - k), "b-o", label="quasi-static deflection along B_a, 1/(1-kappa_s)")
    ax[1].plot(k, tr["margin_6_62"], "g-s", label="Eq 6.62 margin")
    ax[2].plot(k, tr["voltage_max"], "r-^", label="max V, design slew")
    ax[2].plot(k, tr["voltage_min"], "m-v", label="min V, design slew")
    for lim in limits:
        ax[2].axhline(lim, color="0.5", lw=0.8, ls=":")
    for a in ax:
        a.axvline(k[ch], color="orange", lw=2, alpha=0.6, label="chosen" if a is ax[0] else None)
        a.plot(k[~feas], np.full((~feas).sum(), np.nan), "x")
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="best")
    ax[2].plot(k[~feas], np.asarray(tr["voltage_min"])[~feas], "kx", ms=9, label="outside the bounds")
    ax[2].set_xlabel("static softening kappa_s (fraction of the Eq 6.62 limit)")
    ax[0].set_ylabel("1/s, 1")
    ax[1].set_ylabel("1")
    ax[2].set_ylabel("V")
    fig.suptitle("PPF design: added damping vs static softening vs voltage (6.4.2-6.4.3)", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, config=config, inputs=inputs)


STUDY_METRICS = {"attitude_reached_s": "time to target (s)", "tip_vibration_amplitude_mm": "vibration amplitude (mm)",
                 "voltage_min_V": "V min (V)", "voltage_max_V": "V max (V)",
                 "torque_jitter_p2p_during_Nm": "torque jitter p2p during (N m)",
                 "rate_jitter_p2p_after_dps": "rate jitter p2p after (deg/s)"}


def attitude_law_study(table, readings: dict, limits) -> pd.DataFrame:
    """The 6.4.3 attitude-law study: for each reading {name: (case without PPF, case with PPF)} of
    the coupling metric table, the metrics with and without PPF and the three tests the section
    states (PPF lowers the amplitude; the time is essentially unchanged, < 5 %; the voltage stays
    inside the limits without touching them)."""
    import pandas as pd

    v = table.set_index(["case", "metric"])["value"]
    rows = []
    lo, hi = limits
    for name, (c0, c1) in readings.items():
        r = {"reading": name, "case": c0, "case_ppf": c1}
        for m in STUDY_METRICS:
            r[m] = float(v.get((c0, m), np.nan))
            r[m + "_ppf"] = float(v.get((c1, m), np.nan))
        r["amplitude_ratio"] = r["tip_vibration_amplitude_mm_ppf"] / r["tip_vibration_amplitude_mm"]
        r["time_change"] = abs(r["attitude_reached_s_ppf"] / r["attitude_reached_s"] - 1.0)
        r["ppf_lowers_amplitude"] = bool(r["amplitude_ratio"] < 1.0)
        r["time_unchanged_5pc"] = bool(r["time_change"] < 0.05)
        r["voltage_inside_limits"] = bool(lo < r["voltage_min_V_ppf"] and r["voltage_max_V_ppf"] < hi)
        rows.append(r)
    return pd.DataFrame(rows)
