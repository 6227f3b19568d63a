"""Coupling control of the hub-plate: modal PPF on the piezo patches plus the attitude law
(book 6.4.2, Eq 6.58-6.67).

Plant (Eq 6.58, 6.63 single axis about y, theta the attitude error, omega = theta'):

    J theta'' + D^T eta'' = tau
    D theta'' + eta'' + 2 zeta Omega eta' + Omega^2 eta = B_a V
    eps'' + 2 zeta_c Omega_c eps' + Omega_c^2 eps = Omega_c^2 B_s^T eta     (6.59)
    V = sat(G Omega_c^2 eps)                                                (6.60)

(zeta and zeta_c are the book's xi and xi_c: the plate's and the compensator's damping ratios.)

One compensator per retained mode (Omega_c = Omega, n_c = n, 6.4.3), all fed the same
collocated sensor signal y = B_s^T eta (the root strain gauge: B_s = the gauge's modal strain
row), each driving the patch channel(s) through the gain row G (n_ch x n_c).  The printed
Eq 6.60 is V = G Lambda^2 eps; with Omega_c = Omega this is the same.

Stability (6.62).  Eliminating eps statically, the closed-loop stiffness K_q of Eq 6.66 is
positive definite after the symmetrising scaling diag(I, diag(G)) (possible when every
G_j > 0 and the sensor is collocated, B_s proportional to B_a) iff its Schur complement

    S = Omega^2 - B_a G Omega_c^2 1 B_s^T > 0,

which is Eq 6.62 with the gain taken as G Omega_c^2 1 (the printed Omega^2 - B_a G B_s has
inconsistent dimensions, guide erratum 9).  ``stability_margin_662`` returns the smallest
eigenvalue of the symmetric part of Omega^-1 S Omega^-1 (> 0: the condition holds); the
closed-loop eigenvalues of Eq 6.61 (hub clamped) and of 6.65 (hub free, linearised attitude
law) are computed by :func:`clamped_closed_loop` and :func:`coupled_closed_loop`; with a linear
dynamic attitude law (the H-infinity controller of 6.2 as 6.4.3's "robust control") by
:func:`coupled_closed_loop_linear`.

Static softening.  At zero frequency every compensator passes the sensor signal (eps_j = y),
so the loop adds the static stiffness -B_a (sum_j g_j) B_s^T, g_j = G_j Omega_cj^2 (V per unit
strain).  For one channel its size relative to the 6.62 limit is

    kappa_s = (sum_j g_j) b,   b = B_s^T Omega^-2 B_a,

and a collocated pair is stable iff kappa_s < 1 (``static_softening``).  kappa_s is the fraction
of the plate's static stiffness along B_a that the PPF removes: a quasi-static load along B_a
deflects the plate by 1 / (1 - kappa_s) times more.

Gain rules.  ``design_ppf`` (equal share): G_j = kappa / (n_c Omega_cj^2 b), each filter takes
kappa / n_c of the softening.  ``design_ppf_split`` (designed per-mode gains): the split
kappa_j = g_j b >= 0, sum_j kappa_j = kappa, searched on the simplex grid of step kappa / n_steps
(deterministic; every grid point evaluated), that minimises the plate's vibration energy under a
hub torque on the free hub (``free_hub_energy_norm``: the H2 norm of 6.65 from the torque to the
energy coordinates, the chapter-4 trace criterion for a torque impulse) or, as before, maximises
the slowest decay rate min(-Re lambda) of the hub-clamped loop 6.61.  The size kappa itself is
chosen by the stage from the bound on kappa_s and on the peak voltage of a design slew
(``flexsc.stages.coupling.choose_ppf``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable

import numpy as np

if TYPE_CHECKING:
    from .hinf import Controller

__all__ = ["PPF", "design_ppf", "ppf_from_gains", "static_softening", "slowest_decay_rate", "modal_damping_6_61",
           "design_ppf_split", "free_hub_energy_norm", "PPF_CRITERIA", "stability_margin_662", "clamped_closed_loop",
           "coupled_closed_loop",
           "coupled_closed_loop_linear", "second_order_matrices", "simulate_coupled", "smc_law_single_axis",
           "LinearAttitudeLaw", "slew_mrp", "torque_response", "free_hub_closed_loop", "free_hub_stable",
           "collocation_gain"]


@dataclass(frozen=True)
class PPF:
    omega_c: np.ndarray          # (n_c,) rad/s
    zeta_c: float
    G: np.ndarray                # (n_ch, n_c) V per unit sensor signal
    B_s: np.ndarray              # (n,) sensor row: y = B_s . eta
    kappa: float = float("nan")  # fraction of the 6.62 limit (design rule)

    @property
    def n_c(self) -> int:
        return self.omega_c.size

    def voltage(self, eps: np.ndarray) -> np.ndarray:
        """Unsaturated command V = G Omega_c^2 eps (Eq 6.60), eps (..., n_c)."""
        return np.asarray(eps) @ (self.G * self.omega_c**2).T


def collocation_gain(plant, B_s) -> float:
    """b = B_s^T Omega^-2 B_a (one patch channel): the static strain the sensor row B_s reads
    per volt on the patch; the PPF's static softening is kappa_s = (sum_j G_j Omega_cj^2) b."""
    return float(np.asarray(B_s, float) @ (plant.B_a[:, 0] / plant.omega**2))


