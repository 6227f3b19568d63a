"""Compiled (numba) right-hand side and DOP853 integrator of the spacecraft with rotating wings.

The same equations as :func:`flexsc.spacecraft.dynamics.rhs_factory` (first-order model
Eq 2.132, zero-order model Eq 2.134, quaternion attitude), evaluated without any per-call
numpy dispatch:

- the coefficients J, D, B, h and their gamma-derivatives from the degree-2 harmonics fitted
  once by :meth:`SpacecraftModel._fit_harmonics` (``model.fast_arrays()``);
- the (3 + N) mass-matrix system [[J, D], [D^T, I]] [w'; eta''] = [r_w; r_e] solved by its
  3x3 Schur complement J - D D^T (closed-form inverse);
- the platform torque compiled too: none, the piecewise Chebyshev table of the slews
  (:func:`flexsc.shaping.slew.chebyshev_torque`, the same Clenshaw recurrence as numpy's
  ``chebval``), or the nominal inverse dynamics of ``flexible_torque_table`` (platform
  acceleration prescribed per interval, Eq 5.10 / 5.15).

The integrator is scipy's DOP853 rewritten step for step (:func:`flexsc.core.ode.dop853_segment`:
the same initial-step selection, error norm, step-size control and 7th-order dense output at
the requested times), so a run differs from ``solve_ivp(..., method="DOP853")`` only by
floating-point rounding (in practice far below the tolerance; the benchmark measures it).  A
step size below 10 ulp of t, or a NaN step size, raises (``status`` -1).

Import of this module compiles nothing; the first call compiles (cached on disk by numba).
"""
from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

from ..core.ode import dop853_segments, register_rhs

# torque modes
NO_TORQUE, CHEBYSHEV, PRESCRIBED = 0, 1, 2


@njit(cache=True)
def _chebval(x, c, k, out):
    """numpy.polynomial.chebyshev.chebval(x, c[k]) for c[k] of shape (nc, 3) (same recurrence)."""
    nc = c.shape[1]
    for j in range(3):
        if nc == 1:
            out[j] = c[k, 0, j]
        elif nc == 2:
            out[j] = c[k, 0, j] + c[k, 1, j] * x
        else:
            x2 = 2.0 * x
            c0 = c[k, nc - 2, j]
            c1 = c[k, nc - 1, j]
            for i in range(3, nc + 1):
                tmp = c0
                c0 = c[k, nc - i, j] - c1
                c1 = tmp + c1 * x2
            out[j] = c0 + c1 * x


def work_size(F, lam2) -> int:
    """Length of the scratch array of :func:`rhs_core`."""
    return 2 * F.shape[0] + lam2.shape[0] + 27


