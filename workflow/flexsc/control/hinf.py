"""Robust H-infinity attitude control of a flexible body (book 6.2, Eq 6.1-6.22).

Model (6.1-6.7, small angles, zero order): M_s q'' + C_s q' + K_s q = F (tau + tau_d) on
q = [theta; eta], M_s = [[J, D], [D^T, I]], C_s = diag(0, 2 zeta Lambda), K_s = diag(0, Lambda^2),
state x = [theta; eta; theta'; eta'] (6.3), y = [theta; theta'] (6.6).

Generalised plant (6.8-6.9), weights invented (the book prints none; see docs/attitude.md):
w = [tau_d (disturbance torque through F, weight w_d); sensor noise n (weights n_theta, n_rate)],
z = [w_theta theta; w_rate theta'; w_tip tip; w_u tau], u = tau, y = [theta; theta'] + n, so that
D11 = 0, D12^T C1 = 0, B1 D21^T = 0 (the orthogonality DGKF assumes).

epsilon-regularised "aided system" (6.11-6.14): B1 <- [B1, sqrt(eps) I_N, 0], C1 <- [C1; sqrt(eps) I_N; 0],
D12 <- [D12; 0; sqrt(eps) I_m2], D21 <- [D21, 0, sqrt(eps) I_p2] (Q_b, Q_c, Q12, Q21 = I, Eq 6.12); it
makes the rank conditions 6.13 hold for the free rigid-body modes and the undamped elastic modes.

DGKF two-Riccati solution (6.15-6.17) with R1 = D12^T D12, R2 = D21 D21^T (the book's normalised
case R1 = I, R2 = I after scaling u and y):
  X: A^T X + X A + X (g^-2 B1 B1^T - B2 R1^-1 B2^T) X + C1^T C1 = 0   (Hamiltonian H_inf, 6.15)
  Y: A Y + Y A^T + Y (g^-2 C1^T C1 - C2^T R2^-1 C2) Y + B1 B1^T = 0   (Hamiltonian J_inf, 6.15)
  F = -R1^-1 B2^T X, L = -Y C2^T R2^-1, Z = (I - g^-2 Y X)^-1,
  A_K = A + g^-2 B1 B1^T X + B2 F + Z L C2, B_K = -Z L, C_K = F          (6.16-6.17; erratum: the
  print of Theorem 6.1 in 6.2 drops L in Z L C2), existing iff X >= 0, Y >= 0 and rho(X Y) < g^2.
State feedback (the "state feedback" of Fig 6.1 / Eq 6.10): K = -R1^-1 B2^T X with the same X.

Time-varying parameters (6.18-6.22): M_s(gamma) = M_nom + sum_i delta_i E_i, |delta_i| <= 1; with
E_i = L_i R_i, w_Delta = Delta z_Delta, z_Delta = R q'' one gets q'' = M_nom^-1 (f - L w_Delta) and
the augmented plant w <- [w_Delta; w], z <- [z_Delta; z]; small gain: ||T_{z_Delta w_Delta}|| < 1
guarantees stability for every frozen ||Delta|| <= 1 (the repeated scalars are treated as one full
block: conservative).  That plant has D11 != 0 (z_Delta = R q'' feeds through), so its design uses
python-control's ``hinfsyn`` (SLICOT SB10AD, Glover-Doyle 1988, general D11); every result is
checked independently on the frozen-gamma grid (stability and the norm by :func:`hinf_norm`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla

__all__ = ["GenPlant", "mechanical_ss", "attitude_plant", "regularise", "ham_riccati", "dgkf",
           "DgkfResult", "bisect_gamma", "state_feedback", "lft", "closed_loop_ss", "hinf_norm",
           "hinfsyn_design", "sb10fd_controller", "sb10fd_design", "Controller", "is_stable", "uncertainty_basis",
           "augment_uncertainty", "mass_matrix", "slicot_norm", "d_scaling", "simulate_loop"]


@dataclass(frozen=True)
class GenPlant:
    """P = [A B1 B2; C1 D11 D12; C2 D21 0] (Eq 6.8-6.9, D22 = 0)."""

    A: np.ndarray
    B1: np.ndarray
    B2: np.ndarray
    C1: np.ndarray
    C2: np.ndarray
    D11: np.ndarray
    D12: np.ndarray
    D21: np.ndarray

    @property
    def dims(self):
        return self.A.shape[0], self.B1.shape[1], self.B2.shape[1], self.C1.shape[0], self.C2.shape[0]

    def packed(self):
        """(A, B, C, D) with B = [B1 B2], C = [C1; C2] (Eq 6.8)."""
        n, m1, m2, p1, p2 = self.dims
        B = np.hstack([self.B1, self.B2])
        C = np.vstack([self.C1, self.C2])
        D = np.block([[self.D11, self.D12], [self.D21, np.zeros((p2, m2))]])
        return self.A, B, C, D

    def to_control(self):
        import control
        return control.ss(*self.packed())


@dataclass(frozen=True)
class Controller:
    """K(s) = [Ak Bk; Ck Dk] from y to u."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray


