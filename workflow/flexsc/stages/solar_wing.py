"""The solar-wing stage: calibration -> mesh artefact -> modal artefact -> tables, figures.

Functions turn the ``solar_wing`` config subtree into the data the rule scripts write, so
the scripts stay thin and the stage can be run and tested without Snakemake.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..structures import solar_wing as sw
from ..structures import wing_calibration as wc
from ..io.artefacts import Q, as_artefact
from ..io.config import ConfigError
from ..structures.solar_wing import GEOMETRY_KEYS
from ..fe.plate import rigid_body_vectors
from ..modal.spin_sweep import spin_sweep

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["calibration_data", "geometry_from_calibration", "mesh_data", "wing_from_mesh_artefact",
           "modal_data", "DataView", "table_3_8", "spin_table", "tracked", "spin_grid"]


def calibration_data(cfg: dict, log=None):
    """Verify the pinned geometry (``refit: false``) or re-fit it (``refit: true``); raise
    :class:`flexsc.wing_calibration.CalibrationError` when a tolerance is missed.  The config
    is checked at parse time (:func:`check_solar_wing`)."""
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
    full, mats = sw.assemble_all(mesh)
    modal = cfg["modal"]
    n = int(modal["n_modes"])
    f, Phi = sw.cantilever_modes(mats, n)
    fam, fr = sw.classify_modes(mesh, mats.M, Phi)
    desc = sw.describe(fam)
    mp = sw.mass_properties(mesh, full["M"])
    w10 = 2 * np.pi * f[0]
    star = spin_grid(modal["spin"])
    tol = modal.get("tol", solver_cfg["tol"])
    res = spin_sweep(mats, star * w10, n, tol=tol, shift_fraction=solver_cfg["shift_fraction"],
                     lu_options=sw.PENCIL_LU_OPTIONS, omega_lowest=w10)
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


# the stage's data read like its artefact (the spin table from memory in modal_solar_wing)
DataView = as_artefact


def table_3_8(modal, book: dict) -> pd.DataFrame:
    import pandas as pd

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
    import pandas as pd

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
    cal = cfg["calibration"]
    if cal["refit"]:                      # the re-fit needs bounds around each free parameter
        for k in cal["free"]:
            b = cal["bounds"].get(k)
            if b is None:
                raise ConfigError(f"config key 'solar_wing.calibration.bounds.{k}': required key is missing "
                                  f"(solar_wing.calibration.free names {k!r})")
            if not b[0] < b[1]:
                raise ConfigError(f"config key 'solar_wing.calibration.bounds.{k}': {b} not allowed; allowed: "
                                  "[lower, upper] with lower < upper")


# ------------------------------------------------------------------ issue 12, item 5
def calibration_extension(cfg: dict, book_modes: list, study: dict, log=None):
    """Table 3.8 modes 7-10 (book 3.2.2.1): can the calibrated layout (yoke + three equal
    panels, ``calibration.free`` parameters) reach all ten modes with the book's mode types?

    With the ten book modes as type-matched targets (each matched to the model's mode of the
    same type and rank, :func:`flexsc.structures.wing_calibration.evaluate`):

    - ``pinned_6``: the pinned geometry (fitted to the first six);
    - ``linearised_<trust>``: the residuals' sensitivities d r / d ln p at the pinned geometry and
      the linear programme min max |r_7..10| with r_1..6 and the mass properties within
      ``calibration.tolerance_frequency`` (|d ln p| <= trust, inside the bounds); the row
      ``predicted`` is the linear model, ``actual`` the FE evaluation of that geometry;
    - ``refit_10``: a least-squares re-fit to all ten modes and the mass properties on the
      coarse mesh ``study['mesh']`` (``study['max_evaluations']`` steps), evaluated on the
      default mesh.

    Returns (long table, sensitivity table, attrs)."""
    import pandas as pd
    import copy

    c = copy.deepcopy(cfg)
    c["calibration"]["targets"]["modes"] = [{"description": m["description"], "frequency_hz": m["frequency_hz"]}
                                            for m in book_modes]
    free = list(c["calibration"]["free"])
    g0 = dict(c["geometry"])
    tol = c["calibration"]["tolerance_frequency"]
    tg = c["calibration"]["targets"]
    book = {f"mode_{k + 1}": m["frequency_hz"] for k, m in enumerate(book_modes)}
    book.update(mass=tg["mass_kg"], **{f"I_{a}{a}": v for a, v in zip("xyz", tg["hinge_inertia_kg_m2"])})
    bdesc = {f"mode_{k + 1}": m["description"] for k, m in enumerate(book_modes)}
    rows = []

    def add(fit, kind, residuals, ev=None):
        for k, r in residuals.items():
            i = int(k.split("_")[1]) - 1 if k.startswith("mode_") else None
            value = (ev.matched_hz[i] if (ev is not None and i is not None) else book[k] * (1 + r))
            if ev is not None and i is None:
                value = ev.mass_kg if k == "mass" else float(ev.inertia["xyz".index(k[2])])
            rows.append({"fit": fit, "kind": kind, "target": k, "units": "Hz" if i is not None else
                         ("kg" if k == "mass" else "kg m^2"), "value": float(value), "book": float(book[k]),
                         "rel_error": float(r), "book_description": bdesc.get(k, ""),
                         "model_description": (ev.description[i] if (ev is not None and i is not None
                                                                    and i < len(ev.description)) else "")})

    ev0 = wc.evaluate(c, g0, study["n_modes"])
    add("pinned_6", "actual", ev0.residuals, ev0)
    names, r0, S = wc.sensitivities(c, g0, free, study["step"], study["n_modes"], ev0=ev0)
    sens = pd.DataFrame([{"target": n, "parameter": p, "d_residual_d_ln_p": float(S[i, j])}
                         for i, n in enumerate(names) for j, p in enumerate(free)])
    keep = [i for i, n in enumerate(names) if not n.startswith("mode_") or int(n.split("_")[1]) <= 6]
    fit = [i for i, n in enumerate(names) if n.startswith("mode_") and int(n.split("_")[1]) > 6]
    bd = c["calibration"]["bounds"]
    attrs = {}
    for trust in study["trust"]:
        lo = np.array([max(np.log(bd[k][0] / g0[k]), -trust) for k in free])
        hi = np.array([min(np.log(bd[k][1] / g0[k]), trust) for k in free])
        t, dz, msg = wc.linearised_tradeoff(r0, S, keep, fit, tol, lo, hi)
        attrs[f"linearised_{trust:g}_max_residual_7_10"] = t
        if log:
            log.info("trust %g: linearised min max |r_7..10| = %.4f (%s)", trust, t, msg)
        if not np.isfinite(t):
            continue
        add(f"linearised_{trust:g}", "predicted", dict(zip(names, r0 + S @ dz)))
        g = {**g0, **{k: g0[k] * float(np.exp(d)) for k, d in zip(free, dz)}}
        try:
            ev = wc.evaluate(c, g, study["n_modes"])
            add(f"linearised_{trust:g}", "actual", ev.residuals, ev)
        except ValueError as e:            # an infeasible layout
            if log:
                log.info("trust %g: geometry infeasible: %s", trust, e)
    cc = copy.deepcopy(c)
    cc["mesh"].update(study["mesh"])
    cc["calibration"]["max_evaluations"] = study["max_evaluations"]
    g10, _, opt = wc.calibrate(cc)
    ev10 = wc.evaluate(c, g10, study["n_modes"])
    add("refit_10", "actual", ev10.residuals, ev10)
    attrs.update(refit_10_nfev=int(opt.nfev), refit_10_status=int(opt.status), refit_10_message=str(opt.message))
    for k in free:
        attrs[f"refit_10_{k}"] = float(g10[k])
    df = pd.DataFrame(rows)
    for fitname, grp in df[df.kind == "actual"].groupby("fit", sort=False):
        m = grp[grp.target.str.startswith("mode_")]
        attrs[f"{fitname}_max_abs_residual_1_6"] = float(m.rel_error.iloc[:6].abs().max())
        attrs[f"{fitname}_max_abs_residual_7_10"] = float(m.rel_error.iloc[6:].abs().max())
    return df, sens, attrs
