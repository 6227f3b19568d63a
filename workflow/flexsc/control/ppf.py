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

Speed and accuracy of the DE cost (evaluated ~2-3 x 10^3 times per design): the complex-mode
model has the exact conjugate structure A = diag(lam, lam*), B = [b; b*], C = [c, c*] (and Q is the
energy of a real motion), so with the unitary V = blkdiag([[I, iI], [I, -iI]] / sqrt 2, I)
(x = [z; z*], z = a + ib) the closed loop V^H A_cl V and the weight V^H W V are real, and so is
the Lyapunov equation; trace(P) is unchanged (P -> V^H P V).  The DE evaluates the criterion on
that real system (:func:`real_closed_loop`, :func:`real_cost`), balanced first by a diagonal
similarity of powers of 2 (LAPACK dgebal; exact in floating point): A_cl couples the filters
through K_c C_s ~ 1e7 while the modal decay rates are ~5e-3 1/s, and without balancing the
rounding of the Schur form (backward error ~ eps |A_cl|) perturbs trace(P) by 1e-7 to 6e-6
relative at the Omega = 0 designs (measured against an extended-precision refinement; ~1e-9 at
spin), the size of the DE tolerance.  Balanced, the real criterion is accurate to ~1e-14
(tested to 1e-11); it costs one real Schur form (dgees) and one dtrsyl, ~4 x less than the
complex zgeev + zgees + ztrsyl of :func:`ppf_cost`.  Where the complex criterion's rounding is
far below the DE's tolerance (every design at spin of the default workflow), the DE takes the
same path and returns the same gains bit for bit; at Omega = 0 it converges to another point
of the same flat optimum (gains up to 5 % apart) whose exact J is lower by 1e-8 to 3e-7.  The
returned J, P, eigenvalues and residual are always those of :func:`ppf_cost` / scipy at the
optimal G.
"""
from __future__ import annotations

import warnings
from collections.abc import Sequence

import numpy as np
import scipy.linalg as la

from ..core.errors import NumericalFailure

__all__ = ["ppf_maps", "ppf_closed_loop", "ppf_cost", "real_closed_loop", "real_cost", "optimise_ppf_gains"]


def ppf_maps(sb, pairs: Sequence[Sequence[str]]) -> tuple[np.ndarray, np.ndarray, list[str], list[str]]:
    """(Ta, Ts) of the book's decentralised PPF: filter j is fed by sensor j and drives
    actuator j (``pairs`` = [[actuator, sensor], ...], filter j tuned to mode j).

    Ta (n_a, n_f) is the identity (u_j = G_j xi_j, Eq 4.51 up to the sign of the amplifier)
    and Ts (n_f, n_s) = diag(s_j), s_j = sign(chi_a,j . chi_s,j), the polarity that makes
    the loop positive position feedback (a collocated pair on opposite faces has
    chi_s = -chi_a).  G is then dimensionless (V/V), like the book's printed gains."""
    names = {p.name: i for i, p in enumerate(sb.patches)}
    ia: list[int] = []
    isn: list[int] = []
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


REAL_FORM_RTOL = 1e-12    # imaginary parts of V^H (A_cl, B, W) V allowed (relative): rounding only


def _no_sort(*_):
    return None


def real_closed_loop(model, Kc, Cc, Ta, Ts, Qz) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """The closed loop of :func:`ppf_closed_loop` in the real coordinates of the module docstring:
    (A0, Bv, Wq) real with V^H A_cl(G) V = A0 with its block [:2n, 2n:2n+nf] replaced by Bv diag(G),
    and V^H Qz V = Wq; None when the model lacks the conjugate structure (an imaginary part above
    REAL_FORM_RTOL of the block's largest entry), the criterion then stays complex."""
    n2, nf = model.A.shape[0], len(Kc)
    if n2 % 2 or np.iscomplexobj(Ta) and np.any(np.imag(Ta)):
        return None
    n = n2 // 2
    s = 1.0 / np.sqrt(2.0)
    Vs = np.zeros((n2, n2), dtype=complex)
    Vs[:n, :n] = Vs[n:, :n] = s * np.eye(n)
    Vs[:n, n:] = 1j * s * np.eye(n)
    Vs[n:, n:] = -1j * s * np.eye(n)
    V = np.eye(n2 + 2 * nf, dtype=complex)
    V[:n2, :n2] = Vs
    A0, _, _ = ppf_closed_loop(model, Kc, Cc, np.zeros(nf), Ta, Ts)
    out = (V.conj().T @ A0 @ V, Vs.conj().T @ (model.B @ Ta), V.conj().T @ Qz @ V)
    for X in out:
        if np.abs(X.imag).max() > REAL_FORM_RTOL * max(np.abs(X).max(), 1e-300):
            return None
    A0r, Bv, Wq = (np.ascontiguousarray(X.real) for X in out)
    return A0r, Bv, Wq