def design_ppf(plant, zeta_c: float, kappa: float, n_c: int | None = None, B_s=None) -> PPF:
    """PPF of Eq 6.59-6.60 with Omega_c = Omega (the first n_c modes), damping zeta_c, sensor
    row B_s (default: the plant's root-strain gauge), gains by the kappa rule above."""
    n_c = plant.n if n_c is None else int(n_c)
    if plant.B_a.shape[1] != 1:
        raise ValueError("the gain rule is written for one patch channel")
    B_s = plant.root_strain if B_s is None else np.asarray(B_s, float)
    b = collocation_gain(plant, B_s)
    if b == 0:
        raise ValueError("sensor and actuator are orthogonal on the retained modes (B_s^T Omega^-2 B_a = 0)")
    wc = plant.omega[:n_c].copy()
    G = (kappa / (n_c * wc**2 * b))[None, :]
    return PPF(omega_c=wc, zeta_c=float(zeta_c), G=G, B_s=B_s, kappa=float(kappa))


def ppf_from_gains(plant, zeta_c: float, gains, B_s=None, omega_c=None) -> PPF:
    """PPF with per-filter gains g_j = G_j Omega_cj^2 (V per unit sensor strain; V = sum_j g_j
    eps_j) and Omega_c = the first n_c = len(gains) plate frequencies, or ``omega_c`` (rad/s)."""
    g = np.asarray(gains, float).ravel()
    if np.any(g < 0):
        raise ValueError(f"PPF gains must be >= 0 (collocated positive feedback), got {g}")
    B_s = plant.root_strain if B_s is None else np.asarray(B_s, float)
    wc = plant.omega[:g.size].copy() if omega_c is None else np.asarray(omega_c, float).ravel()
    if wc.size != g.size:
        raise ValueError(f"{g.size} PPF gains for {wc.size} filter frequencies")
    ppf = PPF(omega_c=wc, zeta_c=float(zeta_c), G=(g / wc**2)[None, :], B_s=B_s)
    return PPF(omega_c=wc, zeta_c=float(zeta_c), G=ppf.G, B_s=B_s, kappa=static_softening(plant, ppf))


def static_softening(plant, ppf: PPF) -> float:
    """kappa_s = (sum_j G_j Omega_cj^2) B_s^T Omega^-2 B_a: the fraction of the static stiffness
    along B_a removed by the PPF loop (one channel; < 1 for stability of a collocated pair)."""
    if plant.B_a.shape[1] != 1:
        raise ValueError("static softening is defined here for one patch channel")
    return float((ppf.G * ppf.omega_c**2).sum() * collocation_gain(plant, ppf.B_s))


def slowest_decay_rate(plant, ppf: PPF) -> float:
    """min(-Re lambda) over the eigenvalues of the hub-clamped closed loop 6.61 (1/s)."""
    return float((-clamped_closed_loop(plant, ppf).real).min())


