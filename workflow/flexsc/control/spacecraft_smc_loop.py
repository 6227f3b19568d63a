"""Compiled three-axis sliding-mode loop of the spacecraft with rotating wings (book 6.3.2.2,
backend ``fast`` of :func:`flexsc.control.attitude_smc.simulate_spacecraft`): the plant of
:func:`flexsc.spacecraft.fast.rhs_core` (Eq 2.132 / 2.134, quaternion attitude, wings at a
constant rate), the law 6.53 with the "difference" error (:func:`smc_torque_3axis`, the
operations of ``attitude_smc._terms`` and ``smc_torque``) and, optionally, the adapted gains as
states, integrated by the compiled DOP853 of :mod:`flexsc.core.ode` (scipy's steps).  A run
agrees with the reference (solve_ivp on the same compiled plant, the law in Python) to the
integration tolerance; ``tests/benchmarks/bench_hub_plate_loop.py`` times both.
"""
from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from ..core.ode import dop853_segments, register_rhs, run_dop853_kernel
from ..spacecraft.fast import rhs_core, work_size

__all__ = ["SmcSpacecraftParams", "smc_torque_3axis", "smc_spacecraft_params", "integrate_smc_spacecraft",
           "smc_spacecraft_signals"]

SmcSpacecraftParams = namedtuple("SmcSpacecraftParams", "fo g0 rate F Gm KW fc g10 lam2 cd ws nx Jn lam k phi "
                                                        "lim sd adapt law tau spare kk")
SmcSpacecraftParams.__doc__ = """Numbers of one loop, SI units: the plant's arrays (``model.fast_arrays()``,
first-order flag fo, wing angle g0 + rate t) and scratch ws; nx = 7 + 2N plant states; J_nom
(3, 3) kg m^2, lam 1/s, k (3,) N m, phi rad/s, lim N m (inf: none), sigma_d (3,); adapt = [on
0/1, gamma_k, k_max]; scratch: law (4, 3) = [tau, s, tau_bar, a], tau, spare and kk (the gains
in use) (3,)."""


@njit(cache=True)
def _mv(sg, s2, v, sign, out):
    """[(1 - s2) I + sign 2 [sg x] + 2 sg sg^T] v (attitude_smc._Mv)."""
    c0 = sg[1] * v[2] - sg[2] * v[1]
    c1 = sg[2] * v[0] - sg[0] * v[2]
    c2 = sg[0] * v[1] - sg[1] * v[0]
    d = 2.0 * (sg[0] * v[0] + sg[1] * v[1] + sg[2] * v[2])
    out[0] = (1.0 - s2) * v[0] + sign * 2.0 * c0 + d * sg[0]
    out[1] = (1.0 - s2) * v[1] + sign * 2.0 * c1 + d * sg[1]
    out[2] = (1.0 - s2) * v[2] + sign * 2.0 * c2 + d * sg[2]


@njit(cache=True)
def smc_torque_3axis(sig, w, Jn, lam, k, phi, sd, lim, out):
    """Eq 6.53 on three axes with sigma_e = sigma - sigma_d and G at sigma (the law of
    ``attitude_smc.smc_torque``, same operations): fills out (4, 3) with tau (clipped to +-lim),
    s, tau_bar and the nominal acceleration a."""
    se = np.empty(3)
    for i in range(3):
        se[i] = sig[i] - sd[i]
    sg = sig
    s2 = sg[0] * sg[0] + sg[1] * sg[1] + sg[2] * sg[2]
    c = 4.0 / (1.0 + s2) ** 2
    m = np.empty(3)
    _mv(sg, s2, w, 1.0, m)
    sg_dot = np.empty(3)
    for i in range(3):
        sg_dot[i] = 0.25 * m[i]
    M_se = np.empty(3)
    _mv(sg, s2, se, -1.0, M_se)
    M_sed = np.empty(3)
    _mv(sg, s2, sg_dot, -1.0, M_sed)
    a_dot = 2.0 * (sg[0] * sg_dot[0] + sg[1] * sg_dot[1] + sg[2] * sg_dot[2])
    c_dot = -8.0 * a_dot / (1.0 + s2) ** 3
    cr0 = sg_dot[1] * se[2] - sg_dot[2] * se[1]
    cr1 = sg_dot[2] * se[0] - sg_dot[0] * se[2]
    cr2 = sg_dot[0] * se[1] - sg_dot[1] * se[0]
    p1 = sg[0] * se[0] + sg[1] * se[1] + sg[2] * se[2]
    p2 = sg_dot[0] * se[0] + sg_dot[1] * se[1] + sg_dot[2] * se[2]
    cr = (cr0, cr1, cr2)
    for i in range(3):
        Md = -a_dot * se[i] - 2.0 * cr[i] + 2.0 * (sg_dot[i] * p1 + sg[i] * p2)
        Gid = c_dot * M_se[i] + c * Md
        out[1, i] = w[i] + lam * (c * M_se[i])
        out[3, i] = -lam * (Gid + c * M_sed[i])
    Jw0 = Jn[0, 0] * w[0] + Jn[0, 1] * w[1] + Jn[0, 2] * w[2]
    Jw1 = Jn[1, 0] * w[0] + Jn[1, 1] * w[1] + Jn[1, 2] * w[2]
    Jw2 = Jn[2, 0] * w[0] + Jn[2, 1] * w[1] + Jn[2, 2] * w[2]
    gyro = (w[1] * Jw2 - w[2] * Jw1, w[2] * Jw0 - w[0] * Jw2, w[0] * Jw1 - w[1] * Jw0)
    for i in range(3):
        tb = -k[i] * min(1.0, max(-1.0, out[1, i] / phi))
        ja = Jn[i, 0] * out[3, 0] + Jn[i, 1] * out[3, 1] + Jn[i, 2] * out[3, 2]
        out[2, i] = tb
        out[0, i] = min(lim, max(-lim, gyro[i] + ja + tb))


