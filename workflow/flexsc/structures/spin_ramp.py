"""Time-varying spin speed (book 4.3.2.3): the smart beam in a fixed reduced real basis.

With Omega = Omega(t) the FE equations in the rotating frame are

    M q'' + (D + Omega G1) q' + (K0 - Omega^2 K_Omega + (Omega'/2) G1) q = chi_a^T u,

the last stiffness term being the Euler (angular-acceleration) force m Omega' x r, which has
the skew operator of the Coriolis term 2 m Omega x r' (G1 is per unit Omega of the Coriolis
term, hence the 1/2).  The quasi-static loads of the eccentric mass (centrifugal Omega^2 f_c
and its Euler counterpart, the book's d) only shift the equilibrium and are left out, as in
the book's Fig 4.7 whose responses oscillate about zero.

The model is projected once on the first n_r mass-normalised real modes Phi0 of the
non-spinning beam: q = Phi0 eta, so every matrix is a fixed small matrix and the
Omega(t)-dependence is explicit (no re-computation of modes along the ramp):

    eta'' + (D_r + Omega G_r) eta' + (Lambda - Omega^2 K_r + (Omega'/2) G_r) eta = Phi0^T chi_a^T u.

The projection is verified against the full FE model in the tests.  The PPF compensator
(control_ppf) is appended with Omega-dependent K_c, C_c, G (scheduled) or fixed ones.
"""
from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

__all__ = ["RealReduced", "project", "ramp", "simulate_ramp", "simulate_full_fe", "static_tip_shape"]


class RealReduced:
    def __init__(self, mats, Phi0, D=None):
        P = Phi0
        self.Phi0 = P
        self.n = P.shape[1]
        self.M = P.T @ (mats.M @ P)
        self.G = P.T @ (mats.G1 @ P)
        self.K0 = P.T @ (mats.K0 @ P)
        self.KO = P.T @ (mats.K_Omega @ P)
        self.D = np.zeros((self.n, self.n)) if D is None else P.T @ D @ P
        self.Minv = np.linalg.inv(self.M)


def project(mats, n_r, D=None):
    import scipy.linalg as la

    _, Phi0 = la.eigh(mats.K0.toarray(), mats.M.toarray(), subset_by_index=[0, n_r - 1])
    return RealReduced(mats, Phi0, D)


def ramp(Omega_end, t_ramp):
    """(Omega(t), Omega'(t)) of a linear ramp from 0 to Omega_end over t_ramp, then constant."""
    def Om(t):
        return Omega_end * min(t / t_ramp, 1.0)

    def dOm(t):
        return Omega_end / t_ramp if t < t_ramp else 0.0
    return Om, dOm


def static_tip_shape(mats, tip_dof, value):
    """Static deflection under a tip load in the direction of tip_dof, scaled to ``value`` there."""
    import scipy.sparse.linalg as spla

    f = np.zeros(mats.M.shape[0])
    f[tip_dof] = 1.0
    q = spla.spsolve(mats.K0.tocsc(), f)
    return q * (value / q[tip_dof])


def simulate_ramp(rr: RealReduced, Om, dOm, q0, t_eval, Ba=None, Cs=None, ppf=None, rtol=1e-8, atol=1e-12,
                  damping=None, method: str = "RK45", substeps: int = 2):
    """Structure in the real basis (+ PPF filters).  ``ppf(Omega)`` -> (Kc, Cc, G) diagonals;
    Ba = Phi0^T chi_a^T (n_r, na), Cs = Ts gamma^-1 chi_s Phi0 (n_f, n_r).
    ``damping(Omega)`` -> (n_r, n_r) replaces the fixed rr.D (a spin-dependent damping matrix,
    e.g. complex-mode damping ratios at each speed).  ``method="magnus"``: the linear
    time-varying system y' = A(t) y by the exponential midpoint rule with ``substeps`` steps
    per output interval (fast for studies; checked against RK45 in the tests)."""
    n = rr.n
    eta0 = np.linalg.lstsq(rr.Phi0, q0, rcond=None)[0]
    nf = 0 if ppf is None else len(ppf(0.0)[0])
    y0 = np.concatenate([eta0, np.zeros(n), np.zeros(2 * nf)])
    Minv = rr.Minv
    Dof = (lambda Omega: rr.D) if damping is None else damping

    if method == "magnus":
        return _magnus_ramp(rr, Om, dOm, y0, t_eval, Ba, Cs, ppf, nf, Dof, substeps)

    def rhs(t, y):
        Omega, dOmega = Om(t), dOm(t)
        eta, deta = y[:n], y[n:2 * n]
        f = -(Dof(Omega) + Omega * rr.G) @ deta - (rr.K0 - Omega**2 * rr.KO + 0.5 * dOmega * rr.G) @ eta
        out = np.empty_like(y)
        out[:n] = deta
        if nf:
            Kc, Cc, G = ppf(Omega)
            xi, dxi = y[2 * n:2 * n + nf], y[2 * n + nf:]
            f = f + Ba @ (G * xi)
            out[2 * n:2 * n + nf] = dxi
            out[2 * n + nf:] = -Cc * dxi - Kc * xi + Kc * (Cs @ eta)
        out[n:2 * n] = Minv @ f
        return out

    sol = solve_ivp(rhs, (t_eval[0], t_eval[-1]), y0, t_eval=t_eval, rtol=rtol, atol=atol, method="RK45")
    if not sol.success:
        raise RuntimeError(f"spin-ramp integration failed: {sol.message}")
    Y = sol.y.T
    q = Y[:, :n] @ rr.Phi0.T
    u = None
    if nf:
        u = np.array([ppf(Om(t))[2] * Y[k, 2 * n:2 * n + nf] for k, t in enumerate(t_eval)])
    return q, u


