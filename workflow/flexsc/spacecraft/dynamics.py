"""Equations of motion of the spacecraft with rotating wings (Eq 2.131-2.134): the right-hand
side of the first- and zero-order models, energy, angular momentum and simulation.

Two backends of the same equations: ``"reference"`` (numpy right-hand side under scipy's
solve_ivp; the default, whose results the workflow's artefacts hold) and ``"fast"`` (the
compiled right-hand side and DOP853 of :mod:`flexsc.spacecraft.fast`, numba; scipy's step
sequence, results equal to the reference to rounding, some 50-150 times faster).  numba is
imported only when ``"fast"`` is asked for."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from .kinematics import E_X, dcm_to_euler321, quat_rate, quat_to_dcm
from .model import SpacecraftModel


# ------------------------------------------------------------------ nonlinear dynamics
def _profile(gamma0: float, rate: float):
    def gam(t):
        return gamma0 + rate * t, rate, 0.0
    return gam

BACKENDS = ("reference", "fast")


def _check_backend(backend: str) -> None:
    if backend not in BACKENDS:
        raise ValueError(f"backend {backend!r}; allowed: {list(BACKENDS)}")

def rhs_factory(model: SpacecraftModel, gamma: Callable[[float], tuple] | float, order: int = 1,
                torque: Callable[[float, np.ndarray], np.ndarray] | None = None,
                rate: float | None = None, fast: bool = True, backend: str = "reference"):
    """Right-hand side of the nonlinear time-varying model (one code, ``order`` = 1: first-order
    model Eq 2.132; 0: zero-order model Eq 2.134).  State x = [q (4), w (3), eta (N), eta' (N)].

    ``gamma``: callable t -> (gamma, gamma', gamma'') of the prescribed wing angle, or a start
    angle with ``rate`` (rad/s).  ``torque``: optional callable (t, x) -> body torque (N m) on
    the platform (for later stages: slews, control).  Modal damping from ``model.zeta``.
    ``fast=False`` evaluates the coefficients from their definitions at every call (the
    reference the benchmark compares the fitted harmonics with).
    ``backend="fast"``: the same equations compiled (:func:`flexsc.spacecraft.fast.rhs_core`,
    fitted harmonics, closed-form 3x3 Schur complement; equal to this code to rounding);
    ``gamma`` and ``torque`` stay Python callables.
    """
    _check_backend(backend)
    if not callable(gamma):
        gamma = _profile(float(gamma), float(rate or 0.0))
    if order not in (0, 1):
        raise ValueError("order must be 0 (zero-order model) or 1 (first-order model)")
    if backend == "fast":
        return _fast_rhs(model, gamma, order, torque)
    N = model.N
    G, K_W, f_c, g10, Lam2 = model.G, model.K_W, model.f_c, model.g10, model.Lam2
    assert model.zeta is not None       # SpacecraftModel.__post_init__ replaces the default None by zeros
    Cd = 2 * model.zeta * model.omega
    fo = 1.0 if order == 1 else 0.0

    def f(t, x):
        w = x[4:7]
        eta = x[7:7 + N]
        deta = x[7 + N:]
        g, gd, gdd = gamma(t)
        if fast:
            J, D, B, h, J_g, D_g, B_g, h_g = model.fast_coefficients(g)
        else:
            c = model.coefficients(g)
            J, D, B, h, J_g, D_g, B_g, h_g = (c[k] for k in ("J", "D", "B", "h", "J_g", "D_g", "B_g", "h_g"))
        Beh = B @ eta + h
        H = J @ w + D @ deta + gd * Beh
        wxH = np.array([w[1] * H[2] - w[2] * H[1], w[2] * H[0] - w[0] * H[2], w[0] * H[1] - w[1] * H[0]])
        rw = -wxH - gd * (B @ deta) - gdd * Beh
        # elastic: eta'' + D^T w' = re
        re = (-gd * (G @ deta) - (Lam2 - (gd * gd) * K_W) @ eta + (gd * gd) * f_c
              + gd * (B.T @ w) - Cd * deta)
        if gdd != 0.0:
            re -= gdd * (0.5 * (G @ eta) + g10)
        if fo:
            rw -= gd * (J_g @ w + D_g @ deta) + (gd * gd) * (B_g @ eta + h_g)
            re -= gd * (D_g.T @ w)
        if torque is not None:
            rw = rw + torque(t, x)
        # [[J, D], [D^T, I]] [w'; eta''] = [rw; re]  (Schur complement on the 3x3 block)
        dw = np.linalg.solve(J - D @ D.T, rw - D @ re)
        out = np.empty_like(x)
        out[:4] = quat_rate(x, w)
        out[4:7] = dw
        out[7:7 + N] = deta
        out[7 + N:] = re - D.T @ dw
        return out

    return f

def _fast_rhs(model: SpacecraftModel, gamma, order: int, torque):
    """rhs_factory(backend="fast"): Python callables gamma and torque, compiled equations."""
    from .fast import rhs_core, work_size
    arrs = model.fast_arrays()
    ws = np.empty(work_size(arrs[0], arrs[5]))
    fo = 1.0 if order == 1 else 0.0
    nx = 7 + 2 * model.N
    spare = np.zeros(3)

    def f(t, x):
        x = np.ascontiguousarray(x, dtype=float)
        if x.shape != (nx,):
            raise ValueError(f"state of shape {x.shape}; expected ({nx},)")
        g, gd, gdd = gamma(t)
        tau = np.zeros(3) if torque is None else np.array(torque(t, x), dtype=float).reshape(3)
        out = np.empty(nx)
        rhs_core(x, float(g), float(gd), float(gdd), fo, tau, 0, spare, *arrs, out, ws)
        return out

    return f

def integrate_compiled(model: SpacecraftModel, *, order: int, gamma0: float, rate: float, x0, edges, t_out,
                       rtol: float, atol: float, torque: str = "none", table=None, interval: float = 1.0,
                       torque_end: float = np.inf) -> tuple[np.ndarray, np.ndarray, int]:
    """Compiled DOP853 (flexsc.spacecraft.fast) of the model at constant wing rate
    (gamma = gamma0 + rate t), restarted at every ``edges`` value (as solve_ivp interval by
    interval), samples at the sorted times ``t_out``.  Platform torque: ``"none"``;
    ``"chebyshev"``: a table (n_intervals, n_cheb, 3) of :func:`flexsc.shaping.slew.chebyshev_table`
    on intervals of length ``interval``, zero from ``torque_end`` on; ``"prescribed"``: the
    inverse dynamics that gives the platform the acceleration table[k] (n_intervals, 3) on
    interval k (tau = (J - D D^T)(a_k - w'_0), Eq 2.132).  Returns (X (len(t_out), n), x at the
    last edge, nfev); raises RuntimeError when a step falls below 10 ulp (solve_ivp's failure)."""
    from . import fast
    modes = {"none": fast.NO_TORQUE, "chebyshev": fast.CHEBYSHEV, "prescribed": fast.PRESCRIBED}
    if torque not in modes:
        raise ValueError(f"torque {torque!r}; allowed: {sorted(modes)}")
    if order not in (0, 1):
        raise ValueError("order must be 0 (zero-order model) or 1 (first-order model)")
    if torque == "none":
        coef = np.zeros((1, 1, 3))
    elif torque == "chebyshev":
        coef = np.ascontiguousarray(table, dtype=float)
    else:
        coef = np.ascontiguousarray(np.asarray(table, dtype=float)[:, None, :])
    if coef.ndim != 3 or coef.shape[2] != 3:
        raise ValueError(f"torque table of shape {np.shape(table)}")
    x0 = np.ascontiguousarray(x0, dtype=float)
    edges = np.ascontiguousarray(edges, dtype=float)
    t_out = np.ascontiguousarray(t_out, dtype=float)
    if np.any(np.diff(t_out) < 0) or np.any(np.diff(edges) < 0):
        raise ValueError("t_out and edges must be sorted (forward integration only)")
    if rtol < 100 * np.finfo(float).eps:          # as scipy's validate_tol
        import warnings
        warnings.warn(f"`rtol` is too low, setting to {100 * np.finfo(float).eps}", stacklevel=2)
        rtol = 100 * np.finfo(float).eps
    if not atol >= 0:
        raise ValueError("`atol` must be positive.")
    X, xe, nfev, status = fast.integrate_segments(
        edges, t_out, x0, float(rtol),
        float(atol), 1.0 if order == 1 else 0.0, float(gamma0), float(rate), modes[torque], coef,
        float(interval), float(torque_end), *model.fast_arrays())
    if status != 0:
        raise RuntimeError("compiled DOP853 failed: required step size is less than spacing between numbers")
    return X, xe, int(nfev)

def kinetic_energy(model: SpacecraftModel, g: float, gd: float, w, eta, deta) -> float:
    """The model's kinetic energy (module docstring), including T0 = 1/2 g'^2 sum e_s^T J_h e_s."""
    c = model.coefficients(g, derivatives=False)
    w, eta, deta = (np.asarray(a, float) for a in (w, eta, deta))
    T0 = 0.5 * gd * gd * sum((p.P @ E_X) @ p.J_h @ (p.P @ E_X) for p in model.parts)
    return float(0.5 * w @ c["J"] @ w + w @ (c["D"] @ deta + gd * (c["B"] @ eta + c["h"]))
                 + 0.5 * deta @ deta - 0.5 * gd * eta @ model.G @ deta + 0.5 * gd * gd * eta @ model.K_W @ eta
                 + gd * gd * model.f_c @ eta + gd * model.g10 @ deta + T0)

def angular_momentum_body(model: SpacecraftModel, x: np.ndarray, g: float, gd: float) -> np.ndarray:
    """H = dT/dw = J w + D eta' + gamma'(B eta + h) about o in body axes (consistent with T)."""
    N = model.N
    c = model.coefficients(g, derivatives=False)
    w, eta, deta = x[4:7], x[7:7 + N], x[7 + N:]
    return c["J"] @ w + c["D"] @ deta + gd * (c["B"] @ eta + c["h"])

def momentum_inertial(model: SpacecraftModel, t: np.ndarray, X: np.ndarray, gamma) -> np.ndarray:
    """Inertial angular momentum R(q) H along a trajectory X (nt, 4+3+2N)."""
    out = np.empty((len(t), 3))
    for k, (tk, x) in enumerate(zip(t, X)):
        g, gd, _ = gamma(tk)
        q = x[:4] / np.linalg.norm(x[:4])
        out[k] = quat_to_dcm(q) @ angular_momentum_body(model, x, g, gd)
    return out

def static_tip_initial(model: SpacecraftModel, deflection: float, direction: int = 2,
                       pattern: str = "antisymmetric") -> np.ndarray:
    """Initial modal coordinates of a quasi-static tip deflection: the static shape under a
    tip force along wing axis ``direction`` (eta = Lambda^-2 tip^T F), scaled so that wing
    1's tip moves ``deflection`` (m).  For two wings: ``antisymmetric`` (the second wing
    deflected -deflection in its own frame, the shape that couples with the attitude),
    ``symmetric`` or ``single``."""
    eta = np.zeros(model.N)
    signs = {"antisymmetric": [1.0, -1.0], "symmetric": [1.0, 1.0], "single": [1.0, 0.0]}[pattern]
    for k, (p, sl) in enumerate(zip(model.parts, model._slices)):
        sgn = signs[k] if k < 2 else 0.0
        eta[sl] = sgn * p.tip[direction] / model.omega[sl] ** 2
    d1 = model.tip_displacement(eta, 0)[direction]
    if abs(d1) < 1e-300:
        raise ValueError("the tip point has no displacement along the chosen direction in these modes")
    return eta * (deflection / d1)

@dataclass
class SimResult:
    t: np.ndarray
    X: np.ndarray
    gamma: np.ndarray
    H_inertial: np.ndarray
    euler: np.ndarray
    tip: np.ndarray
    nfev: int
    seconds: float

def simulate(model: SpacecraftModel, *, rate: float, duration: float, order: int, eta0: np.ndarray,
             q0=(1.0, 0.0, 0.0, 0.0), w0=(0.0, 0.0, 0.0), gamma0: float = 0.0, output_step: float = 0.02,
             method: str = "DOP853", rtol: float = 1e-10, atol: float = 1e-12, torque=None,
             fast: bool = True, backend: str = "reference") -> SimResult:
    """Integrate the nonlinear model (solve_ivp) at constant wing rate ``rate`` (rad/s).

    ``backend="fast"``: without ``torque`` and with ``method="DOP853"`` the compiled DOP853 of
    :func:`integrate_compiled` (scipy's algorithm, equal to it to rounding) and vectorised
    momentum, Euler angles and tip; otherwise solve_ivp with the compiled right-hand side."""
    import time
    from scipy.integrate import solve_ivp

    _check_backend(backend)
    gam = _profile(gamma0, rate)
    N = model.N
    x0 = np.concatenate([np.asarray(q0, float), np.asarray(w0, float), np.asarray(eta0, float), np.zeros(N)])
    t_eval = np.arange(0.0, duration + 0.5 * output_step, output_step)
    t_eval = t_eval[t_eval <= duration]
    if backend == "fast" and torque is None and method == "DOP853":
        t0 = time.perf_counter()
        X, _, nfev = integrate_compiled(model, order=order, gamma0=gamma0, rate=rate, x0=x0,
                                        edges=[0.0, duration], t_out=t_eval, rtol=rtol, atol=atol)
        sec = time.perf_counter() - t0
        return _sim_result(model, t_eval, X, gamma0 + rate * t_eval, rate, nfev, sec)
    f = rhs_factory(model, gam, order=order, torque=torque, fast=fast, backend=backend)
    t0 = time.perf_counter()
    sol = solve_ivp(f, (0.0, duration), x0, method=method, t_eval=t_eval, rtol=rtol, atol=atol)
    sec = time.perf_counter() - t0
    if not sol.success:
        raise RuntimeError(f"integration failed: {sol.message}")
    X = sol.y.T
    if backend == "fast":
        return _sim_result(model, sol.t, X, gamma0 + rate * sol.t, rate, int(sol.nfev), sec)
    Hn = momentum_inertial(model, sol.t, X, gam)
    qn = X[:, :4] / np.linalg.norm(X[:, :4], axis=1, keepdims=True)
    eul = dcm_to_euler321(quat_to_dcm(qn))
    tip = model.tip_displacement(X[:, 7:7 + N], 0)
    return SimResult(t=sol.t, X=X, gamma=gamma0 + rate * sol.t, H_inertial=Hn, euler=eul, tip=tip,
                     nfev=int(sol.nfev), seconds=sec)

def momentum_inertial_vectorised(model: SpacecraftModel, X: np.ndarray, g: np.ndarray, gd) -> np.ndarray:
    """:func:`momentum_inertial` for arrays of states X (nt, 7 + 2N), angles g and rates gd
    (coefficients from the fitted harmonics; equal to it to rounding)."""
    N = model.N
    c = model.harmonic_coefficients(g)
    w, eta, deta = X[:, 4:7], X[:, 7:7 + N], X[:, 7 + N:]
    gd = np.broadcast_to(np.asarray(gd, float), g.shape)[:, None]
    H = (np.einsum("tij,tj->ti", c["J"], w) + np.einsum("tij,tj->ti", c["D"], deta)
         + gd * (np.einsum("tij,tj->ti", c["B"], eta) + c["h"]))
    q = X[:, :4] / np.linalg.norm(X[:, :4], axis=1, keepdims=True)
    return np.einsum("tij,tj->ti", quat_to_dcm(q), H)

def _sim_result(model, t, X, g, gd, nfev, sec) -> SimResult:
    N = model.N
    Hn = momentum_inertial_vectorised(model, X, g, gd)
    qn = X[:, :4] / np.linalg.norm(X[:, :4], axis=1, keepdims=True)
    eul = dcm_to_euler321(quat_to_dcm(qn))
    tip = model.tip_displacement(X[:, 7:7 + N], 0)
    return SimResult(t=t, X=X, gamma=g, H_inertial=Hn, euler=eul, tip=tip, nfev=int(nfev), seconds=sec)
