"""Tables and figures of book 3.3 (spacecraft with rotating wings) from the system and
simulation artefacts: Table 3.9, the parameter comparison, Figs 3.16-3.28."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .. import spacecraft as sc
from ..io.figures import plt, save_figure

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["table_3_9", "parameters_table", "fig_inertia", "fig_coupling", "fig_sigma",
           "sim_figures", "first_vs_zero_table", "momentum_drift_table", "sim_to_h5",
           "sigma_response", "combo_coupling", "fig_schematic", "fig_system_mode_shapes"]

AXES = ("roll", "pitch", "yaw")




def attitude_modes(model: sc.SpacecraftModel, g: float):
    """Free-free modes at wing angle g with their descriptions and a mask of those that move
    the platform (the others are two-wing combinations coupled only with the translation)."""
    f, V, _ = sc.linear_modes(model, g)
    att = np.linalg.norm(V[:3], axis=0) / np.linalg.norm(V, axis=0)
    return f, V, sc.classify(model, V), att > 1e-9


def table_3_9(models: dict, angles_deg, n_modes: int) -> pd.DataFrame:
    """Six lowest elastic frequencies of the linearised free-free spacecraft (Eq 2.135) that
    take part in the attitude motion, per parameter set and wing angle.  Modes with no
    platform rotation at all (two-wing combinations that only couple with the skipped
    translation; they stay at the cantilever frequencies) are left out and counted in
    ``n_decoupled_skipped``."""
    import pandas as pd

    rows = []
    for name, model in models.items():
        for gdeg in angles_deg:
            f, V, desc, keep = attitude_modes(model, np.radians(gdeg))
            idx = np.flatnonzero(keep)[:n_modes]
            for m, k in enumerate(idx):
                rows.append({"parameter_set": name, "gamma_deg": float(gdeg), "mode": m + 1,
                             "value_hz": float(f[k]), "description": desc[k],
                             "n_decoupled_skipped": int((~keep[:k]).sum())})
    return pd.DataFrame(rows)


def combo_coupling(model: sc.SpacecraftModel, g: float = 0.0) -> tuple[np.ndarray, list[str]]:
    """D at gamma for the coordinates that couple with the attitude: the book set as it is;
    for a two-wing fe set the combinations (eta_1 -+ eta_2)/sqrt 2 of each wing mode, the one
    with the larger coupling (the book's six coordinates are these combinations)."""
    D = model.coefficients(g, derivatives=False)["D"]
    if len(model.parts) == 1:
        return D, list(model.mode_types)
    n = model.parts[0].n
    out = np.zeros((3, n))
    for k in range(n):
        a = (D[:, k] - D[:, n + k]) / np.sqrt(2)
        b = (D[:, k] + D[:, n + k]) / np.sqrt(2)
        out[:, k] = a if np.linalg.norm(a) >= np.linalg.norm(b) else b
    return out, list(model.mode_types[:n])


def parameters_table(book: sc.SpacecraftModel, fe: sc.SpacecraftModel, angles_deg) -> pd.DataFrame:
    """J entries at the given angles, the relative changes of J_yy and J_zz from gamma = 0 to
    90 deg (book 3.3.2.1) and |D| entries at gamma = 0 of both sets, with the relative difference
    fe vs book."""
    import pandas as pd

    rows = []
    names = "xyz"
    for gdeg in angles_deg:
        Jb = book.coefficients(np.radians(gdeg), derivatives=False)["J"]
        Jf = fe.coefficients(np.radians(gdeg), derivatives=False)["J"]
        for i in range(3):
            for j in range(i, 3):
                rows.append({"quantity": f"J_{names[i]}{names[j]}", "gamma_deg": float(gdeg), "mode": 0,
                             "book_set": Jb[i, j], "fe_set": Jf[i, j], "units": "kg m^2"})
    # 3.3.2.1: "the moment of inertia around the y and z axis changes by 1.49 and 1.88 %" as the
    # wings turn from 0 to 90 deg: |J(90) - J(0)| / J(0)
    for i in (1, 2):
        change = [100 * abs(m.coefficients(np.pi / 2, derivatives=False)["J"][i, i] /
                            m.coefficients(0.0, derivatives=False)["J"][i, i] - 1) for m in (book, fe)]
        rows.append({"quantity": f"J_{names[i]}{names[i]} change 0-90 deg", "gamma_deg": 90.0, "mode": 0,
                     "book_set": change[0], "fe_set": change[1], "units": "%"})
    Db, _ = combo_coupling(book)
    Df, _ = combo_coupling(fe)
    n = min(Db.shape[1], Df.shape[1])
    for i in range(3):
        for k in range(n):
            rows.append({"quantity": f"|D_{names[i]}{k + 1}|", "gamma_deg": 0.0, "mode": k + 1,
                         "book_set": abs(Db[i, k]), "fe_set": abs(Df[i, k]), "units": "kg^0.5 m"})
    df = pd.DataFrame(rows)
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.maximum(np.abs(df.book_set), 1e-9)
        df["rel_difference"] = np.where(np.abs(df.book_set) > 1e-6, (df.fe_set - df.book_set) / scale,
                                        np.where(np.abs(df.fe_set) > 1e-6, np.inf, 0.0))
    return df


def fig_inertia(arts: dict, path: str) -> None:
    """Fig 3.17: system inertia entries against the wing angle."""
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    for (name, art), ls in zip(arts.items(), ("-", "--")):
        g = np.asarray(art["gamma_deg"])
        J = np.asarray(art["coefficients/J"])
        for (i, j), col in zip(((0, 0), (1, 1), (2, 2)), ("C0", "C1", "C2")):
            axs[0].plot(g, J[:, i, j], ls, color=col, label=f"J_{'xyz'[i]}{'xyz'[j]} ({name})")
        axs[1].plot(g, J[:, 1, 2], ls, color="C3", label=f"J_yz ({name})")
    for ax in axs:
        ax.set_xlabel("wing angle γ (deg)")
        ax.set_ylabel("kg m²")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axs[0].set_title("diagonal inertia")
    axs[1].set_title("product of inertia")
    fig.suptitle("Fig 3.17: influence of the wing rotation on the spacecraft inertia")
    fig.tight_layout()
    save_figure(fig, path, dpi=120)


def fig_coupling(art, path: str, series=((1, 0), (1, 3), (1, 4), (2, 1))) -> None:
    """Fig 3.18: coupling coefficients D_y1, D_y4, D_y5 (out-of-plane) and D_z2 (in-plane)."""
    g = np.asarray(art["gamma_deg"])
    D = np.asarray(art["coefficients/D"])
    fig, ax = plt.subplots(figsize=(7, 4))
    for i, k in series:
        if k < D.shape[2]:
            ax.plot(g, D[:, i, k], label=f"D_{'xyz'[i]}{k + 1}")
    ax.set_xlabel("wing angle γ (deg)")
    ax.set_ylabel("coupling coefficient (kg$^{1/2}$ m)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title("Fig 3.18: rigid-flexible coupling coefficients during the wing rotation")
    fig.tight_layout()
    save_figure(fig, path, dpi=120)


def sigma_response(model: sc.SpacecraftModel, g: float, f_hz: np.ndarray) -> np.ndarray:
    """Singular values (3, n) of the open loop torques -> attitude angles (python-control)."""
    import control
    sys = sc.state_space(model, g)
    resp = control.singular_values_response(sys, omega=2 * np.pi * f_hz)
    return np.asarray(resp.fresp)[:, 0, :] if np.asarray(resp.fresp).ndim == 3 else np.asarray(resp.fresp)


def fig_sigma(model: sc.SpacecraftModel, angles_deg, f_hz: np.ndarray, path: str) -> None:
    """Fig 3.20: singular-value Bode diagram of the open loop at the wing angles."""
    fig, ax = plt.subplots(figsize=(8, 5))
    for gdeg, col in zip(angles_deg, ("C0", "C1", "C2", "C3", "C4")):
        s = sigma_response(model, np.radians(gdeg), f_hz)
        for k in range(s.shape[0]):
            ax.semilogx(f_hz, 20 * np.log10(s[k]), color=col, lw=1.0, label=f"γ = {gdeg:g}°" if k == 0 else None)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("singular values (dB, rad/(N m))")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title(f"Fig 3.20: singular values, torques -> attitude angles ({model.name} set)")
    fig.tight_layout()
    save_figure(fig, path, dpi=120)


def sim_to_h5(model: sc.SpacecraftModel, runs: dict, rate_dps: float, eta0: np.ndarray) -> dict:
    """Datasets of a zero-input artefact: both models' histories."""
    from ..io.artefacts import Q
    out = {"wing_rate": Q(np.radians(rate_dps), "rad/s", "constant wing rate"),
           "eta0": Q(eta0, "kg^0.5 m", "initial modal coordinates (quasi-static tip deflection)")}
    N = model.N
    for name, r in runs.items():
        out[name] = {
            "t": Q(r.t, "s", "time"),
            "gamma": Q(r.gamma, "rad", "wing angle"),
            "quaternion": Q(r.X[:, :4], "1", "attitude quaternion, scalar first, body -> inertial"),
            "angular_velocity": Q(r.X[:, 4:7], "rad/s", "platform angular velocity, body axes"),
            "eta": Q(r.X[:, 7:7 + N], "kg^0.5 m", "modal coordinates"),
            "eta_dot": Q(r.X[:, 7 + N:], "kg^0.5 m/s", "modal velocities"),
            "euler_321": Q(r.euler, "rad", "roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)"),
            "tip": Q(r.tip, "m", "point A (wing 1 tip) displacement, wing axes x_s, y_s, z_s"),
            "H_inertial": Q(r.H_inertial, "N m s", "angular momentum about o, inertial axes"),
            "nfev": Q(r.nfev, "1", "right-hand side evaluations"),
        }
    return out


def sim_figures(art, paths: list[str], rate_dps: float) -> None:
    """Figs 3.21-3.24 (or 3.25-3.28): tip displacement, angular velocities, Euler angles
    and the Euler-angle deviation first-order minus zero-order."""
    fo, zo = art["first_order"], art["zero_order"]
    t = np.asarray(fo["t"])
    titles = [f"tip (point A) displacements (Ω = {rate_dps:g} °/s)",
              f"angular velocities (Ω = {rate_dps:g} °/s)",
              f"Euler angles 3-2-1 (Ω = {rate_dps:g} °/s)",
              f"Euler angle deviation, first-order minus zero-order (Ω = {rate_dps:g} °/s)"]
    for k, (path, title) in enumerate(zip(paths, titles)):
        fig, axs = plt.subplots(3 if k in (1, 2) else (2 if k == 0 else 3), 1, figsize=(8, 7), sharex=True)
        if k == 0:
            for ax, j, lab in zip(axs, (1, 2), ("y_s", "z_s")):
                ax.plot(t, np.asarray(fo["tip"])[:, j], label="first-order")
                ax.plot(t, np.asarray(zo["tip"])[:, j], "--", label="zero-order")
                ax.set_ylabel(f"{lab} (m)")
        elif k == 1:
            for j, ax in enumerate(axs):
                ax.plot(t, np.degrees(np.asarray(fo["angular_velocity"])[:, j]), label="first-order")
                ax.plot(t, np.degrees(np.asarray(zo["angular_velocity"])[:, j]), "--", label="zero-order")
                ax.set_ylabel(f"ω_{'xyz'[j]} (°/s)")
        elif k == 2:
            for j, ax in enumerate(axs):
                ax.plot(t, np.degrees(np.asarray(fo["euler_321"])[:, j]), label="first-order")
                ax.plot(t, np.degrees(np.asarray(zo["euler_321"])[:, j]), "--", label="zero-order")
                ax.set_ylabel(f"{AXES[j]} (°)")
        else:
            d = np.degrees(np.asarray(fo["euler_321"]) - np.asarray(zo["euler_321"]))
            for j, ax in enumerate(axs):
                ax.plot(t, d[:, j], color="C3")
                ax.set_ylabel(f"Δ{AXES[j]} (°)")
        for ax in np.atleast_1d(axs):
            ax.grid(True, alpha=0.3)
        if k < 3:
            np.atleast_1d(axs)[0].legend()
        np.atleast_1d(axs)[-1].set_xlabel("time (s)")
        fig.suptitle(title)
        fig.tight_layout()
        save_figure(fig, path, dpi=110)


def first_vs_zero_table(arts: dict, book: dict) -> pd.DataFrame:
    """Largest Euler-angle deviation first-order vs zero-order model per rate and axis."""
    import pandas as pd

    rows = []
    for rate, art in arts.items():
        d = np.degrees(np.asarray(art["first_order/euler_321"]) - np.asarray(art["zero_order/euler_321"]))
        for j, ax in enumerate(AXES):
            b = book.get(f"{rate:g}", {}).get(ax)
            v = float(np.abs(d[:, j]).max())
            rows.append({"wing_rate_dps": rate, "axis": ax, "max_euler_deviation_deg": v,
                         "book": b if b is not None else np.nan,
                         "rel_error": (v - b) / b if b else np.nan})
    return pd.DataFrame(rows)


def zero_input_deflection_table(arts: dict, book: dict) -> pd.DataFrame:
    """Largest elastic tip deflection of the wing (norm of the tip displacement in the floating
    frame, Eq 2.128) in the zero-input runs, per wing rate and model, beside the initial one
    (3.3.4: "the maximum value of the elastic deflection of the solar panel remains 0.1 m
    approximately")."""
    import pandas as pd

    rows = []
    for rate, art in arts.items():
        b = book.get(f"{rate:g}")
        for model in ("first_order", "zero_order"):
            tip = np.linalg.norm(np.asarray(art[f"{model}/tip"]), axis=1)
            v = float(tip.max())
            rows.append({"wing_rate_dps": rate, "model": model, "max_tip_deflection_m": v,
                         "initial_tip_deflection_m": float(tip[0]), "book": b if b is not None else np.nan,
                         "rel_error": (v - b) / b if b else np.nan})
    return pd.DataFrame(rows)


def momentum_drift_table(model: sc.SpacecraftModel, rates_dps, rtols, sim: dict, eta0) -> pd.DataFrame:
    """Drift max_t |H_I(t) - H_I(0)| (and |H_I(T) - H_I(0)| at the end) of the inertial
    angular momentum, both models, each rate and solver tolerance (atol = rtol / 100)."""
    import pandas as pd

    rows = []
    ini = sim["initial"]
    for rate in rates_dps:
        for rtol in rtols:
            for order, name in ((1, "first_order"), (0, "zero_order")):
                r = sc.simulate(model, rate=np.radians(rate), duration=sim["duration"], order=order, eta0=eta0,
                                q0=ini["attitude_quaternion"], w0=ini["angular_velocity"],
                                gamma0=np.radians(sim["gamma0_deg"]), output_step=sim["output_step"],
                                method=sim["method"], rtol=rtol, atol=rtol * 1e-2,
                                backend=sim.get("backend", "reference"))
                H = r.H_inertial
                drift = float(np.linalg.norm(H - H[0], axis=1).max())
                rows.append({"wing_rate_dps": rate, "model": name, "rtol": rtol, "drift_N_m_s": drift,
                             "drift_final_N_m_s": float(np.linalg.norm(H[-1] - H[0])),
                             "H0_N_m_s": float(np.linalg.norm(H[0])),
                             "relative_drift": drift / max(float(np.linalg.norm(H[0])), 1e-300),
                             "nfev": r.nfev})
    return pd.DataFrame(rows)


def _wing_geometry(wing_art):
    """Wing-frame node coordinates (n_nodes, 3) and the free index of each node's ux, uy, uz."""
    return np.asarray(wing_art["nodes/xyz"], float), np.asarray(wing_art["dof_map"])[:, :3]


def _to_body(part, g: float, pts: np.ndarray) -> np.ndarray:
    """Wing-frame points -> body frame at wing angle g: r = r_os + T_sb^T rho, T_sb = P R_x(g)."""
    Q = part.P @ sc.Rx(g)
    return part.r + pts @ Q


def _platform_box(ax, half=(1.0, 1.0, 1.0)):
    hx, hy, hz = half
    corners = np.array([[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    for i in range(8):
        for j in range(i + 1, 8):
            if np.sum(corners[i] != corners[j]) == 1:
                ax.plot(*corners[[i, j]].T, color="0.3", lw=0.8)


def fig_schematic(model: sc.SpacecraftModel, wing_art, angles_deg, path: str) -> None:
    """Fig 3.16: the platform (a 2 m box, for scale only: the book gives its inertia, not its
    shape) and the two wings of the fe model at the wing angles ``angles_deg``, body axes."""
    xyz, _ = _wing_geometry(wing_art)
    fig = plt.figure(figsize=(8, 5.5), constrained_layout=True)
    ax = fig.add_subplot(projection="3d")
    _platform_box(ax)
    for g_deg, color in zip(angles_deg, ("C0", "C1", "C2", "C3")):
        for k, part in enumerate(model.parts):
            p = _to_body(part, np.radians(g_deg), xyz)
            ax.scatter(*p.T, s=1, color=color, label=f"γ = {g_deg:g}°" if k == 0 else None)
    L = 2.0
    for v, name in zip(np.eye(3), "xyz"):
        ax.quiver(0, 0, 0, *(L * v), color="k", lw=1)
        ax.text(*(1.1 * L * v), name)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title("Spacecraft with rotating solar wings (fe set; wings turn about x_s ∥ x)")
    ax.legend(markerscale=6, fontsize=8)
    ax.set_box_aspect((np.ptp(ax.get_xlim()), np.ptp(ax.get_ylim()), np.ptp(ax.get_zlim())))
    save_figure(fig, path, dpi=110)


def fig_system_mode_shapes(model: sc.SpacecraftModel, wing_art, g_deg: float, n_modes: int, path: str) -> None:
    """Fig 3.19: the first free-free system modes that move the platform (those of Table 3.9)
    at wing angle g_deg (Eq 2.135 form): both
    wings' deformation u = Phi eta_i from the mass-normalised cantilever modes, scaled so the
    largest displacement is 8 % of the span, drawn in the body frame (the platform's small
    rotation is left out of the picture)."""
    g = np.radians(g_deg)
    freq, V, desc, keep = attitude_modes(model, g)
    xyz, tmap = _wing_geometry(wing_art)
    Phi = np.asarray(wing_art["cantilever/Phi"], float)
    span = np.ptp(xyz[:, 0])
    cols = 3
    rows = int(np.ceil(n_modes / cols))
    fig = plt.figure(figsize=(4.2 * cols, 3.6 * rows), constrained_layout=True)
    for m, k in enumerate(np.flatnonzero(keep)[:n_modes]):
        ax = fig.add_subplot(rows, cols, m + 1, projection="3d")
        eta = V[3:, k]
        disp = []
        for part, sl in zip(model.parts, model._slices):
            u_free = Phi[:, : sl.stop - sl.start] @ eta[sl]
            u = np.where(tmap >= 0, u_free[np.maximum(tmap, 0)], 0.0)
            disp.append((part, u))
        scale = 0.08 * span / max(max(np.abs(u).max() for _, u in disp), 1e-300)
        for part, u in disp:
            ax.scatter(*_to_body(part, g, xyz).T, s=0.5, color="0.75")
            ax.scatter(*_to_body(part, g, xyz + scale * u).T, s=0.8, c=np.linalg.norm(u, axis=1), cmap="viridis")
        ax.set_title(f"mode {m + 1}: {freq[k]:.3f} Hz\n{desc[k].split(';')[0]}", fontsize=8)
        ax.set_axis_off()
        ax.view_init(elev=25, azim=-60)
    fig.suptitle(f"Mode shapes of the spacecraft for γ = {g_deg:g}° (fe set)")
    save_figure(fig, path, dpi=110)
