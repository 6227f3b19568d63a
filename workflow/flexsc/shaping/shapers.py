"""Input shaping for slew maneuvers of flexible spacecraft (book chapter 5).

Classic shapers (Singer & Seering 1990; Singhose; Vaughan, Yano & Singhose 2008) and the
book's variable-amplitude shapers for time-varying systems (Eq 5.16-5.47).

Residual vibration.  A mode eta'' + 2 zeta omega eta' + omega^2 eta = f(t) driven by a
sequence of impulses (or, equivalently for a staircase input, of step increments) f_i at
times t_i is at rest after the sequence iff

    R(s) = sum_i f_i exp(-s t_i) = 0,      s = -zeta omega + i omega_d,

and the residual amplitude relative to a single unit impulse is |R(s)| exp(-zeta omega t_N)
(the percentage residual vibration V of a shaper, whose amplitudes sum to one).  ZVD and
ZVDD add R'(s) = 0 and R''(s) = 0: the insensitivity to frequency errors.

Variable-amplitude (VA) shapers.  The maneuver time is cut into n_int intervals of dt; the
body angular acceleration is a = chi * a0 with chi constant in each interval (Eq 5.18-5.19);
the modal force in interval k is F_k = -D(t_k)^T a_k (Eq 5.21) and its increments
f_k = F_k - F_{k-1} (Eq 5.22-5.23) must satisfy the zero-vibration conditions for every
designed mode.  Two formulations are offered:

* ``"book"`` (Eq 5.17, 5.24): the mode's damped period is rounded to m_p whole intervals;
  for even m_p the increments half a period apart (k, k + m_p/2, ...) must cancel with
  alternating signs, for odd m_p those a whole period apart must cancel (weighted by the
  damping decay): a sufficient condition with m_p/2 or m_p equations per mode.
  VA-ZVD/ZVDD add the same conditions on t f and t^2 f, the derivative constraints that
  make each class's sequence divisible by the ZVD/ZVDD impulse polynomial (Eq 5.33-5.47).  The
  rounding error of T_p = m_p dt is reported, and its effect shows in the exact residual.
* ``"exact"``: R(s_p) = 0 (and R', R'' for ZVD/ZVDD) at the exact poles, 2, 4 or 6 real
  equations per mode and no rounding.

The attitude end-state constraint (Eq 5.25-5.29) propagates the attitude quaternion
through the intervals with the norm-preserving Cayley form of the book's transition
matrix I + 1/2 Omega(omega_k) dt, and the rates return to zero; the objective is the
smoothness function of Eq 5.30.  The problem is solved by SQP (scipy SLSQP) with analytic
Jacobians for every constraint.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from math import comb
from typing import Callable

import numpy as np

from ..spacecraft.kinematics import omega_matrix, quat_conjugate, quat_multiply

__all__ = ["Shaper", "damping_factor", "zv", "zvd", "zvdd", "classic_shaper", "convolve",
           "residual_vibration", "shape_signal", "eigenaxis_bang_bang", "VAProblem", "VAResult",
           "solve_va_shaper", "propagate_quaternion", "modal_forces"]


# ---------------------------------------------------------------------------
# classic shapers
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Shaper:
    """An impulse sequence: amplitudes (sum 1 for a unity-gain shaper) at times [s]."""

    amplitudes: np.ndarray
    times: np.ndarray

    @property
    def duration(self) -> float:
        return float(self.times[-1] - self.times[0])


def damping_factor(zeta: float) -> float:
    """K = exp(-zeta pi / sqrt(1 - zeta^2)) (Eq 5.32, 5.41)."""
    if not 0.0 <= zeta < 1.0:
        raise ValueError(f"damping ratio must be in [0, 1), got {zeta}")
    return float(np.exp(-zeta * np.pi / np.sqrt(1.0 - zeta**2)))


def classic_shaper(order: int, omega: float, zeta: float = 0.0) -> Shaper:
    """ZV (order 1), ZVD (2), ZVDD (3): binomial impulses in K at half damped periods."""
    if omega <= 0:
        raise ValueError(f"omega must be > 0, got {omega}")
    K = damping_factor(zeta)
    amps = np.array([comb(order, k) for k in range(order + 1)], dtype=float) * K ** np.arange(order + 1)
    half = np.pi / (omega * np.sqrt(1.0 - zeta**2))
    return Shaper(amplitudes=amps / amps.sum(), times=half * np.arange(order + 1))


def zv(omega: float, zeta: float = 0.0) -> Shaper:
    return classic_shaper(1, omega, zeta)


def zvd(omega: float, zeta: float = 0.0) -> Shaper:
    return classic_shaper(2, omega, zeta)


def zvdd(omega: float, zeta: float = 0.0) -> Shaper:
    return classic_shaper(3, omega, zeta)


def convolve(*shapers: Shaper) -> Shaper:
    """Multi-mode shaper: the convolution of the impulse sequences (times add, amplitudes
    multiply); coincident impulses are merged."""
    amps, times = np.array([1.0]), np.array([0.0])
    for s in shapers:
        amps = np.outer(amps, s.amplitudes).ravel()
        times = np.add.outer(times, s.times).ravel()
    key = np.round(times, 12)
    uniq, inv = np.unique(key, return_inverse=True)
    merged = np.zeros(uniq.size)
    np.add.at(merged, inv, amps)
    return Shaper(amplitudes=merged, times=uniq)


def residual_vibration(amplitudes, times, omega, zeta: float = 0.0) -> np.ndarray:
    """Percentage residual vibration V(omega, zeta) of an impulse sequence, relative to a
    single impulse of the same total amplitude (vectorised over omega)."""
    A = np.asarray(amplitudes, dtype=float)
    t = np.asarray(times, dtype=float)
    w = np.atleast_1d(np.asarray(omega, dtype=float))[:, None]
    wd = w * np.sqrt(1.0 - zeta**2)
    decay = np.exp(zeta * w * (t - t[-1]))
    C = (A * decay * np.cos(wd * t)).sum(axis=1)
    S = (A * decay * np.sin(wd * t)).sum(axis=1)
    V = 100.0 * np.hypot(C, S) / abs(A.sum())
    return V if np.ndim(omega) else V[0]


def shape_signal(t: np.ndarray, u: np.ndarray, shaper: Shaper) -> np.ndarray:
    """Convolve a sampled command u(t) with a shaper (linear interpolation between samples,
    zero before the start and the last value held after the end)."""
    out = np.zeros_like(np.asarray(u, dtype=float))
    for a, tau in zip(shaper.amplitudes, shaper.times):
        out += a * np.interp(t - tau, t, u, left=0.0, right=u[-1])
    return out


# ---------------------------------------------------------------------------
# attitude end state (Eq 5.25-5.29)
# ---------------------------------------------------------------------------
# Quaternions in and out of this module are the package's: scalar first, Hamilton, body ->
# inertial (flexsc.spacecraft.kinematics).  The solver of the end-state constraint keeps them
# in its own component order u = [q1, q2, q3, q0] (vector first), converted once on entry and
# back on exit: the sums of its 4 x 4 Cayley transitions and of the constraint rows run in this
# order, and the SQP's designs depend on their last bit.
_VF = np.array([1, 2, 3, 0])          # u = q[_VF]
_SF = np.array([3, 0, 1, 2])          # q = u[_SF]


def _omega_basis() -> np.ndarray:
    """Omega(e_c) of ``kinematics.omega_matrix`` for the three body axes, in the solver's order
    (3, 4, 4): Omega is linear in w."""
    return np.stack([omega_matrix(e)[np.ix_(_VF, _VF)] for e in np.eye(3)])


def propagate_quaternion(rates: np.ndarray, dt: float, q0: np.ndarray, jacobian: bool = False):
    """Propagate the attitude q0 (scalar first) through intervals of constant body rate
    ``rates`` (n, 3) with the Cayley transition E_k = (I - X_k)^-1 (I + X_k),
    X_k = Omega(w_k) dt / 4: the norm-preserving, second-order form of the book's
    I + 1/2 Omega(w_k) dt (Eq 5.26-5.28).

    Returns q_end (scalar first), and with ``jacobian`` also d q_end / d w_k of shape (n, 4, 3).
    """
    out = _propagate(rates, dt, np.asarray(q0, float)[_VF], jacobian)
    return (out[0][_SF], out[1][:, _SF]) if jacobian else out[_SF]


def _propagate(rates: np.ndarray, dt: float, u0: np.ndarray, jacobian: bool = False):
    """:func:`propagate_quaternion` in the solver's order u = [q1, q2, q3, q0] (in and out)."""
    basis = _omega_basis()
    n = rates.shape[0]
    X = np.einsum("kc,cij->kij", rates, basis) * (dt / 4.0)
    I4 = np.eye(4)
    inv = np.linalg.inv(I4 - X)
    E = inv @ (I4 + X)
    prefix = np.empty((n + 1, 4))
    prefix[0] = u0
    for k in range(n):
        prefix[k + 1] = E[k] @ prefix[k]
    if not jacobian:
        return prefix[-1]
    suffix = np.empty((n + 1, 4, 4))
    suffix[n] = I4
    for k in range(n - 1, -1, -1):
        suffix[k] = suffix[k + 1] @ E[k]
    # d E_k = (I - X_k)^-1 dX_k (E_k + I),  dX_k = Omega(e_c) dt / 4
    dE = np.einsum("kij,cjl,klm->kcim", inv, basis * (dt / 4.0), E + I4)
    J = np.einsum("kij,kcjl,kl->kic", suffix[1:], dE, prefix[:-1])
    return prefix[-1], J


