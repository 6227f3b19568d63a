"""The solar-wing stage: calibration -> mesh artefact -> modal artefact -> tables, figures.

Functions turn the ``solar_wing`` config subtree into the data the rule scripts write, so
the scripts stay thin and the stage can be run and tested without Snakemake.  The stage is
the only reader of that subtree: :func:`wing_params_from_config`, :func:`targets_from_config`
and :func:`free_parameters_from_config` map it onto the typed parameters of
:mod:`flexsc.structures.solar_wing` and :mod:`flexsc.structures.wing_calibration`, with the
key names of the dataclass fields, so that a missing or unknown key names its dotted config
key (``solar_wing.geometry.panel_length``).
"""
from __future__ import annotations

from dataclasses import fields, replace
from typing import TYPE_CHECKING

import numpy as np

from ..structures import solar_wing as sw
from ..structures import wing_calibration as wc
from ..structures.solar_wing import WingGeometry, WingParams
from ..structures.wing_calibration import CalibrationTargets, FreeParameters
from ..io.artefacts import Q
from ..io.config import ConfigError, config_subsection, dataclass_from_config
from ..fe.plate import rigid_body_vectors
from ..modal.spin_sweep import spin_sweep

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["wing_params_from_config", "targets_from_config", "free_parameters_from_config", "calibration_data",
           "geometry_from_calibration", "mesh_data", "wing_from_mesh_artefact", "modal_data", "table_3_8",
           "spin_table", "tracked", "spin_grid", "check_solar_wing", "calibration_extension"]

_GEOMETRY = fields(WingGeometry)


def wing_params_from_config(section: dict, geometry: WingGeometry | None = None,
                            key: str = "solar_wing") -> WingParams:
    """The typed wing of a ``solar_wing`` config section.

    Parameters
    ----------
    section : dict
        The ``solar_wing`` section: ``geometry`` (:class:`~flexsc.structures.solar_wing.WingGeometry`),
        ``mesh`` (:class:`~flexsc.structures.solar_wing.WingMeshSpec`), ``materials.yoke`` and
        ``materials.panel`` (:class:`~flexsc.structures.solar_wing.Material`), optional
        ``drilling_factor``; the other keys (calibration, modal, figures) are not read.
    geometry : WingGeometry, optional
        Used instead of the section's ``geometry`` (e.g. the calibrated one of an artefact).
    key : str, optional
        Dotted config key of ``section``, for the error messages.

    Returns
    -------
    flexsc.structures.solar_wing.WingParams

    Raises
    ------
    flexsc.io.config.ConfigError
        For a missing or unknown key, naming it (``solar_wing.geometry.panel_length``).
    """
    if geometry is None:
        geometry = dataclass_from_config(sw.WingGeometry, config_subsection(section, "geometry", key),
                                         f"{key}.geometry")
    mats = config_subsection(section, "materials", key)
    yoke, panel = (dataclass_from_config(sw.Material, config_subsection(mats, part, f"{key}.materials"),
                                         f"{key}.materials.{part}")
                   for part in ("yoke", "panel"))
    extra = {"drilling_factor": section["drilling_factor"]} if "drilling_factor" in section else {}
    return sw.WingParams(geometry=geometry,
                         mesh=dataclass_from_config(sw.WingMeshSpec, config_subsection(section, "mesh", key),
                                                    f"{key}.mesh"),
                         yoke=yoke, panel=panel, **extra)


def targets_from_config(section: dict, key: str = "solar_wing") -> CalibrationTargets:
    """The calibration targets and tolerances of a ``solar_wing`` config section
    (``calibration.targets``, ``calibration.tolerance_frequency``, ``calibration.tolerance_mass``).

    Parameters
    ----------
    section : dict
        The ``solar_wing`` section.
    key : str, optional
        Its dotted config key, for the error messages.

    Returns
    -------
    flexsc.structures.wing_calibration.CalibrationTargets
    """
    cal = config_subsection(section, "calibration", key)
    tkey = f"{key}.calibration.targets"
    tg = config_subsection(cal, "targets", f"{key}.calibration")
    modes = tuple(dataclass_from_config(wc.TargetMode, m, f"{tkey}.modes[{i}]")
                  for i, m in enumerate(config_subsection(tg, "modes", tkey)))
    tolerances = {k: config_subsection(cal, k, f"{key}.calibration") for k in ("tolerance_frequency", "tolerance_mass")}
    return dataclass_from_config(CalibrationTargets, {**tg, "modes": modes}, tkey, **tolerances)