def mass_matrix(J, D) -> np.ndarray:
    """M_s = [[J, D], [D^T, I]] (Eq 6.5) with J (r, r), D (r, n)."""
    J = np.atleast_2d(np.asarray(J, float))
    D = np.asarray(D, float).reshape(J.shape[0], -1)
    n = D.shape[1]
    return np.block([[J, D], [D.T, np.eye(n)]])


def mechanical_ss(M, C, K, F):
    """x = [q; q'], x' = A x + B u for M q'' + C q' + K q = F u (Eq 6.7)."""
    m = M.shape[0]
    Mi_K = np.linalg.solve(M, K)
    Mi_C = np.linalg.solve(M, C)
    A = np.block([[np.zeros((m, m)), np.eye(m)], [-Mi_K, -Mi_C]])
    B = np.vstack([np.zeros((m, F.shape[1])), np.linalg.solve(M, F)])
    return A, B


def attitude_plant(J, D, omega, zeta, *, w_theta, w_rate, w_u, w_d, n_theta, n_rate,
                   w_tip: float = 0.0, tip=None) -> GenPlant:
    """Generalised plant (6.9) of the small-angle model 6.1-6.7 (r = 1 or 3 axes, n modes).
    Weights are scalars (same on every axis).  ``tip`` (k, n): rows of tip displacement per
    unit modal coordinate, weighted by ``w_tip`` in z."""
    J = np.atleast_2d(np.asarray(J, float))
    r = J.shape[0]
    D = np.asarray(D, float).reshape(r, -1)
    n = D.shape[1]
    omega = np.asarray(omega, float)
    M = mass_matrix(J, D)
    Cs = np.diag(np.concatenate([np.zeros(r), 2 * zeta * omega]))
    Ks = np.diag(np.concatenate([np.zeros(r), omega**2]))
    F = np.vstack([np.eye(r), np.zeros((n, r))])
    A, B2 = mechanical_ss(M, Cs, Ks, F)
    N = A.shape[0]
    m = r + n
    Sel_th = np.zeros((r, N))
    Sel_th[:, :r] = np.eye(r)
    Sel_w = np.zeros((r, N))
    Sel_w[:, m:m + r] = np.eye(r)
    rows = [w_theta * Sel_th, w_rate * Sel_w]
    if w_tip > 0 and tip is not None:
        T = np.zeros((np.atleast_2d(tip).shape[0], N))
        T[:, r:r + n] = np.atleast_2d(tip)
        rows.append(w_tip * T)
    Cz = np.vstack(rows)
    C1 = np.vstack([Cz, np.zeros((r, N))])
    D12 = np.vstack([np.zeros((Cz.shape[0], r)), w_u * np.eye(r)])
    C2 = np.vstack([Sel_th, Sel_w])
    B1 = np.hstack([w_d * B2, np.zeros((N, 2 * r))])
    D21 = np.hstack([np.zeros((2 * r, r)), np.diag(np.r_[np.full(r, n_theta), np.full(r, n_rate)])])
    D11 = np.zeros((C1.shape[0], B1.shape[1]))
    return GenPlant(A, B1, B2, C1, C2, D11, D12, D21)


