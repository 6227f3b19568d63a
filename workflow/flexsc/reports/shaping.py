"""Figures 5.13-5.31 and the beyond-the-book maps of the input-shaping stage."""
from __future__ import annotations

import numpy as np

from ..io.figures import plt, save_figure
from ..shaping import shapers as sh
from ..stages.shaping import case_key

__all__ = ["plot_figure", "plot_sensitivity_maps", "plot_tradeoff"]

_LABELS = {"torque": ("torque", "N m", ["x", "y", "z"]),
           "omega": ("angular velocity", "deg/s", ["x", "y", "z"]),
           "eta": ("modal coordinate", "kg^0.5 m", ["η1", "η2", "η3", "η4", "η5", "η6"]),
           "tip": ("tip displacement", "m", ["x_s", "y_s", "z_s"]),
           "euler_deg": ("Euler angle", "deg", ["roll", "pitch", "yaw"]),
           "attitude_error_deg": ("attitude error", "deg", [""])}
_NAMES = {"unshaped": "bang-bang", "zv": "VA-ZV", "zvd": "VA-ZVD", "zvdd": "VA-ZVDD"}




def _series(arts, shaper, e, z, quantity):
    g = arts[shaper][case_key(e, z)]
    y = np.asarray(g[quantity], float)
    if quantity == "omega":
        y = np.degrees(y)
    return np.asarray(g["t"]), (y[:, None] if y.ndim == 1 else y)


def plot_figure(spec: dict, arts: dict, cfg: dict, path) -> None:
    """One figure from a spec: {"quantity", "components", "series": [[shaper, e, z], ...], "title"}
    or {"quantity": "schematic", "order": k} for the shaper principle (Figs 5.21, 5.22)."""
    if spec["quantity"] == "schematic":
        return _schematic(spec, path, plt)
    name, unit, comp_names = _LABELS[spec["quantity"]]
    comps = spec.get("components", [0])
    fig, axes = plt.subplots(len(comps), 1, figsize=(7.0, 2.2 * len(comps) + 0.8), sharex=True, constrained_layout=True)
    axes = np.atleast_1d(axes)
    T = cfg["maneuver"]["duration"]
    for (shaper, e, z), ls in zip(spec["series"], ["-", "--", ":", "-."] * 3):
        t, y = _series(arts, shaper, e, z, spec["quantity"])
        label = _NAMES[shaper] + (f", ε = {e:g} %" if e else "") + (f", ζ = {z:g}" if z else "")
        for ax, c in zip(axes, comps):
            ax.plot(t, y[:, c], ls=ls, lw=1.1, label=label)
    for ax, c in zip(axes, comps):
        ax.axvline(T, color="0.6", lw=0.7)
        ax.set_ylabel(f"{comp_names[c]} [{unit}]".strip())
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("t [s]")
    torque = next(iter(arts.values())).attrs.get("torque_model", "")
    fig.suptitle(f"{spec['title']} ({torque} torque model)" if torque else spec["title"])
    save_figure(fig, path, dpi=110)


def _schematic(spec, path, plt):
    order = spec["order"]
    w = 2 * np.pi
    s = sh.classic_shaper(order, w, 0.0)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.4), constrained_layout=True)
    a1.stem(s.times, s.amplitudes)
    a1.set_xlabel("t / T")
    a1.set_ylabel("impulse amplitude")
    a1.set_title(f"{['', 'ZV', 'ZVD', 'ZVDD'][order]} impulses (period T = 1)")
    ratio = np.linspace(0.5, 1.5, 401)
    for k, ls in zip((1, 2, 3), ("-", "--", ":")):
        ck = sh.classic_shaper(k, w, 0.0)
        a2.plot(ratio, sh.residual_vibration(ck.amplitudes, ck.times, ratio * w), ls=ls, label=["ZV", "ZVD", "ZVDD"][k - 1])
    a2.set_xlabel("ω / ω_design")
    a2.set_ylabel("residual vibration V [%]")
    a2.set_title("sensitivity")
    a2.legend()
    for a in (a1, a2):
        a.grid(alpha=0.3)
    fig.suptitle(spec["title"])
    save_figure(fig, path, dpi=110)


def plot_sensitivity_maps(df, path, quantity: str = "eta1") -> None:
    """Heat maps of the residual peak of ``quantity`` over (frequency error, damping), one
    panel per shaper, shared log colour scale.  A slew that leaves ``quantity`` unexcited (every
    peak 0, e.g. a mode the slew's axis does not couple to) is drawn on a linear scale and says so."""
    from matplotlib.colors import LogNorm, Normalize
    d = df[df["quantity"] == quantity]
    shapers = list(dict.fromkeys(d["shaper"]))
    fig, axes = plt.subplots(1, len(shapers), figsize=(3.4 * len(shapers), 3.4), constrained_layout=True,
                             sharey=True)
    axes = np.atleast_1d(axes)
    vals = d["peak"].to_numpy()
    excited = bool((vals > 0).any())
    norm = (LogNorm(vmin=max(vals[vals > 0].min(), vals.max() * 1e-6), vmax=vals.max()) if excited
            else Normalize(vmin=0.0, vmax=1.0))
    for ax, shaper in zip(axes, shapers):
        g = d[d["shaper"] == shaper].pivot_table(index="damping_ratio", columns="freq_error_pct", values="peak")
        im = ax.pcolormesh(g.columns, g.index, np.maximum(g.to_numpy(), norm.vmin), norm=norm, shading="nearest")
        ax.set_title(_NAMES[shaper], fontsize=9)
        ax.set_xlabel("frequency error [%]")
    axes[0].set_ylabel("damping ratio")
    fig.colorbar(im, ax=list(axes), label=f"residual peak of {quantity} after the slew")
    if not excited:
        fig.suptitle(f"{quantity} is not excited by this slew: every residual peak is 0", fontsize=10)
    save_figure(fig, path, dpi=110)


def plot_tradeoff(df, path) -> None:
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.4), constrained_layout=True)
    excited = bool((df["eta1_peak"] > 0).any())        # a slew that leaves eta1 unexcited: linear axis, said
    for shaper, g in df.groupby("shaper", sort=False):
        (a1.semilogy if excited else a1.plot)(g["duration_s"], g["eta1_peak"], "o-", label=_NAMES[shaper])
        a2.plot(g["duration_s"], g["peak_torque_Nm"], "o-", label=_NAMES[shaper])
    a1.set_ylabel("residual peak of η1" if excited else "residual peak of η1 (0: not excited)")
    a2.set_ylabel("peak torque [N m]")
    for a in (a1, a2):
        a.set_xlabel("slew duration [s]")
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    save_figure(fig, path, dpi=110)