@njit(cache=True)
def rhs_core(x, g, gd, gdd, fo, tau, mode, tq_a, F, Gm, KW, fc, g10, lam2, cd, out, ws):
    """One evaluation of the right-hand side (module docstring) into ``out``; ``ws`` scratch
    of length :func:`work_size` (no allocation per call).

    ``tau`` (3,): torque added to the platform row (mode 0 and 1); with ``mode`` = 2 the
    torque is (J - D D^T)(tq_a - w'_0), w'_0 the platform acceleration at zero torque, and
    is returned in ``tau``."""
    N = lam2.shape[0]
    c1 = np.cos(g)
    s1 = np.sin(g)
    c2 = np.cos(2 * g)
    s2 = np.sin(2 * g)
    nf = F.shape[0]
    y = ws[0:nf]
    yg = ws[nf:2 * nf]
    re = ws[2 * nf:2 * nf + N]
    o = 2 * nf + N
    Beh = ws[o:o + 3]
    H = ws[o + 3:o + 6]
    rw = ws[o + 6:o + 9]
    rhs = ws[o + 9:o + 12]
    for i in range(nf):
        y[i] = F[i, 0] + F[i, 1] * c1 + F[i, 2] * s1 + F[i, 3] * c2 + F[i, 4] * s2
    oD = 9
    oB = 9 + 3 * N
    oh = 9 + 6 * N
    w0 = x[4]
    w1 = x[5]
    w2 = x[6]
    w = x[4:7]
    eta = x[7:7 + N]
    deta = x[7 + N:7 + 2 * N]
    for i in range(3):
        be = y[oh + i]
        bd = 0.0
        dd = 0.0
        for j in range(N):
            be += y[oB + i * N + j] * eta[j]
            bd += y[oB + i * N + j] * deta[j]
            dd += y[oD + i * N + j] * deta[j]
        Beh[i] = be
        H[i] = y[3 * i] * w0 + y[3 * i + 1] * w1 + y[3 * i + 2] * w2 + dd + gd * be
        rw[i] = -gd * bd - gdd * be
    rw[0] -= w1 * H[2] - w2 * H[1]
    rw[1] -= w2 * H[0] - w0 * H[2]
    rw[2] -= w0 * H[1] - w1 * H[0]
    gd2 = gd * gd
    for j in range(N):
        gde = 0.0
        kwe = 0.0
        ge = 0.0
        for k in range(N):
            gde += Gm[j, k] * deta[k]
            kwe += KW[j, k] * eta[k]
            ge += Gm[j, k] * eta[k]
        btw = y[oB + j] * w0 + y[oB + N + j] * w1 + y[oB + 2 * N + j] * w2
        r = -gd * gde - (lam2[j] * eta[j] - gd2 * kwe) + gd2 * fc[j] + gd * btw - cd[j] * deta[j]
        if gdd != 0.0:
            r -= gdd * (0.5 * ge + g10[j])
        re[j] = r
    if fo != 0.0:
        for i in range(nf):
            yg[i] = -F[i, 1] * s1 + F[i, 2] * c1 - 2.0 * F[i, 3] * s2 + 2.0 * F[i, 4] * c2
        for i in range(3):
            a = yg[3 * i] * w0 + yg[3 * i + 1] * w1 + yg[3 * i + 2] * w2
            b = yg[oh + i]
            for j in range(N):
                a += yg[oD + i * N + j] * deta[j]
                b += yg[oB + i * N + j] * eta[j]
            rw[i] -= gd * a + gd2 * b
        for j in range(N):
            re[j] -= gd * (yg[oD + j] * w0 + yg[oD + N + j] * w1 + yg[oD + 2 * N + j] * w2)
    # Schur complement S = J - D D^T and the right side r_w - D r_e
    S = ws[o + 12:o + 21].reshape((3, 3))
    for i in range(3):
        a = 0.0
        for k in range(N):
            a += y[oD + i * N + k] * re[k]
        rhs[i] = rw[i] - a
        for l in range(3):
            s = 0.0
            for k in range(N):
                s += y[oD + i * N + k] * y[oD + l * N + k]
            S[i, l] = y[3 * i + l] - s
    # closed-form inverse of the 3x3 block
    i00 = S[1, 1] * S[2, 2] - S[1, 2] * S[2, 1]
    i01 = S[0, 2] * S[2, 1] - S[0, 1] * S[2, 2]
    i02 = S[0, 1] * S[1, 2] - S[0, 2] * S[1, 1]
    i10 = S[1, 2] * S[2, 0] - S[1, 0] * S[2, 2]
    i11 = S[0, 0] * S[2, 2] - S[0, 2] * S[2, 0]
    i12 = S[0, 2] * S[1, 0] - S[0, 0] * S[1, 2]
    i20 = S[1, 0] * S[2, 1] - S[1, 1] * S[2, 0]
    i21 = S[0, 1] * S[2, 0] - S[0, 0] * S[2, 1]
    i22 = S[0, 0] * S[1, 1] - S[0, 1] * S[1, 0]
    det = S[0, 0] * i00 + S[0, 1] * i10 + S[0, 2] * i20
    inv = 1.0 / det
    if mode == 2:
        d0 = (i00 * rhs[0] + i01 * rhs[1] + i02 * rhs[2]) * inv
        d1 = (i10 * rhs[0] + i11 * rhs[1] + i12 * rhs[2]) * inv
        d2 = (i20 * rhs[0] + i21 * rhs[1] + i22 * rhs[2]) * inv
        e0 = tq_a[0] - d0
        e1 = tq_a[1] - d1
        e2 = tq_a[2] - d2
        for i in range(3):
            tau[i] = S[i, 0] * e0 + S[i, 1] * e1 + S[i, 2] * e2
    for i in range(3):
        rhs[i] += tau[i]
    dw0 = (i00 * rhs[0] + i01 * rhs[1] + i02 * rhs[2]) * inv
    dw1 = (i10 * rhs[0] + i11 * rhs[1] + i12 * rhs[2]) * inv
    dw2 = (i20 * rhs[0] + i21 * rhs[1] + i22 * rhs[2]) * inv
    # q' = 1/2 q (x) [0, w]: flexsc.spacecraft.kinematics.quat_rate written out (numba cannot call it;
    # the same terms in the same order)
    q0 = x[0]
    q1 = x[1]
    q2 = x[2]
    q3 = x[3]
    out[0] = 0.5 * (-q1 * w[0] - q2 * w[1] - q3 * w[2])
    out[1] = 0.5 * (q0 * w[0] + q2 * w[2] - q3 * w[1])
    out[2] = 0.5 * (q0 * w[1] + q3 * w[0] - q1 * w[2])
    out[3] = 0.5 * (q0 * w[2] + q1 * w[1] - q2 * w[0])
    out[4] = dw0
    out[5] = dw1
    out[6] = dw2
    for j in range(N):
        out[7 + j] = deta[j]
        out[7 + N + j] = re[j] - (y[oD + j] * dw0 + y[oD + N + j] * dw1 + y[oD + 2 * N + j] * dw2)