def free_parameters_from_config(section: dict, key: str = "solar_wing") -> FreeParameters:
    """The free parameters of a ``solar_wing`` config section (``calibration.free``) with their
    ``calibration.bounds``.

    Parameters
    ----------
    section : dict
        The ``solar_wing`` section.
    key : str, optional
        Its dotted config key, for the error messages.

    Returns
    -------
    flexsc.structures.wing_calibration.FreeParameters

    Raises
    ------
    flexsc.io.config.ConfigError
        For a free parameter that is no geometry key or has no bounds.
    """
    cal = config_subsection(section, "calibration", key)
    free = list(config_subsection(cal, "free", f"{key}.calibration"))
    bounds = config_subsection(cal, "bounds", f"{key}.calibration")
    names = [f.name for f in _GEOMETRY]
    for k in free:
        if k not in names:
            raise ConfigError(f"config key '{key}.calibration.free': {k!r} not allowed; allowed: {', '.join(names)}")
        if k not in bounds:
            raise ConfigError(f"config key '{key}.calibration.bounds.{k}': required key is missing "
                              f"({key}.calibration.free names {k!r})")
    return FreeParameters(names=tuple(free), bounds=tuple(tuple(bounds[k]) for k in free))


CALIBRATION_MODES = ("verify", "refit", "none")


def _residual_key(name: str, key: str = "solar_wing") -> str:
    """The config key of the target behind the residual ``name`` of
    :func:`flexsc.structures.wing_calibration.evaluate` (``mode_4`` -> ``...targets.modes[3]``)."""
    t = f"{key}.calibration.targets"
    if name.startswith("mode_"):
        return f"{t}.modes[{int(name.split('_')[1]) - 1}]"
    return f"{t}.mass_kg" if name == "mass" else f"{t}.hinge_inertia_kg_m2"


def _calibration_miss(mode: str, targets: CalibrationTargets, ev) -> str:
    """The message of a wing that misses the calibration targets: the keys of the missed
    targets with their residuals, and what to do."""
    missed = {}
    for k, v in ev.residuals.items():
        tol = targets.tolerance_frequency if k.startswith("mode_") else targets.tolerance_mass
        if not abs(v) <= tol:
            missed.setdefault(_residual_key(k), []).append(f"{k} {v:+.1%}")
    text = [f"{key} ({', '.join(r)})" for key, r in missed.items()]
    n = len(targets.modes)
    want = [m.description.lower().replace("in plane", "in-plane") for m in targets.modes]
    if ev.description[:n] != want:
        text.append(f"the order of the mode types (computed {ev.description[:n]})")
    what = ("the wing of solar_wing.geometry" if mode == "verify" else
            "the re-fit of solar_wing.calibration.free within solar_wing.calibration.bounds")
    todo = ("set solar_wing.calibration.mode: none to use this wing as it is, or refit to re-fit "
            "solar_wing.calibration.free to the targets" if mode == "verify" else
            "widen solar_wing.calibration.bounds, free more parameters (solar_wing.calibration.free), raise "
            "solar_wing.calibration.max_evaluations, or set solar_wing.calibration.mode: none")
    return (f"config key 'solar_wing.calibration.mode': value {mode!r}: {what} misses the calibration targets "
            f"(tolerances solar_wing.calibration.tolerance_frequency {targets.tolerance_frequency:g}, "
            f"solar_wing.calibration.tolerance_mass {targets.tolerance_mass:g}): {'; '.join(text)}. "
            f"To go on: {todo}")


