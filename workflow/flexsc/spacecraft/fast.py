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

The integrator is scipy's DOP853 (Hairer's 8(5,3) pair, scipy's coefficients, kept in
:mod:`flexsc.core.tableaus`) rewritten step for step: the same initial-step
selection, error norm, step-size control (safety 0.9, factors 0.2 ... 10) and 7th-order dense
output at the requested times, so a run differs from ``solve_ivp(..., method="DOP853")`` only
by floating-point rounding (in practice far below the tolerance; the benchmark measures it).
A step size below 10 ulp of t, or a NaN step size, raises (``status`` -1): solve_ivp fails
on the first and loops forever on the second.

Import of this module compiles nothing; the first call compiles (cached on disk by numba).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..core import tableaus as _tb
from ..core.ode import rms, step_factor

_NS = _tb.DOP853_N_STAGES                             # 12
_NSE = _tb.DOP853_N_STAGES_EXTENDED                   # 16
_A = np.ascontiguousarray(_tb.DOP853_A[:_NS, :_NS])
_B = np.ascontiguousarray(_tb.DOP853_B)
_C = np.ascontiguousarray(_tb.DOP853_C[:_NS])
_E3 = np.ascontiguousarray(_tb.DOP853_E3)
_E5 = np.ascontiguousarray(_tb.DOP853_E5)
_DD = np.ascontiguousarray(_tb.DOP853_D)
_AX = np.ascontiguousarray(_tb.DOP853_A[_NS + 1:])
_CX = np.ascontiguousarray(_tb.DOP853_C[_NS + 1:])

ERR_EXP = -1.0 / 8.0                                  # -1 / (error estimator order 7 + 1)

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


@njit(cache=True)
def _segment(t0, t1, y0, te, Yout, rtol, atol, fo, g0, rate, mode, coef, tdt, tend,
             F, Gm, KW, fc, g10, lam2, cd):
    """solve_ivp(method="DOP853", t_span=(t0, t1), t_eval=te) with ``te`` sorted in [t0, t1]:
    fills Yout (len(te), n); returns (nfev, status) with status 0 success, -1 step too small."""
    n = y0.shape[0]
    ws = np.empty(2 * F.shape[0] + lam2.shape[0] + 27)
    K = np.empty((_NSE, n))
    y = y0.copy()
    f = np.empty(n)
    _f(t0, y, f, fo, g0, rate, mode, coef, tdt, tend, F, Gm, KW, fc, g10, lam2, cd, ws)
    nfev = 1
    # select_initial_step (scipy.integrate._ivp.common)
    L = abs(t1 - t0)
    if L == 0.0:
        for i in range(te.shape[0]):
            Yout[i] = y
        return nfev, 0
    sc = atol + np.abs(y) * rtol
    d0 = rms(y / sc)
    d1 = rms(f / sc)
    if d0 < 1e-5 or d1 < 1e-5:
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    if L < h0:                                    # min(h0, L), Python's semantics
        h0 = L
    y1 = y + h0 * f
    f1 = np.empty(n)
    _f(t0 + h0, y1, f1, fo, g0, rate, mode, coef, tdt, tend, F, Gm, KW, fc, g10, lam2, cd, ws)
    nfev += 1
    d2 = rms((f1 - f) / sc) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = h0 * 1e-3 if h0 * 1e-3 > 1e-6 else 1e-6
    else:
        h1 = (0.01 / (d2 if d2 > d1 else d1)) ** (1.0 / 8.0)
    h_abs = 100 * h0
    if h1 < h_abs:
        h_abs = h1
    if L < h_abs:
        h_abs = L
    t = t0
    ie = 0
    ne = te.shape[0]
    ynew = np.empty(n)
    fnew = np.empty(n)
    ys = np.empty(n)
    Fd = np.empty((7, n))
    while True:
        if t == t1:
            break
        min_step = 10 * abs(np.nextafter(t, np.inf) - t)
        if h_abs < min_step:
            h_abs = min_step
        accepted = False
        rejected = False
        while not accepted:
            if not h_abs >= min_step:                 # too small, or NaN (scipy would loop forever)
                return nfev, -1
            t_new = t + h_abs
            if t_new - t1 > 0:
                t_new = t1
            h = t_new - t
            h_abs = abs(h)
            # rk_step
            for i in range(n):
                K[0, i] = f[i]
            for s in range(1, _NS):
                for i in range(n):
                    acc = 0.0
                    for r in range(s):
                        acc += K[r, i] * _A[s, r]
                    ys[i] = y[i] + acc * h
                _f(t + _C[s] * h, ys, K[s], fo, g0, rate, mode, coef, tdt, tend, F, Gm, KW, fc, g10, lam2, cd, ws)
            for i in range(n):
                acc = 0.0
                for r in range(_NS):
                    acc += K[r, i] * _B[r]
                ynew[i] = y[i] + h * acc
            _f(t + h, ynew, fnew, fo, g0, rate, mode, coef, tdt, tend, F, Gm, KW, fc, g10, lam2, cd, ws)
            for i in range(n):
                K[_NS, i] = fnew[i]
            nfev += _NS
            # error norm (DOP853._estimate_error_norm)
            e5 = 0.0
            e3 = 0.0
            for i in range(n):
                scl = atol + max(abs(y[i]), abs(ynew[i])) * rtol
                a5 = 0.0
                a3 = 0.0
                for r in range(_NS + 1):
                    a5 += K[r, i] * _E5[r]
                    a3 += K[r, i] * _E3[r]
                a5 /= scl
                a3 /= scl
                e5 += a5 * a5
                e3 += a3 * a3
            if e5 == 0.0 and e3 == 0.0:
                err = 0.0
            else:
                err = abs(h) * e5 / np.sqrt((e5 + 0.01 * e3) * n)
            factor, accepted = step_factor(err, rejected, ERR_EXP)
            h_abs *= factor
            if not accepted:
                rejected = True
        t_old = t
        t = t_new
        # dense output at the requested times in (t_old, t] (and t0 on the first step)
        ie_new = ie
        while ie_new < ne and te[ie_new] <= t:
            ie_new += 1
        if ie_new > ie:
            for s in range(_NS + 1, _NSE):
                a_row = s - _NS - 1
                for i in range(n):
                    acc = 0.0
                    for r in range(s):
                        acc += K[r, i] * _AX[a_row, r]
                    ys[i] = y[i] + acc * h
                _f(t_old + _CX[a_row] * h, ys, K[s], fo, g0, rate, mode, coef, tdt, tend,
                   F, Gm, KW, fc, g10, lam2, cd, ws)
            nfev += _NSE - _NS - 1
            for i in range(n):
                dy = ynew[i] - y[i]
                Fd[0, i] = dy
                Fd[1, i] = h * K[0, i] - dy
                Fd[2, i] = 2 * dy - h * (fnew[i] + K[0, i])
                for p in range(4):
                    acc = 0.0
                    for r in range(_NSE):
                        acc += _DD[p, r] * K[r, i]
                    Fd[3 + p, i] = h * acc
            for m in range(ie, ie_new):
                xx = (te[m] - t_old) / h
                for i in range(n):
                    v = 0.0
                    for p in range(7):
                        v += Fd[6 - p, i]
                        if p % 2 == 0:
                            v *= xx
                        else:
                            v *= 1 - xx
                    Yout[m, i] = v + y[i]
            ie = ie_new
        for i in range(n):
            y[i] = ynew[i]
            f[i] = fnew[i]
    return nfev, 0