def regularise(P: GenPlant, eps: float) -> GenPlant:
    """The epsilon-regularised aided system (6.11-6.14), Q_b = Q_c = Q12 = Q21 = I (6.12)."""
    n, m1, m2, p1, p2 = P.dims
    se = np.sqrt(eps)
    B1 = np.hstack([P.B1, se * np.eye(n), np.zeros((n, p2))])
    C1 = np.vstack([P.C1, se * np.eye(n), np.zeros((m2, n))])
    D11 = np.zeros((p1 + n + m2, m1 + n + p2))
    D11[:p1, :m1] = P.D11
    D12 = np.vstack([P.D12, np.zeros((n, m2)), se * np.eye(m2)])
    D21 = np.hstack([P.D21, np.zeros((p2, n)), se * np.eye(p2)])
    return GenPlant(P.A, B1, P.B2, C1, P.C2, D11, D12, D21)


def ham_riccati(A, R, Q, tol: float = 1e-10, residual_tol: float = 1e-6):
    """Stabilising solution of A^T X + X A + X R X + Q = 0 from the stable invariant subspace of
    the Hamiltonian H = [[A, R], [-Q, -A^T]] (ordered real Schur form): X = Ric(H).
    Returns (X, info) or (None, info) when H has imaginary-axis eigenvalues or U11 is singular."""
    n = A.shape[0]
    H = np.block([[A, R], [-Q, -A.T]])
    ev = np.linalg.eigvals(H)
    scale = max(1.0, np.abs(ev).max())
    min_abs_real = float(np.abs(ev.real).min() / scale)
    info: dict[str, float | str] = {"min_abs_real": min_abs_real}
    if min_abs_real < tol:
        info["reason"] = "imaginary-axis eigenvalues"
        return None, info
    T, U, sdim = sla.schur(H, output="real", sort="lhp")
    if sdim != n:
        info["reason"] = f"{sdim} stable eigenvalues, expected {n}"
        return None, info
    U11, U21 = U[:n, :n], U[n:, :n]
    c = np.linalg.cond(U11)
    info["cond_U11"] = float(c)
    if c > 1e12:
        info["reason"] = "U11 singular (not in dom(Ric))"
        return None, info
    X = np.linalg.solve(U11.T, U21.T).T
    X = 0.5 * (X + X.T)
    res = A.T @ X + X @ A + X @ R @ X + Q
    residual = float(np.linalg.norm(res) / max(1.0, np.linalg.norm(Q), np.linalg.norm(X @ R @ X)))
    info["residual"] = residual
    if residual > residual_tol:
        info["reason"] = f"Riccati residual {residual:.2e}"
        return None, info
    return X, info


@dataclass
class DgkfResult:
    gamma: float
    X: np.ndarray
    Y: np.ndarray
    rho: float                 # spectral radius of X Y
    residual_X: float
    residual_Y: float
    K: Controller
    F: np.ndarray
    L: np.ndarray
    info: dict = field(default_factory=dict)


def _check_orthogonal(P: GenPlant, tol=1e-12):
    if np.abs(P.D11).max(initial=0) > tol:
        raise ValueError("dgkf: D11 must be 0 (use hinfsyn_design for a general D11)")
    if np.abs(P.D12.T @ P.C1).max() > tol * max(1, np.abs(P.C1).max()):
        raise ValueError("dgkf: D12^T C1 must be 0")
    if np.abs(P.B1 @ P.D21.T).max() > tol * max(1, np.abs(P.B1).max()):
        raise ValueError("dgkf: B1 D21^T must be 0")


