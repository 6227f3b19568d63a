"""Figures 6.22-6.32 (coupling control, book 6.4.3-6.4.4) and the metric-table gathering shared
with the testbed."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..io.figures import plt, save_figure

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["concat_metrics", "overlay", "figures"]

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
