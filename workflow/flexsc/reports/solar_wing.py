"""Figures of the solar wing (book 3.3.3): cantilever mode shapes (Fig 3.9) and the spin
influence on the frequencies (Figs 3.10-3.15)."""
from __future__ import annotations

import numpy as np
from mpl_toolkits.mplot3d.art3d import Line3DCollection

from ..io.figures import plt, save_figure


def plot_mode_shapes(modal, mesh_art, n: int, path, title: str) -> None:
    xyz = np.asarray(mesh_art["nodes/xyz"])
    dmap = np.asarray(mesh_art["dof_map"])
    Phi = np.asarray(modal["cantilever/Phi"])
    f = np.asarray(modal["cantilever/frequency_hz"])
    desc = modal["cantilever/description"]
    plates, beams = np.asarray(mesh_art["plates"]), np.asarray(mesh_art["beams"])
    fig = plt.figure(figsize=(13, 7))
    span = np.ptp(xyz, axis=0).max()
    for i in range(n):
        u = np.zeros(dmap.shape)
        u[dmap >= 0] = Phi[dmap[dmap >= 0], i]
        d = u[:, :3] * (0.15 * span / np.abs(u[:, :3]).max())
        p = xyz + d
        ax = fig.add_subplot(2, 3, i + 1, projection="3d")
        # one collection of outlines per element kind instead of one line artist per element
        # (~500 per panel): the same segments, styles and drawing order (plates, then yoke)
        ax.computed_zorder = False
        for segs, color, lw in ((p[np.concatenate([plates, plates[:, :1]], axis=1)], "tab:blue", 0.4),
                                (p[beams], "tab:red", 1.5)):
            ax.add_collection3d(Line3DCollection(segs, colors=color, linewidths=lw, capstyle="projecting",
                                                 joinstyle="round"))
        ax.set_title(f"#{i + 1}: {f[i]:.3f} Hz\n{desc[i]}", fontsize=9)
        ax.set_xlabel("x_s [m]")
        ax.set_ylabel("y_s [m]")
        ax.set_zlim(-0.3 * span, 0.3 * span)
        ax.view_init(elev=25, azim=-60)
    fig.suptitle(title)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


def plot_spin(modal, kind: str, arg, path, title: str, n_modes: int, book: dict | None = None) -> None:
    star = np.asarray(modal["spin/omega_star"])
    ft = np.asarray(modal["modes/tracked_frequency_hz"])
    ws = np.asarray(modal["modes/omega_star_frequency"])
    desc = modal["cantilever/description"]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    if kind == "frequency":
        i = int(arg) - 1
        ax.plot(star, ft[:, i], "o-", ms=3, label=f"mode {i + 1} ({desc[i]})")
        for a in (book or {}).get("spin_anchors", []):
            if int(a["mode"]) == i + 1:
                ax.plot(a["omega_star"], a["frequency_hz"], "kx", ms=8)
        ax.set_ylabel("frequency [Hz]")
    else:
        for i in range(min(n_modes, ft.shape[1])):
            if desc[i].split(" ", 1)[-1] == arg:
                ax.plot(star, ws[:, i], "o-", ms=3, label=f"{desc[i]} ({ft[0, i]:.3f} Hz)")
        ax.set_ylabel("ω* = ω_i / ω_i,0")
    ax.set_xlabel("Ω* = Ω / ω_1,0")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