def modal_damping_6_61(plant, ppf: PPF | None) -> np.ndarray:
    """Damping ratio of the closed-loop (6.61, hub clamped) eigenvalue nearest each open-loop
    plate mode j (by |lambda| and the mode-shape share of the eigenvector on eta_j)."""
    if ppf is None:
        return np.full(plant.n, float(plant.zeta))
    M, C, K = second_order_matrices(plant, ppf)
    keep = np.arange(1, M.shape[0])
    A = _first_order(M[np.ix_(keep, keep)], C[np.ix_(keep, keep)], K[np.ix_(keep, keep)])
    ev, vec = np.linalg.eig(A)
    up = ev.imag > 0
    ev, vec = ev[up], vec[:, up]
    n = plant.n
    share = np.abs(vec[:n, :])                      # modal displacement part of each eigenvector
    share = share / np.abs(vec[:keep.size, :]).max(axis=0)
    out = np.empty(n)
    for j in range(n):
        i = int(np.argmax(share[j]))
        out[j] = -ev[i].real / abs(ev[i])
    return out


def free_hub_energy_norm(plant, ppf: PPF | None) -> float:
    """H2 norm of the loop 6.65 with the hub free (no attitude feedback, no drag) from the hub
    torque to the plate's energy coordinates [Omega eta; eta'] (half their squared norm is the
    plate's modal strain plus kinetic energy): sqrt(b^T P b), P the observability Gramian of that
    output (A^T P + P A + C^T C = 0), b the state a unit torque impulse gives the loop.  The
    chapter-4 trace criterion (Eq 4.56-4.61, energy weight, no control weight) for the initial
    state of a torque impulse: the vibration energy that a hub torque puts into the plate.  The
    attitude angle and rate feed no other state of the loop without attitude feedback and drag,
    so they are left out (the rest is exactly the loop's elastic part).  inf if unstable."""
    import scipy.linalg as la

    n = plant.n
    A, B = _free_hub_state_space(plant, ppf)
    N = A.shape[0] // 2
    keep = np.r_[1:N, N + 1:2 * N]
    A, b = A[np.ix_(keep, keep)], B[keep, 0]
    if np.linalg.eigvals(A).real.max() >= 0:
        return math.inf
    Cm = np.zeros((2 * n, keep.size))
    Cm[:n, :n] = np.diag(plant.omega)                   # eta (first n of the kept states)
    Cm[n:, N - 1:N - 1 + n] = np.eye(n)                 # eta' (after the N - 1 kept positions)
    P = la.solve_continuous_lyapunov(A.T, -Cm.T @ Cm)
    return float(np.sqrt(b @ P @ b))


PPF_CRITERIA = ("free_hub_energy", "clamped_decay")


def design_ppf_split(plant, zeta_c: float, kappa: float, n_c: int | None = None, n_steps: int = 20,
                     B_s=None, criterion: str = "free_hub_energy") -> PPF:
    """Per-filter gains for a total static softening kappa (0 < kappa < 1): the split kappa_j =
    g_j b on the simplex grid of step kappa / n_steps that minimises :func:`free_hub_energy_norm`
    (``criterion`` free_hub_energy) or maximises :func:`slowest_decay_rate` of the hub-clamped
    loop 6.61 (clamped_decay).  Every grid point is evaluated (deterministic)."""
    import itertools

    if criterion not in PPF_CRITERIA:
        raise ValueError(f"criterion {criterion!r}: one of {PPF_CRITERIA}")
    if not 0 < kappa < 1:
        raise ValueError(f"kappa = {kappa}: the static softening must lie in (0, 1)")
    n_c = plant.n if n_c is None else int(n_c)
    B_s = plant.root_strain if B_s is None else np.asarray(B_s, float)
    b = collocation_gain(plant, B_s)
    if b <= 0:
        raise ValueError("B_s^T Omega^-2 B_a <= 0: sensor and actuator not collocated on the retained modes")
    score = ((lambda p: free_hub_energy_norm(plant, p)) if criterion == "free_hub_energy"
             else (lambda p: -slowest_decay_rate(plant, p)))
    best, best_score = None, np.inf
    for head in itertools.product(range(n_steps + 1), repeat=n_c - 1):
        rest = n_steps - sum(head)
        if rest < 0:
            continue
        share = np.array((rest,) + head, float) / n_steps       # mode-1 filter first
        ppf = ppf_from_gains(plant, zeta_c, share * kappa / b, B_s)
        v = score(ppf)
        if v < best_score - 1e-12 * abs(best_score if np.isfinite(best_score) else 1.0):
            best, best_score = ppf, v
    if best is None:
        raise ValueError(f"no per-filter split of kappa = {kappa} gives a stable loop")
    return best


