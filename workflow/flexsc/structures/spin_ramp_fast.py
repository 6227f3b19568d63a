"""Compiled (numba) right-hand side and integrators of the spin-ramp model (book 4.3.2.3).

The equations are those of :mod:`flexsc.structures.spin_ramp` (the smart beam in the fixed real
basis, Eq 2.75-2.87 with Omega = Omega(t), plus the PPF filters of Eq 4.50-4.51):

    eta'' = M^-1 [-(D(Omega) + Omega G) eta' - (K0 - Omega^2 K_Omega + (Omega'/2) G) eta + Ba (g xi)]
    xi''  = -C_c xi' - K_c xi + K_c Cs eta,      (K_c, C_c, g) = PPF law at Omega,

with Omega(t) the linear ramp of ``spin_ramp.ramp``, D(Omega) and the PPF law interpolated
linearly on their spin grids by the formulas of ``spin_ramp.DampingSchedule`` and
``spin_ramp.PPFSchedule`` (a grid of one point: a fixed matrix / an invariable law).  The
state is y = [eta; eta'; xi; xi'].  Two integrators:

- :func:`rk45`: scipy's RK45 (Dormand-Prince 5(4), scipy's coefficients, kept in
  :mod:`flexsc.core.tableaus`) rewritten step for step: the same initial-step selection,
  error norm, step-size control (safety 0.9, factors 0.2 ... 10) and 4th-order dense output at
  the requested times, so that a run differs from ``solve_ivp(..., method="RK45", t_eval=...)``
  only by floating-point rounding.  A step below 10 ulp of t, or a NaN step, returns status -1
  (solve_ivp fails on the first and loops forever on the second).
- :func:`magnus`: the exponential midpoint rule y <- exp(h A(t + h/2)) y of ``simulate_ramp``
  (``method="magnus"``), with the action of the exponential computed by the truncated Taylor
  series of Al-Mohy & Higham (2011, the algorithm of ``scipy.sparse.linalg.expm_multiply``:
  degree m and s sub-steps from the 1-norm and theta_m of unit roundoff, early termination)
  on A balanced by a diagonal similarity of powers of 2 (exact; ||h A_bal||_1 ~ 2.6 for the
  default 10-mode basis against ~4e5 unbalanced).  Where A(t + h/2) repeats (after the ramp),
  exp(h A) is formed once per distinct h from the same series and applied as a matrix.

Import of this module compiles nothing; the first call compiles (cached on disk by numba).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..core import tableaus as _tb
from ..core.ode import rms, step_factor

_NS = _tb.RK45_N_STAGES                               # 6
_A = np.ascontiguousarray(_tb.RK45_A, dtype=float)    # (6, 5)
_B = np.ascontiguousarray(_tb.RK45_B, dtype=float)
_C = np.ascontiguousarray(_tb.RK45_C, dtype=float)
_E = np.ascontiguousarray(_tb.RK45_E, dtype=float)    # (7,)
_P = np.ascontiguousarray(_tb.RK45_P, dtype=float)    # (7, 4)

ERR_EXP = -1.0 / 5.0                                  # -1 / (error estimator order 4 + 1)

# theta_m of the truncated Taylor series for unit roundoff 2^-53 (Al-Mohy & Higham 2011, Table 3.1;
# scipy.sparse.linalg._expm_multiply._theta)
_THETA_M = np.array([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
                     26, 27, 28, 29, 30, 35, 40, 45, 50, 55], dtype=np.int64)
_THETA = np.array([2.29e-16, 2.58e-8, 1.39e-5, 3.40e-4, 2.40e-3, 9.07e-3, 2.38e-2, 5.00e-2, 8.96e-2, 1.44e-1,
                   2.14e-1, 3.00e-1, 4.00e-1, 5.14e-1, 6.41e-1, 7.81e-1, 9.31e-1, 1.09, 1.26, 1.44, 1.62, 1.82,
                   2.01, 2.22, 2.43, 2.64, 2.86, 3.08, 3.31, 3.54, 4.7, 6.0, 7.2, 8.5, 9.9])
_UNIT_ROUNDOFF = 2.0 ** -53
_N_CACHE = 32                                         # distinct step sizes of the post-ramp exp(h A)


@njit(cache=True)
def _speed(t, Om_end, t_ramp):
    """(Omega, Omega') of spin_ramp.ramp: Omega_end min(t / t_ramp, 1), Omega_end / t_ramp before t_ramp."""
    Om = Om_end * min(t / t_ramp, 1.0)
    dOm = Om_end / t_ramp if t < t_ramp else 0.0
    return Om, dOm


@njit(cache=True)
def _bisect(xp, x, right):
    """bisect.bisect_right (right) / bisect_left of the sorted xp (np.searchsorted compiles slowly)."""
    lo = 0
    hi = xp.shape[0]
    while lo < hi:
        mid = (lo + hi) // 2
        if xp[mid] < x or (right and xp[mid] == x):
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True)
def _interp_row(x, xp, fp, out):
    """spin_ramp.interp_rows (numpy's interp formula, ends held) into ``out``."""
    m = xp.shape[0]
    nc = fp.shape[1]
    if x <= xp[0]:
        for c in range(nc):
            out[c] = fp[0, c]
    elif x >= xp[m - 1]:
        for c in range(nc):
            out[c] = fp[m - 1, c]
    else:
        j = _bisect(xp, x, True) - 1
        for c in range(nc):
            slope = (fp[j + 1, c] - fp[j, c]) / (xp[j + 1] - xp[j])
            out[c] = slope * (x - xp[j]) + fp[j, c]


