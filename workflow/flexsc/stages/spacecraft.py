"""Spacecraft stage: the typed parameters of the ``spacecraft`` config section
(:func:`book_params_from_config`, :func:`fe_params_from_config`, the only readers of its model
keys: a missing or unknown key names its dotted config key), its checks, the initial state and
gamma grid of its simulations, and the model <-> HDF5 artefact mapping."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..io.artefacts import Q
from ..io.config import ConfigError, config_subsection, dataclass_from_config
from ..spacecraft.dynamics import static_tip_initial
from ..spacecraft.linearisation import coefficient_grid
from ..spacecraft.model import BookParams, Part, SpacecraftModel, book_model
from ..spacecraft.wing_coupling import FeParams, fe_model

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd


# ------------------------------------------------------------------ typed parameters
def _damping(section: dict) -> dict:
    return {"damping_ratio": section["damping_ratio"]} if "damping_ratio" in section else {}


def book_params_from_config(section: dict, key: str = "spacecraft") -> BookParams:
    """The typed ``book`` parameter set of (a subtree of) the ``spacecraft`` config section.

    Parameters
    ----------
    section : dict
        Holds ``book`` (the fields of :class:`~flexsc.spacecraft.model.BookParams` but
        ``hinge_inertia`` and ``damping_ratio``), ``wing.hinge_inertia`` and, optional,
        ``damping_ratio``; other keys are not read.
    key : str, optional
        Dotted config key of ``section``, for the error messages.

    Returns
    -------
    flexsc.spacecraft.model.BookParams

    Raises
    ------
    flexsc.io.config.ConfigError
        For a missing or unknown key, naming it (``spacecraft.book.J_gamma0``).
    """
    wing = config_subsection(section, "wing", key)
    return dataclass_from_config(BookParams, config_subsection(section, "book", key), f"{key}.book",
                                 hinge_inertia=config_subsection(wing, "hinge_inertia", f"{key}.wing"),
                                 **_damping(section))


def fe_params_from_config(section: dict, key: str = "spacecraft") -> FeParams:
    """The typed platform and hinges of the ``fe`` parameter set from (a subtree of) the
    ``spacecraft`` config section: ``platform_inertia``, ``wing.r_os`` and, optional,
    ``damping_ratio`` (:class:`~flexsc.spacecraft.wing_coupling.FeParams`); raises
    :class:`~flexsc.io.config.ConfigError` naming a missing key."""
    wing = config_subsection(section, "wing", key)
    return FeParams(platform_inertia=config_subsection(section, "platform_inertia", key),
                    r_os=config_subsection(wing, "r_os", f"{key}.wing"), **_damping(section))


def book_model_from_config(section: dict) -> SpacecraftModel:
    """The ``book`` model of (a subtree of) the ``spacecraft`` config section
    (:func:`book_params_from_config`, :func:`flexsc.spacecraft.model.book_model`)."""
    return book_model(book_params_from_config(section))


def fe_model_from_config(section: dict, blocks: dict, omega: np.ndarray, descriptions) -> SpacecraftModel:
    """The ``fe`` model of (a subtree of) the ``spacecraft`` config section and the wing of
    :func:`flexsc.spacecraft.wing_coupling.wing_from_artefact` (:func:`fe_params_from_config`,
    :func:`flexsc.spacecraft.wing_coupling.fe_model`)."""
    return fe_model(fe_params_from_config(section), blocks, omega, descriptions)


# ------------------------------------------------------------------ config checks
# kg m^2, the platform about o of 3.3.1: the printed J(gamma) of Eq 3.4 (spacecraft.book.J_gamma0),
# which the book set uses, holds it (and does not follow spacecraft.platform_inertia)
BOOK_PLATFORM_INERTIA = (2666.7, 2666.7, 1666.7)
# m, the hinge of wing 1 of 3.3.1, which the printed J(gamma) and D(gamma) of Eq 3.4-3.5 hold
BOOK_R_OS = (1.0, 0.0, 0.0)


def check_spacecraft(cfg: dict, solar_wing: dict | None = None) -> None:
    """Semantic checks of (a subtree of) the ``spacecraft`` config section: every check runs
    on the keys present; raises ConfigError naming the dotted key and the allowed range.
    Run once at parse time (common.smk) on the whole section; ``solar_wing`` (the
    ``solar_wing`` section) adds the check of ``fe.n_modes`` against the wing's modes."""
    def fail(key, msg):
        raise ConfigError(f"config key 'spacecraft.{key}': {msg}")

    if "wing" in cfg:                  # the typed parameters of the sets: missing and unknown keys
        if "book" in cfg:
            book_params_from_config(cfg)
        if "platform_inertia" in cfg:
            fe_params_from_config(cfg)
    if "parameter_set" in cfg and cfg["parameter_set"] not in ("book", "fe"):
        fail("parameter_set", f"{cfg['parameter_set']!r} not allowed; allowed: one of ['book', 'fe']")
    if "fe" in cfg:
        if cfg.get("parameter_set") == "fe" and not cfg["fe"]["enabled"]:
            fail("parameter_set", "'fe' not allowed with spacecraft.fe.enabled: false; allowed: 'book', or enable "
                 "the fe set")
        n_wing = (solar_wing or {}).get("modal", {}).get("n_modes")
        if cfg["fe"]["enabled"] and n_wing is not None and cfg["fe"]["n_modes"] > n_wing:
            fail("fe.n_modes", f"{cfg['fe']['n_modes']} not allowed; allowed: 1..{n_wing} (the cantilever modes "
                 "of the wing artefact, solar_wing.modal.n_modes)")
    if "platform_inertia" in cfg:
        Jp = np.asarray(cfg["platform_inertia"], float)
        if Jp.shape != (3,) or np.any(Jp <= 0):
            fail("platform_inertia", f"{Jp.tolist()} not allowed; allowed: 3 values > 0 (kg m^2)")
        if not (Jp[0] + Jp[1] >= Jp[2] and Jp[1] + Jp[2] >= Jp[0] and Jp[0] + Jp[2] >= Jp[1]):
            fail("platform_inertia", f"{Jp.tolist()} violates the triangle inequality of a rigid body")
        if cfg.get("parameter_set") == "book" and not np.array_equal(Jp, BOOK_PLATFORM_INERTIA):
            fail("platform_inertia", f"{Jp.tolist()} not allowed with spacecraft.parameter_set: book; allowed: "
                 f"{list(BOOK_PLATFORM_INERTIA)} (3.3.1). The book set uses the printed J(gamma) of Eq 3.4 "
                 "(spacecraft.book.J_gamma0), which does not follow the platform: change spacecraft.book.J_gamma0, "
                 "or set spacecraft.parameter_set: fe (J(gamma) from the platform and the FE wings)")
    if "wing" in cfg:
        w = cfg["wing"]
        Jh = np.asarray(w["hinge_inertia"], float)
        if Jh.shape != (3,) or np.any(Jh <= 0):
            fail("wing.hinge_inertia", f"{Jh.tolist()} not allowed; allowed: 3 values > 0 (kg m^2)")
        if np.linalg.norm(w["r_os"]) == 0:
            fail("wing.r_os", "must not be zero (the two hinges would coincide)")
        if cfg.get("parameter_set") == "book" and not np.array_equal(np.asarray(w["r_os"], float), BOOK_R_OS):
            fail("wing.r_os", f"{list(w['r_os'])} not allowed with spacecraft.parameter_set: book; allowed: "
                 f"{list(BOOK_R_OS)} (3.3.1). The book set uses the printed J(gamma) and D(gamma) of Eq 3.4-3.5 "
                 "(spacecraft.book), which hold the hinge position: set spacecraft.parameter_set: fe (the hinges "
                 "at +-r_os with the FE wings)")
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
        if sim.get("backend", "reference") == "fast" and sim["method"] != "DOP853":
            fail("simulation.method", f"{sim['method']!r} not allowed with simulation.backend 'fast'; allowed: "
                 "DOP853 (the compiled integrator), or backend 'reference'")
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