def stability_margin_662(plant, ppf: PPF) -> float:
    """Smallest eigenvalue of sym(Omega^-1 (Omega^2 - B_a G Omega_c^2 1 B_s^T) Omega^-1) (Eq 6.62)."""
    g = plant.B_a @ (ppf.G * ppf.omega_c**2).sum(axis=1)            # (n,)
    S = np.diag(plant.omega**2) - np.outer(g, ppf.B_s)
    Si = np.diag(1 / plant.omega)
    T = Si @ S @ Si
    return float(np.linalg.eigvalsh(0.5 * (T + T.T)).min())


def second_order_matrices(plant, ppf: PPF | None, k_theta: float = 0.0, c_theta: float = 0.0):
    """(M, C, K) of Eq 6.65 on q = [theta; eta; eps] with a linear attitude law
    tau = -k_theta theta - c_theta theta' (and viscous hub drag folded into c_theta)."""
    n = plant.n
    nc = 0 if ppf is None else ppf.n_c
    N = 1 + n + nc
    M = np.eye(N)
    M[0, 0] = plant.J_total
    M[0, 1:1 + n] = plant.D
    M[1:1 + n, 0] = plant.D
    C = np.zeros((N, N))
    K = np.zeros((N, N))
    C[0, 0], K[0, 0] = c_theta, k_theta
    C[1:1 + n, 1:1 + n] = np.diag(2 * plant.zeta * plant.omega)
    K[1:1 + n, 1:1 + n] = np.diag(plant.omega**2)
    if ppf is not None:
        e = slice(1 + n, N)
        C[e, e] = np.diag(2 * ppf.zeta_c * ppf.omega_c)
        K[e, e] = np.diag(ppf.omega_c**2)
        K[1:1 + n, e] = -plant.B_a @ (ppf.G * ppf.omega_c**2)
        K[e, 1:1 + n] = -np.outer(ppf.omega_c**2, ppf.B_s)
    return M, C, K


def torque_response(plant, ppf: PPF | None, tau, dt: float, drag: float = 0.0, voltage=None) -> np.ndarray:
    """Modal coordinates eta (n_steps + 1, n) of the linear loop 6.65 with the hub free (no
    attitude feedback: the torque history ``tau`` (n_steps,), N m, held over each step ``dt``
    s, is given), viscous hub drag ``drag`` (N m s/rad), the PPF 6.59-6.60 unsaturated, from rest.
    ``voltage`` (n_steps,) or (n_steps, n_ch), V, held likewise, is a patch voltage given on top
    of the PPF's (the modal force B_a V of Eq 6.61).  Exact for the held inputs (zero-order hold,
    :func:`flexsc.control.lti_sim.simulate_lti`).  The idealised PPF: no voltage limit, no sensor
    filter, no sampling."""
    from .lti_sim import simulate_lti

    A, B = _free_hub_state_space(plant, ppf, drag)
    u = np.asarray(tau, float).reshape(-1, 1)
    if voltage is None:
        B = B[:, :1]
    else:
        u = np.column_stack([u, np.asarray(voltage, float).reshape(u.shape[0], -1)])
    Z = simulate_lti(A, B, np.zeros(A.shape[0]), u, dt)
    return Z[:, 1:1 + plant.n]


def _free_hub_state_space(plant, ppf: PPF | None, drag: float = 0.0):
    """(A, B) of Eq 6.65 with the hub free (no attitude feedback, viscous hub drag ``drag``
    N m s/rad) on x = [q; q'], q = [theta; eta; eps]; the inputs (columns of B) are the hub torque
    (N m) and given voltages on the patch channels (V, the modal force B_a V)."""
    M, C, K = second_order_matrices(plant, ppf, 0.0, drag)
    N = M.shape[0]
    F = np.zeros((N, plant.B_a.shape[1]))
    F[1:1 + plant.n] = plant.B_a
    # the torque column solved on its own: its round-off does not depend on the patch channels
    b = np.column_stack([np.linalg.solve(M, np.eye(N)[:, 0]), np.linalg.solve(M, F)])
    return _first_order(M, C, K), np.r_[np.zeros_like(b), b]