def dgkf(P: GenPlant, gamma: float, psd_tol: float = 1e-9) -> DgkfResult | None:
    """Central H-infinity controller at level gamma (Eq 6.15-6.17); None if the level is not
    achievable (a Riccati fails, X or Y is not PSD, or rho(XY) >= gamma^2)."""
    _check_orthogonal(P)
    A, B1, B2, C1, C2 = P.A, P.B1, P.B2, P.C1, P.C2
    R1 = P.D12.T @ P.D12
    R2 = P.D21 @ P.D21.T
    g2 = gamma**-2
    X, ix = ham_riccati(A, g2 * B1 @ B1.T - B2 @ np.linalg.solve(R1, B2.T), C1.T @ C1)
    if X is None:
        return None
    Y, iy = ham_riccati(A.T, g2 * C1.T @ C1 - C2.T @ np.linalg.solve(R2, C2), B1 @ B1.T)
    if Y is None:
        return None
    ex, ey = np.linalg.eigvalsh(X), np.linalg.eigvalsh(Y)
    if ex.min() < -psd_tol * max(1, ex.max()) or ey.min() < -psd_tol * max(1, ey.max()):
        return None
    rho = float(np.abs(np.linalg.eigvals(X @ Y)).max())
    if rho >= gamma**2 * (1 - 1e-9):
        return None
    F = -np.linalg.solve(R1, B2.T @ X)
    L = -Y @ C2.T @ np.linalg.inv(R2)
    Z = np.linalg.inv(np.eye(A.shape[0]) - g2 * Y @ X)
    Ak = A + g2 * B1 @ B1.T @ X + B2 @ F + Z @ L @ C2
    K = Controller(Ak, -Z @ L, F, np.zeros((B2.shape[1], C2.shape[0])))
    return DgkfResult(gamma, X, Y, rho, ix["residual"], iy["residual"], K, F, L,
                      {"X": ix, "Y": iy, "min_eig_X": float(ex.min()), "min_eig_Y": float(ey.min())})


def state_feedback(P: GenPlant, gamma: float, psd_tol: float = 1e-9):
    """State-feedback H-infinity gain K = -R1^-1 B2^T X (u = K x) at level gamma, X from the
    H_inf Riccati of 6.15; returns (K, X, residual) or None."""
    if np.abs(P.D12.T @ P.C1).max() > 1e-12 * max(1, np.abs(P.C1).max()):
        raise ValueError("state_feedback: D12^T C1 must be 0")
    R1 = P.D12.T @ P.D12
    X, ix = ham_riccati(P.A, gamma**-2 * P.B1 @ P.B1.T - P.B2 @ np.linalg.solve(R1, P.B2.T), P.C1.T @ P.C1)
    if X is None:
        return None
    ex = np.linalg.eigvalsh(X)
    if ex.min() < -psd_tol * max(1, ex.max()):
        return None
    return -np.linalg.solve(R1, P.B2.T @ X), X, ix["residual"]


def bisect_gamma(feasible, lo: float, hi: float, rtol: float = 1e-4, max_iter: int = 200) -> float:
    """Smallest level gamma in [lo, hi] with feasible(gamma) true (bisection in log gamma);
    raises ValueError if hi is infeasible."""
    if not feasible(hi):
        raise ValueError(f"bisect_gamma: the upper level {hi:g} is not achievable")
    if feasible(lo):
        return lo
    for _ in range(max_iter):
        if hi / lo - 1 < rtol:
            return hi
        mid = np.sqrt(lo * hi)
        if feasible(mid):
            hi = mid
        else:
            lo = mid
    raise RuntimeError("bisect_gamma: no convergence")


def lft(A, B1, B2, C1, C2, D11, D12, D21, K: Controller):
    """Closed loop of P and u = K y (D22 = 0): (Acl, Bcl, Ccl, Dcl) from w to z; state [x; x_K]."""
    Dk = K.D
    Acl = np.block([[A + B2 @ Dk @ C2, B2 @ K.C], [K.B @ C2, K.A]])
    Bcl = np.vstack([B1 + B2 @ Dk @ D21, K.B @ D21])
    Ccl = np.hstack([C1 + D12 @ Dk @ C2, D12 @ K.C])
    Dcl = D11 + D12 @ Dk @ D21
    return Acl, Bcl, Ccl, Dcl


def closed_loop_ss(P: GenPlant, K: Controller):
    return lft(P.A, P.B1, P.B2, P.C1, P.C2, P.D11, P.D12, P.D21, K)