def compiled_backend_check(model: SpacecraftModel, t_end: float = 2.0, rtol: float = 1e-10,
                           atol: float = 1e-12) -> dict:
    """The compiled backend (flexsc.spacecraft.fast) against the reference right-hand side on this
    model: a free motion of ``t_end`` s from a tumbling, vibrating state with the wings turning,
    by solve_ivp (DOP853) on the reference equations (Eq 2.132), by solve_ivp on the compiled
    right-hand side and by the compiled DOP853; plus the compiled prescribed-acceleration torques
    against tau = (J - D D^T)(a - w'_0) from the reference coefficients.  Returns the largest
    differences relative to each quantity's peak.  Run by the system rule: it also compiles every
    kernel once (numba caches them on disk), before the simulations that use them run in parallel.
    """
    from scipy.integrate import solve_ivp

    from ..core.errors import check_solve_ivp
    from ..core.kernel_lock import kernel_compile_lock
    from ..spacecraft import fast
    from ..spacecraft.dynamics import integrate_compiled, rhs_factory

    N, g0, rate = model.N, 0.3, 0.05                     # rad, rad/s: wings turning
    x0 = np.concatenate([[1.0, 0.0, 0.0, 0.0], [0.01, -0.02, 0.015], np.full(N, 1e-3), np.zeros(N)])
    t = np.linspace(0.0, t_end, 21)
    runs = {}
    rhs = {b: rhs_factory(model, g0, order=1, rate=rate, backend=b) for b in ("reference", "fast")}
    with kernel_compile_lock(fast.__file__):           # the other system rule may be compiling them
        for backend, f in rhs.items():
            sol = solve_ivp(f, (0.0, t_end), x0, method="DOP853", rtol=rtol, atol=atol, t_eval=t)
            check_solve_ivp(sol, f"compiled-backend check ({backend} right-hand side)", t_end=t_end, rtol=rtol,
                            atol=atol)
            runs[backend] = sol.y.T
        runs["compiled_dop853"], _, _ = integrate_compiled(model, order=1, gamma0=g0, rate=rate, x0=x0,
                                                            edges=np.array([0.0, t_end]), t_out=t, rtol=rtol,
                                                            atol=atol)
        # prescribed platform acceleration a on one interval: the compiled inverse dynamics
        a = np.array([[1e-3, -2e-3, 5e-4]])
        tau = fast.prescribed_torques(t, np.ascontiguousarray(runs["reference"]), np.ascontiguousarray(a[:, None, :]),
                                      float(t_end), 1.0, g0, rate, *model.fast_arrays())   # C order: one compiled kernel
    ref = runs["reference"]
    peak = np.maximum(np.abs(ref).max(axis=0), 1e-300)
    out = {k: float((np.abs(v - ref) / peak).max()) for k, v in runs.items() if k != "reference"}
    w0dot = np.array([rhs["reference"](tk, xk)[4:7] for tk, xk in zip(t, ref)])   # free platform acceleration
    tau_ref = np.array([(c["J"] - c["D"] @ c["D"].T) @ (a[0] - wd) for c, wd in
                        zip((model.coefficients(g0 + rate * tk) for tk in t), w0dot)])
    out["prescribed_torque"] = float(np.abs(tau - tau_ref).max() / np.abs(tau_ref).max())
    worst = max(out, key=out.get)
    if out[worst] > 1e3 * rtol:                        # rounding is ~1e-14; a wrong kernel is O(1)
        from ..core.errors import NumericalFailure
        raise NumericalFailure(f"compiled backend differs from the reference equations: {worst} by "
                               f"{out[worst]:.3g} of the peak (allowed {1e3 * rtol:.3g})",
                               {"t_end": t_end, "rtol": rtol, "atol": atol})
    return out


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