def eigenaxis_bang_bang(q_target: np.ndarray, duration: float):
    """Rigid rest-to-rest bang-bang about the eigen-axis (Eq 5.10, 5.18-5.19): the body
    acceleration a0 (rad/s^2) applied for duration/2 and reversed for duration/2 rotates
    the body from identity to ``q_target`` (scalar first)."""
    q = np.asarray(q_target, dtype=float)
    q = q / np.linalg.norm(q[_VF])                 # the norm summed in the solver's order
    if q[0] < 0:
        q = -q
    angle = 2.0 * np.arctan2(np.linalg.norm(q[1:]), q[0])
    axis = q[1:] / np.linalg.norm(q[1:]) if angle > 0 else np.array([1.0, 0.0, 0.0])
    ta = duration / 2.0
    return axis * angle / ta**2


# ---------------------------------------------------------------------------
# variable-amplitude shapers
# ---------------------------------------------------------------------------
@dataclass
class VAProblem:
    """A variable-amplitude shaper design (Eq 5.16-5.31, 5.33-5.47).

    ``coupling(t)`` returns D(t) (3 x n_modes) at time t; ``rate_coupling(t)`` optionally the
    matrix D_r(t) of a forcing term -D_r^T omega (the rotating wings' first-order term
    gamma' dD/dgamma); ``omegas``/``zetas`` the designed modes (rad/s, 1); ``order`` 1 (ZV),
    2 (ZVD), 3 (ZVDD); ``a0`` the reference body acceleration per axis (rad/s^2), e.g. the
    eigen-axis bang-bang's; ``q_target`` and ``q0`` the final and initial attitude quaternions
    (scalar first).
    """

    duration: float
    n_intervals: int
    a0: np.ndarray
    q_target: np.ndarray
    coupling: Callable[[float], np.ndarray]
    omegas: np.ndarray
    zetas: np.ndarray
    order: int = 1
    formulation: str = "exact"
    q0: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0, 0.0]))
    rate_coupling: Callable[[float], np.ndarray] | None = None

    @property
    def dt(self) -> float:
        return self.duration / self.n_intervals