@njit(cache=True)
def _coefficients(t, Om_end, t_ramp, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ct, Kt, kc, cc, g):
    """At time t: Ct = D(Omega) + Omega G, Kt = K0 - Omega^2 K_Omega + (Omega'/2) G and the PPF law
    kc = omega^2, cc = 2 zeta_c omega, g (the formulas of spin_ramp.DampingSchedule/PPFSchedule).
    Returns (Omega, Omega')."""
    Om, dOm = _speed(t, Om_end, t_ramp)
    n = K0.shape[0]
    nd = Dg.shape[0]
    j = 0
    a = 0.0
    if nd > 1:
        # clip(searchsorted(grid, Omega) - 1, 0, nd - 2) and clip(a, 0, 1), as DampingSchedule
        j = min(max(_bisect(Dg, Om, False) - 1, 0), nd - 2)
        a = min(max((Om - Dg[j]) / (Dg[j + 1] - Dg[j]), 0.0), 1.0)
    om2 = Om ** 2
    hd = 0.5 * dOm
    for i in range(n):
        for k in range(n):
            if nd > 1:
                d = (1 - a) * Ds[j, i, k] + a * Ds[j + 1, i, k]
            else:
                d = Ds[0, i, k]
            Ct[i, k] = d + Om * Gm[i, k]
            Kt[i, k] = K0[i, k] - om2 * KO[i, k] + hd * Gm[i, k]
    nf = kc.shape[0]
    if nf:
        _interp_row(Om, Pg, W, kc)               # omega(Omega) first, then K_c, C_c from it
        _interp_row(Om, Pg, Gt, g)
        for i in range(nf):
            w = kc[i]
            kc[i] = w ** 2
            cc[i] = 2 * zc * w
    return Om, dOm


@njit(cache=True)
def _rhs(t, y, out, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs, Ct, Kt, kc, cc, g, f):
    """y' = A(t) y of the module docstring into ``out`` (work arrays Ct, Kt, kc, cc, g, f)."""
    _coefficients(t, Om_end, t_ramp, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ct, Kt, kc, cc, g)
    n = K0.shape[0]
    nf = kc.shape[0]
    for i in range(n):
        a = 0.0
        b = 0.0
        for k in range(n):
            a += Ct[i, k] * y[n + k]
            b += Kt[i, k] * y[k]
        fi = -a - b
        for j in range(nf):
            fi += Ba[i, j] * (g[j] * y[2 * n + j])
        f[i] = fi
        out[i] = y[n + i]
    for i in range(n):
        a = 0.0
        for k in range(n):
            a += Minv[i, k] * f[k]
        out[n + i] = a
    for j in range(nf):
        xi = y[2 * n + j]
        dxi = y[2 * n + nf + j]
        s = 0.0
        for k in range(n):
            s += Cs[j, k] * y[k]
        out[2 * n + j] = dxi
        out[2 * n + nf + j] = -cc[j] * dxi - kc[j] * xi + kc[j] * s


