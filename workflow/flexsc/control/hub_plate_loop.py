"""Compiled closed loops of the single-axis hub-plate (backend ``fast`` of the 6.2 H-infinity,
6.3.2.1 sliding-mode and 6.4 coupling runs): one right-hand side with switches, integrated by the
compiled DOP853 of :mod:`flexsc.core.ode` (scipy's steps), so a run agrees with the reference
``solve_ivp`` run to the integration tolerance (``tests/benchmarks/bench_hub_plate_loop.py``
measures both in the same run).

Plant (hybrid coordinates, error theta -> theta_target, Eq 6.58 / 6.63 and the HubPlate of 6.2):

    M [theta''; eta''] + C [theta'; eta'] + K [theta; eta] = [tau + tau_d(t); B_a V]
    eps'' + 2 zeta_c Omega_c eps' + Omega_c^2 eps = Omega_c^2 B_s^T eta        (PPF, Eq 6.59)
    V = sat(G Omega_c^2 eps)                                                   (Eq 6.60)

with the state x = [theta, eta, eps, theta', eta', eps', x_law]: the mechanical coordinates and
the compensators' (none without PPF), then the law's states.  The law (``law``):

- ``SMC``: Eq 6.53 on one axis, sigma = tan(theta/4) (:func:`smc_torque_1axis`, the operations of
  :func:`flexsc.control.attitude_smc.smc_torque`), optionally with the adapted gain k_hat as its
  state (k_hat' = gamma_k |s| outside the layer, 0 at k_max);
- ``LINEAR``: a linear dynamic law on y = [theta; theta'] (x_K' = A_K x_K + B_K y, tau = C_K x_K
  + D_K y; the H-infinity controller).

tau is clipped to +-``torque_limit`` (inf: none); tau_d is a torque pulse on [start, stop).
"""
from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from ..core.ode import dop853_segments, register_rhs, run_dop853_kernel

__all__ = ["SMC", "LINEAR", "LoopParams", "smc_torque_1axis", "loop_params", "integrate_loop", "loop_signals"]

SMC, LINEAR = 0, 1

LoopParams = namedtuple("LoopParams", "N m nc Mi Cm Km Ba wc zc Gw Bs v_lo v_hi law smc adapt Ak Bk Ck Dk "
                                      "torque_limit pulse V r")
LoopParams.__doc__ = """Numbers of one loop (module docstring), SI units: N = m + nc second-order
coordinates, m = 1 + n mechanical; Mi, Cm, Km (m, m) the inverse mass, damping and stiffness
matrices; Ba (n, n_ch); wc (nc,) rad/s, zc, Gw = G Omega_c^2 (n_ch, nc) V, Bs (n,); v_lo, v_hi V;
law; smc = [lam 1/s, k N m, phi rad/s, J_nom kg m^2, sigma_d, composition 0/1, law's torque limit
N m]; adapt = [on 0/1, gamma_k, k_max N m]; Ak, Bk, Ck, Dk the linear law; torque_limit N m;
pulse = [start s, stop s, torque N m]; V (n_ch,), r (m,) scratch."""


@njit(cache=True)
def smc_torque_1axis(sig, w, J, lam, k, phi, sd, composition, torque_limit):
    """Eq 6.53 on one axis (the x component of the 3-axis law with sigma = [sig, 0, 0]), the
    operations of ``attitude_smc._torque_1axis``: returns (tau, s, tau_bar, a), a the nominal
    acceleration of the law.  ``composition``: sigma_e = (sig - sd)/(1 + sig sd), G at sigma_e;
    otherwise sigma_e = sig - sd, G at sig."""
    if composition:
        se = (sig - sd) / (1.0 + sig * sd)
        sg = se
    else:
        se = sig - sd
        sg = sig
    q = 1.0 + sg * sg
    sg_dot = 0.25 * q * w
    s = w + lam * 4.0 * se / q
    a = -lam * (-8.0 * sg * sg_dot / (q * q) * se + w)
    tau_bar = -k * min(1.0, max(-1.0, s / phi))
    tau = J * a + tau_bar
    tau = min(torque_limit, max(-torque_limit, tau))
    return tau, s, tau_bar, a