def real_cost(A0, Bv, Wq, TaTa, r, margin: float = 0.0):
    """cost(G) -> (J, max Re eig) of :func:`ppf_cost` on the real form (module docstring), for
    the matrices of :func:`real_closed_loop` and TaTa = Ta^T Ta: the balanced A_b = S^-1 A S
    (dgebal, S diagonal), its real Schur form A_b^T = U R U^T (dgees: the eigenvalues give the
    stability margin), R X + X R^T = -U^T S W S U (dtrsyl), P = S^-1 U X U^T S^-1, so that
    trace(P) = sum((U^T S^-2 U) * X)."""
    gebal, gees, trsyl = la.get_lapack_funcs(("gebal", "gees", "trsyl"), (A0,))
    lwork = int(gees(_no_sort, A0, lwork=-1)[-2][0])
    n2, nf = Bv.shape
    N = A0.shape[0]
    ppf = slice(n2, n2 + nf)

    def cost(G):
        A = A0.copy()
        A[:n2, ppf] = Bv * G
        Ab, _, _, s, info = gebal(A, scale=1, permute=0)
        if info != 0:
            raise NumericalFailure(f"PPF cost: balancing (LAPACK dgebal) failed, info={info}", {})
        R, _, wr, _, U, _, info = gees(_no_sort, Ab.T, lwork=lwork)
        if info != 0:
            raise NumericalFailure(f"PPF cost: real Schur form (LAPACK dgees) failed, info={info}", {})
        mre = float(wr.max())
        if mre >= -margin:
            return np.inf, mre
        W = Wq.copy()
        W[ppf, ppf] += r * (G[:, None] * TaTa * G[None, :])      # r C_u^T C_u, C_u = [0, Ta G, 0]
        X, scale, info = trsyl(R, R, U.T @ (-(s[:, None] * W * s[None, :])) @ U, tranb="T")
        if info < 0:
            raise NumericalFailure(f"PPF cost: LAPACK trsyl argument {-info} illegal", {})
        if info == 1:
            warnings.warn("PPF cost: A_cl has an eigenvalue pair whose sum is (nearly) zero; the Lyapunov "
                          "solution was obtained with perturbed coefficients", RuntimeWarning, stacklevel=2)
        return float(np.sum(((U.T / s**2) @ U) * X)) * scale / N, mre
    return cost


def optimise_ppf_gains(model, Kc, Cc, Ta, Ts, Q, r, bounds_log10, seed, popsize=15, maxiter=200,
                       tol=1e-6, margin=0.0, *, on_bound: str = "flag", lyapunov_tol: float = LYAPUNOV_RTOL,
                       criterion: str = "auto"):
    """Differential evolution over log10 G.

    ``criterion``: how the DE evaluates J (module docstring): "auto" (default) on the balanced
    real form (:func:`real_cost`) when the model has the conjugate structure, else on the complex
    closed loop; "complex": always :func:`ppf_cost` on the complex closed loop (the reference).

    Raises :class:`~flexsc.core.errors.NumericalFailure` (a ``RuntimeError``) with diagnostics if DE
    did not converge, found no stable gains, or the Lyapunov residual of the optimum exceeds
    ``lyapunov_tol``.  A gain at a search bound (within 1e-3 in log10) is returned flagged in
    ``at_bound`` (``on_bound="flag"``) or raises (``on_bound="raise"``)."""
    from scipy.optimize import differential_evolution

    if on_bound not in ("flag", "raise"):
        raise ValueError(f"on_bound must be 'flag' or 'raise', got {on_bound!r}")
    if criterion not in ("auto", "complex"):
        raise ValueError(f"criterion must be 'auto' or 'complex', got {criterion!r}")
    nf = len(Kc)
    Qz = np.zeros((model.A.shape[0] + 2 * nf,) * 2, dtype=complex)
    Qz[: model.A.shape[0], : model.A.shape[0]] = Q
    args = {"bounds_log10": list(bounds_log10), "popsize": popsize, "maxiter": maxiter, "tol": tol, "seed": seed}

    # ppf_closed_loop's matrices with only the G-dependent blocks refilled per evaluation (the
    # same products, so the same values as assembling them anew)
    n2 = model.A.shape[0]
    A0, _, Cu0 = ppf_closed_loop(model, Kc, Cc, np.ones(nf), Ta, Ts)
    BTa = model.B @ Ta
    real = real_closed_loop(model, Kc, Cc, Ta, Ts, Qz) if criterion == "auto" else None
    if real is not None:
        cost = real_cost(*real, np.real(Ta.T @ Ta), r, margin)

        def f(logg):
            J, mre = cost(10.0 ** logg)
            return J if np.isfinite(J) else 1e30 * (1.0 + max(mre, 0.0))
    else:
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
