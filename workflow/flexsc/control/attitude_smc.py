"""Sliding-mode attitude control on MRPs (book 6.3, Eqs 6.51-6.56; CH6_7_GUIDE section 2.1).

Rebuilt law (the design pages 146-153 are lost; 6.3.1.3 survives):

- attitude error sigma_e and the point where G is evaluated (``SmcGains.error``):
  ``difference`` (default): sigma_e = sigma - sigma_d, G = G(sigma) (the printed product
  G^-1(sigma) sigma_e of 6.53 suggests it), sigma_e' = G(sigma) omega;
  ``composition``: sigma_e = MRP of R(sigma_d)^T R(sigma), G = G(sigma_e), sigma_e' = G(sigma_e) omega.
  Both assume a rest-to-rest target (sigma_d constant); omega_e = omega - omega_d.
- sliding vector s = omega_e + lambda G^-1 sigma_e (Lambda = lambda I); on s = 0,
  sigma_e' = -lambda sigma_e.
- Eq 6.53: tau = omega x J_nom omega + J_nom a + tau_bar,
  a = omega_d' - lambda [d/dt G^-1] sigma_e - lambda G^-1 sigma_e',
  tau_bar_i = -k_i sat(s_i / Phi) (Eq 6.51: boundary layer |s_i| <= Phi; k in N m).
- For J omega' + omega x J omega = tau + tau_d: J s' = tau_bar + tau_d - delta with
  delta = omega x dJ omega + dJ a (Eq 6.55, dJ = J - J_nom, Eq 6.52); the layer is reached and
  kept if k_i >= |tau_d,i| + |delta_i| (Eq 6.54, 6.56).  :func:`robustness_delta` evaluates
  delta along a run.
- Adaptive gain (the book's adaptation law is lost, every printed case uses a fixed k):
  optional k_i' = gamma_k |s_i| while |s_i| > Phi (0 inside the layer), k_i <= k_max.
  Fixed gain is the default.

One code for one axis (the hub-plate: scalars; the single-axis MRP is sigma = tan(theta/4),
embedded as the x component of a 3-vector) and three axes (the spacecraft).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..spacecraft import mrp
from ..spacecraft.dynamics import rhs_factory
from ..spacecraft.kinematics import dcm_to_euler321, principal_angle, quat_to_dcm, quat_to_mrp
from ..spacecraft.model import SpacecraftModel

__all__ = ["SmcGains", "sat", "attitude_error", "sliding_vector", "smc_torque", "robustness_delta",
           "reaching_time_rigid", "SmcRun", "simulate_hub_plate", "simulate_spacecraft"]

ERRORS = ("difference", "composition")


@dataclass(frozen=True)
class SmcGains:
    """Gains of Eq 6.53: ``lam`` (1/s), switching gain ``k`` (N m, scalar or per axis), boundary
    layer ``phi`` (rad/s, Eq 6.51); ``adaptive`` with rate ``gamma_k`` (N m per rad/s per s)
    and cap ``k_max`` (N m); ``error`` definition; ``torque_limit`` (N m per axis, None: none)."""

    lam: float
    k: float | tuple = 0.0
    phi: float = 0.0
    adaptive: bool = False
    gamma_k: float = 0.0
    k_max: float = math.inf
    error: str = "difference"
    torque_limit: float | None = None

    def __post_init__(self):
        if not self.lam > 0:
            raise ValueError(f"lam = {self.lam}: the sliding-surface gain must be > 0")
        if not np.all(np.asarray(self.k, float) > 0):
            raise ValueError(f"k = {self.k}: the switching gain must be > 0 (N m)")
        if not self.phi > 0:
            raise ValueError(f"phi = {self.phi}: the boundary layer must be > 0")
        if self.error not in ERRORS:
            raise ValueError(f"error = {self.error!r}: one of {ERRORS}")
        if self.torque_limit is not None and not self.torque_limit > 0:
            raise ValueError(f"torque_limit = {self.torque_limit}: must be > 0 (N m) or None")
        if self.adaptive and not self.gamma_k > 0:
            raise ValueError(f"gamma_k = {self.gamma_k}: the adaptation rate must be > 0 when adaptive")


def sat(x):
    """sat(x) = x for |x| <= 1, sgn(x) otherwise."""
    return np.clip(x, -1.0, 1.0)


def _vec(x) -> np.ndarray:
    a = np.atleast_1d(np.asarray(x, float))
    return np.array([a[0], 0.0, 0.0]) if a.size == 1 else a


def _mat(J) -> np.ndarray:
    J = np.asarray(J, float)
    return np.diag([float(J), 1.0, 1.0]) if J.ndim == 0 or J.size == 1 else J


def attitude_error(sigma, sigma_d, error: str = "difference") -> tuple[np.ndarray, np.ndarray]:
    """(sigma_e, sigma_G): the error and the MRP at which G is evaluated (module docstring)."""
    sigma = np.asarray(sigma, float)
    sigma_d = np.asarray(sigma_d, float)
    if error == "difference":
        return sigma - sigma_d, sigma
    if error == "composition":
        se = mrp.mrp_relative(sigma, sigma_d)
        return se, se
    raise ValueError(f"error = {error!r}: one of {ERRORS}")


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _Mv(sg, s2, v, sign):
    """[(1 - s2) I + sign 2 [sg x] + 2 sg sg^T] v (G: sign +1, G^-1: sign -1), in floats."""
    c = _cross(sg, v)
    d = 2.0 * _dot(sg, v)
    return tuple((1.0 - s2) * v[i] + sign * 2.0 * c[i] + d * sg[i] for i in range(3))


def _terms(sigma, omega, gains: SmcGains, sigma_d, omega_d, domega_d):
    """(s, a, omega): the sliding vector and the nominal acceleration a of Eq 6.53 (closed-form
    products of G, G^-1 and d/dt G^-1 of :mod:`flexsc.spacecraft.mrp`, written out in floats:
    the law is evaluated at every right-hand-side call)."""
    sigma, omega = _vec(sigma), _vec(omega)
    sigma_d = np.zeros(3) if sigma_d is None else _vec(sigma_d)
    se_arr, sg_arr = attitude_error(sigma, sigma_d, gains.error)
    w = tuple(omega.tolist())
    se = tuple(se_arr.tolist())
    sg = tuple(sg_arr.tolist())
    s2 = _dot(sg, sg)
    c = 4.0 / (1.0 + s2) ** 2
    sg_dot = tuple(0.25 * x for x in _Mv(sg, s2, w, 1.0))       # G(sg) omega
    se_dot = sg_dot                                             # sigma_d constant (rest to rest)
    Gi_se = tuple(c * x for x in _Mv(sg, s2, se, -1.0))
    Gi_sed = tuple(c * x for x in _Mv(sg, s2, se_dot, -1.0))
    a_dot = 2.0 * _dot(sg, sg_dot)
    c_dot = -8.0 * a_dot / (1.0 + s2) ** 3
    M_se = _Mv(sg, s2, se, -1.0)
    cr = _cross(sg_dot, se)
    p1, p2 = _dot(sg, se), _dot(sg_dot, se)
    Md_se = tuple(-a_dot * se[i] - 2.0 * cr[i] + 2.0 * (sg_dot[i] * p1 + sg[i] * p2) for i in range(3))
    Gid_se = tuple(c_dot * M_se[i] + c * Md_se[i] for i in range(3))
    lam = gains.lam
    s = [w[i] + lam * Gi_se[i] for i in range(3)]
    a = [-lam * (Gid_se[i] + Gi_sed[i]) for i in range(3)]
    if omega_d is not None:
        s = [x - y for x, y in zip(s, _vec(omega_d).tolist())]
    if domega_d is not None:
        a = [x + y for x, y in zip(a, _vec(domega_d).tolist())]
    return s, a, w


def sliding_vector(sigma, omega, gains: SmcGains, sigma_d=None, omega_d=None):
    """s = omega_e + lambda G^-1 sigma_e (scalar for a single axis)."""
    s, _, _ = _terms(sigma, omega, gains, sigma_d, omega_d, None)
    return float(s[0]) if np.ndim(sigma) == 0 else np.array(s)


def _torque_1axis(sig, w, J, gains: SmcGains, sigma_d, omega_d, domega_d, k):
    """Single-axis Eq 6.53 in scalars (the x component of the 3-axis law with sigma = [sig, 0, 0]):
    G = (1 + sig^2)/4, G^-1 = 4/(1 + sig^2), d/dt G^-1 = -8 sig sig'/(1 + sig^2)^2; composition:
    sigma_e = (sig - sig_d)/(1 + sig sig_d) = tan((theta - theta_d)/4)."""
    sd = 0.0 if sigma_d is None else float(np.ravel(sigma_d)[0])
    if gains.error == "composition":
        se = (sig - sd) / (1.0 + sig * sd)
        sg = se
    else:
        se, sg = sig - sd, sig
    q = 1.0 + sg * sg
    sg_dot = 0.25 * q * w
    lam = gains.lam
    s = w + lam * 4.0 * se / q
    a = -lam * (-8.0 * sg * sg_dot / (q * q) * se + w)
    if omega_d is not None:
        s -= float(np.ravel(omega_d)[0])
    if domega_d is not None:
        a += float(np.ravel(domega_d)[0])
    kk = float(np.ravel(gains.k if k is None else k)[0])
    tau_bar = -kk * min(1.0, max(-1.0, s / gains.phi))
    tau = J * a + tau_bar
    lim = gains.torque_limit
    if lim is not None:
        tau = min(lim, max(-lim, tau))
    return tau, s, tau_bar


def smc_torque(sigma, omega, J_nom, gains: SmcGains, sigma_d=None, omega_d=None, domega_d=None, k=None):
    """Eq 6.53 with the saturated switching term: returns (tau, s, tau_bar).  Single axis when
    ``sigma`` is a scalar (then J_nom scalar, results scalars).  ``k`` overrides gains.k (the
    adapted gain)."""
    if np.ndim(sigma) == 0 and np.ndim(J_nom) == 0:
        return _torque_1axis(float(sigma), float(omega), float(J_nom), gains, sigma_d, omega_d, domega_d, k)
    s, a, w = _terms(sigma, omega, gains, sigma_d, omega_d, domega_d)
    one = np.ndim(sigma) == 0
    k_in = gains.k if k is None else k
    if isinstance(k_in, (int, float)):
        kk = [float(k_in)] * 3
    else:                                   # per axis, or one value in a sequence / array
        kk = [float(x) for x in np.ravel(k_in)] * (3 if np.size(k_in) == 1 else 1)
    Jn = _mat(J_nom).tolist()
    Jw = [_dot(Jn[i], w) for i in range(3)]
    gyro = _cross(w, Jw)
    phi = gains.phi
    tau_bar = [-kk[i] * min(1.0, max(-1.0, s[i] / phi)) for i in range(3)]
    tau = [gyro[i] + _dot(Jn[i], a) + tau_bar[i] for i in range(3)]
    lim = gains.torque_limit
    if lim is not None:
        tau = [min(lim, max(-lim, x)) for x in tau]
    if one:
        return tau[0], s[0], tau_bar[0]
    return np.array(tau), np.array(s), np.array(tau_bar)


def robustness_delta(sigma, omega, J, J_nom, gains: SmcGains, sigma_d=None, omega_d=None, domega_d=None):
    """delta of Eq 6.55 for the inertia error dJ = J - J_nom (Eq 6.52)."""
    _, a, w = _terms(sigma, omega, gains, sigma_d, omega_d, domega_d)
    w, a = np.array(w), np.array(a)
    dJ = _mat(J) - _mat(J_nom)
    d = np.cross(w, dJ @ w) + dJ @ a
    return float(d[0]) if np.ndim(sigma) == 0 else d


def reaching_time_rigid(J: float, s0: float, k: float, phi: float) -> float:
    """Time for the rigid single-axis J s' = -k sat(s/Phi) (J_nom = J) to bring s from s0 to the
    layer |s| = Phi: J (|s0| - Phi) / k (guide 2.3: 2 J s for the 60 deg case)."""
    return J * (abs(s0) - phi) / k


# ------------------------------------------------------------------ closed-loop simulations
@dataclass
class SmcRun:
    """Histories of a closed-loop run (SI units, rad): ``t``; ``data`` name -> (nt, ...) array."""

    t: np.ndarray
    data: dict = field(default_factory=dict)
    nfev: int = 0
    seconds: float = 0.0
    method: str = ""


def _adapt_rate(s, khat, gains: SmcGains, n_axes: int):
    a = np.abs(np.atleast_1d(s))[:n_axes]
    rate = np.where(a > gains.phi, gains.gamma_k * a, 0.0)
    return np.where(np.atleast_1d(khat) >= gains.k_max, 0.0, rate)


def _output_times(duration: float, output_step: float) -> np.ndarray:
    """The sampling times of a run, 0 ... duration every output_step (s)."""
    t_eval = np.arange(0.0, duration + 0.5 * output_step, output_step)
    return t_eval[t_eval <= duration + 1e-12]


def _solve(f, x0, duration, output_step, method, rtol, atol, max_step):
    from scipy.integrate import solve_ivp

    t_eval = _output_times(duration, output_step)
    t0 = time.perf_counter()
    sol = solve_ivp(f, (0.0, duration), x0, method=method, t_eval=t_eval, rtol=rtol, atol=atol,
                    max_step=max_step)
    sec = time.perf_counter() - t0
    if sol.status != 0 or not sol.success:
        raise RuntimeError(f"closed-loop integration failed ({method}, status {sol.status}): {sol.message}")
    return sol, sec


def simulate_hub_plate(hp, gains: SmcGains, *, theta0: float, theta_d: float = 0.0, rate0: float = 0.0,
                       J_nom: float | None = None, duration: float = 50.0, output_step: float = 0.01,
                       method: str = "DOP853", rtol: float = 1e-8, atol: float = 1e-10,
                       max_step: float = 0.05, backend: str = "reference") -> SmcRun:
    """Single-axis SMC of the hub-plate (book 6.3.2.1): plant M q'' + C q' + K q = [tau; 0] of
    ``hp.matrices()`` (q = [theta; eta], the HubPlate interface), law on sigma = tan(theta/4).
    J_nom defaults to hp.J_total.  Histories: theta, rate, sigma, s, tau, tau_bar, eta, tip,
    k_hat, tau_d (= -D^T eta'', the flexible disturbance), delta (Eq 6.55).  ``backend``:
    ``reference`` (solve_ivp with ``method``) or ``fast`` (DOP853 on the compiled loop of
    :mod:`flexsc.control.hub_plate_loop`, the same steps)."""
    M, C, K = hp.matrices()
    n = M.shape[0]
    Jn = float(hp.J_total if J_nom is None else J_nom)
    sd = math.tan(theta_d / 4.0)
    x0 = _hub_plate_x0(n, gains, theta0, rate0)
    if backend == "fast":
        return _simulate_hub_plate_fast(hp, gains, M, C, K, Jn, sd, x0, duration, output_step, method,
                                        rtol, atol, max_step)
    if backend != "reference":
        raise ValueError(f"backend {backend!r}: fast or reference")
    Minv = np.linalg.inv(M)
    nk = 1 if gains.adaptive else 0

    def law(x, khat):
        sig = math.tan(x[0] / 4.0)
        return smc_torque(sig, x[n], Jn, gains, sigma_d=sd, k=None if khat is None else khat[0])

    def f(t, y):
        x = y[:2 * n]
        khat = y[2 * n:] if nk else None
        tau, s, _ = law(x, khat)
        F = -C @ x[n:] - K @ x[:n]
        F[0] += tau
        out = np.empty_like(y)
        out[:n] = x[n:]
        out[n:2 * n] = Minv @ F
        if nk:
            out[2 * n:] = _adapt_rate(s, khat, gains, 1)
        return out

    sol, sec = _solve(f, x0, duration, output_step, method, rtol, atol, max_step)
    Y = sol.y.T
    nt = Y.shape[0]
    keys = ("tau", "s", "tau_bar", "tau_d", "delta", "theta_ddot")
    h = {k: np.empty(nt) for k in keys}
    for i, (ti, y) in enumerate(zip(sol.t, Y)):
        x = y[:2 * n]
        khat = y[2 * n:] if nk else None
        tau, s, tb = law(x, khat)
        acc = f(ti, y)[n:2 * n]
        h["tau"][i], h["s"][i], h["tau_bar"][i] = tau, s, tb
        h["theta_ddot"][i] = acc[0]
        h["tau_d"][i] = Jn * acc[0] - tau                 # = -D^T eta'' when J_nom = J_total
        h["delta"][i] = robustness_delta(math.tan(x[0] / 4.0), x[n], hp.J_total, Jn, gains, sigma_d=sd)
    return _hub_plate_run(hp, gains, n, sol.t, Y, h, sol.nfev, sec, method)


def _fast_method(method: str) -> None:
    if method != "DOP853":
        raise ValueError(f"method {method!r}: the fast backend integrates with DOP853 (use backend reference)")


def _hub_plate_x0(n: int, gains: SmcGains, theta0: float, rate0: float) -> np.ndarray:
    """Initial state [theta, eta, theta', eta' (, k_hat)] of a hub-plate run, n = 1 + the modes."""
    x0 = np.zeros(2 * n + (1 if gains.adaptive else 0))
    x0[0] = theta0
    x0[n] = rate0
    if gains.adaptive:
        x0[2 * n] = float(np.atleast_1d(gains.k)[0])
    return x0


def _hub_plate_run(hp, gains: SmcGains, n: int, t, Y, h: dict, nfev: int, sec: float, method: str) -> SmcRun:
    """The SmcRun of a hub-plate run: states Y (nt, 2 n [+ 1]), n = 1 + the plate modes, and the
    law's histories h."""
    nt = Y.shape[0]
    eta = Y[:, 1:n]
    data = dict(theta=Y[:, 0], rate=Y[:, n], sigma=np.tan(Y[:, 0] / 4.0), eta=eta, eta_dot=Y[:, n + 1:2 * n],
                tip=eta @ np.asarray(hp.tip, float)[: n - 1],
                k_hat=(Y[:, 2 * n] if gains.adaptive else np.full(nt, float(np.atleast_1d(gains.k)[0]))), **h)
    if getattr(hp, "root_strain", None) is not None:
        data["root_strain"] = eta @ np.asarray(hp.root_strain, float)[: n - 1]
    return SmcRun(t=t, data=data, nfev=int(nfev), seconds=sec, method=method)