def _first_order(M, C, K):
    N = M.shape[0]
    Mi = np.linalg.inv(M)
    return np.block([[np.zeros((N, N)), np.eye(N)], [-Mi @ K, -Mi @ C]])


def clamped_closed_loop(plant, ppf: PPF) -> np.ndarray:
    """Eigenvalues of Eq 6.61: the modes and compensators with the hub held (omega' = 0)."""
    M, C, K = second_order_matrices(plant, ppf)
    keep = np.arange(1, M.shape[0])
    return np.linalg.eigvals(_first_order(M[np.ix_(keep, keep)], C[np.ix_(keep, keep)], K[np.ix_(keep, keep)]))


def free_hub_closed_loop(plant, ppf: PPF | None, drag: float = 0.0) -> np.ndarray:
    """Eigenvalues of Eq 6.65 with the hub free (no attitude feedback, viscous drag ``drag``
    N m s/rad): the loop of :func:`torque_response`.  The attitude angle contributes a zero
    eigenvalue (and, without drag, a second one): stable means no eigenvalue with Re > 0."""
    return np.linalg.eigvals(_free_hub_state_space(plant, ppf, drag)[0])


def free_hub_stable(plant, ppf: PPF | None, drag: float = 0.0) -> bool:
    """No eigenvalue of :func:`free_hub_closed_loop` in the right half plane (the attitude's zero
    eigenvalue allowed, relative tolerance 1e-9)."""
    lam = free_hub_closed_loop(plant, ppf, drag)
    return bool(lam.real.max() <= 1e-9 * np.abs(lam).max())


def coupled_closed_loop(plant, ppf: PPF | None, lam: float, k: float, phi: float, J_nom: float) -> np.ndarray:
    """Eigenvalues of Eq 6.65 with the attitude law 6.67 linearised about the target inside the
    boundary layer (single axis: s = omega + 2 lam sin(theta/2), tau = -lam J_nom cos(theta/2) omega
    - k s / Phi), i.e. tau = -(k lam / Phi) theta - (lam J_nom + k / Phi) omega."""
    M, C, K = second_order_matrices(plant, ppf, k_theta=k * lam / phi, c_theta=lam * J_nom + k / phi)
    return np.linalg.eigvals(_first_order(M, C, K))


def coupled_closed_loop_linear(plant, ppf: PPF | None, law: "LinearAttitudeLaw") -> np.ndarray:
    """Eigenvalues of Eq 6.65 closed by a linear dynamic attitude law (``law``: x_K' = A_K x_K +
    B_K y, tau = C_K x_K + D_K y, y = [theta; theta']), torque unsaturated: the plant, the
    compensators and the controller states together."""
    M, C, K = second_order_matrices(plant, ppf)
    A = _first_order(M, C, K)
    N = M.shape[0]
    B = np.concatenate([np.zeros(N), np.linalg.solve(M, np.eye(N)[:, 0])])[:, None]
    Cy = np.zeros((2, 2 * N))
    Cy[0, 0], Cy[1, N] = 1.0, 1.0
    k = law.controller
    Acl = np.block([[A + B @ k.D @ Cy, B @ k.C], [k.B @ Cy, k.A]])
    return np.linalg.eigvals(Acl)


@dataclass(frozen=True)
class LinearAttitudeLaw:
    """A linear dynamic attitude law on the measured y = [theta; theta'] (attitude error and
    rate): x_K' = A_K x_K + B_K y, tau = C_K x_K + D_K y, x_K(0) = 0.  ``controller`` is any
    object with the matrices A, B, C, D (a :class:`flexsc.control.hinf.Controller`)."""

    controller: "Controller"

    @property
    def n_states(self) -> int:
        return int(np.shape(self.controller.A)[0])

    def torque(self, xk, theta: float, omega: float) -> float:
        k = self.controller
        return float((k.C @ xk + k.D @ np.array([theta, omega]))[0])

    def derivative(self, xk, theta: float, omega: float) -> np.ndarray:
        k = self.controller
        return k.A @ xk + k.B @ np.array([theta, omega])