@dataclass
class VAResult:
    chi: np.ndarray                 # (3, n_intervals)
    torque_accel: np.ndarray        # a = chi * a0, (3, n_intervals), rad/s^2
    success: bool
    message: str
    iterations: int
    objective: float
    residuals: dict
    period_rounding: np.ndarray     # (m_p dt - T_p) / T_p for the book formulation
    intervals_per_period: np.ndarray


def _interval_times(p: VAProblem) -> tuple[np.ndarray, np.ndarray]:
    dt = p.dt
    mids = (np.arange(p.n_intervals) + 0.5) * dt
    steps = np.arange(p.n_intervals + 1) * dt          # times of the increments f_k
    return mids, steps


def _forcing_at_nodes(p: VAProblem, n_gauss: int = 4):
    """Gauss nodes tau (n, g), weights (n, g) and the linear map chi (3 n) -> modal force
    F(tau) (n_modes, n, g, 3 n) with F = -D(t)^T a(t) - D_r(t)^T omega(t) (Eq 5.15 plus the
    first-order term of the rotating wings, D_r = gamma' dD/dgamma, when given);
    a = chi a0 is constant and omega linear in each interval."""
    n, N, dt = p.n_intervals, len(p.omegas), p.dt
    xg, wg = np.polynomial.legendre.leggauss(n_gauss)
    t0 = np.arange(n) * dt
    tau = t0[:, None] + (xg + 1) / 2 * dt
    w = np.broadcast_to(wg / 2 * dt, tau.shape)
    D = np.array([[np.asarray(p.coupling(t), float)[:, :N] for t in row] for row in tau])     # (n, g, 3, N)
    Dr = (np.array([[np.asarray(p.rate_coupling(t), float)[:, :N] for t in row] for row in tau])
          if p.rate_coupling is not None else np.zeros_like(D))
    # coefficient of a_k (own interval) and of each earlier a_l (through omega_k0 = dt sum a_l)
    own = -(D + Dr * (tau - t0[:, None])[..., None, None])                # (n, g, 3, N)
    prev = -Dr * dt
    own = np.moveaxis(own, -1, 0) * p.a0[None, None, None, :]            # (N, n, g, 3)
    prev = np.moveaxis(prev, -1, 0) * p.a0[None, None, None, :]
    eye = np.eye(n)[:, None, None, :]                                     # (k, 1, 1, l)
    lower = np.tril(np.ones((n, n)), -1)[:, None, None, :]
    Fmap = own[..., None] * eye + prev[..., None] * lower                 # (N, n, g, 3, n)
    return tau, w, Fmap.reshape(N, n, n_gauss, 3 * n)


