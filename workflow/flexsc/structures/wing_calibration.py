"""Calibration of the solar wing's geometry to Table 3.8 and the 3.3.1 mass properties.

The book does not give the wing's dimensions (Fig 3.8 is missing).  The free parameters
(a subset of :data:`flexsc.solar_wing.GEOMETRY_KEYS`, the rest held at their configured
values) are fitted by bounded nonlinear least squares (scipy.optimize.least_squares, trust
region reflective, in log-parameters) to the relative residuals of

- the cantilever frequencies of the target modes, each matched to the computed mode of the
  same type and rank (``1st torsion`` to the first mode the energy classification calls
  torsion), so that two close modes of different type (Table 3.8 #3 and #4 are 1.3 %
  apart) cannot be confused by frequency sorting;
- the wing's mass and its hinge inertia (diagonal), from the FE mass matrix.

:func:`verify` checks a geometry against the tolerances and the mode-type order; a failed
check raises :class:`CalibrationError` with every residual in the message.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from threadpoolctl import threadpool_limits

from ..structures import solar_wing as sw

__all__ = ["CalibrationError", "Evaluation", "evaluate", "verify", "calibrate", "sensitivities",
           "linearised_tradeoff"]


class CalibrationError(RuntimeError):
    """The calibrated wing misses a tolerance or the mode-type order (residuals in the text)."""


@dataclass
class Evaluation:
    frequency_hz: np.ndarray          # lowest modes, ascending
    description: list
    fractions: np.ndarray
    matched_hz: np.ndarray            # computed frequency of each target mode (nan if absent)
    mass_kg: float
    inertia: np.ndarray               # (3,) diagonal of the hinge inertia
    residuals: dict                   # name -> relative residual


def _targets(targets: dict):
    modes = targets["modes"]
    fams = sw.mode_families([m["description"] for m in modes])
    return fams, np.array([float(m["frequency_hz"]) for m in modes])


def evaluate(cfg: dict, geometry: dict, n_modes: int = 14) -> Evaluation:
    """Frequencies, mode types, mass properties and residuals of one geometry."""
    tg = cfg["calibration"]["targets"]
    mesh = sw.wing_from_config(cfg, geometry=geometry)
    full, mats = sw.assemble_all(mesh)
    f, Phi = sw.cantilever_modes(mats, n_modes)
    fam, fr = sw.classify_modes(mesh, mats.M, Phi)
    desc = sw.describe(fam)
    fams, ft = _targets(tg)
    matched = np.full(ft.size, np.nan)
    for k, (fi, rank) in enumerate(fams):
        hits = np.flatnonzero(fam == fi)
        if hits.size >= rank:
            matched[k] = f[hits[rank - 1]]
    mp = sw.mass_properties(mesh, full["M"])
    J = np.diag(mp["hinge_inertia_kg_m2"])
    res = {}
    for k, m in enumerate(tg["modes"]):
        # a target mode the mesh or the geometry does not produce: a large finite residual
        res[f"mode_{k + 1}"] = (matched[k] / ft[k] - 1.0) if np.isfinite(matched[k]) else 10.0
    res["mass"] = mp["mass_kg"] / tg["mass_kg"] - 1.0
    for a, Jt, Ja in zip("xyz", tg["hinge_inertia_kg_m2"], J):
        res[f"I_{a}{a}"] = Ja / Jt - 1.0
    return Evaluation(frequency_hz=f, description=desc, fractions=fr, matched_hz=matched,
                      mass_kg=mp["mass_kg"], inertia=J, residuals=res)


def _report(ev: Evaluation) -> str:
    return ", ".join(f"{k}: {v:+.4f}" for k, v in ev.residuals.items())


def verify(cfg: dict, geometry: dict, ev: Evaluation | None = None) -> Evaluation:
    """Raise :class:`CalibrationError` unless every residual is within its tolerance and the
    lowest modes come in the target order of types."""
    cal = cfg["calibration"]
    ev = ev or evaluate(cfg, geometry)
    bad = []
    for k, v in ev.residuals.items():
        tol = cal["tolerance_frequency"] if k.startswith("mode_") else cal["tolerance_mass"]
        if not abs(v) <= tol:
            bad.append(k)
    n = len(cal["targets"]["modes"])
    want = [m["description"].lower().replace("in plane", "in-plane") for m in cal["targets"]["modes"]]
    got = ev.description[:n]
    if got != want:
        bad.append(f"mode order {got} != {want}")
    if bad:
        raise CalibrationError(f"solar wing calibration misses its tolerances ({'; '.join(bad)}); "
                               f"residuals: {_report(ev)}")
    return ev


def calibrate(cfg: dict, x0: dict | None = None):
    """Fit ``calibration.free`` parameters from ``x0`` (default: the configured geometry).
    Returns (geometry, Evaluation, optimiser result)."""
    from scipy.optimize import least_squares

    cal = cfg["calibration"]
    base = dict(cfg["geometry"] if x0 is None else x0)
    free = list(cal["free"])
    lo = np.log([cal["bounds"][k][0] for k in free])
    hi = np.log([cal["bounds"][k][1] for k in free])
    z0 = np.clip(np.log([base[k] for k in free]), lo + 1e-9, hi - 1e-9)

    def geom(z):
        g = dict(base)
        g.update({k: float(np.exp(v)) for k, v in zip(free, z)})
        return g

    def fun(z):
        try:
            ev = evaluate(cfg, geom(z))
        except ValueError:          # an infeasible layout (e.g. arm tips beyond the panel edge)
            return np.full(len(cal["targets"]["modes"]) + 4, 10.0)
        return np.array(list(ev.residuals.values()))

    # max_nfev counts the residual evaluations of the steps (a Jacobian costs len(free) more);
    # each evaluation's dense kernels are small: BLAS threads only cost
    with threadpool_limits(limits=1, user_api="blas"):
        opt = least_squares(fun, z0, bounds=(lo, hi), x_scale=1.0, diff_step=1e-4,
                            xtol=1e-6, ftol=1e-8, gtol=1e-8, max_nfev=int(cal["max_evaluations"]), verbose=0)
    g = geom(opt.x)
    return g, evaluate(cfg, g), opt


def sensitivities(cfg: dict, geometry: dict, free, step: float = 1e-3, n_modes: int = 16,
                  ev0: Evaluation | None = None):
    """(names, r0, S): the residuals of :func:`evaluate` at ``geometry`` and their forward
    difference derivatives S[i, j] = d r_i / d ln p_j for the parameters ``free`` (relative
    step ``step``).  A residual that jumps (a type-matched mode changes rank) shows as a large
    entry; the caller sees r0 and can judge.  ``ev0``: the caller's ``evaluate(cfg, geometry,
    n_modes)``, if it has it (saves one evaluation)."""
    ev0 = ev0 or evaluate(cfg, geometry, n_modes)
    names = list(ev0.residuals)
    r0 = np.array([ev0.residuals[k] for k in names])
    S = np.zeros((r0.size, len(free)))
    with threadpool_limits(limits=1, user_api="blas"):
        for j, key in enumerate(free):
            g = dict(geometry)
            g[key] = geometry[key] * np.exp(step)
            ev = evaluate(cfg, g, n_modes)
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
        A.append(np.append(S[i], -1.0)); b.append(-r0[i])
        A.append(np.append(-S[i], -1.0)); b.append(r0[i])
    for i in keep:                     # +-(r0 + S dz) <= tol
        A.append(np.append(S[i], 0.0)); b.append(tol - r0[i])
        A.append(np.append(-S[i], 0.0)); b.append(tol + r0[i])
    bounds = [(lo, hi) for lo, hi in zip(dz_lo, dz_hi)] + [(0, None)]
    res = linprog(c, A_ub=np.array(A), b_ub=np.array(b), bounds=bounds, method="highs")
    if res.status != 0:
        return np.nan, np.full(n, np.nan), res.message
    return float(res.x[-1]), res.x[:n], res.message
