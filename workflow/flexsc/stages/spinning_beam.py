"""The spinning-beam stage of the workflow: config -> mesh artefact -> modal artefact.

Functions here turn a config case into the data the rule scripts write, so the scripts
stay thin and the stage can be run and tested without Snakemake.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..io.artefacts import Q
from ..fe.beam import (DOF_NAMES, BeamSection, assemble, build_mesh, mesh_from_artefact, omega0,
                      section_to_dict)
from ..modal.complex_modes import complex_modes
from ..io.config import beam_properties
from ..modal.spin_sweep import critical_spin_speed, lowest_frequency, spin_sweep

__all__ = ["case_mesh", "mesh_data", "spin_grid", "modal_data", "check_spinning_beam"]

_SECTION_UNITS = {"EI_y": "N m^2", "EI_z": "N m^2", "m": "kg/m", "GJ": "N m^2", "EGamma": "N m^4",
                  "I_s": "kg m", "e_y": "m", "e_z": "m", "EA": "N"}


def case_mesh(beam_cfg: dict, case_cfg: dict):
    """The mesh of a modal case: the beam's section with the case's warping switch."""
    props = beam_properties(beam_cfg)
    section = BeamSection(EI_y=props["EI_y"], EI_z=props["EI_z"], m=props["m"], GJ=props.get("GJ"),
                          EGamma=props.get("EGamma") or 0.0, I_s=props.get("I_s"),
                          e_y=props.get("e_y", 0.0), e_z=props.get("e_z", 0.0), EA=props.get("EA"))
    if not case_cfg["warping"]:
        section = replace(section, EGamma=0.0)
    return build_mesh(section, props["L"], props["n_elements"], root_warping=case_cfg["root_warping"])


def mesh_data(mesh) -> tuple[dict, dict]:
    """(datasets, root attributes) of a mesh artefact."""
    data = {
        "nodes": {"x": Q(mesh.x, "m", "node positions along the shear-centre axis")},
        "elements": Q(mesh.elements, "1", "node indices of each element"),
        "dof_map": Q(mesh.dof_map, "1", "free-DOF index of (node, dof), -1 where constrained"),
        "dof_names": Q(list(DOF_NAMES), "1", "u, v, w [m]; theta_x, theta_y, theta_z, warp [rad]"),
        "section": {k: Q(v, _SECTION_UNITS[k], "NaN: field not modelled")
                    for k, v in section_to_dict(mesh.section).items()},
    }
    attrs = {"length_m": mesh.length, "root_warping": mesh.root_warping, "n_free": mesh.n_free,
             "omega0_rad_s": omega0(mesh.section, mesh.length)}
    return data, attrs


def spin_grid(spin_cfg: dict, extra_points) -> np.ndarray:
    """Omega* grid: linspace(0, max, n) united with the tables' spin speeds (sorted, unique)."""
    grid = np.linspace(0.0, spin_cfg["omega_star_max"], spin_cfg["n_points"])
    pts = np.asarray(sorted(set(np.round(np.concatenate([grid, np.asarray(extra_points, float)]), 12))))
    return pts


