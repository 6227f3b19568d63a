"""Tables 3.2-3.6 and Figures 3.2-3.7 of book 3.2.1 from the modal artefacts.

Tables are long-form pandas DataFrames (one value per row).  Wherever the book prints a
value the table carries it in ``book`` with ``rel_error`` = |value - book| / |book|
(and ``abs_error``, since the book prints 0 where the relative error is undefined).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..io.figures import plt, save_figure

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["speed_index", "modes_at", "table_3_2", "table_3_3", "table_3_4", "table_spin",
           "plot_mode_shapes", "plot_spin_curves"]


def speed_index(modal, omega_star: float) -> int:
    star = np.asarray(modal["spin/omega_star"])
    hits = np.flatnonzero(np.isclose(star, omega_star, rtol=0, atol=1e-9))
    if hits.size == 0:
        raise KeyError(f"Omega* = {omega_star} is not on the sweep grid of this modal artefact "
                       f"(grid {star.min()}..{star.max()}, {star.size} points)")
    return int(hits[0])


def modes_at(modal, omega_star: float, n_modes: int, key: str = "omega_star_frequency"):
    """(values, stable) of the first n_modes (|lam| order) at a spin speed on the grid."""
    j = speed_index(modal, omega_star)
    vals = np.asarray(modal[f"modes/{key}"])[j, :n_modes]
    stable = np.asarray(modal["modes/stable"])[j, :n_modes].astype(bool)
    if vals.size < n_modes:
        raise ValueError(f"the modal artefact holds {vals.size} modes, {n_modes} requested")
    return vals, stable


def _compare(df: pd.DataFrame) -> pd.DataFrame:
    book = df["book"].astype(float)
    err = (df["value" if "value" in df else "value_hz"] - book).abs()
    df["abs_error"] = err
    df["rel_error"] = np.where(book.abs() > 0, err / book.abs(), np.nan)
    return df


def table_3_2(modal, omega_star, n_modes: int, book_rows) -> pd.DataFrame:
    """Symmetric beam: omega_i* at each Omega* (all branches; the book omits 22.034 - Omega*)."""
    import pandas as pd

    book = {(float(s), int(m)): float(v) for s, m, v in book_rows}
    rows = []
    for s in omega_star:
        vals, stable = modes_at(modal, s, n_modes)
        for i in range(n_modes):
            rows.append({"omega_star": float(s), "mode": i + 1,
                         "value": float(vals[i]) if stable[i] else np.nan, "stable": bool(stable[i]),
                         "book": book.get((float(s), i + 1), np.nan)})
    return _compare(pd.DataFrame(rows))


def table_3_3(modals: dict, n_modes: int, book: dict) -> pd.DataFrame:
    """Examples I and II at rest, with and without warping, Hz.  ``modals`` maps
    (example, warping) -> modal artefact; ``book`` is the reference's table_3_3."""
    import pandas as pd

    rows = []
    for (example, warping), modal in modals.items():
        vals, _ = modes_at(modal, 0.0, n_modes, key="frequency_hz")
        ref = book[example]["with_warping" if warping else "without_warping"]
        lit = book[example]["literature"]
        for i in range(n_modes):
            rows.append({"example": example, "mode": i + 1, "warping": bool(warping),
                         "value_hz": float(vals[i]),
                         "book": ref[i] if i < len(ref) and ref[i] is not None else np.nan,
                         "literature": lit[i] if (warping and i < len(lit) and lit[i] is not None) else np.nan})
    return _compare(pd.DataFrame(rows))


def table_3_4(modal, omega_star, n_modes: int, book: dict) -> pd.DataFrame:
    """Example III: frequencies in Hz against Omega*."""
    import pandas as pd

    ref = {float(s): v for s, v in zip(book["omega_star"], book["values"])}
    rows = []
    for s in omega_star:
        vals, stable = modes_at(modal, s, n_modes, key="frequency_hz")
        for i in range(n_modes):
            b = ref.get(float(s))
            rows.append({"omega_star": float(s), "mode": i + 1,
                         "value_hz": float(vals[i]) if stable[i] else np.nan,
                         "book": b[i] if b is not None and i < len(b) else np.nan})
    return _compare(pd.DataFrame(rows))