def _simulate_hub_plate_fast(hp, gains: SmcGains, M, C, K, Jn, sd, x0, duration, output_step, method,
                             rtol, atol, max_step) -> SmcRun:
    """:func:`simulate_hub_plate` on the compiled loop (same histories)."""
    from . import hub_plate_loop as hl

    _fast_method(method)
    n = M.shape[0]
    P = hl.loop_params(M, C, K, law=hl.SMC, torque_limit=gains.torque_limit,
                       smc=(gains.lam, float(np.atleast_1d(gains.k)[0]), gains.phi, Jn, sd,
                            gains.error == "composition", gains.torque_limit),
                       adapt=(gains.gamma_k, gains.k_max) if gains.adaptive else None)
    t_eval = _output_times(duration, output_step)
    t0 = time.perf_counter()
    Y, nfev = hl.integrate_loop(P, x0, t_eval, rtol=rtol, atol=atol, max_step=max_step, t_span=(0.0, duration))
    sec = time.perf_counter() - t0
    sig = hl.loop_signals(P, t_eval, Y)
    acc0 = sig["acc"][:, 0]
    h = {"tau": sig["tau"], "s": sig["s"], "tau_bar": sig["tau_bar"], "theta_ddot": acc0,
         "tau_d": Jn * acc0 - sig["tau"], "delta": (hp.J_total - Jn) * sig["a"]}   # Eq 6.55 on one axis: dJ a
    return _hub_plate_run(hp, gains, n, t_eval, Y, h, nfev, sec, "DOP853")