@njit(cache=True)
def rk45(te, y0, rtol, atol, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs):
    """solve_ivp(rhs, (te[0], te[-1]), y0, method="RK45", t_eval=te, rtol, atol) for te sorted:
    returns (Y (len(te), n), nfev, status) with status 0 success, -1 step too small (or NaN)."""
    N = y0.shape[0]
    n = K0.shape[0]
    nf = Ba.shape[1]
    Ct = np.empty((n, n))
    Kt = np.empty((n, n))
    kc = np.empty(nf)
    cc = np.empty(nf)
    g = np.empty(nf)
    fw = np.empty(n)
    ne = te.shape[0]
    Y = np.empty((ne, N))
    t0 = te[0]
    t1 = te[ne - 1]
    K = np.empty((_NS + 1, N))
    y = y0.copy()
    f = np.empty(N)
    _rhs(t0, y, f, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs, Ct, Kt, kc, cc, g, fw)
    nfev = 1
    # select_initial_step (scipy.integrate._ivp.common), order = 4
    L = abs(t1 - t0)
    if L == 0.0:
        for m in range(ne):
            for i in range(N):
                Y[m, i] = y[i]
        return Y, nfev, 0
    sc = np.empty(N)
    v = np.empty(N)
    for i in range(N):
        sc[i] = atol + abs(y[i]) * rtol
        v[i] = y[i] / sc[i]
    d0 = rms(v)
    for i in range(N):
        v[i] = f[i] / sc[i]
    d1 = rms(v)
    if d0 < 1e-5 or d1 < 1e-5:
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    if L < h0:                                    # min(h0, L), Python's semantics
        h0 = L
    y1 = np.empty(N)
    for i in range(N):
        y1[i] = y[i] + h0 * f[i]
    f1 = np.empty(N)
    _rhs(t0 + h0, y1, f1, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs, Ct, Kt, kc, cc, g, fw)
    nfev += 1
    for i in range(N):
        v[i] = (f1[i] - f[i]) / sc[i]
    d2 = rms(v) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = h0 * 1e-3 if h0 * 1e-3 > 1e-6 else 1e-6
    else:
        h1 = (0.01 / (d2 if d2 > d1 else d1)) ** (1.0 / 5.0)
    h_abs = 100 * h0
    if h1 < h_abs:
        h_abs = h1
    if L < h_abs:
        h_abs = L
    t = t0
    ie = 0
    ynew = np.empty(N)
    fnew = np.empty(N)
    ys = np.empty(N)
    Q = np.empty((N, 4))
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
                return Y, nfev, -1
            t_new = t + h_abs
            if t_new - t1 > 0:
                t_new = t1
            h = t_new - t
            h_abs = abs(h)
            # rk_step
            for i in range(N):
                K[0, i] = f[i]
            for s in range(1, _NS):
                for i in range(N):
                    acc = 0.0
                    for r in range(s):
                        acc += K[r, i] * _A[s, r]
                    ys[i] = y[i] + acc * h
                _rhs(t + _C[s] * h, ys, K[s], Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs,
                     Ct, Kt, kc, cc, g, fw)
            for i in range(N):
                acc = 0.0
                for r in range(_NS):
                    acc += K[r, i] * _B[r]
                ynew[i] = y[i] + h * acc
            _rhs(t + h, ynew, fnew, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs,
                 Ct, Kt, kc, cc, g, fw)
            for i in range(N):
                K[_NS, i] = fnew[i]
            nfev += _NS
            # error norm (RungeKutta._estimate_error_norm)
            e = 0.0
            for i in range(N):
                scl = atol + max(abs(y[i]), abs(ynew[i])) * rtol
                a = 0.0
                for r in range(_NS + 1):
                    a += K[r, i] * _E[r]
                a = a * h / scl
                e += a * a
            err = np.sqrt(e) / np.sqrt(N)
            factor, accepted = step_factor(err, rejected, ERR_EXP)
            h_abs *= factor
            if not accepted:
                rejected = True
        t_old = t
        t = t_new
        # dense output (RkDenseOutput: y_old + h Q [x, x^2, x^3, x^4], Q = K^T P) at the requested
        # times in (t_old, t] (and t0 on the first step)
        ie_new = ie
        while ie_new < ne and te[ie_new] <= t:
            ie_new += 1
        if ie_new > ie:
            for i in range(N):
                for p in range(4):
                    acc = 0.0
                    for r in range(_NS + 1):
                        acc += K[r, i] * _P[r, p]
                    Q[i, p] = acc
            for m in range(ie, ie_new):
                x = (te[m] - t_old) / h
                x2 = x * x
                x3 = x2 * x
                x4 = x3 * x
                for i in range(N):
                    Y[m, i] = h * (Q[i, 0] * x + Q[i, 1] * x2 + Q[i, 2] * x3 + Q[i, 3] * x4) + y[i]
            ie = ie_new
        for i in range(N):
            y[i] = ynew[i]
            f[i] = fnew[i]
    return Y, nfev, 0


