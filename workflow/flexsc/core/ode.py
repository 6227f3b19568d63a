"""scipy's explicit Runge-Kutta integrators (``scipy.integrate._ivp.rk``), compiled: the error
norm and step-size control shared by the project's compiled RK45 (flexsc.structures.spin_ramp_fast)
and DOP853, and the DOP853 itself (:func:`dop853_segment`) for any compiled right-hand side (the
spacecraft with rotating wings, flexsc.spacecraft.fast; the single-axis hub-plate loops,
flexsc.control.hub_plate_loop).  Both take scipy's steps to rounding; their Butcher tableaus are
in :mod:`flexsc.core.tableaus`.

A model enters the integrator through its parameters: a namedtuple class of its own, registered
with its right-hand side by :func:`register_rhs`; :func:`rhs_of` then resolves, at compile time,
to that model's function.  (numba does not cache a kernel that passes a compiled function as an
argument; resolved by the parameters' type, the call is an ordinary one.)  The integrator is
compiled into the cached kernel of the model that calls it; numba checks a cached kernel against
its own file only, so after an edit of this module delete the callers' ``__pycache__/*.nb[ci]``."""
from __future__ import annotations

import numpy as np
from numba import njit, types
from numba.extending import overload

from . import tableaus as _tb

SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0


@njit(cache=True)
def rms(v):
    """Root mean square of a vector (scipy's ``norm(x) / sqrt(n)`` error and step-size norm)."""
    s = 0.0
    for i in range(v.shape[0]):
        s += v[i] * v[i]
    return np.sqrt(s) / np.sqrt(v.shape[0])


@njit(cache=True)
def step_factor(err, rejected, err_exp):
    """(factor, accepted) after a step with error norm ``err`` (1 = the tolerance), as
    ``RungeKutta._step_impl``: accepted for err < 1, factor SAFETY err^err_exp bounded by
    MAX_FACTOR (MAX_FACTOR for err = 0; at most 1 right after a rejection); rejected otherwise,
    factor at least MIN_FACTOR with Python's max semantics (a NaN norm shrinks the step by
    MIN_FACTOR until it is too small, and the integration then fails)."""
    if err < 1.0:
        if err == 0.0:
            factor = MAX_FACTOR
        else:
            factor = SAFETY * err ** err_exp
            if not factor < MAX_FACTOR:
                factor = MAX_FACTOR
        if rejected and not factor < 1.0:
            factor = 1.0
        return factor, True
    factor = SAFETY * err ** err_exp
    if not factor > MIN_FACTOR:
        factor = MIN_FACTOR
    return factor, False


# DOP853 (Hairer's 8(5,3) pair, scipy's coefficients)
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

DOP853_ERR_EXP = -1.0 / 8.0                           # -1 / (error estimator order 7 + 1)


DOP853_WORK_ROWS = _NSE + 7 + 8


def rhs_of(t, y, out, P):
    """y' of the model whose parameters are ``P`` into ``out`` (compiled code only: the function
    registered for ``type(P)`` by :func:`register_rhs`)."""
    raise NotImplementedError("rhs_of is resolved in compiled code, by register_rhs")


def register_rhs(params_class, rhs) -> None:
    """Make :func:`rhs_of` call the compiled ``rhs(t, y, out, P)`` for parameters ``P`` of the
    namedtuple class ``params_class``."""

    @overload(rhs_of)
    def _rhs_of(t, y, out, P):
        if isinstance(P, types.BaseNamedTuple) and P.instance_class is params_class:
            def impl(t, y, out, P):
                rhs(t, y, out, P)
            return impl
        return None