# ---------------------------------------- Table 3.9 variants (a study beyond the book, docs/spacecraft.md)
def consistent_inertia_gap(cfg: dict) -> float:
    """J_yy(0) - J_zz(0) [kg m^2] that the 3.3.1 data imply (r_os along x: the wings'
    parallel-axis and first-moment terms add equally to yy and zz):
    (Jp_yy - Jp_zz) + 2 (Jh_yy - Jh_zz) = 892.6 kg m^2 for the printed data (Eq 3.4: 1492.7)."""
    Jp, Jh = np.asarray(cfg["platform_inertia"], float), np.asarray(cfg["wing"]["hinge_inertia"], float)
    return float((Jp[1] - Jp[2]) + 2 * (Jh[1] - Jh[2]))


def _with_J0(model: SpacecraftModel, J0_target: np.ndarray) -> SpacecraftModel:
    """The same model with its constant inertia part shifted so that J(gamma = 0) = J0_target."""
    from dataclasses import replace

    J0 = model.coefficients(0.0, derivatives=False)["J"]
    return replace(model, J_fixed=model.J_fixed + (np.asarray(J0_target, float) - J0))


def _attitude_mode_table(models: dict, angles_deg, n_modes: int) -> pd.DataFrame:
    """The n lowest elastic modes that move the platform, per model and wing angle (the rows of
    reports.spacecraft.table_3_9, which the stages layer may not import)."""
    import pandas as pd
    from ..spacecraft.linearisation import classify, linear_modes

    rows = []
    for name, model in models.items():
        for gdeg in angles_deg:
            f, V, _ = linear_modes(model, np.radians(gdeg))
            keep = np.linalg.norm(V[:3], axis=0) / np.linalg.norm(V, axis=0) > 1e-9
            desc = classify(model, V)
            for m, k in enumerate(np.flatnonzero(keep)[:n_modes]):
                rows.append({"variant": name, "gamma_deg": float(gdeg), "mode": m + 1, "value_hz": float(f[k]),
                             "description": desc[k], "n_decoupled_skipped": int((~keep[:k]).sum())})
    return pd.DataFrame(rows)