def calibration_data(cfg: dict, log=None):
    """The wing of ``calibration.mode`` (docs/solar_wing.md, "Your own wing"):

    - ``verify``: the configured geometry, checked against the targets (Table 3.8, 3.3.1);
    - ``refit``: the free parameters re-fitted to the targets (least squares), then checked;
    - ``none``: the configured geometry as it is, evaluated (the table and the artefact give its
      residuals against the targets) but not checked.

    A wing that misses a tolerance or the mode-type order raises :class:`ConfigError` naming the
    keys and what to do (no artefact is written).  The config is checked at parse time
    (:func:`check_solar_wing`).  Returns (data, attrs, the geometry as a
    :class:`~flexsc.structures.solar_wing.WingGeometry`)."""
    cal = cfg["calibration"]
    mode = cal["mode"]
    params, targets = wing_params_from_config(cfg), targets_from_config(cfg)
    status, message, nfev = "pinned", "configured geometry verified, no re-fit", 0
    if mode == "refit":
        geo, ev, opt = wc.calibrate(params, targets, free_parameters_from_config(cfg), cal["max_evaluations"])
        status, message, nfev = f"least_squares status {opt.status}", str(opt.message), int(opt.nfev)
    else:
        geo = params.geometry
        ev = wc.evaluate(params, targets)
    if mode == "none":
        status, message = "as given", "configured geometry used as it is, not verified against the targets"
    if log:
        log.info("calibration (%s): residuals %s", status, ev.residuals)
    if mode != "none":
        try:
            wc.verify(replace(params, geometry=geo), targets, ev)
        except wc.CalibrationError:
            raise ConfigError(_calibration_miss(mode, targets, ev)) from None
    tg = cal["targets"]
    n = len(tg["modes"])
    names = list(ev.residuals)
    data = {
        "geometry": {f.name: Q(getattr(geo, f.name), f.metadata["units"],
                               "as given (calibration.mode: none)" if mode == "none" else
                               "calibrated" if f.name in cal["free"] else "fixed")
                     for f in _GEOMETRY},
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
    attrs = {"status": status, "message": message, "n_evaluations": nfev, "mode": mode,
             "max_abs_frequency_residual": float(max(abs(ev.residuals[f"mode_{k + 1}"]) for k in range(n))),
             "max_abs_mass_residual": float(max(abs(v) for k, v in ev.residuals.items() if not k.startswith("mode_")))}
    return data, attrs, geo


def geometry_from_calibration(art) -> WingGeometry:
    """The geometry group of a calibration (or mesh) artefact."""
    return WingGeometry(**{f.name: float(np.asarray(art[f"geometry/{f.name}"])) for f in _GEOMETRY})


def mesh_data(cfg: dict, geometry: WingGeometry):
    """The mesh artefact's data and attrs, and the mesh, of the ``solar_wing`` section ``cfg``
    with the (calibrated) ``geometry``."""
    mesh = sw.build_mesh(wing_params_from_config(cfg, geometry=geometry))
    data = {
        "nodes": {"xyz": Q(mesh.xyz, "m", "wing frame: origin at the hinge, x_s the span and spin axis")},
        "plates": Q(mesh.plates, "1", "node ids i, j, k, l of each plate element"),
        "plate_panel": Q(mesh.plate_panel, "1", "panel 0..2 of each plate element, -1: joint strip"),
        "beams": Q(mesh.beams, "1", "node ids of each yoke beam element"),
        "beam_member": Q(mesh.beam_member, "1", "0, 1: yoke arms, 2: cross bar"),
        "root_nodes": Q(mesh.root_nodes, "1", "clamped nodes"),
        "dof_map": Q(mesh.dof_map, "1", "free index of (node, dof), -1 where clamped"),
        "dof_names": Q(list(sw.DOF_NAMES), "1", "ux, uy, uz [m]; rx, ry, rz [rad]"),
        "geometry": {f.name: Q(getattr(geometry, f.name), f.metadata["units"]) for f in _GEOMETRY},
    }
    attrs = {"n_nodes": mesh.n_nodes, "n_free": mesh.n_free, "n_plates": len(mesh.plates),
             "n_beams": len(mesh.beams)}
    return data, attrs, mesh


def wing_from_mesh_artefact(art, cfg: dict):
    """The mesh of a mesh artefact, rebuilt from its geometry and the ``solar_wing`` section
    ``cfg``; raises ``ValueError`` when they no longer match."""
    mesh = sw.build_mesh(wing_params_from_config(cfg, geometry=geometry_from_calibration(art)))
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
            "R_rigid": Q(R, "m or 1 (per DOF type)",
                         "free-DOF part of the rigid-body vectors (tx, ty, tz, rx, ry, rz about the hinge)"),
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
    """Semantic checks of the ``solar_wing`` config a schema cannot express (and the mapping
    onto the typed parameters: :func:`wing_params_from_config`, :func:`targets_from_config`)."""
    wing_params_from_config(cfg)
    targets_from_config(cfg)
    g = cfg["geometry"]
    for k in (f.name for f in _GEOMETRY):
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
    if cal["mode"] not in CALIBRATION_MODES:
        raise ConfigError(f"config key 'solar_wing.calibration.mode': value {cal['mode']!r} not allowed; allowed: "
                          f"one of {list(CALIBRATION_MODES)}")
    if cal["mode"] == "refit":            # the re-fit needs bounds around each free parameter
        for k in cal["free"]:
            b = cal["bounds"].get(k)
            if b is None:
                raise ConfigError(f"config key 'solar_wing.calibration.bounds.{k}': required key is missing "
                                  f"(solar_wing.calibration.free names {k!r})")
            if not b[0] < b[1]:
                raise ConfigError(f"config key 'solar_wing.calibration.bounds.{k}': {b} not allowed; allowed: "
                                  "[lower, upper] with lower < upper")


# ------------------------------------------------------------------ Table 3.8 modes 7-10 (3.2.2.1)
def calibration_extension(cfg: dict, geometry: WingGeometry, book_modes: list, study: dict, log=None):
    """Table 3.8 modes 7-10 (book 3.2.2.1): can the calibrated layout (yoke + three equal
    panels, ``calibration.free`` parameters) reach all ten modes with the book's mode types?

    With the ten book modes as type-matched targets (each matched to the model's mode of the
    same type and rank, :func:`flexsc.structures.wing_calibration.evaluate`):

    - ``pinned_6``: the pinned ``geometry`` (fitted to the first six; the calibration
      artefact's);
    - ``linearised_<trust>``: the residuals' sensitivities d r / d ln p at the pinned geometry and
      the linear programme min max |r_7..10| with r_1..6 and the mass properties within
      ``calibration.tolerance_frequency`` (|d ln p| <= trust, inside the bounds); the row
      ``predicted`` is the linear model, ``actual`` the FE evaluation of that geometry;
    - ``refit_10``: a least-squares re-fit to all ten modes and the mass properties on the
      coarse mesh ``study['mesh']`` (``study['max_evaluations']`` steps), evaluated on the
      default mesh.

    Returns (long table, sensitivity table, attrs)."""
    import pandas as pd

    params = wing_params_from_config(cfg, geometry=geometry)
    targets = replace(targets_from_config(cfg), modes=tuple(
        wc.TargetMode(description=m["description"], frequency_hz=m["frequency_hz"]) for m in book_modes))
    fp = free_parameters_from_config(cfg)
    free = list(fp.names)
    g0 = params.geometry
    tol = targets.tolerance_frequency
    book = {f"mode_{k + 1}": m["frequency_hz"] for k, m in enumerate(book_modes)}
    book.update(mass=targets.mass_kg, **{f"I_{a}{a}": v for a, v in zip("xyz", targets.hinge_inertia_kg_m2)})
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

    ev0 = wc.evaluate(params, targets, study["n_modes"])
    add("pinned_6", "actual", ev0.residuals, ev0)
    names, r0, S = wc.sensitivities(params, targets, free, study["step"], study["n_modes"], ev0=ev0)
    sens = pd.DataFrame([{"target": n, "parameter": p, "d_residual_d_ln_p": float(S[i, j])}
                         for i, n in enumerate(names) for j, p in enumerate(free)])
    keep = [i for i, n in enumerate(names) if not n.startswith("mode_") or int(n.split("_")[1]) <= 6]
    fit = [i for i, n in enumerate(names) if n.startswith("mode_") and int(n.split("_")[1]) > 6]
    bd = dict(zip(fp.names, fp.bounds))
    attrs = {}
    for trust in study["trust"]:
        lo = np.array([max(np.log(bd[k][0] / getattr(g0, k)), -trust) for k in free])
        hi = np.array([min(np.log(bd[k][1] / getattr(g0, k)), trust) for k in free])
        t, dz, msg = wc.linearised_tradeoff(r0, S, keep, fit, tol, lo, hi)
        attrs[f"linearised_{trust:g}_max_residual_7_10"] = t
        if log:
            log.info("trust %g: linearised min max |r_7..10| = %.4f (%s)", trust, t, msg)
        if not np.isfinite(t):
            continue
        add(f"linearised_{trust:g}", "predicted", dict(zip(names, r0 + S @ dz)))
        g = replace(g0, **{k: getattr(g0, k) * float(np.exp(d)) for k, d in zip(free, dz)})
        try:
            ev = wc.evaluate(replace(params, geometry=g), targets, study["n_modes"])
            add(f"linearised_{trust:g}", "actual", ev.residuals, ev)
        except ValueError as e:            # an infeasible layout
            if log:
                log.info("trust %g: geometry infeasible: %s", trust, e)
    coarse = replace(params, mesh=dataclass_from_config(sw.WingMeshSpec, study["mesh"], "solar_wing_study.mesh",
                                                        base=params.mesh))
    g10, _, opt = wc.calibrate(coarse, targets, fp, study["max_evaluations"])
    ev10 = wc.evaluate(replace(params, geometry=g10), targets, study["n_modes"])
    add("refit_10", "actual", ev10.residuals, ev10)
    attrs.update(refit_10_nfev=int(opt.nfev), refit_10_status=int(opt.status), refit_10_message=str(opt.message))
    for k in free:
        attrs[f"refit_10_{k}"] = float(getattr(g10, k))
    df = pd.DataFrame(rows)
    for fitname, grp in df[df.kind == "actual"].groupby("fit", sort=False):
        m = grp[grp.target.str.startswith("mode_")]
        attrs[f"{fitname}_max_abs_residual_1_6"] = float(m.rel_error.iloc[:6].abs().max())
        attrs[f"{fitname}_max_abs_residual_7_10"] = float(m.rel_error.iloc[6:].abs().max())
    return df, sens, attrs