@njit(cache=True)
def _law(x, P):
    """(tau, s, tau_bar, a) of the law at the state x, tau clipped to the torque limit; fills P.V
    with the saturated patch voltages."""
    N = P.N
    m = P.m
    th = x[0]
    om = x[N]
    if P.law == SMC:
        g = P.smc
        k = x[2 * N] if P.adapt[0] != 0.0 else g[1]
        tau, s, tb, a = smc_torque_1axis(math.tan(th / 4.0), om, g[3], g[0], k, g[2], g[4], g[5] != 0.0, g[6])
    else:
        tau = P.Dk[0, 0] * th + P.Dk[0, 1] * om
        for j in range(P.Ak.shape[0]):
            tau += P.Ck[0, j] * x[2 * N + j]
        s = math.nan
        tb = math.nan
        a = math.nan
    lim = P.torque_limit
    tau = min(lim, max(-lim, tau))
    for ch in range(P.V.shape[0]):
        v = 0.0
        for j in range(P.nc):
            v += P.Gw[ch, j] * x[m + j]
        P.V[ch] = min(P.v_hi, max(P.v_lo, v))
    return tau, s, tb, a


@njit(cache=True)
def _pulse(t, P):
    return P.pulse[2] if P.pulse[0] <= t < P.pulse[1] else 0.0


@njit(cache=True)
def _accelerations(t, x, tau, P, out):
    """[theta''; eta''] into out[0:m] for the law's torque tau and the voltages P.V."""
    N = P.N
    m = P.m
    r = P.r
    for i in range(m):
        cq = 0.0
        kq = 0.0
        for j in range(m):
            cq += P.Cm[i, j] * x[N + j]
            kq += P.Km[i, j] * x[j]
        r[i] = -cq - kq
    r[0] += tau + _pulse(t, P)
    for i in range(m - 1):
        for ch in range(P.V.shape[0]):
            r[1 + i] += P.Ba[i, ch] * P.V[ch]
    for i in range(m):
        acc = 0.0
        for j in range(m):
            acc += P.Mi[i, j] * r[j]
        out[i] = acc


@njit(cache=True)
def loop_rhs(t, x, out, P):
    """x' of the loop (module docstring) into ``out``."""
    N = P.N
    m = P.m
    tau, s, _, _ = _law(x, P)
    for i in range(N):
        out[i] = x[N + i]
    acc = out[N:N + m]
    _accelerations(t, x, tau, P, acc)
    for j in range(P.nc):
        y = 0.0
        for i in range(m - 1):
            y += P.Bs[i] * x[1 + i]
        w = P.wc[j]
        out[N + m + j] = -2 * P.zc * w * x[N + m + j] - w * w * (x[m + j] - y)
    o = 2 * N
    if P.law == SMC:
        if P.adapt[0] != 0.0:
            a = abs(s)
            rate = P.adapt[1] * a if a > P.smc[2] else 0.0
            out[o] = 0.0 if x[o] >= P.adapt[2] else rate
    else:
        th = x[0]
        om = x[N]
        for i in range(P.Ak.shape[0]):
            v = P.Bk[i, 0] * th + P.Bk[i, 1] * om
            for j in range(P.Ak.shape[0]):
                v += P.Ak[i, j] * x[o + j]
            out[o + i] = v


register_rhs(LoopParams, loop_rhs)


def loop_params(M, C, K, *, law: int, B_a=None, ppf=None, v_limits=(-500.0, 1500.0), smc=None, adapt=None,
                controller=None, torque_limit=None, pulse=None) -> LoopParams:
    """The numbers of a loop: M, C, K (m, m) of the mechanical part; ``B_a`` (n, n_ch) and ``ppf``
    (a :class:`flexsc.control.coupling_ppf.PPF`) for the compensators; ``smc`` = (lam, k, phi,
    J_nom, sigma_d, composition, law's torque limit or None) and ``adapt`` = (gamma_k, k_max) or
    None for law SMC; ``controller`` (A, B, C, D) for law LINEAR; ``pulse`` = (start, stop,
    torque) or None."""
    M = np.asarray(M, float)
    m = M.shape[0]
    n = m - 1
    nc = 0 if ppf is None else int(ppf.n_c)
    f = np.ascontiguousarray
    if ppf is None:
        Ba, wc, zc, Gw, Bs = np.zeros((n, 0)), np.zeros(0), 0.0, np.zeros((0, 0)), np.zeros(n)
    else:
        Ba, wc, zc = f(np.asarray(B_a, float)), f(ppf.omega_c, float), float(ppf.zeta_c)
        Gw, Bs = f(ppf.G * ppf.omega_c**2, float), f(ppf.B_s, float)
    if law == SMC:
        lam, k, phi, J_nom, sd, comp, lim = smc
        smc_arr = np.array([lam, k, phi, J_nom, sd, 1.0 if comp else 0.0, np.inf if lim is None else lim], float)
        adapt_arr = np.zeros(3) if adapt is None else np.array([1.0, adapt[0], adapt[1]], float)
        Ak, Bk, Ck, Dk = np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((1, 0)), np.zeros((1, 2))
    elif law == LINEAR:
        smc_arr, adapt_arr = np.zeros(7), np.zeros(3)
        Ak, Bk, Ck, Dk = (f(np.asarray(a, float)) for a in controller)
        if Bk.shape[1] != 2 or Ck.shape[0] != 1 or Dk.shape != (1, 2):
            raise ValueError("the linear law measures [theta; theta'] and commands one torque (B_K (nk, 2), "
                             f"C_K (1, nk), D_K (1, 2)); got {Bk.shape}, {Ck.shape}, {Dk.shape}")
    else:
        raise ValueError(f"law {law}: SMC ({SMC}) or LINEAR ({LINEAR})")
    return LoopParams(N=m + nc, m=m, nc=nc, Mi=f(np.linalg.inv(M)), Cm=f(np.asarray(C, float)),
                      Km=f(np.asarray(K, float)), Ba=Ba, wc=wc, zc=zc, Gw=Gw, Bs=Bs,
                      v_lo=float(v_limits[0]), v_hi=float(v_limits[1]), law=int(law), smc=smc_arr,
                      adapt=adapt_arr, Ak=Ak, Bk=Bk, Ck=Ck, Dk=Dk,
                      torque_limit=np.inf if torque_limit is None else float(torque_limit),
                      pulse=np.array([0.0, 0.0, 0.0] if pulse is None else pulse, float),
                      V=np.zeros(Ba.shape[1]), r=np.zeros(m))


