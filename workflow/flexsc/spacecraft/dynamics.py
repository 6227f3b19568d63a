"""Equations of motion of the spacecraft with rotating wings (Eq 2.131-2.134): the right-hand
side of the first- and zero-order models, energy, angular momentum and simulation."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from .kinematics import E_X, dcm_to_euler321, quat_to_dcm
from .model import SpacecraftModel


# ------------------------------------------------------------------ nonlinear dynamics
def _profile(gamma0: float, rate: float):
    def gam(t):
        return gamma0 + rate * t, rate, 0.0
    return gam

def rhs_factory(model: SpacecraftModel, gamma: Callable[[float], tuple] | float, order: int = 1,
                torque: Callable[[float, np.ndarray], np.ndarray] | None = None,
                rate: float | None = None, fast: bool = True):
    """Right-hand side of the nonlinear time-varying model (one code, ``order`` = 1: first-order
    model Eq 2.132; 0: zero-order model Eq 2.134).  State x = [q (4), w (3), eta (N), eta' (N)].

    ``gamma``: callable t -> (gamma, gamma', gamma'') of the prescribed wing angle, or a start
    angle with ``rate`` (rad/s).  ``torque``: optional callable (t, x) -> body torque (N m) on
    the platform (for later stages: slews, control).  Modal damping from ``model.zeta``.
    ``fast=False`` evaluates the coefficients from their definitions at every call (the
    reference the benchmark compares the fitted harmonics with).
    """
    if not callable(gamma):
        gamma = _profile(float(gamma), float(rate or 0.0))
    N = model.N
    G, K_W, f_c, g10, Lam2 = model.G, model.K_W, model.f_c, model.g10, model.Lam2
    Cd = 2 * model.zeta * model.omega
    fo = 1.0 if order == 1 else 0.0
    if order not in (0, 1):
        raise ValueError("order must be 0 (zero-order model) or 1 (first-order model)")

    def f(t, x):
        q0, q1, q2, q3 = x[0], x[1], x[2], x[3]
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
        out[0] = 0.5 * (-q1 * w[0] - q2 * w[1] - q3 * w[2])
        out[1] = 0.5 * (q0 * w[0] + q2 * w[2] - q3 * w[1])
        out[2] = 0.5 * (q0 * w[1] + q3 * w[0] - q1 * w[2])
        out[3] = 0.5 * (q0 * w[2] + q1 * w[1] - q2 * w[0])
        out[4:7] = dw
        out[7:7 + N] = deta
        out[7 + N:] = re - D.T @ dw
        return out

    return f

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
             fast: bool = True) -> SimResult:
    """Integrate the nonlinear model (solve_ivp) at constant wing rate ``rate`` (rad/s)."""
    import time
    from scipy.integrate import solve_ivp

    gam = _profile(gamma0, rate)
    f = rhs_factory(model, gam, order=order, torque=torque, fast=fast)
    N = model.N
    x0 = np.concatenate([np.asarray(q0, float), np.asarray(w0, float), np.asarray(eta0, float), np.zeros(N)])
    t_eval = np.arange(0.0, duration + 0.5 * output_step, output_step)
    t_eval = t_eval[t_eval <= duration]
    t0 = time.perf_counter()
    sol = solve_ivp(f, (0.0, duration), x0, method=method, t_eval=t_eval, rtol=rtol, atol=atol)
    sec = time.perf_counter() - t0
    if not sol.success:
        raise RuntimeError(f"integration failed: {sol.message}")
    X = sol.y.T
    Hn = momentum_inertial(model, sol.t, X, gam)
    qn = X[:, :4] / np.linalg.norm(X[:, :4], axis=1, keepdims=True)
    eul = dcm_to_euler321(quat_to_dcm(qn))
    tip = model.tip_displacement(X[:, 7:7 + N], 0)
    return SimResult(t=sol.t, X=X, gamma=gamma0 + rate * sol.t, H_inertial=Hn, euler=eul, tip=tip,
                     nfev=int(sol.nfev), seconds=sec)