def is_stable(A, margin: float = 0.0) -> bool:
    return bool(np.linalg.eigvals(A).real.max() < -margin)


def _sigma_max(A, B, C, D, w):
    G = C @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, B) + D
    return float(np.linalg.svd(G, compute_uv=False)[0])


def hinf_norm(A, B, C, D, rtol: float = 1e-7, max_iter: int = 100) -> float:
    """H-infinity norm of a stable (A, B, C, D), independent of any design: the
    Boyd-Balakrishnan / Bruinsma-Steinbuch two-step iteration.  For a level g the Hamiltonian
    of g has imaginary-axis eigenvalues j w_k iff g < ||G||; the next lower bound is the largest
    sigma_max(G(j w)) at the midpoints of consecutive w_k.  inf if A is not stable."""
    if not is_stable(A):
        return np.inf
    ev = np.linalg.eigvals(A)
    freqs = np.unique(np.r_[0.0, np.abs(ev.imag), np.abs(ev)])
    lo = max([np.linalg.svd(D, compute_uv=False)[0] if D.size else 0.0]
             + [_sigma_max(A, B, C, D, w) for w in freqs])
    if lo == 0.0:
        return 0.0
    DtD = D.T @ D
    for _ in range(max_iter):
        g = lo * (1 + 2 * rtol)
        R = g * g * np.eye(D.shape[1]) - DtD
        Ri = np.linalg.inv(R)
        Ah = A + B @ Ri @ D.T @ C
        H = np.block([[Ah, B @ Ri @ B.T], [-C.T @ (np.eye(D.shape[0]) + D @ Ri @ D.T) @ C, -Ah.T]])
        e = np.linalg.eigvals(H)
        on = np.abs(e.real) < 1e-7 * max(1.0, np.abs(e).max())
        ws = np.unique(np.round(np.abs(e[on].imag), 12))
        if ws.size == 0:
            return float(g)
        mids = 0.5 * (ws[:-1] + ws[1:]) if ws.size > 1 else ws
        cand = max(_sigma_max(A, B, C, D, w) for w in np.r_[mids, ws])
        if cand <= g:
            return float(g)
        lo = cand
    raise RuntimeError("hinf_norm: no convergence")


def hinfsyn_design(P: GenPlant, gamma0: float | None = None, job: int = 1, gtol: float = 1e-6):
    """SLICOT SB10AD (gamma iteration and the Glover-Doyle 1988 controller, general D11), the
    routine behind python-control's ``hinfsyn``.  With ``gamma0`` None this is exactly
    ``control.hinfsyn`` (initial level 1e100); a finite ``gamma0`` (an admissible upper level)
    avoids the overflow SB10AD meets at 1e100 when D11 != 0.  Returns (Controller, gamma)."""
    n, m1, m2, p1, p2 = P.dims
    if gamma0 is None:
        import control
        K, CL, gam, rcond = control.hinfsyn(P.to_control(), p2, m2)
        return Controller(np.asarray(K.A), np.asarray(K.B), np.asarray(K.C), np.asarray(K.D)), float(gam)
    import slycot
    A, B, C, D = P.packed()
    out = slycot.sb10ad(n, m1 + m2, p1 + p2, m2, p2, float(gamma0), A, B, C, D, job=job, gtol=gtol)
    return Controller(out[1], out[2], out[3], out[4]), float(out[0])


def sb10fd_design(P: GenPlant, lo: float, hi: float, rtol: float = 1e-3):
    """Bisected level with SLICOT SB10FD (Glover-Doyle central controller at a fixed level,
    general D11): a level is accepted when SB10FD returns a controller, the closed loop is
    stable and its norm (SLICOT AB13DD) is below the level.  Used for the augmented (D11 != 0)
    plant, on which SB10AD's gamma iteration fails.
    Returns (Controller, gamma)."""
    def feasible(g):
        try:
            K = sb10fd_controller(P, g)
        except Exception:          # SLICOT: not admissible at this level
            return False
        cl = closed_loop_ss(P, K)
        return is_stable(cl[0]) and slicot_norm(*cl) < g

    g = bisect_gamma(feasible, lo, hi, rtol)
    return sb10fd_controller(P, g), g