@njit
def dop853_segment(P, t0, t1, y0, te, Yout, rtol, atol, max_step, W):
    """solve_ivp(fun, (t0, t1), y0, method="DOP853", t_eval=te, rtol, atol, max_step) for the
    right-hand side of the model with parameters ``P`` (:func:`rhs_of`), ``te`` sorted in
    [t0, t1]: fills Yout (len(te), n); returns (nfev, status), status 0 success, -1 a step
    below 10 ulp of t or a NaN step (solve_ivp fails on the first and loops forever on the
    second).  Step for step scipy's algorithm: the initial step of ``select_initial_step``, the
    error norm of ``DOP853._estimate_error_norm``, the step-size control of
    ``RungeKutta._step_impl`` and the 7th-order dense output at ``te``.  ``W``: scratch of shape
    (DOP853_WORK_ROWS, n)."""
    n = y0.shape[0]
    K = W[0:_NSE]
    Fd = W[_NSE:_NSE + 7]
    o = _NSE + 7
    y = W[o]
    fy = W[o + 1]
    f1 = W[o + 2]
    ynew = W[o + 3]
    fnew = W[o + 4]
    ys = W[o + 5]
    sc = W[o + 6]
    y1 = W[o + 7]
    for i in range(n):
        y[i] = y0[i]
    rhs_of(t0, y, fy, P)
    nfev = 1
    # select_initial_step (scipy.integrate._ivp.common)
    L = abs(t1 - t0)
    if L == 0.0:
        for m in range(te.shape[0]):
            for i in range(n):
                Yout[m, i] = y[i]
        return nfev, 0
    d0 = 0.0
    d1 = 0.0
    for i in range(n):
        sc[i] = atol + abs(y[i]) * rtol
        v = y[i] / sc[i]
        d0 += v * v
        v = fy[i] / sc[i]
        d1 += v * v
    d0 = np.sqrt(d0) / np.sqrt(n)
    d1 = np.sqrt(d1) / np.sqrt(n)
    if d0 < 1e-5 or d1 < 1e-5:
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    if L < h0:                                    # min(h0, L), Python's semantics
        h0 = L
    for i in range(n):
        y1[i] = y[i] + h0 * fy[i]
    rhs_of(t0 + h0, y1, f1, P)
    nfev += 1
    d2 = 0.0
    for i in range(n):
        v = (f1[i] - fy[i]) / sc[i]
        d2 += v * v
    d2 = np.sqrt(d2) / np.sqrt(n) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = h0 * 1e-3 if h0 * 1e-3 > 1e-6 else 1e-6
    else:
        h1 = (0.01 / (d2 if d2 > d1 else d1)) ** (1.0 / 8.0)
    h_abs = 100 * h0
    if h1 < h_abs:
        h_abs = h1
    if L < h_abs:
        h_abs = L
    if max_step < h_abs:
        h_abs = max_step
    t = t0
    ie = 0
    ne = te.shape[0]
    while True:
        if t == t1:
            break
        min_step = 10 * abs(np.nextafter(t, np.inf) - t)
        if h_abs > max_step:
            h_abs = max_step
        elif h_abs < min_step:
            h_abs = min_step
        accepted = False
        rejected = False
        while not accepted:
            if not h_abs >= min_step:                 # too small, or NaN
                return nfev, -1
            t_new = t + h_abs
            if t_new - t1 > 0:
                t_new = t1
            h = t_new - t
            h_abs = abs(h)
            # rk_step
            for i in range(n):
                K[0, i] = fy[i]
            for s in range(1, _NS):
                for i in range(n):
                    acc = 0.0
                    for r in range(s):
                        acc += K[r, i] * _A[s, r]
                    ys[i] = y[i] + acc * h
                rhs_of(t + _C[s] * h, ys, K[s], P)
            for i in range(n):
                acc = 0.0
                for r in range(_NS):
                    acc += K[r, i] * _B[r]
                ynew[i] = y[i] + h * acc
            rhs_of(t + h, ynew, fnew, P)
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
            factor, accepted = step_factor(err, rejected, DOP853_ERR_EXP)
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
                rhs_of(t_old + _CX[a_row] * h, ys, K[s], P)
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
            fy[i] = fnew[i]
    return nfev, 0


@njit
def dop853_segments(P, edges, t_out, x0, rtol, atol, max_step):
    """:func:`dop853_segment` interval by interval between the sorted ``edges`` (an input may
    jump at each: the integrator restarts there, as solve_ivp called once per interval), samples
    at the sorted ``t_out`` (those at or after the last edge take the state there).  Returns
    (X (len(t_out), n), x at the last edge, nfev, status)."""
    n = x0.shape[0]
    X = np.zeros((t_out.shape[0], n))
    x = x0.copy()
    nfev = 0
    W = np.empty((DOP853_WORK_ROWS, n))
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
        nf, st = dop853_segment(P, a, b, x, te, Y, rtol, atol, max_step, W)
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


def run_dop853_kernel(kernel, module_file, P, x0, t_eval, edges, rtol: float, atol: float, max_step: float,
                      what: str):
    """(X, nfev) of a model's cached kernel ``kernel(P, x0, t_eval, edges, rtol, atol, max_step)
    -> (X, nfev, status)`` (its :func:`dop853_segments`), the first call of the process under the
    compile lock of ``module_file``; raises RuntimeError naming ``what`` where solve_ivp would fail
    (a step below 10 ulp of t)."""
    from .kernel_lock import call_kernel

    X, nfev, status = call_kernel(kernel, module_file, P, np.ascontiguousarray(x0, float),
                                  np.ascontiguousarray(t_eval, float), np.asarray(edges, float), float(rtol),
                                  float(atol), float(max_step))
    if status != 0:
        raise RuntimeError(f"{what} integration failed (compiled DOP853): the step size fell below 10 ulp of t")
    return X, int(nfev)
