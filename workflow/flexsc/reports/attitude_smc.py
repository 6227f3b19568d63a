"""Figures of book 6.3.2 (sliding-mode attitude control on MRPs) from the simulation artefacts:
Figs 6.8-6.13 (hub-plate, single axis) and 6.14-6.20 (spacecraft, three axes); axes as printed
(CH6_7_GUIDE section 6)."""
from __future__ import annotations

import numpy as np

from ..io.figures import pyplot

__all__ = ["hub_plate_figures", "spacecraft_figures"]

AX = ("x", "y", "z")


def _fig(n=1, h=3.2):
    plt = pyplot()
    fig, axs = plt.subplots(n, 1, figsize=(6.4, h * n), squeeze=False)
    return fig, axs[:, 0]


def hub_plate_figures(art, theta_target_deg: float, phi: float) -> dict:
    """{fig_6_8 ... fig_6_13: matplotlib figure} of the hub-plate run (artefact loaded)."""
    t = np.asarray(art["t"])
    h = lambda k: np.asarray(art[f"histories/{k}"])  # noqa: E731
    figs = {}
    spec = [("fig_6_8", "Fig 6.8 Control torque", h("tau"), "torque (N m)"),
            ("fig_6_9", "Fig 6.9 Hub angular velocity", np.degrees(h("rate")), "angular velocity (deg/s)"),
            ("fig_6_11", "Fig 6.11 Hub MRP", h("sigma"), "MRP sigma"),
            ("fig_6_12", "Fig 6.12 Switching function", h("s"), "s (rad/s)"),
            ("fig_6_13", "Fig 6.13 Plate-tip displacement", 1e3 * h("tip"), "tip displacement (mm)")]
    for name, title, y, lab in spec:
        fig, (ax,) = _fig()
        ax.plot(t, y, lw=1.0)
        if name == "fig_6_12":
            ax.axhline(phi, color="grey", ls=":", lw=0.8, label="boundary layer ±Φ")
            ax.axhline(-phi, color="grey", ls=":", lw=0.8)
            ax.legend()
        ax.set(xlabel="time (s)", ylabel=lab, title=title, xlim=(t[0], t[-1]))
        ax.grid(alpha=0.3)
        fig.tight_layout()
        figs[name] = fig
    fig, (ax,) = _fig()
    ax.plot(t, np.degrees(h("theta")), lw=1.0, label="actual")
    ax.plot(t, np.full_like(t, theta_target_deg), "--", lw=1.0, label="targeted")
    ax.set(xlabel="time (s)", ylabel="hub angle (deg)", title="Fig 6.10 Hub attitude angle", xlim=(t[0], t[-1]))
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    figs["fig_6_10"] = fig
    return dict(sorted(figs.items(), key=lambda kv: int(kv[0].split("_")[-1])))


def spacecraft_figures(art, euler_target_deg, phi: float, mode_groups=((0, 1), (2, 3), (4, 5))) -> dict:
    """{fig_6_14 ... fig_6_20} of the spacecraft run."""
    t = np.asarray(art["t"])
    h = lambda k: np.asarray(art[f"histories/{k}"])  # noqa: E731
    figs = {}
    s = h("s")
    fig, (a, b) = _fig(2)
    for j in range(3):
        a.plot(t, s[:, j], lw=1.0, label=f"s{j + 1}")
    a.set(xlim=(0, min(20.0, t[-1])), xlabel="time (s)", ylabel="s (rad/s)", title="Fig 6.14a Sliding manifold")
    m = (t >= 10.0) & (t <= 20.0)
    for j in range(3):
        b.plot(t[m], 1e4 * s[m, j], lw=1.0, label=f"s{j + 1}")
    b.axhline(1e4 * phi, color="grey", ls=":", lw=0.8)
    b.axhline(-1e4 * phi, color="grey", ls=":", lw=0.8)
    b.set(xlabel="time (s)", ylabel="s (1e-4 rad/s)", title="Fig 6.14b Zoom 10-20 s (dotted: ±Φ)")
    for ax in (a, b):
        ax.legend()
        ax.grid(alpha=0.3)
    fig.tight_layout()
    figs["fig_6_14"] = fig

    def three(name, title, y, lab, target=None, xmax=None, comps=AX):
        fig, axs = _fig(3, 2.4)
        for j, ax in enumerate(axs):
            ax.plot(t, y[:, j], lw=1.0, label="actual" if target is not None else None)
            if target is not None:
                ax.plot(t, np.full_like(t, target[j]), "--", lw=1.0, label="targeted")
                ax.legend()
            ax.set(ylabel=f"{comps[j]} {lab}", xlim=(0, t[-1] if xmax is None else min(xmax[j], t[-1])))
            ax.grid(alpha=0.3)
        axs[0].set_title(title)
        axs[-1].set_xlabel("time (s)")
        fig.tight_layout()
        figs[name] = fig

    three("fig_6_15", "Fig 6.15 Control torque", h("tau"), "torque (N m)", xmax=(10.0, 40.0, 10.0))
    three("fig_6_16", "Fig 6.16 MRP", h("sigma"), "sigma", target=np.asarray(art["sigma_target"]))
    three("fig_6_17", "Fig 6.17 Angular velocity", np.degrees(h("omega")), "omega (deg/s)")
    eul = np.degrees(h("euler"))
    three("fig_6_18", "Fig 6.18 Euler angles (3-2-1: R = Rz(yaw) Ry(pitch) Rx(roll))", eul, "(deg)",
          target=np.asarray(euler_target_deg, float), comps=("roll", "pitch", "yaw"))
    eta = h("eta")
    fig, axs = _fig(len(mode_groups), 2.4)
    for ax, grp in zip(axs, mode_groups):
        for k in grp:
            if k < eta.shape[1]:
                ax.plot(t, eta[:, k], lw=1.0, label=f"eta{k + 1}")
        ax.set(ylabel="modal coordinate", xlim=(t[0], t[-1]))
        ax.legend()
        ax.grid(alpha=0.3)
    axs[0].set_title("Fig 6.19 Wing modal coordinates")
    axs[-1].set_xlabel("time (s)")
    fig.tight_layout()
    figs["fig_6_19"] = fig
    tip = 1e3 * h("tip")
    fig, axs = _fig(2, 2.8)
    for ax, j, lab in zip(axs, (1, 2), ("y", "z")):
        ax.plot(t, tip[:, j], lw=1.0)
        ax.set(ylabel=f"tip {lab}-displacement (mm)", xlim=(t[0], t[-1]))
        ax.grid(alpha=0.3)
    axs[0].set_title("Fig 6.20 Wing-tip displacements (book's axis label '(m)': mm)")
    axs[-1].set_xlabel("time (s)")
    fig.tight_layout()
    figs["fig_6_20"] = fig
    return dict(sorted(figs.items(), key=lambda kv: int(kv[0].split("_")[-1])))