def sb10fd_controller(P: GenPlant, gamma: float) -> Controller:
    """SLICOT SB10FD central controller at a fixed level gamma (for comparison with :func:`dgkf`)."""
    import slycot
    n, m1, m2, p1, p2 = P.dims
    A, B, C, D = P.packed()
    Ak, Bk, Ck, Dk, rcond = slycot.sb10fd(n, m1 + m2, p1 + p2, m2, p2, gamma, A, B, C, D)
    return Controller(Ak, Bk, Ck, Dk)


# ------------------------------------------------------------------ time-varying parameters
def uncertainty_basis(Ms_of_gamma, gamma_nom: float, n_fit: int = 24):
    """Structured decomposition (6.18-6.22) of M_s(gamma) = M0 + M1c cos g + M1s sin g + M2c cos 2g
    + M2s sin 2g (the form of Eq 3.4-3.5: J in 2 gamma, D in gamma):
    M_s(gamma) = M_s(gamma_nom) + sum_i delta_i(gamma) E_i with delta_i = (b_i(gamma) - b_i(gamma_nom)) / s_i,
    s_i = max_gamma |b_i(gamma) - b_i(gamma_nom)|, E_i = s_i M_i, so |delta_i| <= 1.
    Returns (M_nom, [E_i], delta(gamma) function, fit residual)."""
    gs = np.linspace(0, 2 * np.pi, n_fit, endpoint=False)
    basis = lambda g: np.array([1.0, np.cos(g), np.sin(g), np.cos(2 * g), np.sin(2 * g)])  # noqa: E731
    Bm = np.array([basis(g) for g in gs])
    Ms = np.array([Ms_of_gamma(g) for g in gs])
    coef, *_ = np.linalg.lstsq(Bm, Ms.reshape(len(gs), -1), rcond=None)
    fit = float(np.abs(Bm @ coef - Ms.reshape(len(gs), -1)).max() / np.abs(Ms).max())
    coef = coef.reshape(5, *Ms.shape[1:])
    b0 = basis(gamma_nom)
    gg = np.linspace(0, 2 * np.pi, 3601)
    dev = np.abs(np.array([basis(g) for g in gg]) - b0).max(axis=0)
    Es, idx = [], []
    for i in range(1, 5):
        if np.abs(coef[i]).max() > 1e-12 * np.abs(coef[0]).max():
            Es.append(dev[i] * coef[i])
            idx.append(i)
    M_nom = Ms_of_gamma(gamma_nom)

    def delta(g):
        return (basis(g)[idx] - b0[idx]) / dev[idx]

    return M_nom, Es, delta, fit


def _factor(E, tol=1e-10):
    """E = L R for symmetric E (eigen-decomposition, rank-revealing)."""
    lam, V = np.linalg.eigh(0.5 * (E + E.T))
    keep = np.abs(lam) > tol * max(1.0, np.abs(lam).max())
    s = np.sqrt(np.abs(lam[keep]))
    return V[:, keep] * (s * np.sign(lam[keep])), (V[:, keep] * s).T


def augment_uncertainty(P: GenPlant, M_nom, Es, r: int, radius: float = 1.0):
    """Augmented plant for the small-gain design: w <- [w_Delta; w], z <- [z_Delta; z] with
    z_Delta = R q'' and M_nom q'' = f - L w_Delta (guide 1.3); ``radius`` scales the uncertainty
    (|delta_i| <= radius).  P must be built on M_nom (its A, B rows of q'' are M_nom^-1 f).
    Returns (augmented GenPlant, size of the Delta block)."""
    Ls, Rs = zip(*[_factor(E) for E in Es])
    L = np.hstack(Ls) * np.sqrt(radius)
    R = np.vstack(Rs) * np.sqrt(radius)
    N = P.A.shape[0]
    m = N // 2
    Mi_L = np.linalg.solve(M_nom, L)
    # x' rows m: are q'' = (A x + B1 w + B2 u)[m:] - M_nom^-1 L w_Delta
    Bd = np.vstack([np.zeros((m, L.shape[1])), -Mi_L])
    A, B1, B2 = P.A, P.B1, P.B2
    Cd = R @ A[m:]
    Dd_d = R @ Bd[m:]
    Dd_w = R @ B1[m:]
    Dd_u = R @ B2[m:]
    k = L.shape[1]
    p1 = P.C1.shape[0]
    p2 = P.C2.shape[0]
    return GenPlant(A=A, B1=np.hstack([Bd, B1]), B2=B2, C1=np.vstack([Cd, P.C1]), C2=P.C2,
                    D11=np.block([[Dd_d, Dd_w], [np.zeros((p1, k)), P.D11]]),
                    D12=np.vstack([Dd_u, P.D12]), D21=np.hstack([np.zeros((p2, k)), P.D21])), k