def modal_data(mesh_art, case_cfg: dict, solver_cfg: dict, extra_points) -> tuple[dict, dict]:
    """Spin sweep of a case: complex modes at every Omega*, tracked branches, critical speed."""
    mesh = mesh_from_artefact(mesh_art)
    effects = {"gyroscopic": True, "softening": True, **case_cfg.get("spin_effects", {})}
    mats = assemble(mesh).switched(**effects)
    w0 = omega0(mesh.section, mesh.length)
    star = spin_grid(case_cfg["spin"], extra_points)
    n = case_cfg["n_pairs"]
    res = spin_sweep(mats, star * w0, n, tol=solver_cfg["tol"], shift_fraction=solver_cfg["shift_fraction"])
    Om_c = critical_spin_speed(mats)
    crit = {}
    if np.isfinite(Om_c):
        sigma = -solver_cfg["shift_fraction"] * lowest_frequency(mats)
        cm = complex_modes(*mats.at_spin(Om_c), n, sigma=sigma, tol=solver_cfg["tol"])
        f = cm.frequency.copy()
        crit = {"frequency": Q(f, "rad/s", "frequencies at the critical speed (mode 1 is zero)"),
                "omega_star_frequency": Q(f / w0, "1")}
    data = {
        "spin": {"Omega": Q(res.Omega, "rad/s"), "omega_star": Q(star, "1", "Omega/omega0, Eq 3.1")},
        "modes": {
            "lam": Q(res.lam, "1/s", "eigenvalues; columns n..2n-1 are the partners (Eq 2.65)"),
            "Phi": Q(res.Phi, "1", "right state eigenvectors [q'; q], max |q| = 1"),
            "Psi": Q(res.Psi, "1", "left state eigenvectors, Psi^T A Phi = I (Eq 2.59)"),
            "frequency": Q(res.frequency, "rad/s", "rotating-frame frequency, NaN where unstable"),
            "frequency_hz": Q(res.frequency / (2 * np.pi), "Hz"),
            "omega_star_frequency": Q(res.frequency / w0, "1", "omega/omega0"),
            "stable": Q(res.stable, "1"),
            "branch": Q(res.branch, "1", "MAC-tracked branch id of each |lam|-sorted mode"),
            "tracking_mac": Q(res.mac, "1", "smallest MAC of the assignment into each speed"),
        },
        "matrices": {
            "M": Q(mats.M, "kg (per DOF type)", "mass, Eq 2.44"),
            "G1": Q(mats.G1, "kg (per DOF type)", "gyroscopic per unit spin: C = Omega G1, Eq 2.45"),
            "K0": Q(mats.K0, "N/m (per DOF type)", "elastic stiffness, Eq 2.39"),
            "K_Omega": Q(mats.K_Omega, "kg (per DOF type)", "softening per Omega^2: K = K0 - Omega^2 K_Omega, Eq 2.46"),
            "f_c": Q(mats.f_c, "kg m (per DOF type)", "centrifugal load per Omega^2, Eq 2.37"),
        },
        "dof_map": Q(mesh.dof_map, "1"),
        "nodes_x": Q(mesh.x, "m"),
    }
    if crit:
        data["critical"] = crit
    attrs = {"omega0_rad_s": w0, "critical_Omega_rad_s": Om_c, "critical_omega_star": Om_c / w0,
             "gyroscopic": effects["gyroscopic"], "softening": effects["softening"],
             "n_pairs": n, "warping": bool(case_cfg["warping"]), "root_warping": case_cfg["root_warping"]}
    return data, attrs


_POSITIVE = ("EI_y", "EI_z", "GJ", "I_s", "m", "L", "EA")


def check_spinning_beam(config: dict) -> None:
    """Parse-time checks of the spinning-beam sections (``beams``, ``modal_cases``,
    ``beam_reports``) that neither the schema nor :func:`flexsc.io.config.check_references`
    (run by ``validate_config``: cases name existing beams, warping needs EGamma, I_s about
    the shear centre) makes: the book's printed values (``values: printed``) bypass the
    schema's ranges, and Figs 3.2 and 3.3 draw the first two ``mode_shapes`` speeds."""
    from ..io.config import ConfigError

    for name, beam in config.get("beams", {}).items():
        for prop, v in beam.get("printed", {}).items():
            if (prop in _POSITIVE and not v > 0) or (prop == "EGamma" and not v >= 0):
                raise ConfigError(f"config key 'beams.{name}.printed.{prop}': {v!r} not allowed; allowed: "
                                  f"{'>= 0' if prop == 'EGamma' else '> 0'} (as beams.{name}.{prop})")
    shapes = config.get("beam_reports", {}).get("mode_shapes")
    if shapes is not None and len(shapes["omega_star"]) < 2:
        raise ConfigError(f"config key 'beam_reports.mode_shapes.omega_star': {shapes['omega_star']} not allowed; "
                          "allowed: at least 2 values (Figs 3.2 and 3.3 draw the first two)")