def simulate_spacecraft(model: SpacecraftModel, gains: SmcGains, *, J_nom: np.ndarray, q0, w0, q_d,
                        gamma0: float = 0.0, wing_rate: float = 0.0, order: int = 1, eta0=None,
                        duration: float = 100.0, output_step: float = 0.02, method: str = "DOP853",
                        rtol: float = 1e-8, atol: float = 1e-10, max_step: float = 0.05,
                        backend: str = "reference") -> SmcRun:
    """Three-axis SMC of the spacecraft with rotating wings (book 6.3.2.2): plant
    ``rhs_factory(model, gamma, order)`` (nonlinear time-varying, quaternion state, wings at
    ``wing_rate`` rad/s from ``gamma0``), the law on sigma = MRP(q) (short set, |sigma| <= 1)
    with the nominal inertia J_nom (Eq 6.57).  Histories: q, sigma, omega, euler (3-2-1), s,
    tau, tau_bar, eta, eta_dot, tip (wing 1, wing axes), gamma, k_hat, tau_d (flexible and
    time-varying disturbance w.r.t. J(gamma(t))), delta (Eq 6.55 with dJ = J(gamma(t)) - J_nom),
    principal_error (rad).  ``backend``: ``reference`` (solve_ivp with ``method`` on the
    rhs_factory plant, the law in Python) or ``fast`` (the compiled loop of
    :mod:`flexsc.control.spacecraft_smc_loop`: plant, law and DOP853; the "difference" error)."""
    N = model.N
    sigma_d = quat_to_mrp(q_d)
    J_nom = np.asarray(J_nom, float)
    x0 = _spacecraft_x0(N, gains, q0, w0, eta0)
    if backend == "fast":
        return _simulate_spacecraft_fast(model, gains, J_nom, sigma_d, x0, q_d, gamma0, wing_rate, order,
                                         duration, output_step, method, rtol, atol, max_step)
    if backend != "reference":
        raise ValueError(f"backend {backend!r}: fast or reference")
    nk = 3 if gains.adaptive else 0
    holder = {"k": None}

    def gam(t):
        return gamma0 + wing_rate * t, wing_rate, 0.0

    def law(x, khat):
        q = x[:4] / math.sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3])
        if q[0] < 0.0:                                   # short set, |sigma| <= 1 (shadow switch)
            q = -q
        return smc_torque(q[1:] / (1.0 + q[0]), x[4:7], J_nom, gains, sigma_d=sigma_d, k=khat)

    plant = rhs_factory(model, gam, order=order, torque=lambda t, x: law(x, holder["k"])[0], backend="reference")
    nx = 7 + 2 * N

    def f(t, y):
        holder["k"] = y[nx:] if nk else None
        out = np.empty_like(y)
        out[:nx] = plant(t, y[:nx])
        if nk:
            _, s, _ = law(y[:nx], holder["k"])
            out[nx:] = _adapt_rate(s, holder["k"], gains, 3)
        return out

    sol, sec = _solve(f, x0, duration, output_step, method, rtol, atol, max_step)
    Y = sol.y.T
    nt = Y.shape[0]
    h = {k: np.empty((nt, 3)) for k in ("tau", "s", "tau_bar", "tau_d", "delta", "sigma")}
    for i, (ti, y) in enumerate(zip(sol.t, Y)):
        x = y[:nx]
        khat = y[nx:] if nk else None
        holder["k"] = khat
        tau, s, tb = law(x, khat)
        dw = plant(ti, x)[4:7]
        J = model.fast_coefficients(gam(ti)[0])[0]
        w = x[4:7]
        h["tau"][i], h["s"][i], h["tau_bar"][i] = tau, s, tb
        h["tau_d"][i] = J @ dw + np.cross(w, J @ w) - tau
        h["sigma"][i] = quat_to_mrp(x[:4])
        h["delta"][i] = robustness_delta(h["sigma"][i], w, J, J_nom, gains, sigma_d=sigma_d)
    return _spacecraft_run(model, gains, q_d, sol.t, Y, h, gamma0, wing_rate, sol.nfev, sec, method)