def modal_forces(p: VAProblem) -> np.ndarray:
    """Linear map chi (3 n) -> increments of the interval-averaged modal force, (n_modes, n+1, 3 n):
    the staircase F_k of Eq 5.21 differenced as in Eq 5.22-5.23 (F_n = 0 after the slew)."""
    _, w, Fmap = _forcing_at_nodes(p)
    n = p.n_intervals
    Fbar = np.einsum("kg,pkgv->pkv", w, Fmap) / p.dt                        # (N, n, 3n)
    diff = np.zeros((n + 1, n))
    diff[np.arange(n), np.arange(n)] = 1.0
    diff[np.arange(1, n + 1), np.arange(n)] = -1.0
    return np.einsum("kj,pjv->pkv", diff, Fbar)


def _vibration_constraints(p: VAProblem):
    """Rows G with G chi = 0 for the zero-vibration (and derivative) conditions."""
    _, t = _interval_times(p)
    rows, m_list, rounding = [], [], []
    if p.formulation == "book":
        fmap = modal_forces(p)
    elif p.formulation == "exact":
        tau, w, Fmap = _forcing_at_nodes(p)
    else:
        raise ValueError(f"formulation must be 'book' or 'exact', got {p.formulation!r}")
    for j, (om, z) in enumerate(zip(p.omegas, p.zetas)):
        wd = om * np.sqrt(1 - z**2)
        Td = 2 * np.pi / wd
        if p.formulation == "book":
            m = max(int(round(Td / p.dt)), 1)
            m_list.append(m)
            rounding.append((m * p.dt - Td) / Td)
            # Eq 5.17: m even -> classes half a period apart with alternating signs (m/2
            # classes); m odd -> classes a whole period apart (m classes)
            step, n_cls = (m // 2, m // 2) if m % 2 == 0 else (m, m)
            for k in range(n_cls):
                cls = np.arange(k, t.size, step)
                sign = (-1.0) ** np.arange(cls.size) if m % 2 == 0 else np.ones(cls.size)
                weight = sign * np.exp(z * om * t[cls])
                for d in range(p.order):
                    rows.append((weight * t[cls] ** d) @ fmap[j, cls, :])
        else:
            # the mode is at rest after the slew iff int F(t) e^{-s t} dt = 0 (and t, t^2 moments)
            s = -z * om + 1j * wd
            base = w * np.exp(-s * tau)
            for d in range(p.order):
                r = np.einsum("kg,kgv->v", base * tau**d, Fmap[j])
                rows += [r.real, r.imag]
    G = np.array(rows)
    scale = np.linalg.norm(G, axis=1, keepdims=True)
    return G / np.where(scale > 0, scale, 1.0), np.array(m_list), np.array(rounding)


def _rates(chi: np.ndarray, p: VAProblem) -> np.ndarray:
    """Mean body rate in each interval (n, 3) for accelerations chi * a0."""
    a = chi * p.a0[:, None]
    cum = np.cumsum(a, axis=1) * p.dt
    return (cum - 0.5 * a * p.dt).T


def solve_va_shaper(p: VAProblem, tol: float = 1e-10, maxiter: int = 200) -> VAResult:
    """Minimise the smoothness function (Eq 5.30) subject to the vibration constraints
    (Eq 5.24 / 5.36-5.47), zero final rate and the quaternion end state (Eq 5.29), by SQP.

    Only the axes with a0 != 0 carry decision variables (on the others chi = 0: no acceleration,
    hence no rate, whatever chi).  A slew about one body axis is a rotation about that axis
    throughout, so the two other components of the attitude condition vanish identically and
    are left out of the SQP (their residual is still reported)."""
    from scipy.optimize import minimize

    n = p.n_intervals
    a0 = np.asarray(p.a0, float)
    active = np.flatnonzero(a0 != 0.0)
    if active.size == 0:
        raise ValueError("VA shaper: a0 is zero on every axis (no slew to shape)")
    cols = (active[:, None] * n + np.arange(n)).ravel()      # the active axes' chi in x = chi.ravel()
    keep = active if active.size == 1 else np.arange(3)      # attitude components that can be nonzero
    reduced = active.size < 3                                # else the full problem, unindexed (bit-identical)
    G, m_list, rounding = _vibration_constraints(p)
    rate_rows = np.kron(np.diag(a0) * p.dt, np.ones((1, n)))                 # final rate = 0
    if reduced:
        G, rate_rows = G[:, cols], rate_rows[np.ix_(active, cols)]
    qt = np.asarray(p.q_target, float)
    qt_conj = quat_conjugate(qt / np.linalg.norm(qt[_VF]))
    # the vector part of qt^* (x) q as a linear map of u (the solver's order; exact entries)
    Lq = np.array([quat_multiply(qt_conj, e)[1:] for e in np.eye(4)[_VF]]).T
    u0 = np.asarray(p.q0, float)[_VF]

    # d rate_k / d a_l: dt for l < k, dt/2 for l = k
    W = np.tril(np.ones((n, n)), -1) * p.dt + np.eye(n) * (p.dt / 2)

    def full(x):
        if not reduced:
            return x
        xf = np.zeros(3 * n)
        xf[cols] = x
        return xf

    def attitude_all(x):
        chi = full(x).reshape(3, n)
        return Lq @ _propagate(_rates(chi, p), p.dt, u0)

    def attitude(x):
        return attitude_all(x)[keep] if reduced else attitude_all(x)

    def attitude_jac(x):
        chi = full(x).reshape(3, n)
        _, J = _propagate(_rates(chi, p), p.dt, u0, jacobian=True)   # (n, 4, 3)
        dq = np.einsum("kic,kl->icl", J, W) * a0[None, :, None]              # (4, 3, n)
        jac = Lq @ dq.reshape(4, 3 * n)
        return jac[np.ix_(keep, cols)] if reduced else jac

    def objective(x):
        chi = x.reshape(active.size, n)
        dev = chi - chi.mean(axis=1, keepdims=True)
        return float(np.sum(dev**2)) / n

    def objective_grad(x):
        chi = x.reshape(active.size, n)
        return (2.0 * (chi - chi.mean(axis=1, keepdims=True)) / n).ravel()

    x0 = np.concatenate([np.r_[np.ones(n // 2), -np.ones(n - n // 2)]] * active.size)
    # the book's class conditions are linearly dependent (each mode's classes sum to the
    # total increment, which is zero for a rest-to-rest staircase): keep an orthonormal
    # basis of their row space, so SQP sees independent, well-scaled equations
    A_all = np.vstack([G, rate_rows / np.linalg.norm(rate_rows, axis=1, keepdims=True)])
    _, sv, Vt = np.linalg.svd(A_all, full_matrices=False)
    rank = int(np.sum(sv > 1e-10 * sv[0]))
    A_lin = Vt[:rank]
    cons = [{"type": "eq", "fun": lambda x: A_lin @ x, "jac": lambda x: A_lin},
            {"type": "eq", "fun": attitude, "jac": attitude_jac}]
    res = minimize(objective, x0, jac=objective_grad, constraints=cons, method="SLSQP",
                   options={"ftol": tol, "maxiter": maxiter})
    chi = full(res.x).reshape(3, n)
    residuals = {"vibration": float(np.abs(G @ res.x).max()) if G.size else 0.0,
                 "final_rate": float(np.abs(rate_rows @ res.x).max()),
                 "attitude": float(np.abs(attitude_all(res.x)).max())}
    residuals["independent_linear_constraints"] = rank
    return VAResult(chi=chi, torque_accel=chi * p.a0[:, None], success=bool(res.success), message=str(res.message),
                    iterations=int(res.nit), objective=float(res.fun), residuals=residuals,
                    period_rounding=rounding, intervals_per_period=m_list)