@njit(cache=True)
def _assemble(tm, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs, bal, Ct, Kt, kc, cc, g, Ab, AbT):
    """AbT = (S^-1 A(tm) S)^T, the transposed balanced matrix (S = diag(bal), powers of 2) of the
    reference _magnus_ramp's A(t) (Ab: work array, A itself); returns (Omega, Omega')."""
    Om, dOm = _coefficients(tm, Om_end, t_ramp, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ct, Kt, kc, cc, g)
    n = K0.shape[0]
    nf = kc.shape[0]
    N = Ab.shape[0]
    for i in range(N):
        for k in range(N):
            Ab[i, k] = 0.0
    for i in range(n):
        Ab[i, n + i] = 1.0
        # rows of -M^-1 Kt, -M^-1 Ct, M^-1 (Ba g): accumulated over m in order, row-wise
        for m in range(n):
            mim = Minv[i, m]
            for k in range(n):
                Ab[n + i, k] -= mim * Kt[m, k]
                Ab[n + i, n + k] -= mim * Ct[m, k]
            for j in range(nf):
                Ab[n + i, 2 * n + j] += mim * (Ba[m, j] * g[j])
    for j in range(nf):
        Ab[2 * n + j, 2 * n + nf + j] = 1.0
        for k in range(n):
            Ab[2 * n + nf + j, k] = kc[j] * Cs[j, k]
        Ab[2 * n + nf + j, 2 * n + j] = -kc[j]
        Ab[2 * n + nf + j, 2 * n + nf + j] = -cc[j]
    # S^-1 A S with S = diag(bal) of powers of 2: exact, so multiplying by 1 / bal[i] (exact too)
    # instead of dividing changes nothing
    for k in range(N):
        bk = bal[k]
        for i in range(N):
            AbT[k, i] = Ab[i, k] * bk * (1.0 / bal[i])
    return Om, dOm


@njit(cache=True)
def _inf_norm(v):
    s = 0.0
    for i in range(v.shape[0]):
        a = abs(v[i])
        if a > s:
            s = a
    return s


@njit(cache=True)
def _taylor_degree(AbT, h):
    """(m, s) of Al-Mohy & Higham's fragment (3.1), condition (3.13) branch: min m s with
    s = ceil(||h A||_1 / theta_m) (AbT: A transposed, its rows are A's columns)."""
    N = AbT.shape[0]
    nrm = 0.0
    for k in range(N):
        c = 0.0
        for i in range(N):
            c += abs(AbT[k, i])
        if c > nrm:
            nrm = c
    nrm *= abs(h)
    best_m = 0
    best_s = 0
    for q in range(_THETA_M.shape[0]):
        m = _THETA_M[q]
        s = max(int(np.ceil(nrm / _THETA[q])), 1)
        if best_m == 0 or m * s < best_m * best_s:
            best_m = m
            best_s = s
    return best_m, best_s