def table_3_9_variants(models: dict, cfg: dict, angles_deg, n_modes: int, book_fem=None):
    """Table 3.9 for the parameter sets and the choices of Eq 3.4's constant part (book 3.3.3):

    - ``book``: Eq 3.4/3.5 and Table 3.8 as printed; ``book_Jzz_consistent`` / ``book_Jyy_consistent``:
      J_zz(0) raised (J_yy(0) lowered) until J_yy(0) - J_zz(0) equals the value the platform and
      wing data imply (:func:`consistent_inertia_gap`);
    - ``fe``: the FE wings with the 3.3.1 platform (its J(0) follows from the data);
      ``fe_J_eq34``: the fe wings with J(0) forced to Eq 3.4 as printed.

    ``book_fem`` (the book's FEM column, mode -> angle -> Hz) fills ``book``/``rel_error``;
    the project's copy of the book holds Table 3.9 out, so by default they are NaN."""
    gap = consistent_inertia_gap(cfg)
    variants = {}
    if "book" in models:
        b = models["book"]
        J0 = b.coefficients(0.0, derivatives=False)["J"]
        Jz = J0.copy()
        Jz[2, 2] = J0[1, 1] - gap
        Jy = J0.copy()
        Jy[1, 1] = J0[2, 2] + gap
        variants.update(book=b, book_Jzz_consistent=_with_J0(b, Jz), book_Jyy_consistent=_with_J0(b, Jy))
    if "fe" in models:
        variants["fe"] = models["fe"]
        if "book" in models:
            variants["fe_J_eq34"] = _with_J0(models["fe"], models["book"].coefficients(0.0, derivatives=False)["J"])
    # a variant whose forced inertia is smaller than its wings' coupling (J - D D^T not positive
    # definite: the mass matrix of Eq 2.135 is indefinite) has no modes: another wing than the
    # book's with Eq 3.4's J(0) (fe_J_eq34) is not comparable, and is reported so, not computed
    skipped = {}
    for name, m in list(variants.items()):
        for gdeg in angles_deg:
            c = m.coefficients(np.radians(gdeg), derivatives=False)
            low = float(np.linalg.eigvalsh(c["J"] - c["D"] @ c["D"].T).min())
            if not low > 0:
                skipped[name] = (f"not comparable: J({gdeg:g} deg) - D D^T of this variant is not positive definite "
                                 f"(smallest eigenvalue {low:.4g} kg m^2): its J(0) does not fit these wings")
                break
    df = _attitude_mode_table({n: m for n, m in variants.items() if n not in skipped}, angles_deg, n_modes)
    if skipped:
        import pandas as pd

        df = pd.concat([df, pd.DataFrame([{"variant": n, "gamma_deg": float(g), "mode": np.nan, "value_hz": np.nan,
                                           "description": reason, "n_decoupled_skipped": 0}
                                          for n, reason in skipped.items() for g in angles_deg])],
                       ignore_index=True)
    base = {"book": "book", "book_Jzz_consistent": "book", "book_Jyy_consistent": "book", "fe": "fe",
            "fe_J_eq34": "fe"}
    # change against the unmodified set's mode of the same type (same dominant cantilever
    # coordinate, first occurrence), not of the same rank: the variants reorder the modes
    ref = {}
    for n, g, d, v in zip(df.variant, df.gamma_deg, df.description, df.value_hz):
        ref.setdefault((n, g, d), v)
    df["base_set"] = df["variant"].map(base)
    df["change_vs_base_pct"] = [100 * (v / ref[(base[n], g, d)] - 1) if (base[n], g, d) in ref else np.nan
                                for n, g, d, v in zip(df.variant, df.gamma_deg, df.description, df.value_hz)]
    J0s = {n: m.coefficients(0.0, derivatives=False)["J"] for n, m in variants.items()}
    for a, k in (("xx", 0), ("yy", 1), ("zz", 2)):
        df[f"J0_{a}"] = df["variant"].map(lambda n, k=k: float(J0s[n][k, k]))
    bk = []
    for g, m in zip(df.gamma_deg, df["mode"]):
        v = (book_fem or {}).get(int(m), {}).get(f"{g:g}") if book_fem else None
        bk.append(np.nan if v is None else float(v))
    df["book"] = bk
    df["rel_error"] = (df["value_hz"] - df["book"]) / df["book"]
    return df
