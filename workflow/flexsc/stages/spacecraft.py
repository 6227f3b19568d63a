"""Spacecraft stage: checks of the ``spacecraft`` config section, the initial state and gamma
grid of its simulations, and the model <-> HDF5 artefact mapping."""
from __future__ import annotations

import numpy as np

from ..io.artefacts import Q
from ..io.config import ConfigError
from ..spacecraft.dynamics import static_tip_initial
from ..spacecraft.linearisation import coefficient_grid
from ..spacecraft.model import Part, SpacecraftModel


# ------------------------------------------------------------------ config checks
def check_spacecraft(cfg: dict) -> None:
    """Semantic checks of (a subtree of) the ``spacecraft`` config section: every check runs
    on the keys present; raises ConfigError naming the dotted key and the allowed range."""
    def fail(key, msg):
        raise ConfigError(f"config key 'spacecraft.{key}': {msg}")

    if "parameter_set" in cfg and cfg["parameter_set"] not in ("book", "fe"):
        fail("parameter_set", f"{cfg['parameter_set']!r} not allowed; allowed: one of ['book', 'fe']")
    if "platform_inertia" in cfg:
        Jp = np.asarray(cfg["platform_inertia"], float)
        if Jp.shape != (3,) or np.any(Jp <= 0):
            fail("platform_inertia", f"{Jp.tolist()} not allowed; allowed: 3 values > 0 (kg m^2)")
        if not (Jp[0] + Jp[1] >= Jp[2] and Jp[1] + Jp[2] >= Jp[0] and Jp[0] + Jp[2] >= Jp[1]):
            fail("platform_inertia", f"{Jp.tolist()} violates the triangle inequality of a rigid body")
    if "wing" in cfg:
        w = cfg["wing"]
        if not w["mass"] > 0:
            fail("wing.mass", f"{w['mass']} not allowed; allowed: > 0 (kg)")
        Jh = np.asarray(w["hinge_inertia"], float)
        if Jh.shape != (3,) or np.any(Jh <= 0):
            fail("wing.hinge_inertia", f"{Jh.tolist()} not allowed; allowed: 3 values > 0 (kg m^2)")
        if np.linalg.norm(w["r_os"]) == 0:
            fail("wing.r_os", "must not be zero (the two hinges would coincide)")
    if "book" in cfg:
        b = cfg["book"]
        J0 = np.asarray(b["J_gamma0"], float)
        D0 = np.asarray(b["D_gamma0"], float)
        f = np.asarray(b["frequency_hz"], float)
        if J0.shape != (3, 3) or not np.allclose(J0, J0.T):
            fail("book.J_gamma0", "must be a symmetric 3x3 matrix (kg m^2)")
        if np.any(np.linalg.eigvalsh(J0) <= 0):
            fail("book.J_gamma0", "must be positive definite")
        if D0.ndim != 2 or D0.shape[0] != 3 or D0.shape[1] != f.size:
            fail("book.D_gamma0", f"shape {D0.shape} not allowed; allowed: 3 x len(book.frequency_hz) = 3 x {f.size}")
        if np.any(f <= 0):
            fail("book.frequency_hz", f"{f.tolist()} not allowed; allowed: all > 0 (Hz)")
        if len(b["mode_types"]) != f.size:
            fail("book.mode_types", f"needs {f.size} entries (one per mode), has {len(b['mode_types'])}")
        for key in ("tip_modal_displacement", "tip_modal_displacement_y"):
            if key in b and len(b[key]) != f.size:
                fail(f"book.{key}", f"needs {f.size} entries (one per mode), has {len(b[key])}")
        if "wing" in cfg:
            Jfix = J0 - 2 * np.diag(cfg["wing"]["hinge_inertia"])
            if np.any(np.linalg.eigvalsh(Jfix) <= 0):
                fail("book.J_gamma0", "J_gamma0 - 2 diag(wing.hinge_inertia) is not positive definite")
        if np.any(np.linalg.eigvalsh(J0 - D0 @ D0.T) <= 0):
            fail("book.D_gamma0", "J - D D^T is not positive definite (coupling exceeds the inertia)")
    if "gamma_grid_deg" in cfg:
        gg = cfg["gamma_grid_deg"]
        if gg["stop"] <= gg["start"]:
            fail("gamma_grid_deg.stop", f"{gg['stop']} not allowed; allowed: > gamma_grid_deg.start {gg['start']}")
    if "bode" in cfg and cfg["bode"]["f_max_hz"] <= cfg["bode"]["f_min_hz"]:
        fail("bode.f_max_hz", f"{cfg['bode']['f_max_hz']} not allowed; allowed: > bode.f_min_hz")
    if "simulation" in cfg:
        sim = cfg["simulation"]
        if sim["output_step"] > sim["duration"]:
            fail("simulation.output_step", f"{sim['output_step']} not allowed; allowed: <= simulation.duration "
                 f"{sim['duration']}")
        q = np.asarray(sim["initial"]["attitude_quaternion"], float)
        if abs(np.linalg.norm(q) - 1.0) > 1e-6:
            fail("simulation.initial.attitude_quaternion", f"{q.tolist()} not allowed; allowed: unit norm")


