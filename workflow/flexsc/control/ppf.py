"""Gain-scheduled positive position feedback in complex mode space (book 4.3.1, Eq 4.50-4.61).

Structure: the reduced complex-mode model x' = A x + B u + Bd f, V_s = C x (Eq 2.86-2.87)
at spin rate Omega, with structural damping.  Compensator (Eq 4.50-4.51): one second-order
filter per controlled mode,

    xi'' + C_c xi' + K_c xi = K_c B_s^T eta,    modal actuator forces  B_a G xi,

with K_c = diag(omega_i(Omega)^2) and C_c = diag(2 zeta_c omega_i(Omega)) following the
structure's rotating-frame frequencies (the book's printed K_c and C_c are exactly
omega_i^2 and 2 * 0.5 * omega_i: zeta_c = 0.5).  As in the book (n_f filters, a gain vector
G of n_f entries), the compensator is decentralised: filter j is fed by the voltage of
sensor j (B_s^T eta = V_s, Eq 2.83) and drives actuator j (u_j = G_j xi_j, so B_a is the
actuators' modal participation), the pairs named in the config, filter j tuned to mode j.

Gain optimisation (Eq 4.56-4.61): with u = C_u z, the closed-loop state z = [x; xi; xi'] and
the Lyapunov solution A_cl^H P + P A_cl + Q + C_u^H R C_u = 0 (P = P_s + P_u of Eq 4.58-4.59),
minimise trace(P)/dim(P) subject to Re eig(A_cl) < 0, over log10 G by differential
evolution (the book's genetic algorithm), seeded from the config.  Q weights the beam's
mechanical energy (see control_lqr.energy_weight), R = r I.
"""
from __future__ import annotations

import warnings

import numpy as np
import scipy.linalg as la
from scipy.optimize import differential_evolution

from ..fe.errors import NumericalFailure

__all__ = ["ppf_maps", "ppf_closed_loop", "ppf_cost", "optimise_ppf_gains"]


def ppf_maps(sb, pairs, n_f: int = None):
    """(Ta, Ts) of the book's decentralised PPF: filter j is fed by sensor j and drives
    actuator j (``pairs`` = [[actuator, sensor], ...], filter j tuned to mode j).

    Ta (n_a, n_f) is the identity (u_j = G_j xi_j, Eq 4.51 up to the sign of the amplifier)
    and Ts (n_f, n_s) = diag(s_j), s_j = sign(chi_a,j . chi_s,j), the polarity that makes
    the loop positive position feedback (a collocated pair on opposite faces has
    chi_s = -chi_a).  G is then dimensionless (V/V), like the book's printed gains."""
    names = {p.name: i for i, p in enumerate(sb.patches)}
    ia, isn = [], []
    for k, (a, s_) in enumerate(pairs):
        for nm, role, lst in ((a, "actuator", ia), (s_, "sensor", isn)):
            if nm not in names or sb.patches[names[nm]].role != role:
                raise ValueError(f"PPF pair {k}: {nm!r} is not a {role} patch")
            lst.append(names[nm])
    sign = np.array([np.sign(sb.chi[i] @ sb.chi[j]) or 1.0 for i, j in zip(ia, isn)])
    return np.eye(len(ia)), np.diag(sign), [sb.patches[i].name for i in ia], [sb.patches[i].name for i in isn]


def ppf_closed_loop(model, Kc, Cc, G, Ta, Ts):
    """(A_cl, B_f, C_u): closed-loop matrix on z = [x; xi; xi'], tip-load input, voltages."""
    n2, nf = model.A.shape[0], len(Kc)
    Kc, Cc = np.diag(Kc), np.diag(Cc)
    BaG = model.B @ Ta @ np.diag(G)
    Z = np.zeros
    A = np.block([[model.A, BaG, Z((n2, nf))],
                  [Z((nf, n2)), Z((nf, nf)), np.eye(nf)],
                  [Kc @ Ts @ model.C, -Kc, -Cc]])
    Bf = np.vstack([model.Bd, Z((2 * nf, model.Bd.shape[1]))])
    Cu = np.hstack([Z((Ta.shape[0], n2)), Ta @ np.diag(G), Z((Ta.shape[0], nf))])
    return A, Bf, Cu


def ppf_cost(A_cl, Q, Cu, r: float, margin: float = 0.0):
    """(J = trace(P)/dim, max Re eig).  J = inf when unstable.

    P solves A_cl^H P + P A_cl + W = 0 (W = Q + r Cu^H Cu) by the Bartels-Stewart steps of
    scipy.linalg.solve_continuous_lyapunov (Schur form of A_cl^H, LAPACK trsyl), the same calls
    in the same order, so bit for bit the same P, without that wrapper's input checks and batch
    dispatch (the DE cost is evaluated ~10^4 times per design)."""
    ev = np.linalg.eigvals(A_cl)
    mre = float(ev.real.max())
    if mre >= -margin:
        return np.inf, mre
    W = Q + r * (Cu.conj().T @ Cu)
    a = np.asarray(A_cl).conj().T
    R, U = la.schur(a, output="real", check_finite=False)
    f = U.conj().T.dot((-W).dot(U))
    trsyl = la.get_lapack_funcs("trsyl", (R, f))
    y, scale, info = trsyl(R, R, f, tranb="C" if np.iscomplexobj(R) or np.iscomplexobj(f) else "T")
    if info < 0:
        raise NumericalFailure(f"PPF cost: LAPACK trsyl argument {-info} illegal", {})
    if info == 1:   # as solve_continuous_lyapunov: solved with perturbed coefficients
        warnings.warn("PPF cost: A_cl has an eigenvalue pair whose sum is (nearly) zero; the Lyapunov "
                      "solution was obtained with perturbed coefficients", RuntimeWarning, stacklevel=2)
    y *= scale
    P = U.dot(y).dot(U.conj().T)
    return float(np.real(np.trace(P)) / P.shape[0]), mre