@njit(cache=True)
def _integrate(P, x0, t_eval, edges, rtol, atol, max_step):
    # this module's own cached kernel: numba checks a cache against the kernel's file, so an edit
    # of the right-hand side above recompiles it
    X, _, nfev, status = dop853_segments(P, edges, t_eval, x0, rtol, atol, max_step)
    return X, nfev, status


def integrate_loop(P: LoopParams, x0, t_eval, *, rtol: float, atol: float, max_step: float = np.inf,
                   t_span=None):
    """States (len(t_eval), len(x0)) of the loop at the sorted ``t_eval`` and the evaluation
    count: solve_ivp(method="DOP853", t_span, t_eval=t_eval) step for step (``t_span`` default
    (t_eval[0], t_eval[-1])), through the jumps of the torque pulse as solve_ivp (its error
    control shrinks the steps onto them); raises RuntimeError where solve_ivp would fail (a step
    below 10 ulp)."""
    x0 = np.ascontiguousarray(x0, float)
    t_eval = np.ascontiguousarray(t_eval, float)
    t0, t1 = (t_eval[0], t_eval[-1]) if t_span is None else (float(t_span[0]), float(t_span[1]))
    if not t0 <= t_eval[0] <= t_eval[-1] <= t1:
        raise ValueError(f"t_eval [{t_eval[0]}, {t_eval[-1]}] outside t_span [{t0}, {t1}]")
    want = 2 * P.N + (P.Ak.shape[0] if P.law == LINEAR else int(P.adapt[0]))
    if x0.shape != (want,):
        raise ValueError(f"initial state of shape {x0.shape}; the loop has {want} states")
    return run_dop853_kernel(_integrate, __file__, P, x0, t_eval, [t0, t1], rtol, atol, max_step, "hub-plate loop")


@njit(cache=True)
def _signals(ts, X, P):
    nt = ts.shape[0]
    law = np.empty((nt, 4))
    V = np.empty((nt, P.V.shape[0]))
    acc = np.empty((nt, P.m))
    pulse = np.empty(nt)
    for i in range(nt):
        tau, s, tb, a = _law(X[i], P)
        law[i, 0] = tau
        law[i, 1] = s
        law[i, 2] = tb
        law[i, 3] = a
        V[i] = P.V
        _accelerations(ts[i], X[i], tau, P, acc[i])
        pulse[i] = _pulse(ts[i], P)
    return law, V, acc, pulse


def loop_signals(P: LoopParams, ts, X) -> dict:
    """The loop's signals at the samples (ts, X): tau (the law's torque after the limit), s,
    tau_bar, a (SMC; NaN for a linear law), V (nt, n_ch), acc = [theta''; eta''] (nt, m) and the
    pulse tau_d (nt,)."""
    law, V, acc, pulse = _signals(np.ascontiguousarray(ts, float), np.ascontiguousarray(X, float), P)
    return {"tau": law[:, 0], "s": law[:, 1], "tau_bar": law[:, 2], "a": law[:, 3], "V": V, "acc": acc,
            "pulse": pulse}