def slew_mrp(theta):
    """Single-axis MRP of the attitude error, sigma = tan(theta / 4)."""
    return np.tan(np.asarray(theta) / 4.0)


def smc_law_single_axis(lam: float, k: float, phi: float, J_nom: float, error: str = "difference",
                        torque_limit: float | None = None) -> Callable:
    """The attitude law 6.67 (= 6.53) for one axis, from :mod:`flexsc.control.attitude_smc`
    (the same code as the 6.3 simulations), on the single-axis MRP sigma = tan(theta/4) of the
    attitude error theta (target 0): (theta, omega) -> (tau, s)."""
    from .attitude_smc import SmcGains, smc_torque
    return SingleAxisSmcLaw(SmcGains(lam=float(lam), k=float(k), phi=float(phi), error=error,
                                     torque_limit=torque_limit), float(J_nom), smc_torque)


@dataclass(frozen=True)
class SingleAxisSmcLaw:
    """The single-axis law of :func:`smc_law_single_axis`: ``law(theta, omega) -> (tau, s)``; its
    gains and nominal inertia are the numbers the compiled loops run (the twin's, and the 6.4
    slew's with backend fast)."""

    gains: object              # flexsc.control.attitude_smc.SmcGains
    J_nom: float               # kg m^2
    torque: Callable = field(repr=False, compare=False)   # attitude_smc.smc_torque (imported where the law is made)

    def __call__(self, theta, omega):
        tau, s, _ = self.torque(math.tan(theta / 4.0), float(omega), self.J_nom, self.gains)
        return tau, s


def simulate_coupled(plant, law, ppf: PPF | None, theta0: float, t_end: float,
                     v_limits=(-500.0, 1500.0), torque_limit: float | None = None, drag: float = 0.0,
                     rtol: float = 1e-8, atol: float = 1e-10, output_step: float = 0.01,
                     max_step: float = 0.01, backend: str = "reference") -> dict:
    """The coupled slew of Eq 6.63 (single axis, error coordinates: theta0 -> 0), the attitude
    law and, if given, the PPF with saturated voltages.  ``law`` is a static law
    ``law(theta, omega) -> (tau, s)`` (the SMC of 6.67) or a :class:`LinearAttitudeLaw` (its
    states integrated with the plant; s is NaN).  Continuous time (the 'ideal' simulation);
    raises if the integrator fails.  ``backend``: ``reference`` (solve_ivp, DOP853) or ``fast``
    (the compiled loop of :mod:`flexsc.control.hub_plate_loop`, the same steps; the SMC given as
    :func:`smc_law_single_axis`)."""
    from scipy.integrate import solve_ivp

    if backend == "fast":
        return _simulate_coupled_fast(plant, law, ppf, theta0, t_end, v_limits, torque_limit, drag, rtol, atol,
                                      output_step, max_step)
    if backend != "reference":
        raise ValueError(f"backend {backend!r}: fast or reference")

    n = plant.n
    nc = 0 if ppf is None else ppf.n_c
    nk = law.n_states if isinstance(law, LinearAttitudeLaw) else 0
    N = 1 + n + nc
    Mi = np.linalg.inv(plant.mass_matrix())
    Om2 = plant.omega**2
    c2 = 2 * plant.zeta * plant.omega
    lo, hi = v_limits

    def inputs(x):
        th, om = x[0], x[1 + n + nc]
        if nk:
            tau, s = law.torque(x[2 * N:], th, om), math.nan
        else:
            tau, s = law(th, om)
        if torque_limit is not None:
            tau = float(np.clip(tau, -torque_limit, torque_limit))
        if ppf is not None:
            V = np.clip(ppf.voltage(x[1 + n:1 + n + nc]), lo, hi)
        else:
            V = np.zeros(plant.B_a.shape[1])
        return tau, s, V

    def f(t, x):
        q, qd = x[:N], x[N:2 * N]
        eta, etad = q[1:1 + n], qd[1:1 + n]
        tau, _, V = inputs(x)
        rhs = np.empty(1 + n)
        rhs[0] = tau - drag * qd[0]
        rhs[1:] = plant.B_a @ V - c2 * etad - Om2 * eta
        acc = Mi @ rhs
        out = np.empty_like(x)
        out[:N] = qd
        out[N:N + 1 + n] = acc
        if nc:
            eps, epsd = q[1 + n:], qd[1 + n:]
            out[N + 1 + n:2 * N] = -2 * ppf.zeta_c * ppf.omega_c * epsd - ppf.omega_c**2 * (eps - ppf.B_s @ eta)
        if nk:
            out[2 * N:] = law.derivative(x[2 * N:], q[0], qd[0])
        return out

    x0 = np.zeros(2 * N + nk)
    x0[0] = theta0
    t_out = np.arange(0.0, t_end + 0.5 * output_step, output_step)
    sol = solve_ivp(f, (0.0, t_end), x0, method="DOP853", t_eval=t_out, rtol=rtol, atol=atol, max_step=max_step)
    if not sol.success:
        raise RuntimeError(f"coupled slew integration failed: {sol.message}")
    X = sol.y.T
    ins = [inputs(x) for x in X]
    eta = X[:, 1:1 + n]
    return {"t": sol.t, "theta": X[:, 0], "omega": X[:, N], "eta": eta, "eta_dot": X[:, N + 1:N + 1 + n],
            "eps": X[:, 1 + n:N], "tau": np.array([i[0] for i in ins]), "s": np.array([i[1] for i in ins]),
            "V": np.array([i[2] for i in ins]), "tip": eta @ plant.tip, "root_strain": eta @ plant.root_strain,
            "sigma": slew_mrp(X[:, 0]), "nfev": sol.nfev}