@njit(cache=True)
def _law(x, P):
    """The law at the state x into P.law (the gains adapted if P.adapt[0])."""
    nq = math.sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3])
    q0 = x[0] / nq
    sgn = -1.0 if q0 < 0.0 else 1.0                  # short set, |sigma| <= 1 (shadow switch)
    q0 = sgn * q0
    sig = np.empty(3)
    for i in range(3):
        sig[i] = (sgn * (x[1 + i] / nq)) / (1.0 + q0)
    adapted = P.adapt[0] != 0.0
    for i in range(3):
        P.kk[i] = x[P.nx + i] if adapted else P.k[i]
    smc_torque_3axis(sig, x[4:7], P.Jn, P.lam, P.kk, P.phi, P.sd, P.lim, P.law)


@njit(cache=True)
def smc_spacecraft_rhs(t, x, out, P):
    """x' of the loop into ``out``: the plant (rhs_core, torque = the law's) and the gains."""
    _law(x, P)
    for i in range(3):
        P.tau[i] = P.law[0, i]
    # mode an int64, not the literal 0: the rhs_core compiled for every other caller
    rhs_core(x, P.g0 + P.rate * t, P.rate, 0.0, P.fo, P.tau, np.int64(0), P.spare, P.F, P.Gm, P.KW, P.fc, P.g10,
             P.lam2, P.cd, out, P.ws)
    if P.adapt[0] != 0.0:
        for i in range(3):
            a = abs(P.law[1, i])
            rate = P.adapt[1] * a if a > P.phi else 0.0
            out[P.nx + i] = 0.0 if x[P.nx + i] >= P.adapt[2] else rate


register_rhs(SmcSpacecraftParams, smc_spacecraft_rhs)


def smc_spacecraft_params(model, gains, *, J_nom, sigma_d, gamma0: float, wing_rate: float, order: int) -> SmcSpacecraftParams:
    """The numbers of the loop of ``model`` (a SpacecraftModel) under ``gains`` (SmcGains, error
    "difference")."""
    if gains.error != "difference":
        raise ValueError(f"error {gains.error!r}: the compiled spacecraft loop runs the 'difference' error "
                         "(backend reference runs both)")
    arrs = model.fast_arrays()
    nx = 7 + 2 * model.N
    k = np.broadcast_to(np.asarray(gains.k, float), (3,)).copy()
    return SmcSpacecraftParams(
        fo=1.0 if order == 1 else 0.0, g0=float(gamma0), rate=float(wing_rate), F=arrs[0], Gm=arrs[1], KW=arrs[2],
        fc=arrs[3], g10=arrs[4], lam2=arrs[5], cd=arrs[6], ws=np.empty(work_size(arrs[0], arrs[5])), nx=nx,
        Jn=np.ascontiguousarray(J_nom, float), lam=float(gains.lam), k=k, phi=float(gains.phi),
        lim=np.inf if gains.torque_limit is None else float(gains.torque_limit),
        sd=np.ascontiguousarray(sigma_d, float).reshape(3),
        adapt=np.array([1.0, gains.gamma_k, gains.k_max]) if gains.adaptive else np.zeros(3),
        law=np.zeros((4, 3)), tau=np.zeros(3), spare=np.zeros(3), kk=np.zeros(3))


@njit(cache=True)
def _integrate(P, x0, t_eval, edges, rtol, atol, max_step):
    # this module's own cached kernel: numba checks a cache against the kernel's file, so an edit
    # of the right-hand side above recompiles it
    X, _, nfev, status = dop853_segments(P, edges, t_eval, x0, rtol, atol, max_step)
    return X, nfev, status


def integrate_smc_spacecraft(P: SmcSpacecraftParams, x0, t_eval, *, duration: float, rtol: float, atol: float,
                             max_step: float):
    """States at ``t_eval`` (sorted in [0, duration]) and the evaluation count: solve_ivp(method=
    "DOP853", (0, duration)) step for step; raises RuntimeError where solve_ivp would fail."""
    x0 = np.ascontiguousarray(x0, float)
    want = P.nx + (3 if P.adapt[0] else 0)
    if x0.shape != (want,):
        raise ValueError(f"initial state of shape {x0.shape}; the loop has {want} states")
    return run_dop853_kernel(_integrate, __file__, P, x0, t_eval, [0.0, float(duration)], rtol, atol, max_step,
                             "spacecraft SMC loop")


@njit(cache=True)
def _signals(ts, X, P):
    nt = ts.shape[0]
    L = np.empty((nt, 4, 3))
    dw = np.empty((nt, 3))
    out = np.empty(X.shape[1])
    for i in range(nt):
        smc_spacecraft_rhs(ts[i], X[i], out, P)
        L[i] = P.law
        for j in range(3):
            dw[i, j] = out[4 + j]
    return L, dw


def smc_spacecraft_signals(P: SmcSpacecraftParams, ts, X) -> dict:
    """The law's tau, s, tau_bar, a (nt, 3) and the body acceleration w' (nt, 3) at the samples."""
    L, dw = _signals(np.ascontiguousarray(ts, float), np.ascontiguousarray(X, float), P)
    return {"tau": L[:, 0], "s": L[:, 1], "tau_bar": L[:, 2], "a": L[:, 3], "dw": dw}