def _spacecraft_x0(N: int, gains: SmcGains, q0, w0, eta0) -> np.ndarray:
    """Initial state [q, omega, eta, eta' (, k_hat)] of a spacecraft run, N modes."""
    x0 = np.concatenate([np.asarray(q0, float), np.asarray(w0, float),
                         np.zeros(N) if eta0 is None else np.asarray(eta0, float), np.zeros(N)])
    if gains.adaptive:
        x0 = np.concatenate([x0, np.broadcast_to(np.asarray(gains.k, float), (3,))])
    return x0


def _spacecraft_run(model, gains: SmcGains, q_d, t, Y, h: dict, gamma0, wing_rate, nfev, sec, method) -> SmcRun:
    """The SmcRun of a spacecraft run: states Y (nt, 7 + 2N [+ 3]) and the law's histories h."""
    N = model.N
    nx = 7 + 2 * N
    nt = Y.shape[0]
    q = Y[:, :4] / np.linalg.norm(Y[:, :4], axis=1, keepdims=True)
    eta = Y[:, 7:7 + N]
    data = dict(q=q, omega=Y[:, 4:7], euler=dcm_to_euler321(quat_to_dcm(q)), eta=eta, eta_dot=Y[:, 7 + N:nx],
                tip=model.tip_displacement(eta, 0), gamma=gamma0 + wing_rate * t,
                k_hat=(Y[:, nx:] if gains.adaptive else np.broadcast_to(np.asarray(gains.k, float), (nt, 3)).copy()),
                principal_error=principal_angle(q, q_d), **h)
    return SmcRun(t=t, data=data, nfev=int(nfev), seconds=sec, method=method)