def _simulate_coupled_fast(plant, law, ppf, theta0, t_end, v_limits, torque_limit, drag, rtol, atol,
                           output_step, max_step) -> dict:
    """:func:`simulate_coupled` on the compiled loop (same histories)."""
    from . import hub_plate_loop as hl

    n = plant.n
    nc = 0 if ppf is None else ppf.n_c
    N = 1 + n + nc
    C = np.diag(np.concatenate([[drag], 2 * plant.zeta * plant.omega]))
    K = np.diag(np.concatenate([[0.0], plant.omega**2]))
    kw: dict[str, Any]
    if isinstance(law, LinearAttitudeLaw):
        k = law.controller
        kw = dict(law=hl.LINEAR, controller=(k.A, k.B, k.C, k.D))
        nk = law.n_states
    elif isinstance(law, SingleAxisSmcLaw):
        g: Any = law.gains
        kw = dict(law=hl.SMC, smc=(g.lam, float(np.ravel(g.k)[0]), g.phi, law.J_nom, 0.0, g.error == "composition",
                                   g.torque_limit))
        nk = 0
    else:
        raise ValueError("the fast backend runs the laws of smc_law_single_axis and LinearAttitudeLaw; "
                         f"got {type(law).__name__}")
    P = hl.loop_params(plant.mass_matrix(), C, K, B_a=plant.B_a, ppf=ppf, v_limits=v_limits,
                       torque_limit=torque_limit, **kw)
    x0 = np.zeros(2 * N + nk)
    x0[0] = theta0
    t_out = np.arange(0.0, t_end + 0.5 * output_step, output_step)
    X, nfev = hl.integrate_loop(P, x0, t_out, rtol=rtol, atol=atol, max_step=max_step, t_span=(0.0, t_end))
    sig = hl.loop_signals(P, t_out, X)
    eta = X[:, 1:1 + n]
    V = sig["V"] if ppf is not None else np.zeros((t_out.size, plant.B_a.shape[1]))
    return {"t": t_out, "theta": X[:, 0], "omega": X[:, N], "eta": eta, "eta_dot": X[:, N + 1:N + 1 + n],
            "eps": X[:, 1 + n:N], "tau": sig["tau"], "s": sig["s"], "V": V, "tip": eta @ plant.tip,
            "root_strain": eta @ plant.root_strain, "sigma": slew_mrp(X[:, 0]), "nfev": nfev}