@njit(cache=True)
def integrate_segments(edges, t_out, x0, rtol, atol, fo, g0, rate, mode, coef, tdt, tend,
                       F, Gm, KW, fc, g10, lam2, cd):
    """Interval by interval (the input may jump at each edge) as slew._integrate: restart the
    integrator at each edge, samples at t_out (sorted).  Returns (X, x_end, nfev, status)."""
    n = x0.shape[0]
    X = np.zeros((t_out.shape[0], n))
    x = x0.copy()
    nfev = 0
    for s in range(edges.shape[0] - 1):
        a = edges[s]
        b = edges[s + 1]
        if b <= a:
            continue
        idx = np.flatnonzero((t_out >= a) & (t_out < b))
        te = np.empty(idx.shape[0] + 1)
        for i in range(idx.shape[0]):
            te[i] = t_out[idx[i]]
        te[idx.shape[0]] = b
        Y = np.empty((te.shape[0], n))
        nf, st = _segment(a, b, x, te, Y, rtol, atol, fo, g0, rate, mode, coef, tdt, tend,
                          F, Gm, KW, fc, g10, lam2, cd)
        nfev += nf
        if st != 0:
            return X, x, nfev, st
        for i in range(idx.shape[0]):
            X[idx[i]] = Y[i]
        x = Y[te.shape[0] - 1].copy()
    last = edges[edges.shape[0] - 1]
    for i in range(t_out.shape[0]):
        if t_out[i] >= last:
            X[i] = x
    return X, x, nfev, 0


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
        rhs_core(X[i], g0 + rate * t, rate, 0.0, fo, tau, 2, a, F, Gm, KW, fc, g10, lam2, cd, out, ws)
        for j in range(3):
            T[i, j] = tau[j]
    return T
