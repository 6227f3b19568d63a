"""Saturated state feedback in complex mode space (book 4.2.2, Lemma 4.2, Eq 4.18-4.49):
low-gain feedback, nested ellipsoids and the gain-scheduled coefficient alpha(t)
(after Lin & Saberi's low-and-high-gain / nested design).

* Low gain (Lemma 4.2, Eq 4.20-4.24): Q_eps = eps Q0 with Q0 Hermitian positive definite
  (the beam's energy weight), R = I / u_max^2, P_eps the stabilising solution of
  P A + A^H P - P B R^-1 B^H P + Q_eps = 0, u = -R^-1 B^H P_eps x.
* Ellipsoid (Eq 4.26-4.31): on E(P, c) = {x^H P x <= c} with
  c = min_j u_max,j^2 / (K_j P^-1 K_j^H) (K = R^-1 B^H P, the exact bound for |K_j x| <= u_max
  on the ellipsoid; Eq 4.29 with R = I) the control never saturates, and E is invariant
  for the unsaturated closed loop.  eps_0 is the largest eps whose ellipsoid holds x(0)
  (bisection in log eps).
* Nested control (Eq 4.33-4.35): eps_i = eps_0 ratio^i, i = 0..N; the level used is the
  highest i whose ellipsoid E(P_i, c_i) contains the state (the state enters the smaller,
  higher-gain ellipsoids as it decays; a level once reached is kept).
* Gain scheduling (Eq 4.36-4.37): inside level i, u = -(1 + alpha_i) K_i x with
  alpha_i(t) = exp(int_{t_i}^t eta_i/2 dtau) - 1 and
  eta_i = lambda_min(P_i^-1/2 (Q_i + (1 + 2 alpha_i) P_i B R^-1 B^H P_i) P_i^-1/2), so that
  V = x^H P_i x decays at least like exp(-int eta_i) and (1 + alpha_i)^2 V(t) <= V(t_i) <= c_i:
  the scheduled input respects the limit (Eq 4.45-4.49).  The book lets alpha grow without
  bound; but a gain (1 + alpha) K_i beyond some value over-damps the modes and slows the
  decay again.  So alpha at level i is capped at alpha_cap_i, the alpha in [0, alpha_max]
  (grid, config) that minimises the spectral abscissa of A - (1 + alpha) B K_i (0 when no
  alpha > 0 speeds the decay up).
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as la

from ..control.lqr import complex_lqr
from ..core.errors import NumericalFailure, check_solve_ivp

__all__ = ["low_gain", "ellipsoid_level", "ellipsoid_inside", "largest_eps", "nested_design",
           "simulate_saturated"]


def low_gain(A, B, Q0, u_max, eps, check: bool = True):
    """(K, P, c, eig, residual) of the low-gain design at eps.  ``check``: enforce the Riccati
    residual and closed-loop stability (:func:`complex_lqr`); off only inside the bisection of
    :func:`largest_eps`, where only the ellipsoid matters."""
    R = np.eye(B.shape[1]) / u_max**2
    K, P, eig, res = complex_lqr(A, B, eps * Q0, R, check=check)
    Pinv = np.linalg.inv(P)
    c = float(min(u_max**2 / np.real(K[j] @ Pinv @ K[j].conj()) for j in range(K.shape[0])))
    return K, P, c, eig, res


def largest_eps(A, B, Q0, u_max, x0, lo=1e-14, hi=1e4, iters=60):
    """Largest eps with x0 in E(P_eps, c_eps) (bisection in log eps on [lo, hi]).

    Raises :class:`NumericalFailure` if x0 is outside the ellipsoid already at ``lo`` or still
    inside at ``hi`` (the bracket binds: the cap is no result)."""
    def inside(eps):
        _, P, c, _, _ = low_gain(A, B, Q0, u_max, eps, check=False)
        return np.real(x0.conj() @ P @ x0) <= c

    if not inside(lo):
        raise NumericalFailure(f"largest_eps: x(0) is outside the low-gain ellipsoid even at the lower bracket "
                               f"eps = {lo:g} (initial state too large for the voltage limit)",
                               {"u_max": u_max, "|x0|": float(np.linalg.norm(x0)), "lo": lo})
    if inside(hi):
        raise NumericalFailure(f"largest_eps: x(0) is still inside the low-gain ellipsoid at the upper bracket "
                               f"eps = {hi:g}: the bracket binds, eps_0 is not determined",
                               {"u_max": u_max, "|x0|": float(np.linalg.norm(x0)), "hi": hi})
    a, b = np.log(lo), np.log(hi)
    for _ in range(iters):
        m = 0.5 * (a + b)
        a, b = (m, b) if inside(np.exp(m)) else (a, m)
    return float(np.exp(a))


def alpha_cap(A, B, K, alpha_max, n_grid=200):
    """alpha in {0} U logspace(-3, log10 alpha_max) minimising max Re eig(A - (1 + alpha) B K).

    Raises :class:`NumericalFailure` if the minimiser is the grid's upper end ``alpha_max``
    (the bound binds: a larger alpha might decay faster still)."""
    grid = np.concatenate([[0.0], np.logspace(-3, np.log10(alpha_max), n_grid)])
    absc = [np.linalg.eigvals(A - (1 + a) * B @ K).real.max() for a in grid]
    i = int(np.argmin(absc))
    if i == grid.size - 1 and alpha_max > 0:
        raise NumericalFailure(f"alpha_cap: the spectral abscissa is smallest at the search bound alpha = "
                               f"{alpha_max:g} (abscissa {absc[i]:.6g} 1/s)", {"alpha_max": alpha_max})
    return float(grid[i])


def nested_design(A, B, Q0, u_max, x0, N, ratio, alpha_max=100.0):
    """Levels i = 0..N of the nested design (Eq 4.33-4.35), eps_i = eps_0 ratio^i.  Every level's
    Riccati solution is checked (residual, closed-loop stability: :func:`complex_lqr`)."""
    eps0 = largest_eps(A, B, Q0, u_max, x0)
    levels = []
    for i in range(N + 1):
        eps = eps0 * ratio**i
        try:
            K, P, c, eig, res = low_gain(A, B, Q0, u_max, eps)
        except NumericalFailure as err:
            raise NumericalFailure(f"nested design level {i} (eps = {eps:.6g}): {err.what}",
                                   {**err.arguments, "N": N, "eps_ratio": ratio}) from err
        levels.append({"eps": eps, "K": K, "P": P, "c": c, "eig": eig, "residual": res, "Q": eps * Q0,
                       "alpha_cap": alpha_cap(A, B, K, alpha_max)})
    return levels


def ellipsoid_level(levels, x, current=0):
    """Highest level whose ellipsoid contains x (never below ``current``)."""
    lvl = current
    for i in range(current, len(levels)):
        if np.real(x.conj() @ levels[i]["P"] @ x) <= levels[i]["c"] * (1 + 1e-12):
            lvl = i
    return lvl


def ellipsoid_inside(inner, outer) -> bool:
    """Whether the ellipsoid E(P_in, c_in) of level ``inner`` lies within E(P_out, c_out) of
    ``outer`` (levels of :func:`nested_design`; the nesting of Eq 4.34):
    lambda_max(P_out / c_out, P_in / c_in) <= 1 (to 1e-9)."""
    w = la.eigh(outer["P"] / outer["c"], inner["P"] / inner["c"], eigvals_only=True)
    return bool(w.max() <= 1 + 1e-9)


def _eta(level, B, u_max, alpha):
    P = level["P"]
    S = B @ B.conj().T * u_max**2
    W = level["Q"] + (1 + 2 * alpha) * P @ S @ P
    w = la.eigh(0.5 * (W + W.conj().T), 0.5 * (P + P.conj().T), eigvals_only=True)
    return float(w[0])


def simulate_saturated(A, B, Ctip, levels, x0, u_max, t_end, dt, schedule=False, rtol=1e-8, atol=1e-10):
    """Closed loop x' = A x + B sat(u) on [0, t_end], outputs every dt.

    Without scheduling every segment is LTI and is advanced exactly (matrix exponential,
    level switches checked every dt).  With scheduling, x and s = int eta/2 are integrated by
    solve_ivp (RK45, rtol/atol), with a terminal event at the next ellipsoid's boundary."""
    from scipy.integrate import solve_ivp

    n_out = int(round(t_end / dt)) + 1
    t = np.arange(n_out) * dt
    X = np.empty((n_out, A.shape[0]), dtype=complex)
    lvl = np.zeros(n_out, dtype=int)
    alpha = np.zeros(n_out)
    sat = lambda u: np.clip(u.real, -u_max, u_max)  # noqa: E731
    if not schedule:
        Ad = [la.expm((A - B @ L["K"]) * dt) for L in levels]
        x, cur = x0.astype(complex), ellipsoid_level(levels, x0)
        for k in range(n_out):
            cur = ellipsoid_level(levels, x, cur)
            X[k], lvl[k] = x, cur
            x = Ad[cur] @ x
    else:
        cur = ellipsoid_level(levels, x0)
        k, x, t0 = 0, x0.astype(complex), 0.0
        while k < n_out:
            L = levels[cur]
            nxt = levels[cur + 1] if cur + 1 < len(levels) else None

            def rhs(tt, y, L=L):
                xx, s = y[:-1], y[-1].real
                a = min(np.exp(s) - 1.0, L["alpha_cap"])
                u = sat(-(1 + a) * (L["K"] @ xx))
                return np.concatenate([A @ xx + B @ u, [0.5 * _eta(L, B, u_max, a) if a < L["alpha_cap"] else 0.0]])

            events = []
            if nxt is not None:
                def enter(tt, y, nxt=nxt):
                    xx = y[:-1]
                    return np.real(xx.conj() @ nxt["P"] @ xx) - nxt["c"]
                enter.terminal, enter.direction = True, -1
                events = [enter]
            t_eval = t[k:]
            sol = solve_ivp(rhs, (t0, t[-1]), np.concatenate([x, [0.0]]).astype(complex), t_eval=t_eval,
                            events=events, rtol=rtol, atol=atol, method="RK45")
            check_solve_ivp(sol, f"saturated gain-scheduled closed loop at level {cur} (RK45)", t_end=t[-1],
                            rtol=rtol, atol=atol)
            m = sol.t.size
            X[k:k + m] = sol.y[:-1].T
            lvl[k:k + m] = cur
            alpha[k:k + m] = np.minimum(np.exp(sol.y[-1].real) - 1.0, L["alpha_cap"])
            k += m
            if sol.status == 1 and sol.t_events[0].size:
                t0 = float(sol.t_events[0][0])
                x = sol.y_events[0][0][:-1]
                cur += 1
            else:
                break
        if k != n_out:
            raise NumericalFailure(f"saturated gain-scheduled closed loop filled {k} of {n_out} output samples",
                                   {"rtol": rtol, "atol": atol})
    if not np.all(np.isfinite(X)):
        raise NumericalFailure("saturated closed loop: non-finite states", {"rtol": rtol, "atol": atol, "dt": dt})
    U = np.empty((n_out, B.shape[1]))
    for i in range(n_out):
        U[i] = sat(-(1 + alpha[i]) * (levels[lvl[i]]["K"] @ X[i]))
    U_raw = np.array([(-(1 + alpha[i]) * (levels[lvl[i]]["K"] @ X[i])).real for i in range(n_out)])
    return {"t": t, "x": X, "level": lvl, "alpha": alpha, "u": U, "u_unsat": U_raw,
            "tip": (X @ Ctip.T).real}
