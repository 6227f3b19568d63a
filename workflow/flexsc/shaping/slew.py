"""Rest-to-rest slews of the spacecraft with rotating wings by input shaping (book 5.2-5.4).

The rigid-body reference is the eigen-axis bang-bang of Eq 5.10, 5.18-5.19: the body
angular acceleration a(t) = chi(t) a0 with chi = +1 for the first half of the maneuver and
-1 for the second, a0 chosen so that the rigid body reaches the target attitude at rest.
The variable-amplitude shapers (flexsc.shaping) replace chi by a piecewise-constant profile
whose modal forcing -D(gamma(t))^T a(t) (Eq 5.15) leaves the designed modes at rest.  In
both cases the torque applied to the platform is the rigid model's inverse dynamics for
that acceleration (Eq 5.10 with the time-varying inertia of the rotating wings),

    tau = J a + omega x (J omega + gamma' h) + gamma' J_gamma omega + gamma'^2 h_gamma,

and the response is that of the flexible, time-varying spacecraft model
(flexsc.spacecraft, first-order model of Eq 2.132).

Quaternions: the package's convention (flexsc.spacecraft.kinematics): Hamilton quaternions
of the body -> inertial rotation, scalar first, in the config, the maneuver, the shaper and
the spacecraft state; scipy's ``Rotation`` (scalar last) is called with ``scalar_first=True``.
Euler angles for targets: scipy's sequences (``"xyz"``: extrinsic x, y, z = intrinsic 3-2-1,
R = R_z(psi) R_y(theta) R_x(phi)).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..core.errors import check_solve_ivp
from ..shaping import shapers as sh
from ..spacecraft import SpacecraftModel, rhs_factory
from ..spacecraft.dynamics import BACKENDS, integrate_compiled

__all__ = ["SlewTarget", "ManeuverSpec", "ShaperDesign", "Maneuver", "maneuver", "bang_bang_chi", "design_profile",
           "rigid_rates", "rigid_torque_law", "chebyshev_table", "chebyshev_torque", "flexible_torque_table",
           "plant", "simulate_slew", "residuals",
           "ORDERS"]

ORDERS = {"unshaped": 0, "zv": 1, "zvd": 2, "zvdd": 3}


@dataclass(frozen=True)
class SlewTarget:
    """The attitude a slew reaches from the identity (config ``shaping.maneuver.target``).

    Parameters
    ----------
    euler_deg : sequence of float, (3,)
        Euler angles [deg] of ``sequence`` (5.3.2: roll, pitch, yaw).
    sequence : str
        scipy Euler sequence (``"xyz"``: extrinsic x, y, z = intrinsic 3-2-1).
    quaternion : sequence of float, (4,), optional
        Target quaternion, scalar first (normalised); when given it replaces the Euler angles.
    """

    euler_deg: tuple[float, ...]
    sequence: str
    quaternion: tuple[float, ...] | None = None

    def __post_init__(self):
        object.__setattr__(self, "euler_deg", tuple(float(v) for v in self.euler_deg))
        object.__setattr__(self, "sequence", str(self.sequence))
        if self.quaternion is not None:
            object.__setattr__(self, "quaternion", tuple(float(v) for v in self.quaternion))

    def as_quaternion(self) -> np.ndarray:
        """The target attitude as a unit quaternion, scalar first."""
        if self.quaternion is not None:
            q = np.asarray(self.quaternion, float)
            return q / np.linalg.norm(q)
        from scipy.spatial.transform import Rotation

        return Rotation.from_euler(self.sequence, list(self.euler_deg), degrees=True).as_quat(scalar_first=True)


@dataclass(frozen=True)
class ManeuverSpec:
    """A rest-to-rest slew as configured (config ``shaping.maneuver``, 5.3.2).

    Parameters
    ----------
    duration : float
        Slew time [s] (bang-bang: accelerate for half of it, decelerate for the other half).
    target : SlewTarget
        Attitude to reach.
    wing_rate_dps : float
        The wings' rotation rate about x_s [deg/s].
    gamma0_deg : float
        Wing angle at t = 0 [deg].
    settle : float, optional
        Free motion after the slew [s], over which the residuals are taken; None where no
        slew is simulated (a shaper design does not read it).
    """

    duration: float
    target: SlewTarget
    wing_rate_dps: float
    gamma0_deg: float
    settle: float | None = None

    def __post_init__(self):
        for name in ("duration", "wing_rate_dps", "gamma0_deg"):
            object.__setattr__(self, name, float(getattr(self, name)))
        if self.settle is not None:
            object.__setattr__(self, "settle", float(self.settle))


@dataclass(frozen=True)
class ShaperDesign:
    """Settings of the variable-amplitude shaper design (config ``shaping.design``, Eq 5.16-5.47).

    Parameters
    ----------
    n_intervals : int
        Piecewise-constant intervals of the slew (Eq 5.18-5.19).
    n_modes : int
        Designed modes: the first ``n_modes`` of the model.
    formulation : str
        ``"exact"`` (zero-vibration integrals at each designed pole) or ``"book"`` (Eq 5.17, 5.24).
    zeta : float or None
        Damping ratio the design assumes; None: the plant's modal damping.
    tol : float
        SLSQP ftol.
    maxiter : int
        SLSQP iterations.
    max_constraint_residual : float
        Largest constraint residual a design may leave.
    """

    n_intervals: int
    n_modes: int
    formulation: str
    zeta: float | None
    tol: float
    maxiter: int
    max_constraint_residual: float

    def __post_init__(self):
        for name in ("n_intervals", "n_modes", "maxiter"):
            object.__setattr__(self, name, int(getattr(self, name)))
        for name in ("tol", "max_constraint_residual"):
            object.__setattr__(self, name, float(getattr(self, name)))
        object.__setattr__(self, "formulation", str(self.formulation))
        if self.zeta is not None:
            object.__setattr__(self, "zeta", float(self.zeta))


@dataclass(frozen=True)
class Maneuver:
    duration: float                 # s
    n_intervals: int
    q_target: np.ndarray            # scalar first
    gamma0: float                   # rad
    wing_rate: float                # rad/s

    @property
    def dt(self) -> float:
        return self.duration / self.n_intervals

    @property
    def a0(self) -> np.ndarray:
        return sh.eigenaxis_bang_bang(self.q_target, self.duration)

    def gamma(self, t):
        return self.gamma0 + self.wing_rate * t, self.wing_rate, 0.0


def maneuver(spec: ManeuverSpec, n_intervals: int) -> Maneuver:
    """The slew of ``spec`` on ``n_intervals`` piecewise-constant intervals (angles in rad).

    Parameters
    ----------
    spec : ManeuverSpec
        The configured slew.
    n_intervals : int
        Intervals of the acceleration profile (:attr:`ShaperDesign.n_intervals`).

    Returns
    -------
    Maneuver
    """
    return Maneuver(duration=spec.duration, n_intervals=int(n_intervals), q_target=spec.target.as_quaternion(),
                    gamma0=np.radians(spec.gamma0_deg), wing_rate=np.radians(spec.wing_rate_dps))


def bang_bang_chi(n: int) -> np.ndarray:
    half = n // 2
    return np.tile(np.r_[np.ones(half), -np.ones(n - half)], (3, 1))


def design_profile(model: SpacecraftModel, man: Maneuver, shaper: str, design: ShaperDesign):
    """chi (3, n) of a shaper ('unshaped' = rigid bang-bang) and the optimiser's result; the
    design assumes the damping ``design.zeta`` (None: the model's)."""
    if shaper not in ORDERS:
        raise ValueError(f"unknown shaper {shaper!r}; allowed: {sorted(ORDERS)}")
    if ORDERS[shaper] == 0:
        return bang_bang_chi(man.n_intervals), None
    n = design.n_modes
    assert model.zeta is not None       # SpacecraftModel.__post_init__ replaces the default None by zeros
    prob = sh.VAProblem(duration=man.duration, n_intervals=man.n_intervals, a0=man.a0, q_target=man.q_target,
                        coupling=lambda t: model.fast_coefficients(man.gamma(t)[0])[1],
                        rate_coupling=lambda t: man.gamma(t)[1] * model.fast_coefficients(man.gamma(t)[0])[5],
                        omegas=model.omega[:n],
                        zetas=(np.asarray(model.zeta[:n], float) if design.zeta is None     # None: the plant's
                               else np.full(n, design.zeta)),
                        order=ORDERS[shaper], formulation=design.formulation)
    res = sh.solve_va_shaper(prob, tol=design.tol, maxiter=design.maxiter)
    return res.chi, res


def _accel_table(chi: np.ndarray, man: Maneuver):
    a = (chi * man.a0[:, None]).T                                   # (n, 3)
    start = np.vstack([np.zeros(3), np.cumsum(a, axis=0)[:-1] * man.dt])
    return a, start


def rigid_rates(chi: np.ndarray, man: Maneuver, t) -> tuple[np.ndarray, np.ndarray]:
    """Rigid body rate omega(t) and acceleration a(t), each (len(t), 3), of the profile chi."""
    a, start = _accel_table(chi, man)
    t = np.atleast_1d(np.asarray(t, float))
    k = np.clip((t // man.dt).astype(int), 0, man.n_intervals - 1)
    w = start[k] + a[k] * (t - k * man.dt)[:, None]
    acc = a[k].copy()
    after = t >= man.duration
    w[after] = a.sum(axis=0) * man.dt
    acc[after] = 0.0
    return w, acc


def rigid_torque_law(model: SpacecraftModel, chi: np.ndarray, man: Maneuver):
    """Eq 5.10 for the time-varying rigid spacecraft: (t, x) -> the torque that gives the rigid
    body the acceleration chi a0 (zero after the maneuver), the wings' flexibility ignored."""
    a, start = _accel_table(chi, man)

    def tau(t, x=None):
        if t >= man.duration:
            return np.zeros(3)
        k = min(int(t // man.dt), man.n_intervals - 1)
        w = start[k] + a[k] * (t - k * man.dt)
        g, gd, _ = man.gamma(t)
        J, _, _, h, J_g, _, _, h_g = model.fast_coefficients(g)
        return J @ a[k] + np.cross(w, J @ w + gd * h) + gd * (J_g @ w) + gd * gd * h_g

    return tau


N_CHEB = 12


def chebyshev_table(law, man: Maneuver, state=None) -> np.ndarray:
    """Tabulate a torque law that is smooth inside each interval: Chebyshev coefficients
    (n_intervals, N_CHEB, 3) at N_CHEB points per interval (fit error far below the solver
    tolerances).  ``state(k, t)`` gives the state the law needs, if any."""
    nodes = np.cos(np.pi * (np.arange(N_CHEB) + 0.5) / N_CHEB)
    coef = np.empty((man.n_intervals, N_CHEB, 3))
    for k in range(man.n_intervals):
        ts = (k + (nodes + 1) / 2) * man.dt
        vals = np.array([law(t, None if state is None else state(k, t)) for t in ts])
        coef[k] = np.polynomial.chebyshev.chebfit(nodes, vals, N_CHEB - 1)
    return coef


class _ChebyshevTorque:
    """The torque function ``tau(t, x=None)`` of :func:`chebyshev_torque`; its ``chebyshev``
    attribute (table, interval, end of the maneuver) is what the compiled backend integrates."""

    def __init__(self, coef: np.ndarray, man: Maneuver):
        self._coef = coef
        self._man = man
        self.chebyshev = (np.asarray(coef, float), man.dt, man.duration)

    def __call__(self, t, x=None):
        man = self._man
        if t >= man.duration:
            return np.zeros(3)
        k = min(int(t // man.dt), man.n_intervals - 1)
        return np.polynomial.chebyshev.chebval(2 * (t - k * man.dt) / man.dt - 1, self._coef[k])


def chebyshev_torque(coef: np.ndarray, man: Maneuver) -> _ChebyshevTorque:
    """t -> torque from a table of :func:`chebyshev_table` (zero after the maneuver)."""
    return _ChebyshevTorque(coef, man)


def _integrate(f, x0, edges, t_out, rtol, atol, dense=False):
    """Integrate interval by interval (the input jumps at each edge); samples at t_out."""
    from scipy.integrate import solve_ivp  # here, not at import: the parse-time checks import this module

    X = np.empty((t_out.size, x0.size))
    x, sols, nfev = x0, [], 0
    for a, b in zip(edges[:-1], edges[1:]):
        if b <= a:
            continue
        sel = (t_out >= a) & (t_out < b)
        sol = solve_ivp(f, (a, b), x, method="DOP853", rtol=rtol, atol=atol, t_eval=np.r_[t_out[sel], b],
                        dense_output=dense)
        check_solve_ivp(sol, f"slew integration on [{a}, {b}] s (DOP853)", t_end=b, rtol=rtol, atol=atol)
        X[sel] = sol.y[:, :-1].T
        x = sol.y[:, -1]
        nfev += sol.nfev
        if dense:
            sols.append((a, b, sol.sol))
    X[t_out >= edges[-1]] = x
    return X, sols, nfev


def flexible_torque_table(model: SpacecraftModel, chi: np.ndarray, man: Maneuver, rtol: float,
                          atol: float, backend: str = "reference") -> np.ndarray:
    """Chebyshev table of the open-loop torque under which the NOMINAL flexible model's
    platform follows the designed acceleration exactly: tau = (J - D D^T)(a - w'_0(x)) along
    the nominal motion, w'_0 the platform acceleration of the model's right-hand side at zero
    torque.  This is the inverse dynamics of Eq 2.132 along the trajectory for which the
    shaper's modal forcing -D^T a (Eq 5.15) is exact; on a perturbed plant it stays the same
    function of time.  ``backend="fast"``: the compiled right-hand side and DOP853
    (flexsc.spacecraft.fast; equal to the reference to rounding)."""
    if backend not in BACKENDS:
        raise ValueError(f"backend {backend!r}; allowed: {list(BACKENDS)}")
    if backend == "fast":
        return _flexible_torque_table_compiled(model, chi, man, rtol, atol)
    f0 = rhs_factory(model, man.gamma, order=1)
    a_tab, _ = _accel_table(chi, man)

    def law(t, x):
        g = man.gamma(t)[0]
        J, D = model.fast_coefficients(g)[:2]
        return (J - D @ D.T) @ (a_tab[min(int(t // man.dt), man.n_intervals - 1)] - f0(t, x)[4:7])

    f = rhs_factory(model, man.gamma, order=1, torque=law)
    x0 = np.concatenate([[1.0, 0.0, 0.0, 0.0], np.zeros(3 + 2 * model.N)])
    edges = np.r_[np.arange(man.n_intervals + 1) * man.dt]
    _, sols, _ = _integrate(f, x0, edges, np.zeros(0), rtol, atol, dense=True)
    return chebyshev_table(law, man, state=lambda k, t: sols[k][2](t))


def simulate_slew(model: SpacecraftModel, torque, man: Maneuver, settle: float, rtol: float, atol: float,
                  output_step: float, backend: str = "reference") -> dict:
    """Open-loop slew of ``model`` (first-order time-varying model, Eq 2.132) under the torque
    function ``torque(t)``, then ``settle`` seconds of free motion.  ``backend="fast"``: a
    Chebyshev torque (:func:`chebyshev_torque`) is integrated by the compiled DOP853 of
    flexsc.spacecraft (equal to the reference to rounding), any other torque function by
    solve_ivp with the compiled right-hand side."""
    from scipy.spatial.transform import Rotation

    N = model.N
    x0 = np.concatenate([[1.0, 0.0, 0.0, 0.0], np.zeros(3 + 2 * N)])
    t_end = man.duration + settle
    t_out = np.arange(0.0, t_end + 0.5 * output_step, output_step)
    t_out = t_out[t_out <= t_end + 1e-12]
    edges = np.r_[np.arange(man.n_intervals + 1) * man.dt, t_end]
    if backend not in BACKENDS:
        raise ValueError(f"backend {backend!r}; allowed: {list(BACKENDS)}")
    cheb = getattr(torque, "chebyshev", None)
    if backend == "fast" and cheb is not None:
        X, _, nfev = integrate_compiled(model, order=1, gamma0=man.gamma0, rate=man.wing_rate, x0=x0, edges=edges,
                                        t_out=t_out, rtol=rtol, atol=atol, torque="chebyshev", table=cheb[0],
                                        interval=cheb[1], torque_end=cheb[2])
        torques = _chebyshev_values(cheb, t_out)
    else:
        f = rhs_factory(model, man.gamma, order=1, torque=lambda t, x: torque(t), backend=backend)
        X, _, nfev = _integrate(f, x0, edges, t_out, rtol, atol)
        torques = None
    q = X[:, :4] / np.linalg.norm(X[:, :4], axis=1, keepdims=True)
    att = Rotation.from_quat(q, scalar_first=True)
    err = Rotation.from_quat(man.q_target, scalar_first=True).inv() * att
    eta = X[:, 7:7 + N]
    return {"t": t_out, "q": q, "omega": X[:, 4:7], "eta": eta, "eta_dot": X[:, 7 + N:],
            "tip": model.tip_displacement(eta, 0),
            "torque": np.array([torque(t) for t in t_out]) if torques is None else torques,
            "euler_deg": np.degrees(att.as_euler("xyz")),
            "attitude_error_deg": np.degrees(err.magnitude()), "nfev": nfev}


def _chebyshev_values(cheb, t: np.ndarray) -> np.ndarray:
    """:func:`chebyshev_torque` at an array of times (the same Clenshaw recurrence as numpy's
    chebval, element by element: identical values)."""
    coef, dt, duration = cheb
    n, nc = coef.shape[0], coef.shape[1]
    k = np.minimum((t // dt).astype(int), n - 1)
    x = (2 * (t - k * dt) / dt - 1)[:, None]
    c = coef[k]
    if nc == 1:
        out = c[:, 0] + 0 * x
    elif nc == 2:
        out = c[:, 0] + c[:, 1] * x
    else:
        x2 = 2 * x
        c0, c1 = c[:, -2], c[:, -1]
        for i in range(3, nc + 1):
            c0, c1 = c[:, -i] - c1, c0 + c1 * x2
        out = c0 + c1 * x
    out[t >= duration] = 0.0
    return out


def _flexible_torque_table_compiled(model: SpacecraftModel, chi: np.ndarray, man: Maneuver, rtol: float,
                                    atol: float) -> np.ndarray:
    """flexible_torque_table(backend="fast"): the nominal motion under the prescribed platform
    acceleration by the compiled integrator, sampled at the Chebyshev nodes of every interval
    (the same dense-output interpolants the reference evaluates)."""
    a_tab, _ = _accel_table(chi, man)
    nodes = np.cos(np.pi * (np.arange(N_CHEB) + 0.5) / N_CHEB)
    ts = np.array([(k + (nodes + 1) / 2) * man.dt for k in range(man.n_intervals)]).ravel()
    order = np.argsort(ts, kind="stable")
    x0 = np.concatenate([[1.0, 0.0, 0.0, 0.0], np.zeros(3 + 2 * model.N)])
    edges = np.r_[np.arange(man.n_intervals + 1) * man.dt]
    X, _, _ = integrate_compiled(model, order=1, gamma0=man.gamma0, rate=man.wing_rate, x0=x0, edges=edges,
                                 t_out=ts[order], rtol=rtol, atol=atol, torque="prescribed", table=a_tab,
                                 interval=man.dt)
    from ..spacecraft.fast import prescribed_torques
    vals = np.empty((ts.size, 3))
    vals[order] = prescribed_torques(ts[order], X, np.ascontiguousarray(a_tab[:, None, :]), man.dt, 1.0,
                                     man.gamma0, man.wing_rate, *model.fast_arrays())
    # chebyshev_table's per-interval fits as one least-squares problem (same Vandermonde matrix)
    V = vals.reshape(man.n_intervals, N_CHEB, 3).transpose(1, 0, 2).reshape(N_CHEB, -1)
    coef = np.polynomial.chebyshev.chebfit(nodes, V, N_CHEB - 1)
    return np.ascontiguousarray(coef.reshape(N_CHEB, man.n_intervals, 3).transpose(1, 0, 2))


def plant(model: SpacecraftModel, freq_error: float, zeta: float) -> SpacecraftModel:
    """The simulated plant: frequencies (1 + freq_error) times the design's, modal damping zeta."""
    return replace(model, omega=model.omega * (1.0 + freq_error), zeta=np.full(model.N, float(zeta)))


def residuals(sim: dict, t_from: float, t_to: float, n_modes: int = 3) -> dict:
    """Peak and RMS of each residual quantity over [t_from, t_to]."""
    w = (sim["t"] >= t_from) & (sim["t"] <= t_to)
    series = {f"eta{k + 1}": sim["eta"][w, k] for k in range(n_modes)}
    series["tip_y_m"] = sim["tip"][w, 1]
    series["tip_z_m"] = sim["tip"][w, 2]
    series["attitude_error_deg"] = sim["attitude_error_deg"][w]
    return {k: (float(np.abs(v).max()), float(np.sqrt(np.mean(v**2)))) for k, v in series.items()}