def slicot_norm(A, B, C, D) -> float:
    """H-infinity (L-infinity) norm by SLICOT AB13DD (a second, independent norm computation);
    inf if A is not stable."""
    import slycot
    if not is_stable(A):
        return np.inf
    n, m, p = A.shape[0], B.shape[1], C.shape[0]
    gpeak, _ = slycot.ab13dd("C", "I", "S", "D", n, m, p, A, np.eye(n), B, C, D)
    return float(gpeak)


def d_scaling(D11_block, sizes, x0=None):
    """Constant block-diagonal scaling S = diag(s_i I_{r_i}) minimising ||S D11 S^-1|| (the
    Delta-Delta feedthrough; S commutes with Delta = diag(delta_i I_{r_i})).  Returns the
    (sum r_i,) diagonal of S and the scaled norm."""
    from scipy.optimize import minimize
    idx = np.repeat(np.arange(len(sizes)), sizes)

    def f(logs):
        s = np.exp(np.r_[0.0, logs])[idx]
        return np.linalg.norm((s[:, None] * D11_block) / s[None, :], 2)

    x0 = np.zeros(len(sizes) - 1) if x0 is None else x0
    r = minimize(f, x0, method="Nelder-Mead", options={"xatol": 1e-6, "fatol": 1e-9, "maxiter": 4000})
    s = np.exp(np.r_[0.0, r.x])[idx]
    return s, float(r.fun)


def simulate_loop(plant_rhs, measure, K: Controller, x0, t_eval, *, u_limit: float | None = None,
                  rtol: float = 1e-8, atol: float = 1e-10, max_step: float = np.inf):
    """Integrate [plant; controller] together (solve_ivp, LSODA... here DOP853): plant_rhs(t, x, u)
    -> x', measure(t, x) -> y, controller x_K' = A_K x_K + B_K y, u = C_K x_K + D_K y, clipped
    to +-u_limit (actuator saturation, componentwise).  Raises RuntimeError if the integrator
    fails.  Returns (t, X (nt, nx), XK (nt, nk), U (nt, nu))."""
    from scipy.integrate import solve_ivp
    nx = len(x0)
    nk = K.A.shape[0]

    def control_u(t, x, xk):
        u = K.C @ xk + K.D @ measure(t, x)
        if u_limit is not None:
            u = np.clip(u, -u_limit, u_limit)
        return u

    def f(t, s):
        x, xk = s[:nx], s[nx:]
        y = measure(t, x)
        u = K.C @ xk + K.D @ y
        if u_limit is not None:
            u = np.clip(u, -u_limit, u_limit)
        return np.concatenate([plant_rhs(t, x, u), K.A @ xk + K.B @ y])

    s0 = np.concatenate([np.asarray(x0, float), np.zeros(nk)])
    sol = solve_ivp(f, (t_eval[0], t_eval[-1]), s0, t_eval=t_eval, method="DOP853", rtol=rtol, atol=atol,
                    max_step=max_step)
    if sol.status != 0:
        raise RuntimeError(f"simulate_loop: solve_ivp failed: {sol.message}")
    S = sol.y.T
    X, XK = S[:, :nx], S[:, nx:]
    U = np.array([control_u(t, x, xk) for t, x, xk in zip(sol.t, X, XK)])
    return sol.t, X, XK, U