def _simulate_spacecraft_fast(model, gains: SmcGains, J_nom, sigma_d, x0, q_d, gamma0, wing_rate, order,
                              duration, output_step, method, rtol, atol, max_step) -> SmcRun:
    """:func:`simulate_spacecraft` on the compiled loop (same histories; delta of Eq 6.55 and the
    disturbance from J(gamma) of the model's harmonics, vectorised)."""
    from . import spacecraft_smc_loop as sl

    _fast_method(method)
    P = sl.smc_spacecraft_params(model, gains, J_nom=J_nom, sigma_d=sigma_d, gamma0=gamma0, wing_rate=wing_rate,
                                 order=order)
    t_eval = _output_times(duration, output_step)
    t0 = time.perf_counter()
    Y, nfev = sl.integrate_smc_spacecraft(P, x0, t_eval, duration=duration, rtol=rtol, atol=atol, max_step=max_step)
    sec = time.perf_counter() - t0
    sig = sl.smc_spacecraft_signals(P, t_eval, Y)
    w = Y[:, 4:7]
    J = model.harmonic_coefficients(gamma0 + wing_rate * t_eval)["J"]               # (nt, 3, 3)
    Jw = np.einsum("tij,tj->ti", J, w)
    dJ = J - J_nom
    h = {"tau": sig["tau"], "s": sig["s"], "tau_bar": sig["tau_bar"],
         "tau_d": np.einsum("tij,tj->ti", J, sig["dw"]) + np.cross(w, Jw) - sig["tau"],
         "sigma": quat_to_mrp(Y[:, :4]),
         # Eq 6.55 at the law's sigma (the short set of the normalised attitude, as quat_to_mrp)
         "delta": np.cross(w, np.einsum("tij,tj->ti", dJ, w)) + np.einsum("tij,tj->ti", dJ, sig["a"])}
    return _spacecraft_run(model, gains, q_d, t_eval, Y, h, gamma0, wing_rate, nfev, sec, "DOP853")