@njit(cache=True)
def _expm_action(AbT, h, z, m, s, b, c, out):
    """out = exp(h A) z by the truncated Taylor series (expm_multiply's core, no shift); AbT is A
    transposed: the products A b are formed column by column (sum over k in order, as a dot
    product, but vectorisable)."""
    N = z.shape[0]
    for i in range(N):
        out[i] = z[i]
    for _ in range(s):
        for i in range(N):
            b[i] = out[i]
        c1 = _inf_norm(b)
        for j in range(m):
            coeff = h / (s * (j + 1))
            for i in range(N):
                c[i] = 0.0
            for k in range(N):
                bk = b[k]
                for i in range(N):
                    c[i] += AbT[k, i] * bk
            for i in range(N):
                b[i] = coeff * c[i]
                out[i] += b[i]
            c2 = _inf_norm(b)
            if c1 + c2 <= _UNIT_ROUNDOFF * _inf_norm(out):
                break
            c1 = c2


@njit(cache=True)
def magnus(te, y0, substeps, bal, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs):
    """The exponential midpoint rule of ``simulate_ramp(method="magnus")``: per output interval
    ``substeps`` steps y <- exp(h A(t + (j + 1/2) h)) y, h = (te[k] - te[k-1]) / substeps, in the
    balanced coordinates z = y / bal.  Returns (Y (len(te), n), n_series, n_matrix): the number
    of series evaluations and of steps applied as a stored exp(h A) (A unchanged, after the ramp)."""
    N = y0.shape[0]
    n = K0.shape[0]
    nf = Ba.shape[1]
    Ct = np.empty((n, n))
    Kt = np.empty((n, n))
    kc = np.empty(nf)
    cc = np.empty(nf)
    g = np.empty(nf)
    Ab = np.empty((N, N))
    AbT = np.empty((N, N))
    b = np.empty(N)
    c = np.empty(N)
    e = np.zeros(N)
    ne = te.shape[0]
    Y = np.empty((ne, N))
    z = np.empty(N)
    zn = np.empty(N)
    for i in range(N):
        z[i] = y0[i] / bal[i]
        Y[0, i] = y0[i]
    # exp(h A) of the repeated A (after the ramp), one per distinct h
    hs = np.empty(_N_CACHE)
    Es = np.empty((_N_CACHE, N, N))
    n_cache = 0
    cache_on = False
    c_Om = np.nan
    c_dOm = np.nan
    p_Om = np.nan
    p_dOm = np.nan
    n_series = 0
    n_matrix = 0
    m = 0
    s = 0
    for k in range(1, ne):
        h = (te[k] - te[k - 1]) / substeps
        for j in range(substeps):
            tm = te[k - 1] + (j + 0.5) * h
            Om, dOm = _speed(tm, Om_end, t_ramp)
            if cache_on and Om == c_Om and dOm == c_dOm:
                q = -1
                for r in range(n_cache):
                    if hs[r] == h:
                        q = r
                        break
                if q < 0:
                    m, s = _taylor_degree(AbT, h)
                if q < 0 and n_cache < _N_CACHE:
                    # columns exp(h Ab) e_l by the same series (Ab is the repeated matrix)
                    for l in range(N):
                        e[l] = 1.0
                        _expm_action(AbT, h, e, m, s, b, c, zn)
                        for i in range(N):
                            Es[n_cache, l, i] = zn[i]           # stored transposed (column l of exp(h A))
                        e[l] = 0.0
                    hs[n_cache] = h
                    q = n_cache
                    n_cache += 1
                if q >= 0:
                    for i in range(N):
                        zn[i] = 0.0
                    for l in range(N):
                        zl = z[l]
                        for i in range(N):
                            zn[i] += Es[q, l, i] * zl
                    n_matrix += 1
                else:
                    _expm_action(AbT, h, z, m, s, b, c, zn)
                    n_series += 1
            else:
                if Om == p_Om and dOm == p_dOm:
                    # A repeats from here on while (Omega, Omega') do: store exp(h A) per h
                    cache_on = True
                    n_cache = 0
                    c_Om = Om
                    c_dOm = dOm
                    m, s = _taylor_degree(AbT, h)
                else:
                    cache_on = False
                    _assemble(tm, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs, bal,
                              Ct, Kt, kc, cc, g, Ab, AbT)
                    m, s = _taylor_degree(AbT, h)
                _expm_action(AbT, h, z, m, s, b, c, zn)
                n_series += 1
            p_Om = Om
            p_dOm = dOm
            for i in range(N):
                z[i] = zn[i]
        for i in range(N):
            Y[k, i] = z[i] * bal[i]
    return Y, n_series, n_matrix