LYAPUNOV_RTOL = 1e-10     # stated tolerance of the relative Lyapunov residual


def optimise_ppf_gains(model, Kc, Cc, Ta, Ts, Q, r, bounds_log10, seed, popsize=15, maxiter=200,
                       tol=1e-6, margin=0.0, *, on_bound: str = "flag", lyapunov_tol: float = LYAPUNOV_RTOL):
    """Differential evolution over log10 G.

    Raises :class:`~flexsc.fe.errors.NumericalFailure` (a ``RuntimeError``) with diagnostics if DE
    did not converge, found no stable gains, or the Lyapunov residual of the optimum exceeds
    ``lyapunov_tol``.  A gain at a search bound (within 1e-3 in log10) is returned flagged in
    ``at_bound`` (``on_bound="flag"``) or raises (``on_bound="raise"``)."""
    if on_bound not in ("flag", "raise"):
        raise ValueError(f"on_bound must be 'flag' or 'raise', got {on_bound!r}")
    nf = len(Kc)
    Qz = np.zeros((model.A.shape[0] + 2 * nf,) * 2, dtype=complex)
    Qz[: model.A.shape[0], : model.A.shape[0]] = Q
    args = {"bounds_log10": list(bounds_log10), "popsize": popsize, "maxiter": maxiter, "tol": tol, "seed": seed}

    # ppf_closed_loop's matrices with only the G-dependent blocks refilled per evaluation (the
    # same products, so the same values as assembling them anew)
    n2 = model.A.shape[0]
    A0, _, Cu0 = ppf_closed_loop(model, Kc, Cc, np.ones(nf), Ta, Ts)
    BTa = model.B @ Ta

    def f(logg):
        G = 10.0 ** logg
        A, Cu = A0.copy(), Cu0.copy()
        A[:n2, n2:n2 + nf] = BTa @ np.diag(G)
        Cu[:, n2:n2 + nf] = Ta @ np.diag(G)
        J, mre = ppf_cost(A, Qz, Cu, r, margin)
        return J if np.isfinite(J) else 1e30 * (1.0 + max(mre, 0.0))

    res = differential_evolution(f, [tuple(bounds_log10)] * nf, seed=seed, popsize=popsize, maxiter=maxiter,
                                 tol=tol, polish=False, updating="immediate")
    if not res.success or not np.isfinite(res.fun) or res.fun >= 1e29:
        raise NumericalFailure(f"PPF gain optimisation (differential evolution) did not converge: {res.message}; "
                               f"nit={res.nit}, nfev={res.nfev}, best J={res.fun:.6g}, best log10 G={res.x}", args)
    G = 10.0 ** res.x
    A, Bf, Cu = ppf_closed_loop(model, Kc, Cc, G, Ta, Ts)
    J, mre = ppf_cost(A, Qz, Cu, r, margin)
    P = la.solve_continuous_lyapunov(A.conj().T, -(Qz + r * Cu.conj().T @ Cu))
    W = Qz + r * Cu.conj().T @ Cu
    resid = float(np.linalg.norm(A.conj().T @ P + P @ A + W) /
                  (2 * np.linalg.norm(A) * np.linalg.norm(P) + np.linalg.norm(W)))
    if not resid <= lyapunov_tol:
        raise NumericalFailure(f"PPF Lyapunov solve: relative residual {resid:.3g} exceeds the tolerance "
                               f"{lyapunov_tol:.3g}", {"lyapunov_tol": lyapunov_tol})
    at_bound = np.isclose(res.x, bounds_log10[0], atol=1e-3) | np.isclose(res.x, bounds_log10[1], atol=1e-3)
    # DE never steps exactly onto a bound: a gain within 1 % of the range from a bound counts as at
    # the bound if moving it 1 % of the range past the bound lowers the cost (optimum outside the box)
    lo, hi = float(bounds_log10[0]), float(bounds_log10[1])
    step = 0.01 * (hi - lo)
    for i, xi in enumerate(res.x):
        for edge, out in ((lo, lo - step), (hi, hi + step)):
            if not at_bound[i] and abs(xi - edge) <= step:
                probe = np.array(res.x, dtype=float)
                probe[i] = out
                at_bound[i] = bool(f(probe) < res.fun)
    if on_bound == "raise" and at_bound.any():
        raise NumericalFailure(f"PPF gain optimisation: gain(s) {np.flatnonzero(at_bound).tolist()} at the search "
                               f"bound (log10 G = {np.round(res.x, 4).tolist()})", args)
    return {"G": G, "J": J, "P": P, "eig": np.linalg.eigvals(A), "lyapunov_residual": resid, "nit": res.nit,
            "nfev": res.nfev, "message": res.message, "at_bound": at_bound, "max_real": mre}
