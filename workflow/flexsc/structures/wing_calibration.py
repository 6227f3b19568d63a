"""Calibration of the solar wing's geometry to Table 3.8 and the 3.3.1 mass properties.

The book does not give the wing's dimensions (Fig 3.8 is missing).  The free parameters
(:class:`FreeParameters`: a subset of the fields of
:class:`flexsc.structures.solar_wing.WingGeometry` with their bounds, the rest held at their
given values) are fitted by bounded nonlinear least squares (scipy.optimize.least_squares,
trust region reflective, in log-parameters) to the relative residuals of

- the cantilever frequencies of the target modes, each matched to the computed mode of the
  same type and rank (``1st torsion`` to the first mode the energy classification calls
  torsion), so that two close modes of different type (Table 3.8 #3 and #4 are 1.3 %
  apart) cannot be confused by frequency sorting;
- the wing's mass and its hinge inertia (diagonal), from the FE mass matrix.

:func:`verify` checks a geometry against the tolerances and the mode-type order; a failed
check raises :class:`CalibrationError` with every residual in the message.

The targets and tolerances are a :class:`CalibrationTargets`; the ``solar_wing.calibration``
config section maps onto it and onto :class:`FreeParameters` in
:mod:`flexsc.stages.solar_wing`.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields, replace

import numpy as np
from threadpoolctl import threadpool_limits

from ..structures import solar_wing as sw

__all__ = ["CalibrationError", "TargetMode", "CalibrationTargets", "FreeParameters", "Evaluation", "evaluate",
           "verify", "calibrate", "sensitivities", "linearised_tradeoff"]


class CalibrationError(RuntimeError):
    """The calibrated wing misses a tolerance or the mode-type order (residuals in the text)."""


@dataclass(frozen=True)
class TargetMode:
    """One target cantilever mode (Table 3.8).

    Parameters
    ----------
    description : str
        Type and rank, e.g. ``"1st torsion"`` or ``"2nd out-of-plane bending"``
        (:func:`flexsc.structures.solar_wing.mode_families`).
    frequency_hz : float
        Target frequency [Hz].
    """

    description: str
    frequency_hz: float

    def __post_init__(self):
        object.__setattr__(self, "description", str(self.description))
        object.__setattr__(self, "frequency_hz", float(self.frequency_hz))


@dataclass(frozen=True)
class CalibrationTargets:
    """What the geometry is fitted to (Table 3.8, 3.3.1) and how close :func:`verify` wants it.

    Parameters
    ----------
    modes : tuple of TargetMode
        Target modes; each is matched to the computed mode of the same type and rank.
    mass_kg : float
        Wing mass [kg].
    hinge_inertia_kg_m2 : tuple of 3 floats
        Diagonal of the inertia about the hinge, wing frame [kg m^2].
    tolerance_frequency : float
        Largest relative frequency residual :func:`verify` accepts.
    tolerance_mass : float
        Largest relative residual of the mass and the hinge inertia :func:`verify` accepts.
    """

    modes: tuple[TargetMode, ...]
    mass_kg: float
    hinge_inertia_kg_m2: tuple[float, float, float]
    tolerance_frequency: float
    tolerance_mass: float

    def __post_init__(self):
        modes = tuple(m if isinstance(m, TargetMode) else TargetMode(**m) for m in self.modes)
        inertia = tuple(float(v) for v in self.hinge_inertia_kg_m2)
        if len(inertia) != 3:
            raise ValueError(f"hinge_inertia_kg_m2 needs 3 values (the diagonal), got {len(inertia)}")
        object.__setattr__(self, "modes", modes)
        object.__setattr__(self, "hinge_inertia_kg_m2", inertia)
        for k in ("mass_kg", "tolerance_frequency", "tolerance_mass"):
            object.__setattr__(self, k, float(getattr(self, k)))


@dataclass(frozen=True)
class FreeParameters:
    """The geometry parameters :func:`calibrate` fits, and their bounds.

    Parameters
    ----------
    names : tuple of str
        Fields of :class:`flexsc.structures.solar_wing.WingGeometry`.
    bounds : tuple of (float, float)
        (lower, upper) of each parameter in ``names``, both > 0 (the fit is in log-parameters).
    """

    names: tuple[str, ...]
    bounds: tuple[tuple[float, float], ...]

    def __post_init__(self):
        names = tuple(str(k) for k in self.names)
        bounds = tuple((float(lo), float(hi)) for lo, hi in self.bounds)
        known = {f.name for f in fields(sw.WingGeometry)}
        unknown = [k for k in names if k not in known]
        if unknown:
            raise ValueError(f"free parameters {unknown} are not WingGeometry fields")
        if len(bounds) != len(names):
            raise ValueError(f"{len(names)} free parameters but {len(bounds)} bounds")
        object.__setattr__(self, "names", names)
        object.__setattr__(self, "bounds", bounds)


@dataclass
class Evaluation:
    frequency_hz: np.ndarray          # lowest modes, ascending
    description: list
    fractions: np.ndarray
    matched_hz: np.ndarray            # computed frequency of each target mode (nan if absent)
    mass_kg: float
    inertia: np.ndarray               # (3,) diagonal of the hinge inertia
    residuals: dict                   # name -> relative residual


def _targets(targets: CalibrationTargets):
    modes = targets.modes
    fams = sw.mode_families([m.description for m in modes])
    return fams, np.array([m.frequency_hz for m in modes])


def evaluate(params: sw.WingParams, targets: CalibrationTargets, n_modes: int = 14) -> Evaluation:
    """Frequencies, mode types, mass properties and residuals of one wing.

    Parameters
    ----------
    params : flexsc.structures.solar_wing.WingParams
        The wing (its geometry is the one evaluated).
    targets : CalibrationTargets
        Target modes and mass properties.
    n_modes : int, optional
        Lowest cantilever modes computed (enough to contain every target's type and rank).

    Returns
    -------
    Evaluation
        The residuals ``mode_<k>`` (matched/target - 1; 10 where the type and rank are
        absent), ``mass`` and ``I_xx``, ``I_yy``, ``I_zz``.
    """
    mesh = sw.build_mesh(params)
    full, mats = sw.assemble_all(mesh)
    f, Phi = sw.cantilever_modes(mats, n_modes)
    fam, fr = sw.classify_modes(mesh, mats.M, Phi)
    desc = sw.describe(fam)
    fams, ft = _targets(targets)
    matched = np.full(ft.size, np.nan)
    for k, (fi, rank) in enumerate(fams):
        hits = np.flatnonzero(fam == fi)
        if hits.size >= rank:
            matched[k] = f[hits[rank - 1]]
    mp = sw.mass_properties(mesh, full["M"])
    J = np.diag(mp["hinge_inertia_kg_m2"])
    res = {}
    for k in range(len(targets.modes)):
        # a target mode the mesh or the geometry does not produce: a large finite residual
        res[f"mode_{k + 1}"] = (matched[k] / ft[k] - 1.0) if np.isfinite(matched[k]) else 10.0
    res["mass"] = mp["mass_kg"] / targets.mass_kg - 1.0
    for a, Jt, Ja in zip("xyz", targets.hinge_inertia_kg_m2, J):
        res[f"I_{a}{a}"] = Ja / Jt - 1.0
    return Evaluation(frequency_hz=f, description=desc, fractions=fr, matched_hz=matched,
                      mass_kg=mp["mass_kg"], inertia=J, residuals=res)


def _report(ev: Evaluation) -> str:
    return ", ".join(f"{k}: {v:+.4f}" for k, v in ev.residuals.items())


def verify(params: sw.WingParams, targets: CalibrationTargets, ev: Evaluation | None = None) -> Evaluation:
    """Check a wing against the targets' tolerances and mode-type order.

    Parameters
    ----------
    params : flexsc.structures.solar_wing.WingParams
        The wing (evaluated unless ``ev`` is given).
    targets : CalibrationTargets
        Targets and tolerances.
    ev : Evaluation, optional
        ``evaluate(params, targets)``, if the caller has it.

    Returns
    -------
    Evaluation
        The evaluation checked.

    Raises
    ------
    CalibrationError
        Unless every residual is within its tolerance and the lowest modes come in the
        target order of types (every residual in the message).
    """
    ev = ev or evaluate(params, targets)
    bad = []
    for k, v in ev.residuals.items():
        tol = targets.tolerance_frequency if k.startswith("mode_") else targets.tolerance_mass
        if not abs(v) <= tol:
            bad.append(k)
    n = len(targets.modes)
    want = [m.description.lower().replace("in plane", "in-plane") for m in targets.modes]
    got = ev.description[:n]
    if got != want:
        bad.append(f"mode order {got} != {want}")
    if bad:
        raise CalibrationError(f"solar wing calibration misses its tolerances ({'; '.join(bad)}); "
                               f"residuals: {_report(ev)}")
    return ev


def calibrate(params: sw.WingParams, targets: CalibrationTargets, free: FreeParameters, max_evaluations: int):
    """Fit the free geometry parameters, starting from ``params.geometry``.

    Parameters
    ----------
    params : flexsc.structures.solar_wing.WingParams
        The wing; its geometry is the start and gives the parameters held fixed.
    targets : CalibrationTargets
        Target modes and mass properties.
    free : FreeParameters
        The parameters fitted and their bounds.
    max_evaluations : int
        Residual evaluations of the optimiser's steps (a Jacobian costs ``len(free.names)``
        more).

    Returns
    -------
    geometry : flexsc.structures.solar_wing.WingGeometry
        The fitted geometry.
    evaluation : Evaluation
        Its evaluation.
    result : scipy.optimize.OptimizeResult
        The optimiser's result (status, message, nfev).
    """
    from scipy.optimize import least_squares

    base = params.geometry
    names = list(free.names)
    lo = np.log([b[0] for b in free.bounds])
    hi = np.log([b[1] for b in free.bounds])
    z0 = np.clip(np.log([getattr(base, k) for k in names]), lo + 1e-9, hi - 1e-9)

    def geom(z):
        return replace(base, **{k: float(np.exp(v)) for k, v in zip(names, z)})

    def fun(z):
        try:
            ev = evaluate(replace(params, geometry=geom(z)), targets)
        except ValueError:          # an infeasible layout (e.g. arm tips beyond the panel edge)
            return np.full(len(targets.modes) + 4, 10.0)
        return np.array(list(ev.residuals.values()))

    # max_nfev counts the residual evaluations of the steps (a Jacobian costs len(free) more);
    # each evaluation's dense kernels are small: BLAS threads only cost
    with threadpool_limits(limits=1, user_api="blas"):
        opt = least_squares(fun, z0, bounds=(lo, hi), x_scale=1.0, diff_step=1e-4,
                            xtol=1e-6, ftol=1e-8, gtol=1e-8, max_nfev=int(max_evaluations), verbose=0)
    g = geom(opt.x)
    return g, evaluate(replace(params, geometry=g), targets), opt


def sensitivities(params: sw.WingParams, targets: CalibrationTargets, free: Sequence[str], step: float = 1e-3,
                  n_modes: int = 16, ev0: Evaluation | None = None):
    """Forward-difference sensitivities of the residuals to the log of geometry parameters.

    A residual that jumps (a type-matched mode changes rank) shows as a large entry; the
    caller sees r0 and can judge.

    Parameters
    ----------
    params : flexsc.structures.solar_wing.WingParams
        The wing at which the derivatives are taken.
    targets : CalibrationTargets
        Target modes and mass properties.
    free : sequence of str
        The :class:`~flexsc.structures.solar_wing.WingGeometry` fields p_j.
    step : float, optional
        Relative step (in ln p).
    n_modes : int, optional
        Cantilever modes of each evaluation.
    ev0 : Evaluation, optional
        ``evaluate(params, targets, n_modes)``, if the caller has it (saves one evaluation).

    Returns
    -------
    names : list of str
        The residuals' names (:func:`evaluate`).
    r0 : numpy.ndarray
        The residuals at ``params``.
    S : numpy.ndarray
        S[i, j] = d r_i / d ln p_j.
    """
    ev0 = ev0 or evaluate(params, targets, n_modes)
    names = list(ev0.residuals)
    r0 = np.array([ev0.residuals[k] for k in names])
    S = np.zeros((r0.size, len(free)))
    geometry = params.geometry
    with threadpool_limits(limits=1, user_api="blas"):
        for j, key in enumerate(free):
            g = replace(geometry, **{key: getattr(geometry, key) * np.exp(step)})
            ev = evaluate(replace(params, geometry=g), targets, n_modes)
            S[:, j] = (np.array([ev.residuals[k] for k in names]) - r0) / step
    return names, r0, S


def linearised_tradeoff(r0, S, keep, fit, tol: float, dz_lo, dz_hi):
    """Linear programme on the linearised residuals r0 + S dz (dz = change of ln p within
    [dz_lo, dz_hi]): the smallest t with |r_i| <= t for the residuals ``fit`` while every
    residual in ``keep`` stays within ``tol``.  Returns (t, dz, status message); t > tol means
    that no geometry in that neighbourhood meets all the targets at once (to first order)."""
    from scipy.optimize import linprog

    n = S.shape[1]
    c = np.zeros(n + 1)
    c[-1] = 1.0
    A, b = [], []
    for i in fit:                      # +-(r0 + S dz) <= t
        A.append(np.append(S[i], -1.0))
        b.append(-r0[i])
        A.append(np.append(-S[i], -1.0))
        b.append(r0[i])
    for i in keep:                     # +-(r0 + S dz) <= tol
        A.append(np.append(S[i], 0.0))
        b.append(tol - r0[i])
        A.append(np.append(-S[i], 0.0))
        b.append(tol + r0[i])
    bounds = [(lo, hi) for lo, hi in zip(dz_lo, dz_hi)] + [(0, None)]
    res = linprog(c, A_ub=np.array(A), b_ub=np.array(b), bounds=bounds, method="highs")
    if res.status != 0:
        return np.nan, np.full(n, np.nan), res.message
    return float(res.x[-1]), res.x[:n], res.message