def table_spin(modal, omega_star, n_modes: int) -> pd.DataFrame:
    """Tables 3.5/3.6: omega_i* against Omega*, and the critical speed as its own rows."""
    import pandas as pd

    rows = []
    for s in omega_star:
        vals, stable = modes_at(modal, s, n_modes)
        for i in range(n_modes):
            rows.append({"omega_star": float(s), "mode": i + 1,
                         "value": float(vals[i]) if stable[i] else np.nan,
                         "stable": bool(stable[i]), "critical": False})
    crit = float(modal.attrs["critical_omega_star"])
    if np.isfinite(crit):
        f = np.asarray(modal["critical/omega_star_frequency"])[:n_modes]
        for i in range(n_modes):
            rows.append({"omega_star": crit, "mode": i + 1, "value": 0.0 if i == 0 else float(f[i]),
                         "stable": True, "critical": True})
    df = pd.DataFrame(rows)
    df["book"] = np.nan      # the book's Tables 3.5/3.6 are not in the available text
    return df




def _nodal_shapes(modal, j: int, n_modes: int) -> np.ndarray:
    """(n_modes, n_nodes, DOF types) complex nodal displacements of the first modes at speed index
    j: the displacement half of each first-order eigenvector, DOFs placed by ``dof_map`` (0 where
    restrained)."""
    dof_map = np.asarray(modal["dof_map"])
    Phi = np.asarray(modal["modes/Phi"])[j]
    N = Phi.shape[0] // 2
    mask = dof_map >= 0
    out = np.zeros((n_modes,) + dof_map.shape, dtype=complex)
    for i in range(n_modes):
        out[i][mask] = Phi[N:, i][dof_map[mask]]
    return out


def mode_phase_table(modal, omega_star: float, n_modes: int, book_v_w_deg: float) -> pd.DataFrame:
    """Phases between the parts of the complex modes at the free end (3.2.1.3, Fig 3.3: "the z
    bending and the torsion have the same phase, and there is a 90 deg phase difference between
    the y and the z bending"): arg(v/w) and arg(phi/w) at the tip node, in degrees, and |arg(v/w)|
    against the book's 90 deg.  A part smaller than 1e-9 of the mode's largest translation has
    no phase (NaN)."""
    import pandas as pd

    j = speed_index(modal, omega_star)
    freq = np.asarray(modal["modes/frequency_hz"])[j]
    rows = []
    for i, nodal in enumerate(_nodal_shapes(modal, j, n_modes)):
        v, w, phi = nodal[-1, 1], nodal[-1, 2], nodal[-1, 3]
        scale = max(np.abs(nodal[:, 1:3]).max(), 1e-300)
        ok_w = abs(w) > 1e-9 * scale
        vw = float(np.degrees(np.angle(v / w))) if ok_w and abs(v) > 1e-9 * scale else np.nan
        pw = float(np.degrees(np.angle(phi / w))) if ok_w and abs(phi) > 0 else np.nan
        rows.append({"omega_star": omega_star, "mode": i + 1, "frequency_hz": float(freq[i]),
                     "phase_v_w_deg": vw, "abs_phase_v_w_deg": abs(vw), "phase_phi_w_deg": pw,
                     "book": book_v_w_deg, "rel_error": (abs(vw) - book_v_w_deg) / book_v_w_deg})
    return pd.DataFrame(rows)


