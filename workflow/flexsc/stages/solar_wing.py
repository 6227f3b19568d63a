"""The solar-wing stage: calibration -> mesh artefact -> modal artefact -> tables, figures.

Functions turn the ``solar_wing`` config subtree into the data the rule scripts write, so
the scripts stay thin and the stage can be run and tested without Snakemake.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..structures import solar_wing as sw
from ..structures import wing_calibration as wc
from ..io.artefacts import Q
from ..io.config import ConfigError
from ..structures.solar_wing import GEOMETRY_KEYS
from ..fe.plate import rigid_body_vectors
from ..modal.spin_sweep import spin_sweep

__all__ = ["calibration_data", "geometry_from_calibration", "mesh_data", "wing_from_mesh_artefact",
           "modal_data", "table_3_8", "spin_table", "tracked", "spin_grid", "plot_mode_shapes",
           "plot_spin"]


def calibration_data(cfg: dict, log=None):
    """Verify the pinned geometry (``refit: false``) or re-fit it (``refit: true``); raise
    :class:`flexsc.wing_calibration.CalibrationError` when a tolerance is missed."""
    check_solar_wing(cfg)
    cal = cfg["calibration"]
    status, message, nfev = "pinned", "configured geometry verified, no re-fit", 0
    if cal["refit"]:
        geo, ev, opt = wc.calibrate(cfg)
        status, message, nfev = f"least_squares status {opt.status}", str(opt.message), int(opt.nfev)
    else:
        geo = {k: float(cfg["geometry"][k]) for k in sw.GEOMETRY_KEYS}
        ev = wc.evaluate(cfg, geo)
    if log:
        log.info("calibration (%s): residuals %s", status, ev.residuals)
    wc.verify(cfg, geo, ev)
    tg = cal["targets"]
    n = len(tg["modes"])
    names = list(ev.residuals)
    data = {
        "geometry": {k: Q(geo[k], sw.GEOMETRY_UNITS[k], "calibrated" if k in cal["free"] else "fixed")
                     for k in sw.GEOMETRY_KEYS},
        "free_parameters": Q(list(cal["free"]), "1", "geometry keys fitted by the calibration"),
        "targets": {
            "frequency_hz": Q(np.array([m["frequency_hz"] for m in tg["modes"]]), "Hz", "Table 3.8 targets"),
            "description": Q([m["description"] for m in tg["modes"]], "1"),
            "mass_kg": Q(float(tg["mass_kg"]), "kg"),
            "hinge_inertia_kg_m2": Q(np.array(tg["hinge_inertia_kg_m2"], float), "kg m^2", "diagonal"),
        },
        "achieved": {
            "frequency_hz": Q(ev.matched_hz, "Hz", "computed frequency of each target mode (same type and rank)"),
            "lowest_frequency_hz": Q(ev.frequency_hz, "Hz", "lowest cantilever modes, ascending"),
            "description": Q(ev.description, "1", "energy classification of the lowest modes"),
            "energy_fractions": Q(ev.fractions, "1", "kinetic energy: oop-sym, oop-anti, ip-anti, ip-sym"),
            "mass_kg": Q(ev.mass_kg, "kg", "from the FE mass matrix"),
            "hinge_inertia_kg_m2": Q(ev.inertia, "kg m^2", "diagonal, from the FE mass matrix"),
        },
        "residuals": {
            "names": Q(names, "1"),
            "values": Q(np.array([ev.residuals[k] for k in names], float), "1", "achieved/target - 1"),
        },
    }
    attrs = {"status": status, "message": message, "n_evaluations": nfev, "refit": bool(cal["refit"]),
             "max_abs_frequency_residual": float(max(abs(ev.residuals[f"mode_{k + 1}"]) for k in range(n))),
             "max_abs_mass_residual": float(max(abs(v) for k, v in ev.residuals.items() if not k.startswith("mode_")))}
    return data, attrs, geo


def geometry_from_calibration(art) -> dict:
    return {k: float(np.asarray(art[f"geometry/{k}"])) for k in sw.GEOMETRY_KEYS}


def mesh_data(cfg: dict, geometry: dict):
    mesh = sw.wing_from_config(cfg, geometry=geometry)
    data = {
        "nodes": {"xyz": Q(mesh.xyz, "m", "wing frame: origin at the hinge, x_s the span and spin axis")},
        "plates": Q(mesh.plates, "1", "node ids i, j, k, l of each plate element"),
        "plate_panel": Q(mesh.plate_panel, "1", "panel 0..2 of each plate element, -1: joint strip"),
        "beams": Q(mesh.beams, "1", "node ids of each yoke beam element"),
        "beam_member": Q(mesh.beam_member, "1", "0, 1: yoke arms, 2: cross bar"),
        "root_nodes": Q(mesh.root_nodes, "1", "clamped nodes"),
        "dof_map": Q(mesh.dof_map, "1", "free index of (node, dof), -1 where clamped"),
        "dof_names": Q(list(sw.DOF_NAMES), "1", "ux, uy, uz [m]; rx, ry, rz [rad]"),
        "geometry": {k: Q(geometry[k], sw.GEOMETRY_UNITS[k]) for k in sw.GEOMETRY_KEYS},
    }
    attrs = {"n_nodes": mesh.n_nodes, "n_free": mesh.n_free, "n_plates": len(mesh.plates),
             "n_beams": len(mesh.beams)}
    return data, attrs, mesh


def wing_from_mesh_artefact(art, cfg: dict):
    geo = {k: float(np.asarray(art[f"geometry/{k}"])) for k in sw.GEOMETRY_KEYS}
    mesh = sw.wing_from_config(cfg, geometry=geo)
    if not np.allclose(mesh.xyz, np.asarray(art["nodes/xyz"])) or not np.array_equal(mesh.dof_map, art["dof_map"]):
        raise ValueError("the mesh artefact does not match the solar_wing config (mesh or materials changed)")
    return mesh


def tracked(branch: np.ndarray, values: np.ndarray) -> np.ndarray:
    """values (ns, n) re-ordered so that column i follows the branch of rest mode i."""
    out = np.full(values.shape, np.nan)
    for i in range(values.shape[1]):
        b = branch[0, i]
        for j in range(values.shape[0]):
            hit = np.flatnonzero(branch[j] == b)
            if hit.size:
                out[j, i] = values[j, hit[0]]
    return out


def spin_grid(spin_cfg: dict) -> np.ndarray:
    grid = np.linspace(0.0, spin_cfg["omega_star_max"], spin_cfg["n_points"])
    extra = np.asarray(spin_cfg.get("extra_points", []), float)
    return np.asarray(sorted(set(np.round(np.concatenate([grid, extra]), 12))))


def modal_data(mesh, cfg: dict, solver_cfg: dict):
    """Cantilever modes, mass properties and the spin sweep of the wing."""
    full = sw.assemble(mesh, full=True)
    mats = sw.restrict(mesh, full)
    modal = cfg["modal"]
    n = int(modal["n_modes"])
    f, Phi = sw.cantilever_modes(mats, n)
    fam, fr = sw.classify_modes(mesh, mats.M, Phi)
    desc = sw.describe(fam)
    mp = sw.mass_properties(mesh, full["M"])
    w10 = 2 * np.pi * f[0]
    star = spin_grid(modal["spin"])
    tol = modal.get("tol", solver_cfg["tol"])
    res = spin_sweep(mats, star * w10, n, tol=tol, shift_fraction=solver_cfg["shift_fraction"])
    fhz = res.frequency / (2 * np.pi)
    ft = tracked(res.branch, fhz)
    free = mesh.dof_map.ravel()
    R = rigid_body_vectors(mesh.xyz)[free >= 0][np.argsort(free[free >= 0])]
    data = {
        "matrices": {
            "M": Q(mats.M, "kg (per DOF type)", "mass M_s, Eq 2.104"),
            "K0": Q(mats.K0, "N/m (per DOF type)", "elastic stiffness K_s, Eq 2.106"),
            "G1": Q(mats.G1, "kg (per DOF type)", "gyroscopic per unit spin about x_s: (G7 - G7^T)/Omega, skew"),
            "K_Omega": Q(mats.K_Omega, "kg (per DOF type)", "softening per Omega^2: G8/Omega^2, K = K0 - Omega^2 K_Omega"),
            "f_c": Q(mats.f_c, "kg m (per DOF type)", "centrifugal load per Omega^2: G9/Omega^2"),
            "R_rigid": Q(R, "m or 1 (per DOF type)", "free-DOF part of the rigid-body vectors (tx, ty, tz, rx, ry, rz about the hinge)"),
        },
        "nodes": {"xyz": Q(mesh.xyz, "m", "wing frame, origin at the hinge")},
        "dof_map": Q(mesh.dof_map, "1", "free index of (node, dof ux uy uz rx ry rz), -1 where clamped"),
        "cantilever": {
            "frequency_hz": Q(f, "Hz", "cantilever (root clamped) modes at rest"),
            "Phi": Q(Phi, "1/sqrt(kg) (per DOF type)", "mass-normalised real shapes, Phi^T M Phi = I"),
            "description": Q(desc, "1", "kinetic-energy classification"),
            "energy_fractions": Q(fr, "1", "oop-sym, oop-anti, ip-anti, ip-sym"),
        },
        "mass_kg": Q(mp["mass_kg"], "kg", "from the FE mass matrix with rigid-body vectors"),
        "first_moment_kg_m": Q(mp["first_moment_kg_m"], "kg m", "about the hinge, wing frame"),
        "hinge_inertia_kg_m2": Q(mp["hinge_inertia_kg_m2"], "kg m^2", "about the hinge, wing frame"),
        "spin": {"Omega": Q(res.Omega, "rad/s"), "omega_star": Q(star, "1", "Omega/omega_1,0, Eq 3.3")},
        "modes": {
            "lam": Q(res.lam, "1/s", "eigenvalues; columns n..2n-1 are the partners (Eq 2.65)"),
            "Phi": Q(res.Phi, "1", "right state eigenvectors [q'; q], max |q| = 1"),
            "Psi": Q(res.Psi, "1", "left state eigenvectors, Psi^T A Phi = I"),
            "frequency": Q(res.frequency, "rad/s", "rotating-frame frequency, |lam| order, NaN where unstable"),
            "frequency_hz": Q(fhz, "Hz"),
            "stable": Q(res.stable, "1"),
            "branch": Q(res.branch, "1", "MAC-tracked branch id"),
            "tracking_mac": Q(res.mac, "1"),
            "tracked_frequency_hz": Q(ft, "Hz", "column i follows the branch of cantilever mode i"),
            "omega_star_frequency": Q(ft / f[None, :], "1", "omega_i / omega_i,0 of the tracked branches (Eq 3.3)"),
        },
    }
    attrs = {"omega_10_rad_s": w10, "n_modes": n, "mass_kg": mp["mass_kg"]}
    return data, attrs


def table_3_8(modal, book: dict) -> pd.DataFrame:
    ref = book["table_3_8"]
    f = np.asarray(modal["cantilever/frequency_hz"])
    desc = modal["cantilever/description"]
    rows = []
    for i, m in enumerate(ref):
        if i >= f.size:
            break
        rows.append({"mode": i + 1, "value_hz": float(f[i]), "book_hz": float(m["frequency_hz"]),
                     "rel_error": abs(f[i] / m["frequency_hz"] - 1), "description": desc[i],
                     "book_description": m["description"]})
    return pd.DataFrame(rows)


def spin_table(modal, book: dict) -> pd.DataFrame:
    star = np.asarray(modal["spin/omega_star"])
    ft = np.asarray(modal["modes/tracked_frequency_hz"])
    ws = np.asarray(modal["modes/omega_star_frequency"])
    desc = modal["cantilever/description"]
    anchors = {(float(a["omega_star"]), int(a["mode"])): float(a["frequency_hz"]) for a in book["spin_anchors"]}
    rows = []
    for j, s in enumerate(star):
        for i in range(ft.shape[1]):
            b = anchors.get((round(float(s), 12), i + 1), np.nan)
            rows.append({"omega_star": float(s), "mode": i + 1, "value_hz": ft[j, i], "omega_star_frequency": ws[j, i],
                         "description": desc[i], "book_hz": b,
                         "rel_error": abs(ft[j, i] / b - 1) if np.isfinite(b) else np.nan})
    return pd.DataFrame(rows)


def plot_mode_shapes(modal, mesh_art, n: int, path, title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
        for e in plates:
            q = p[np.append(e, e[0])]
            ax.plot(q[:, 0], q[:, 1], q[:, 2], color="tab:blue", lw=0.4)
        for e in beams:
            q = p[e]
            ax.plot(q[:, 0], q[:, 1], q[:, 2], color="tab:red", lw=1.5)
        ax.set_title(f"#{i + 1}: {f[i]:.3f} Hz\n{desc[i]}", fontsize=9)
        ax.set_xlabel("x_s [m]")
        ax.set_ylabel("y_s [m]")
        ax.set_zlim(-0.3 * span, 0.3 * span)
        ax.view_init(elev=25, azim=-60)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110, format="png")
    plt.close(fig)


def plot_spin(modal, kind: str, arg, path, title: str, n_modes: int, book: dict | None = None) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
    fig.savefig(path, dpi=110, format="png")
    plt.close(fig)


def check_solar_wing(cfg: dict) -> None:
    """Semantic checks of the ``solar_wing`` config a schema cannot express."""
    g = cfg["geometry"]
    for k in GEOMETRY_KEYS:
        if k not in g:
            raise ConfigError(f"config key 'solar_wing.geometry.{k}': required key is missing")
        if not g[k] > 0:
            raise ConfigError(f"config key 'solar_wing.geometry.{k}': value {g[k]!r} not allowed; allowed: > 0")
    if g["yoke_tip_fraction"] > 1.0:
        raise ConfigError("config key 'solar_wing.geometry.yoke_tip_fraction': value "
                          f"{g['yoke_tip_fraction']!r} not allowed; allowed: > 0, <= 1")
    if g["yoke_tube_wall"] >= g["yoke_tube_radius"]:
        raise ConfigError("config key 'solar_wing.geometry.yoke_tube_wall': must be < yoke_tube_radius "
                          f"= {g['yoke_tube_radius']}")
    for part in ("yoke", "panel"):
        m = cfg["materials"][part]
        for k in ("E", "rho"):
            if not m[k] > 0:
                raise ConfigError(f"config key 'solar_wing.materials.{part}.{k}': value {m[k]!r} not allowed; "
                                  "allowed: > 0")
        if not -1.0 < m["nu"] < 0.5:
            raise ConfigError(f"config key 'solar_wing.materials.{part}.nu': value {m['nu']!r} not allowed; "
                              "allowed: > -1, < 0.5")
    msh = cfg["mesh"]
    if msh["n_width_inner"] % 2:
        raise ConfigError("config key 'solar_wing.mesh.n_width_inner': must be even (mirror-symmetric mesh)")
    if g["yoke_tip_fraction"] < 1.0 and msh["n_width_outer"] < 1:
        raise ConfigError("config key 'solar_wing.mesh.n_width_outer': must be >= 1 when "
                          "yoke_tip_fraction < 1")
    # six target modes need at least three bending half-waves along the span and two in torsion
    if 3 * msh["n_span"] < 6 or msh["n_width_inner"] + 2 * msh["n_width_outer"] < 2:
        raise ConfigError("config key 'solar_wing.mesh': too coarse to resolve the six calibration modes "
                          "(need 3 n_span >= 6 and >= 2 elements across the width)")