@njit(cache=True)
def _f(t, x, out, fo, g0, rate, mode, coef, tdt, tend, F, Gm, KW, fc, g10, lam2, cd, ws):
    """Right-hand side at constant wing rate, torque from the compiled torque mode."""
    nw = ws.shape[0]
    tau = ws[nw - 6:nw - 3]
    a = ws[nw - 3:nw]
    for i in range(3):
        tau[i] = 0.0
        a[i] = 0.0
    m = 0
    if mode == 1:
        if t < tend:
            n = coef.shape[0]
            k = min(int(t // tdt), n - 1)
            _chebval(2 * (t - k * tdt) / tdt - 1, coef, k, tau)
    elif mode == 2:
        n = coef.shape[0]
        k = min(int(t // tdt), n - 1)
        for i in range(3):
            a[i] = coef[k, 0, i]
        m = 2
    rhs_core(x, g0 + rate * t, rate, 0.0, fo, tau, m, a, F, Gm, KW, fc, g10, lam2, cd, out, ws)


RhsParams = namedtuple("RhsParams", "fo g0 rate mode coef tdt tend F Gm KW fc g10 lam2 cd ws")


@njit(cache=True)
def _f_params(t, x, out, P):
    """``_f`` on its parameters ``P`` (:class:`RhsParams`, the integrator's view of the model)."""
    _f(t, x, out, P.fo, P.g0, P.rate, P.mode, P.coef, P.tdt, P.tend, P.F, P.Gm, P.KW, P.fc, P.g10, P.lam2,
       P.cd, P.ws)


register_rhs(RhsParams, _f_params)


@njit(cache=True)
def integrate_segments(edges, t_out, x0, rtol, atol, fo, g0, rate, mode, coef, tdt, tend,
                       F, Gm, KW, fc, g10, lam2, cd):
    """Interval by interval (the input may jump at each edge) as slew._integrate: restart the
    integrator at each edge, samples at t_out (sorted).  Returns (X, x_end, nfev, status)."""
    P = RhsParams(fo, g0, rate, mode, coef, tdt, tend, F, Gm, KW, fc, g10, lam2, cd,
                  np.empty(2 * F.shape[0] + lam2.shape[0] + 27))
    return dop853_segments(P, edges, t_out, x0, rtol, atol, np.inf)


@njit(cache=True)
def prescribed_torques(ts, X, coef, tdt, fo, g0, rate, F, Gm, KW, fc, g10, lam2, cd):
    """Torques (len(ts), 3) of the prescribed-acceleration mode (``_f`` with mode 2) at the
    states X[i] at times ts[i]: tau = (J - D D^T)(a_k - w'_0)."""
    n = X.shape[1]
    out = np.empty(n)
    ws = np.empty(2 * F.shape[0] + lam2.shape[0] + 27)
    T = np.empty((ts.shape[0], 3))
    for i in range(ts.shape[0]):
        t = ts[i]
        k = min(int(t // tdt), coef.shape[0] - 1)
        a = np.empty(3)
        for j in range(3):
            a[j] = coef[k, 0, j]
        tau = np.zeros(3)
        # mode an int64, not the literal 2: numba would compile rhs_core once more for a literal
        rhs_core(X[i], g0 + rate * t, rate, 0.0, fo, tau, np.int64(2), a, F, Gm, KW, fc, g10, lam2, cd, out, ws)
        for j in range(3):
            T[i, j] = tau[j]
    return T