def plot_mode_shapes(modal, omega_star: float, n_modes: int, path, title: str) -> None:
    """Real and imaginary parts of v, w and phi along the span (Figs 3.2, 3.3)."""
    j = speed_index(modal, omega_star)
    x = np.asarray(modal["nodes_x"])
    freq = np.asarray(modal["modes/frequency_hz"])[j]
    shapes = _nodal_shapes(modal, j, n_modes)
    fig, axes = plt.subplots(1, n_modes, figsize=(3.2 * n_modes, 3.4), sharey=True, constrained_layout=True)
    for i, ax in enumerate(np.atleast_1d(axes)):
        nodal = shapes[i].copy()
        # phase: the largest component real; translations (m) and twist (rad) are
        # normalised separately, each to a largest magnitude of one
        nodal /= nodal.ravel()[np.argmax(np.abs(nodal))]
        vw = nodal[:, 1:3] / max(np.abs(nodal[:, 1:3]).max(), 1e-300)
        phi = nodal[:, 3] / max(np.abs(nodal[:, 3]).max(), 1e-300)
        for k, (name, color) in enumerate((("v", "C0"), ("w", "C1"), ("φ", "C2"))):
            field = vw[:, k] if k < 2 else phi
            ax.plot(x / x[-1], field.real, color=color, label=f"Re {name}")
            ax.plot(x / x[-1], field.imag, color=color, ls="--", label=f"Im {name}")
        ax.set_title(f"mode {i + 1}: {freq[i]:.3f} Hz")
        ax.set_xlabel("x / L")
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("normalised amplitude (v, w and φ each)")
    np.atleast_1d(axes)[-1].legend(fontsize=7, loc="best")
    fig.suptitle(title)
    save_figure(fig, path, dpi=120)


def plot_spin_curves(series, n_modes: int, path, title: str) -> None:
    """omega* against Omega* along MAC-tracked branches (Figs 3.4-3.7).  ``series`` is a list
    of (label, linestyle, modal artefact); unstable stretches are left blank."""
    fig, ax = plt.subplots(figsize=(6.4, 4.6), constrained_layout=True)
    for label, ls, modal in series:
        star = np.asarray(modal["spin/omega_star"])
        w = np.asarray(modal["modes/omega_star_frequency"])
        branch = np.asarray(modal["modes/branch"])
        crit = float(modal.attrs["critical_omega_star"])
        below = np.flatnonzero(star < crit)
        to_zero = branch[below[-1], 0] if np.isfinite(crit) and below.size else None
        shown = np.zeros(w.shape, dtype=bool)
        for i, b in enumerate(branch[0, :n_modes]):
            curve = np.full(star.size, np.nan)
            for j in range(star.size):
                hit = np.flatnonzero(branch[j] == b)
                if hit.size:
                    curve[j] = w[j, hit[0]]
                    shown[j, hit[0]] = True
            x, y = star, curve
            if b == to_zero and crit <= star.max():     # the branch that reaches zero at Omega*_c
                k = below[-1] + 1
                x, y = np.insert(star, k, crit), np.insert(curve, k, 0.0)
            ax.plot(x, y, ls=ls, color=f"C{i}", label=f"{label} mode {i + 1}".strip())
            pad = np.r_[np.nan, y, np.nan]
            lone = np.isfinite(y) & np.isnan(pad[:-2]) & np.isnan(pad[2:])   # isolated stable points
            ax.plot(x[lone], y[lone], ls="none", marker="o", ms=3, color=f"C{i}")
        # frequencies below the top plotted branch that belong to no plotted branch
        # (e.g. a mode restabilised past a divergence band)
        top = np.nanmax(w[:, :n_modes])
        other = ~shown & np.isfinite(w) & (w <= top)
        if other.any():
            jj, kk = np.nonzero(other)
            ax.plot(star[jj], w[jj, kk], ls="none", marker=".", ms=3, color="0.4",
                    label=f"{label} other branches".strip())
        if np.isfinite(crit) and crit <= star.max():
            ax.axvline(crit, color="k", ls=ls, lw=0.8, label=f"{label} critical Ω* = {crit:.4f}".strip())
    ax.set_xlabel("spin speed parameter Ω*")
    ax.set_ylabel("natural frequency parameter ω*")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    save_figure(fig, path, dpi=120)