def initial_state(model: SpacecraftModel, sim: dict) -> np.ndarray:
    """Initial modal coordinates of the ``simulation.initial`` config (quasi-static tip)."""
    ini = sim["initial"]
    return static_tip_initial(model, ini["tip_deflection"], "xyz".index(ini["direction"]), ini["wing_pattern"])


def gamma_grid(gg: dict) -> np.ndarray:
    """The gamma grid (deg) of ``gamma_grid_deg`` {start, stop, step}, stop included."""
    n = int(np.floor((gg["stop"] - gg["start"]) / gg["step"] + 1e-9)) + 1
    return gg["start"] + gg["step"] * np.arange(n)


# ------------------------------------------------------------------ artefact round trip
_PART_UNITS = {"P": ("1", "mounting rotation (body -> wing frame at gamma = 0)"),
               "r": ("m", "hinge position r_os in body axes"),
               "mass": ("kg", "mass"), "S": ("kg m", "first moment about the hinge, wing axes"),
               "J_h": ("kg m^2", "inertia about the hinge, wing axes"),
               "C": ("kg^0.5", "translational coupling int phi dm (wing axes)"),
               "Dh": ("kg^0.5 m", "rotational coupling about the hinge int rho x phi dm (wing axes)"),
               "E": ("kg^0.5 m", "d(J_h e_s)/d eta: deformation-dependent spin momentum (D2 terms)"),
               "G": ("1", "gyroscopic matrix per unit wing rate (G7 - G7^T), modal"),
               "K_W": ("1", "softening per wing rate^2 (G8), modal"),
               "f_c": ("kg^0.5 m", "centrifugal load per wing rate^2 (G9), modal"),
               "g10": ("kg^0.5 m", "int (e_s x rho).phi dm (G10), modal"),
               "tip": ("m kg^-0.5", "tip point A displacement per modal coordinate (wing axes)")}


def model_to_h5(model: SpacecraftModel, gammas_deg: np.ndarray) -> dict:
    """Datasets of a system artefact: the model's blocks and its coefficients on a gamma grid."""
    grid = coefficient_grid(model, np.radians(gammas_deg))
    N = model.N
    parts = {}
    for k, p in enumerate(model.parts):
        d = {key: Q(np.asarray(getattr(p, key), float), *_PART_UNITS[key]) for key in _PART_UNITS}
        d["name"] = Q(p.name, "1", "part name")
        parts[f"part_{k}"] = d
    units = {"J": "kg m^2", "D": "kg^0.5 m", "B": "kg^0.5 m", "h": "kg m^2", "C": "kg^0.5", "S": "kg m"}
    desc = {"J": "inertia matrix J(gamma) about o, body axes (Eq 2.122, 3.4)",
            "D": "rotational coupling D(gamma) (Eq 2.122, 3.5)",
            "B": "D2 per unit wing rate: spin momentum change with eta (Eq 2.127)",
            "h": "D1 per unit wing rate: the wings' spin momentum (Eq 2.127)",
            "C": "translational coupling C(gamma) (Eq 2.122)",
            "S": "first moment of the wings about o (S_s of Eq 2.122)"}
    coeff = {}
    for key in units:
        coeff[key] = Q(grid[key], units[key], desc[key] + "; leading axis gamma")
        coeff[key + "_g"] = Q(grid[key + "_g"], units[key] + "/rad",
                              "d/dgamma of " + key + ": gamma' times it is the first-order term (Eq 2.133)")
    return {
        "gamma_deg": Q(np.asarray(gammas_deg, float), "deg", "wing angle grid"),
        "coefficients": coeff,
        "modal": {"omega": Q(model.omega, "rad/s", "cantilever circular frequencies of the coordinates"),
                  "frequency_hz": Q(model.omega / (2 * np.pi), "Hz", "cantilever frequencies"),
                  "zeta": Q(model.zeta, "1", "modal damping ratios"),
                  "mode_types": Q(list(model.mode_types), "1", "type of each coordinate"),
                  "labels": Q(list(model.labels), "1", "label of each coordinate")},
        "J_fixed": Q(model.J_fixed, "kg m^2", "platform (and, book set, the constant part of Eq 3.4)"),
        "parts": parts,
        "n_modes": Q(N, "1", "modal coordinates"),
    }


def model_from_artefact(art) -> SpacecraftModel:
    """Rebuild the model written by :func:`model_to_h5`."""
    parts = []
    k = 0
    while f"parts/part_{k}" in art:
        d = art[f"parts/part_{k}"]
        kw = {key: np.asarray(d[key], float) for key in _PART_UNITS}
        kw["mass"] = float(kw["mass"])
        parts.append(Part(name=str(d["name"]), **kw))
        k += 1
    return SpacecraftModel(J_fixed=np.asarray(art["J_fixed"], float), parts=parts,
                           omega=np.asarray(art["modal/omega"], float),
                           mode_types=list(art["modal/mode_types"]), labels=list(art["modal/labels"]),
                           zeta=np.asarray(art["modal/zeta"], float), name=str(art.attrs.get("parameter_set", "")))
