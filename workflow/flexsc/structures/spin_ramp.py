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

Two backends of :func:`simulate_ramp`, the same equations and integrators:
``backend="reference"`` evaluates the right-hand side in Python (solve_ivp's RK45, or the
exponential midpoint rule with scipy's expm per substep); ``backend="fast"``
(:mod:`flexsc.structures.spin_ramp_fast`, numba) needs the spin profile of :func:`ramp`, the
damping as a :class:`DampingSchedule` (or the fixed rr.D) and the PPF law as a
:class:`PPFSchedule` (tables on a spin grid: the form the workflow uses), compiles the
right-hand side from those arrays and runs scipy's RK45 step for step, or the exponential
midpoint rule with the exponential's action by a truncated Taylor series (Al-Mohy & Higham), so
that both backends agree to rounding: the same RK45 evaluation count (tested), tip responses
within 1e-14 to 1e-9 of their peak for RK45 (rounding, amplified in the open loop by the step
control) and 1e-13 for the midpoint rule, 25-35 x (RK45) and ~10 x (midpoint) faster on the
default 4.3.2.3 case.  ``backend="auto"`` (default) takes the fast one when the inputs are such
tables.
"""
from __future__ import annotations

from bisect import bisect_left, bisect_right

import numpy as np

from ..core.errors import NumericalFailure, check_solve_ivp

__all__ = ["RealReduced", "project", "ramp", "RampOmega", "RampRate", "interp_rows", "PPFSchedule",
           "DampingSchedule", "FULL_EQUIVALENT", "ramp_damping_schedule", "patch_influence", "simulate_ramp",
           "simulate_full_fe", "static_tip_shape"]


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


class RampOmega:
    """Omega(t) = Omega_end min(t / t_ramp, 1): a linear ramp from 0 over t_ramp, then constant."""
    __slots__ = ("Omega_end", "t_ramp")

    def __init__(self, Omega_end, t_ramp):
        self.Omega_end, self.t_ramp = float(Omega_end), float(t_ramp)

    def __call__(self, t):
        return self.Omega_end * min(t / self.t_ramp, 1.0)


class RampRate(RampOmega):
    """Omega'(t) of :class:`RampOmega`: Omega_end / t_ramp before t_ramp, 0 from t_ramp on."""
    __slots__ = ()

    def __call__(self, t):
        return self.Omega_end / self.t_ramp if t < self.t_ramp else 0.0


def ramp(Omega_end, t_ramp):
    """(Omega(t), Omega'(t)) of a linear ramp from 0 to Omega_end over t_ramp, then constant."""
    return RampOmega(Omega_end, t_ramp), RampRate(Omega_end, t_ramp)


def interp_rows(x: float, xp, fp) -> np.ndarray:
    """``[np.interp(x, xp, fp[:, j]) for j]`` for a scalar ``x`` in one call, with numpy's own
    formula (fp[j] + slope (x - xp[j]), ends held): equal to it bit for bit, about 20 x cheaper
    inside a right-hand side."""
    x = float(x)
    if x <= xp[0]:
        return np.array(fp[0], dtype=float)
    if x >= xp[-1]:
        return np.array(fp[-1], dtype=float)
    j = bisect_right(xp, x) - 1
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    return slope * (x - xp[j]) + fp[j]


class PPFSchedule:
    """PPF law on a spin grid (book 4.3.1, gain scheduling, Eq 4.50-4.51): filter frequencies
    W (n_grid, n_f) and gains G (n_grid, n_f) interpolated linearly in Omega (:func:`interp_rows`,
    held beyond the grid), K_c = omega^2, C_c = 2 zeta_c omega.  One grid point: the invariable
    law.  ``law(Omega)`` -> (K_c, C_c, G) diagonals, the ``ppf`` argument of :func:`simulate_ramp`."""

    def __init__(self, Omega, W, G, zeta_c):
        self.Omega = np.array(Omega, dtype=float).reshape(-1)
        self.W = np.array(W, dtype=float).reshape(self.Omega.size, -1)
        self.G = np.array(G, dtype=float).reshape(self.W.shape)
        if np.any(np.diff(self.Omega) <= 0):
            raise ValueError(f"PPF schedule grid {self.Omega} not strictly increasing")
        self.zeta_c = float(zeta_c)
        self.knots = self.Omega.tolist()

    @classmethod
    def invariable(cls, W, G, zeta_c):
        """The law fixed at the first grid point (W[0], G[0])."""
        return cls([0.0], np.asarray(W)[:1], np.asarray(G)[:1], zeta_c)

    def __call__(self, Om):
        w, g = interp_rows(Om, self.knots, self.W), interp_rows(Om, self.knots, self.G)
        return w**2, 2 * self.zeta_c * w, g

    def gains(self, Omegas) -> np.ndarray:
        """G at each of ``Omegas`` (len, n_f): the rows of __call__(Omega)[2] (np.interp, which
        interp_rows equals bit for bit)."""
        x = np.asarray(Omegas, dtype=float)
        return np.column_stack([np.interp(x, self.Omega, self.G[:, j]) for j in range(self.G.shape[1])])


class DampingSchedule:
    """damping(Omega) -> D (n_r, n_r): matrices Ds (n_grid, n_r, n_r) on a spin grid interpolated
    linearly in Omega (the ends held); one grid point: a fixed matrix.  The ``damping`` argument
    of :func:`simulate_ramp`."""

    def __init__(self, Omega, Ds):
        self.Omega = np.array(Omega, dtype=float).reshape(-1)
        self.Ds = np.array(Ds, dtype=float)
        if self.Ds.ndim != 3 or self.Ds.shape[0] != self.Omega.size:
            raise ValueError(f"damping tables {self.Ds.shape} do not match the grid {self.Omega.shape}")
        if np.any(np.diff(self.Omega) <= 0):
            raise ValueError(f"damping grid {self.Omega} not strictly increasing")
        self.knots = self.Omega.tolist()

    def __call__(self, Om):
        knots = self.knots
        if len(knots) == 1:
            return self.Ds[0]
        # = clip(searchsorted(grid, Om) - 1, 0, n - 2) and clip(a, 0, 1), on Python floats (the
        # right-hand side calls this at every evaluation)
        j = min(max(bisect_left(knots, Om) - 1, 0), len(knots) - 2)
        a = min(max((Om - knots[j]) / (knots[j + 1] - knots[j]), 0.0), 1.0)
        return (1 - a) * self.Ds[j] + a * self.Ds[j + 1]


#: the full-model equivalent of each damping model of the reduced complex-mode model
#: (structures.smart_beam.DAMPING_MODELS): the real basis needs a damping matrix
FULL_EQUIVALENT = {"complex_reduced": "complex_full", "complex_rate": "complex_rate_full"}


def ramp_damping_schedule(mats, rr: RealReduced, damping_model: str, zeta: float, n_match: int, grid):
    """The structural damping along a spin ramp in the real basis, the ``damping`` argument of
    :func:`simulate_ramp`.

    Parameters
    ----------
    mats : BeamMatrices
        The FE matrices of the smart beam.
    rr : RealReduced
        The real reduced basis (:func:`project`).
    damping_model : str
        One of structures.smart_beam.DAMPING_MODELS; the reduced-model ones are taken as their
        full-model equivalents (:data:`FULL_EQUIVALENT`).
    zeta : float
        Damping ratio (a decay rate [1/s] for the ``*rate*`` models).
    n_match : int
        Complex modes whose ratio structures.smart_beam.spinning_modal_damping sets.
    grid : array_like
        Spin speeds [rad/s] of the table, strictly increasing.

    Returns
    -------
    DampingSchedule or None
        None for ``nonspinning`` (the fixed rr.D); otherwise the full-model D(Omega) of
        spinning_modal_damping on ``grid``, projected (Phi0^T D Phi0) and interpolated linearly
        in Omega.
    """
    from .smart_beam import spinning_modal_damping

    model = FULL_EQUIVALENT.get(damping_model, damping_model)
    if model == "nonspinning":
        return None
    if model not in ("complex_full", "complex_rate_full"):
        raise ValueError(f"damping model {damping_model!r}: allowed nonspinning, {', '.join(FULL_EQUIVALENT)}, "
                         f"{', '.join(FULL_EQUIVALENT.values())}")
    Ds = np.array([rr.Phi0.T @ spinning_modal_damping(mats, Om, zeta, n_match, rate=model == "complex_rate_full")[0]
                   @ rr.Phi0 for Om in grid])
    return DampingSchedule(grid, Ds)


def patch_influence(sb, rr: RealReduced, actuators, sensors, Ta, Ts):
    """(Ba, Cs): the PPF pairs' patches in the real basis, Ba = Phi0^T chi_a^T Ta (n_r, n_f) and
    Cs = Ts gamma^-1 chi_s Phi0 (n_f, n_r) (Eq 2.78, 2.86; ``Ta``, ``Ts`` of control.ppf.ppf_maps),
    the ``Ba``, ``Cs`` arguments of :func:`simulate_ramp`.  ``sb`` a structures.smart_beam.SmartBeam,
    ``actuators``, ``sensors`` its patch names in filter order."""
    ia, isn = sb.rows("actuator", actuators), sb.rows("sensor", sensors)
    Ba = rr.Phi0.T @ sb.chi[ia].T @ Ta
    Cs = Ts @ (sb.chi[isn] / sb.gamma[isn, None]) @ rr.Phi0
    return Ba, Cs


def static_tip_shape(mats, tip_dof, value):
    """Static deflection under a tip load in the direction of tip_dof, scaled to ``value`` there."""
    import scipy.sparse.linalg as spla

    f = np.zeros(mats.M.shape[0])
    f[tip_dof] = 1.0
    q = spla.spsolve(mats.K0.tocsc(), f)
    return q * (value / q[tip_dof])


def simulate_ramp(rr: RealReduced, Om, dOm, q0, t_eval, Ba=None, Cs=None, ppf=None, rtol=1e-8, atol=1e-12,
                  damping=None, method: str = "RK45", substeps: int = 2, backend: str = "auto"):
    """Structure in the real basis (+ PPF filters).  ``ppf(Omega)`` -> (Kc, Cc, G) diagonals;
    Ba = Phi0^T chi_a^T (n_r, na), Cs = Ts gamma^-1 chi_s Phi0 (n_f, n_r).
    ``damping(Omega)`` -> (n_r, n_r) replaces the fixed rr.D (a spin-dependent damping matrix,
    e.g. complex-mode damping ratios at each speed).  ``method="magnus"``: the linear
    time-varying system y' = A(t) y by the exponential midpoint rule with ``substeps`` steps
    per output interval (fast for studies; checked against RK45 in the tests).
    ``backend`` (module docstring): "reference", "fast" (raises ValueError unless Om, dOm are
    those of :func:`ramp`, ``ppf`` is None or a :class:`PPFSchedule` and ``damping`` None or a
    :class:`DampingSchedule`) or "auto" (fast when possible).  A failed integration raises
    :class:`~flexsc.core.errors.NumericalFailure`.  Returns (q (len(t), N) physical DOFs, voltages
    G xi (len(t), n_f) or None)."""
    n = rr.n
    eta0 = np.linalg.lstsq(rr.Phi0, q0, rcond=None)[0]
    nf = 0 if ppf is None else len(ppf(0.0)[0])
    y0 = np.concatenate([eta0, np.zeros(n), np.zeros(2 * nf)])
    if method not in ("RK45", "magnus"):
        raise ValueError(f"method {method!r}: allowed 'RK45' or 'magnus'")
    if backend not in ("auto", "fast", "reference"):
        raise ValueError(f"backend {backend!r}: allowed 'auto', 'fast' or 'reference'")
    tabulated = _tabulated(Om, dOm, ppf, damping)
    if backend == "fast" and not tabulated:
        raise ValueError("backend 'fast' needs Om, dOm of spin_ramp.ramp, ppf None or a PPFSchedule and damping "
                         "None or a DampingSchedule")
    t_eval = np.asarray(t_eval, dtype=float)
    if backend != "reference" and tabulated:
        Y = _simulate_fast(rr, Om, y0, t_eval, Ba, Cs, ppf, nf, damping, method, substeps, rtol, atol)
    else:
        Dof = (lambda Omega: rr.D) if damping is None else damping
        if method == "magnus":
            Y = _magnus_ramp(rr, Om, dOm, y0, t_eval, Ba, Cs, ppf, nf, Dof, substeps)
        else:
            Y = _rk45_ramp(rr, Om, dOm, y0, t_eval, Ba, Cs, ppf, nf, Dof, rtol, atol)
    q = Y[:, :n] @ rr.Phi0.T
    u = None
    if nf and isinstance(ppf, PPFSchedule):
        u = ppf.gains([Om(t) for t in t_eval]) * Y[:, 2 * n:2 * n + nf]
    elif nf:
        u = np.array([ppf(Om(t))[2] * Y[k, 2 * n:2 * n + nf] for k, t in enumerate(t_eval)])
    return q, u


def _tabulated(Om, dOm, ppf, damping) -> bool:
    """True if the compiled backend can take these inputs (module docstring)."""
    ramp_pair = (type(Om) is RampOmega and type(dOm) is RampRate
                 and (Om.Omega_end, Om.t_ramp) == (dOm.Omega_end, dOm.t_ramp))
    return (ramp_pair and (ppf is None or isinstance(ppf, PPFSchedule))
            and (damping is None or isinstance(damping, DampingSchedule)))


def _rk45_ramp(rr, Om, dOm, y0, t_eval, Ba, Cs, ppf, nf, Dof, rtol, atol):
    """Reference: solve_ivp's RK45 on the Python right-hand side."""
    from scipy.integrate import solve_ivp

    n = rr.n
    Minv = rr.Minv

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
    check_solve_ivp(sol, "spin-ramp integration (RK45)", rtol=rtol, atol=atol)
    return sol.y.T


def _first_order_matrix(rr, Omega, dOmega, Ba, Cs, ppf, nf, D):
    """A(Omega, Omega') of y' = A y, y = [eta; eta'; xi; xi'] (module docstring and Eq 4.50)."""
    n = rr.n
    Minv = rr.Minv
    N = 2 * n + 2 * nf
    M = np.zeros((N, N))
    M[:n, n:2 * n] = np.eye(n)
    M[n:2 * n, :n] = -Minv @ (rr.K0 - Omega**2 * rr.KO + 0.5 * dOmega * rr.G)
    M[n:2 * n, n:2 * n] = -Minv @ (D + Omega * rr.G)
    if nf:
        Kc, Cc, G = ppf(Omega)
        M[n:2 * n, 2 * n:2 * n + nf] = Minv @ (Ba * G)
        M[2 * n:2 * n + nf, 2 * n + nf:] = np.eye(nf)
        M[2 * n + nf:, :n] = Kc[:, None] * Cs
        M[2 * n + nf:, 2 * n:2 * n + nf] = -np.diag(Kc)
        M[2 * n + nf:, 2 * n + nf:] = -np.diag(Cc)
    return M


def _magnus_ramp(rr, Om, dOm, y0, t_eval, Ba, Cs, ppf, nf, Dof, substeps):
    """Reference: the exponential midpoint rule with scipy's expm per substep."""
    import scipy.linalg as la

    def A(t):
        Omega = Om(t)
        return _first_order_matrix(rr, Omega, dOm(t), Ba, Cs, ppf, nf, Dof(Omega))

    Y = np.empty((len(t_eval), y0.size))
    Y[0] = y = y0
    for k in range(1, len(t_eval)):
        h = (t_eval[k] - t_eval[k - 1]) / substeps
        for j in range(substeps):
            y = la.expm(h * A(t_eval[k - 1] + (j + 0.5) * h)) @ y
        Y[k] = y
    if not np.all(np.isfinite(Y)):
        raise NumericalFailure("spin-ramp integration (magnus) produced non-finite states", {"substeps": substeps})
    return Y


def _fast_args(rr, Om, Ba, Cs, ppf, nf, damping) -> tuple:
    """The arrays of the compiled kernels (spin_ramp_fast.rk45 / magnus, after their first arguments)
    from the spin profile, the damping and PPF tables and the model."""
    n = rr.n
    if damping is None:
        Dg, Ds = np.zeros(1), rr.D[None]
    else:
        Dg, Ds = damping.Omega, damping.Ds
    if nf:
        Pg, W, Gt, zc = ppf.Omega, ppf.W, ppf.G, ppf.zeta_c
        Ba_, Cs_ = np.asarray(Ba, dtype=float), np.asarray(Cs, dtype=float)
    else:
        Pg, W, Gt, zc = np.zeros(1), np.zeros((1, 0)), np.zeros((1, 0)), 0.0
        Ba_, Cs_ = np.zeros((n, 0)), np.zeros((0, n))
    c = np.ascontiguousarray
    return (float(Om.Omega_end), float(Om.t_ramp), c(rr.Minv), c(rr.G), c(rr.K0), c(rr.KO), c(Dg, dtype=float),
            c(Ds, dtype=float), c(Pg, dtype=float), c(W, dtype=float), c(Gt, dtype=float), float(zc), c(Ba_), c(Cs_))


def _balancing(rr, Om, Ba, Cs, ppf, nf, damping, t) -> np.ndarray:
    """Diagonal scaling S (powers of 2, so S^-1 A S is exact) balancing A at time t (LAPACK
    dgebal via scipy.linalg.matrix_balance): the magnus kernel works on S^-1 A S.  The structure
    of A, which sets the scaling, does not change along the ramp."""
    import scipy.linalg as la

    D = rr.D if damping is None else damping(Om(t))
    A = _first_order_matrix(rr, Om(t), 0.0, Ba, Cs, ppf, nf, D)
    if not np.all(np.isfinite(A)):
        raise NumericalFailure("spin-ramp integration (compiled magnus): the system matrix is not finite", {})
    _, (bal, _) = la.matrix_balance(A, permute=False, separate=True)
    return np.ascontiguousarray(bal, dtype=float)


def _simulate_fast(rr, Om, y0, t_eval, Ba, Cs, ppf, nf, damping, method, substeps, rtol, atol):
    """The compiled backend (flexsc.structures.spin_ramp_fast) on the tables of ``ppf`` and ``damping``."""
    from . import spin_ramp_fast as fast

    if t_eval.ndim != 1 or t_eval.size == 0 or np.any(np.diff(t_eval) < 0):
        raise ValueError("t_eval must be a non-empty sorted 1-D array")
    args = _fast_args(rr, Om, Ba, Cs, ppf, nf, damping)
    if method == "RK45":
        Y, nfev, status = fast.rk45(t_eval, y0, float(rtol), float(atol), *args)
        if status != 0:
            raise NumericalFailure(f"spin-ramp integration (compiled RK45) failed: required step size is less than "
                                   f"spacing between numbers (after {nfev} evaluations)", {"rtol": rtol, "atol": atol})
    else:
        bal = _balancing(rr, Om, Ba, Cs, ppf, nf, damping, t_eval[-1])
        Y, _, _ = fast.magnus(t_eval, y0, int(substeps), bal, *args)
    if not np.all(np.isfinite(Y)):
        raise NumericalFailure(f"spin-ramp integration (compiled {method}) produced non-finite states",
                               {"rtol": rtol, "atol": atol, "substeps": substeps})
    return Y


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