def _magnus_ramp(rr, Om, dOm, y0, t_eval, Ba, Cs, ppf, nf, Dof, substeps):
    import scipy.linalg as la

    n = rr.n
    Minv = rr.Minv
    N = y0.size

    def A(t):
        Omega, dOmega = Om(t), dOm(t)
        M = np.zeros((N, N))
        M[:n, n:2 * n] = np.eye(n)
        M[n:2 * n, :n] = -Minv @ (rr.K0 - Omega**2 * rr.KO + 0.5 * dOmega * rr.G)
        M[n:2 * n, n:2 * n] = -Minv @ (Dof(Omega) + Omega * rr.G)
        if nf:
            Kc, Cc, G = ppf(Omega)
            M[n:2 * n, 2 * n:2 * n + nf] = Minv @ (Ba * G)
            M[2 * n:2 * n + nf, 2 * n + nf:] = np.eye(nf)
            M[2 * n + nf:, :n] = Kc[:, None] * Cs
            M[2 * n + nf:, 2 * n:2 * n + nf] = -np.diag(Kc)
            M[2 * n + nf:, 2 * n + nf:] = -np.diag(Cc)
        return M

    Y = np.empty((len(t_eval), N))
    Y[0] = y = y0
    for k in range(1, len(t_eval)):
        h = (t_eval[k] - t_eval[k - 1]) / substeps
        for j in range(substeps):
            y = la.expm(h * A(t_eval[k - 1] + (j + 0.5) * h)) @ y
        Y[k] = y
    if not np.all(np.isfinite(Y)):
        raise RuntimeError("spin-ramp integration (magnus) produced non-finite states")
    q = Y[:, :n] @ rr.Phi0.T
    u = None
    if nf:
        u = np.array([ppf(Om(t))[2] * Y[k, 2 * n:2 * n + nf] for k, t in enumerate(t_eval)])
    return q, u


def simulate_full_fe(mats, Om, dOm, q0, t_eval, D=None, substeps: int = 4):
    """Reference: the full FE model, same equations, no projection (open loop), by the
    second-order Magnus (exponential midpoint) integrator y <- expm(h A(t + h/2)) y with
    ``substeps`` steps per output interval (explicit integrators are useless here: the full
    model's highest frequencies make it stiff)."""
    import scipy.linalg as la

    M, G1, K0, KO = (X.toarray() for X in (mats.M, mats.G1, mats.K0, mats.K_Omega))
    N = M.shape[0]
    Minv = np.linalg.inv(M)
    Dd = np.zeros((N, N)) if D is None else np.asarray(D)

    def A(t):
        Omega, dOmega = Om(t), dOm(t)
        return np.block([[np.zeros((N, N)), np.eye(N)],
                         [-Minv @ (K0 - Omega**2 * KO + 0.5 * dOmega * G1), -Minv @ (Dd + Omega * G1)]])

    y = np.concatenate([q0, np.zeros(N)])
    out = np.empty((len(t_eval), N))
    out[0] = q0
    for k in range(1, len(t_eval)):
        h = (t_eval[k] - t_eval[k - 1]) / substeps
        for j in range(substeps):
            y = la.expm(h * A(t_eval[k - 1] + (j + 0.5) * h)) @ y
        out[k] = y[:N]
    return out
