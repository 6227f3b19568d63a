"""Discrete-time hardware-in-the-loop twin of the air-bearing testbed (book 7.2-7.4).

Plant: the single-axis hub-plate with MFC patches (:class:`flexsc.structures.piezo_plate.PiezoHubPlate`,
J_total = 10.00 kg m^2), a viscous air-drag torque -c_v omega on the hub (in the linear part)
and an optional quadratic drag -c_q omega |omega| (at the sample instants), driven by the
reaction wheel's torque tau_w and the patch voltage V:

    J theta'' + D^T eta'' = tau_w - c_v theta' + tau_q
    D theta'' + eta'' + 2 zeta Omega eta' + Omega^2 eta = B_a V
    tau_w' = (u - tau_w) / T_w          (wheel torque lag; tau_w = u when T_w = 0 or the wheel is ideal)
    h_w' = -tau_w                       (wheel momentum, |h_w| <= h_max)

The linear part is advanced exactly between samples for inputs held constant over the sample
(zero-order hold): one matrix exponential of the augmented system per run
(scipy.linalg.expm([[A, B], [0, 0]] dt)).  The nonlinear parts (saturations, the momentum
limit, quadratic drag, the controller: sliding mode 6.53 and PPF 6.59-6.60) act at the sample
instants.  Signal chain per sample k (t_k = k dt):

  true state -> FOG volts -> A/D -> rate (nominal SF) -> LPF -> omega_f;  theta_m = theta_0 + sum omega_raw dt
             -> gauge/bridge/MP30 volts -> A/D -> strain (nominal GF) -> LPF -> eps_f
  controller(theta_m, omega_f, eps_f) -> torque command -> delay -> saturation / momentum limit -> wheel lag
                                     -> PPF voltage command -> D/A -> amplifier (clip [-500, 1500] V) -> patches

Noise: numpy default_rng(seed), one standard-normal draw per sensor and sample.
"""
from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass, field, replace
from typing import Any, Callable

import numpy as np
import scipy.linalg as la

from .instruments import ADC, FOG, Amplifier, LowPass, StrainChain, Wheel

__all__ = ["Instruments", "TwinSetup", "OpenLoopTorque", "SmcPpfController", "zoh_matrices", "run_twin",
           "discrete_ppf"]


@dataclass(frozen=True)
class Instruments:
    fog: FOG = field(default_factory=FOG)
    strain: StrainChain = field(default_factory=StrainChain)
    adc: ADC = field(default_factory=ADC)
    lpf_rate: LowPass = field(default_factory=LowPass)
    lpf_strain: LowPass = field(default_factory=LowPass)
    wheel: Wheel = field(default_factory=Wheel)
    amplifier: Amplifier = field(default_factory=Amplifier)

    def ideal(self) -> "Instruments":
        """Every instrument switched off (the patch voltage limits still hold)."""
        return Instruments(fog=replace(self.fog, enabled=False), strain=replace(self.strain, enabled=False),
                           adc=replace(self.adc, enabled=False), lpf_rate=replace(self.lpf_rate, enabled=False),
                           lpf_strain=replace(self.lpf_strain, enabled=False),
                           wheel=replace(self.wheel, enabled=False, time_constant=0.0, delay_steps=0),
                           amplifier=replace(self.amplifier, enabled=False))


@dataclass(frozen=True)
class TwinSetup:
    dt: float = 1e-3                     # s, controller sample time
    t_end: float = 60.0                  # s
    theta0: float = 0.0                  # rad, initial hub angle (error coordinate for the SMC runs)
    omega0: float = 0.0                  # rad/s, initial hub rate (the plate at rest relative to the hub)
    drag_viscous: float = 0.0            # N m s/rad
    drag_quadratic: float = 0.0          # N m s^2/rad^2
    seed: int = 0
    record_every: int = 10               # store every k-th sample
    backend: str = "fast"                # fast: the compiled loop (flexsc.testbed.twin_fast); reference: Python


class OpenLoopTorque:
    """Feed-forward torque profile tau(t) (bang-bang, shaped), no patch voltage."""

    def __init__(self, torque: Callable[[float], float], n_channels: int = 1):
        self.torque = torque
        self.nch = n_channels

    def reset(self):
        return self

    def step(self, t, theta_m, omega_f, eps_f):
        return float(self.torque(t)), np.zeros(self.nch), np.nan

    def sequence(self, t: np.ndarray) -> np.ndarray:
        """The torque at the sample times ``t`` (the profile's ``sample`` if it has one: the same
        values as its scalar calls, vectorised)."""
        f = getattr(self.torque, "sample", None)
        return np.asarray(f(t), float) if f is not None else np.array([float(self.torque(x)) for x in t])


def discrete_ppf(omega_c: np.ndarray, zeta_c: float, dt: float):
    """(Ad, Bd) of the compensators 6.59 on e = [eps; eps'] with input y held over dt (ZOH)."""
    nc = omega_c.size
    A = np.block([[np.zeros((nc, nc)), np.eye(nc)], [-np.diag(omega_c**2), -np.diag(2 * zeta_c * omega_c)]])
    B = np.r_[np.zeros(nc), omega_c**2][:, None]
    E = la.expm(np.block([[A, B], [np.zeros((1, 2 * nc + 1))]]) * dt)
    return E[:2 * nc, :2 * nc], E[:2 * nc, 2 * nc]


class SmcPpfController:
    """The sliding-mode law (``law(theta_err, omega) -> (tau, s)``, the same code as the ideal
    simulations) on the measured attitude and filtered rate, plus, if ``ppf`` is given, the
    PPF compensators (Eq 6.59, discretised exactly for a held input) fed by the filtered strain."""

    def __init__(self, law, ppf=None, dt: float = 1e-3, theta_target: float = 0.0, n_channels: int = 1):
        self.law, self.ppf, self.dt, self.target, self.nch = law, ppf, dt, theta_target, n_channels
        if ppf is not None:
            self.Ad, self.Bd = discrete_ppf(ppf.omega_c, ppf.zeta_c, dt)
            self.Cv = ppf.G * ppf.omega_c**2                 # (n_ch, n_c)
        self.reset()

    def reset(self):
        self.e = np.zeros(0 if self.ppf is None else 2 * self.ppf.n_c)
        return self

    def step(self, t, theta_m, omega_f, eps_f):
        tau, s = self.law(theta_m - self.target, omega_f)
        if self.ppf is None:
            return tau, np.zeros(self.nch), s
        nc = self.ppf.n_c
        V = self.Cv @ self.e[:nc]
        self.e = self.Ad @ self.e + self.Bd * eps_f
        return tau, V, s


def zoh_matrices(plant, dt: float, drag_viscous: float = 0.0, wheel_lag: float = 0.0):
    """(Phi, Gamma) of the augmented linear plant z = [theta; eta; theta'; eta'; tau_w; h_w] with
    inputs u = [torque command; V (n_ch); extra hub torque], exact for inputs held over dt."""
    A, B = plant.state_space(drag=drag_viscous)       # inputs [tau; V]
    nx, nv = A.shape[0], B.shape[1] - 1
    nz, nu = nx + 2, 2 + nv
    Ac = np.zeros((nz, nz))
    Bc = np.zeros((nz, nu))
    Ac[:nx, :nx] = A
    Bc[:nx, 1:1 + nv] = B[:, 1:]
    Bc[:nx, 1 + nv] = B[:, 0]                          # extra hub torque (quadratic drag)
    if wheel_lag > 0:
        Ac[:nx, nx] = B[:, 0]                          # hub torque = wheel torque state
        Ac[nx, nx] = -1.0 / wheel_lag
        Bc[nx, 0] = 1.0 / wheel_lag
        Ac[nx + 1, nx] = -1.0
    else:
        Bc[:nx, 0] = B[:, 0]                           # hub torque = command
        Bc[nx + 1, 0] = -1.0
    E = la.expm(np.block([[Ac, Bc], [np.zeros((nu, nz + nu))]]) * dt)
    return E[:nz, :nz], E[:nz, nz:]


#: the scalar histories of a run, in the order the compiled loop returns them
RECORDED = ("theta", "omega", "theta_meas", "rate_raw", "rate_filt", "strain", "strain_raw", "strain_filt", "tau_cmd",
            "tau_wheel", "h_wheel", "s", "tip")


def run_twin(plant, controller, inst: Instruments, setup: TwinSetup) -> dict:
    """One run of the twin; histories sampled every ``setup.record_every`` samples (SI, rad).
    ``setup.backend``: ``fast``, the compiled loop (:func:`flexsc.testbed.twin_fast.twin_loop`);
    ``reference``, the loop below (the same arithmetic in Python, ~20x slower)."""
    if setup.backend == "fast":
        return _run_twin_fast(plant, controller, inst, setup)
    if setup.backend != "reference":
        raise ValueError(f"twin backend {setup.backend!r}; allowed: fast, reference")
    t0_wall = time.perf_counter()
    dt = setup.dt
    n = plant.n
    nch = plant.B_a.shape[1]
    wh, amp, adc = inst.wheel, inst.amplifier, inst.adc
    nt, lag, Phi, Gam, noise, z = _run_setup(plant, inst, setup)
    nx = 2 * (n + 1)
    fs = 1.0 / dt
    f_rate = inst.lpf_rate.make(fs)
    f_strain = inst.lpf_strain.make(fs)
    delay = deque([0.0] * wh.delay_steps) if wh.enabled else None
    controller.reset()

    theta_m = setup.theta0
    rs, tip = plant.root_strain, plant.tip
    keep = np.arange(0, nt, setup.record_every)
    nk = keep.size
    # histories (arrays) and, at the end, the times "t" and the wall-clock seconds "wall_s" (a float)
    rec: dict[str, Any] = {k: np.empty(nk) for k in ("theta", "omega", "theta_meas", "rate_raw", "rate_filt", "strain",
                                      "strain_raw", "strain_filt", "tau_cmd", "tau_wheel", "h_wheel", "s", "tip")}
    rec["V"] = np.empty((nk, nch))
    rec["eta"] = np.empty((nk, n))
    j = 0
    u = np.zeros(2 + nch)
    for k in range(nt):
        t = k * dt
        th, om = z[0], z[n + 1]
        eta = z[1:n + 1]
        eps = float(rs @ eta)
        # --- sensors
        if inst.fog.enabled:
            w_raw = inst.fog.rate(adc(inst.fog.volts(om, noise[k, 0])))
        else:
            w_raw = om
        if inst.strain.enabled:
            e_raw = inst.strain.strain(adc(inst.strain.volts(eps, noise[k, 1])))
        else:
            e_raw = eps
        w_f = f_rate.step(w_raw) if f_rate is not None else w_raw
        e_f = f_strain.step(e_raw) if f_strain is not None else e_raw
        th_m = theta_m if inst.fog.enabled else th
        # --- controller
        tau_c, V_c, s = controller.step(t, th_m, w_f, e_f)
        # --- actuators
        if delay is not None and wh.delay_steps:
            delay.append(tau_c)
            tau_d = delay.popleft()
        else:
            tau_d = tau_c
        tau_u = wh.limit(tau_d, z[nx + 1])
        V = np.array([amp(v) for v in np.atleast_1d(V_c)])
        tau_q = -setup.drag_quadratic * om * abs(om)
        if j < nk and keep[j] == k:
            rec["theta"][j], rec["omega"][j], rec["theta_meas"][j] = th, om, th_m
            rec["rate_raw"][j], rec["rate_filt"][j] = w_raw, w_f
            rec["strain"][j], rec["strain_raw"][j], rec["strain_filt"][j] = eps, e_raw, e_f
            rec["tau_cmd"][j] = tau_c
            rec["tau_wheel"][j] = z[nx] if lag > 0 else tau_u
            rec["h_wheel"][j], rec["s"][j] = z[nx + 1], s
            rec["V"][j], rec["eta"][j], rec["tip"][j] = V, eta, tip @ eta
            j += 1
        u[0] = tau_u
        u[1:1 + nch] = V
        u[1 + nch] = tau_q
        z = Phi @ z + Gam @ u
        if inst.fog.enabled:
            theta_m += w_raw * dt
    rec["t"] = keep * dt
    rec["wall_s"] = time.perf_counter() - t0_wall
    return rec


def _run_setup(plant, inst: Instruments, setup: TwinSetup):
    """What both loops start from: the sample count, the wheel lag, the exact ZOH step (Phi, Gamma),
    the seeded sensor noise (nt, 2) and the initial augmented state z."""
    nt = int(round(setup.t_end / setup.dt)) + 1
    lag = inst.wheel.time_constant if inst.wheel.enabled else 0.0
    Phi, Gam = zoh_matrices(plant, setup.dt, setup.drag_viscous, lag)
    noise = np.random.default_rng(setup.seed).standard_normal((nt, 2))
    z = np.zeros(2 * (plant.n + 1) + 2)
    z[0] = setup.theta0
    z[plant.n + 1] = setup.omega0
    return nt, lag, Phi, Gam, noise, z


def _instrument_vectors(inst: Instruments, dt: float, lag: float) -> dict:
    """The instruments (``lag``: the wheel lag of :func:`_run_setup`) as the numbers of
    :func:`flexsc.testbed.twin_fast.twin_loop`."""
    fs = 1.0 / dt
    f, st, adc, wh, amp = inst.fog, inst.strain, inst.adc, inst.wheel, inst.amplifier

    def sos(lp):
        filt = lp.make(fs)
        return (np.zeros((0, 6)), False) if filt is None else (np.ascontiguousarray(filt.sos), True)

    sos_rate, rate_on = sos(inst.lpf_rate)
    sos_strain, strain_on = sos(inst.lpf_strain)
    return dict(fog=np.array([f.enabled, f.sf, f.scale_factor_error, f.bias_dps, f.noise_dps], float),
                strain=np.array([st.enabled, st.gauge_factor, st.gauge_factor_error, st.excitation_V,
                                 st.amplifier_gain, st.noise_V], float),
                adc=np.array([adc.enabled, adc.full_scale_V, adc.lsb], float),
                sos_rate=sos_rate, rate_on=rate_on, sos_strain=sos_strain, strain_on=strain_on,
                wheel=np.array([wh.enabled, wh.torque_limit, wh.h_max, lag, wh.delay_steps if wh.enabled else 0], float),
                amp=np.array([amp.enabled, amp.gain, amp.dac_full_scale_V, 2.0 * amp.dac_full_scale_V / 2**amp.dac_bits],
                             float),
                v_lo=float(amp.v_limits[0]), v_hi=float(amp.v_limits[1]))


def _run_twin_fast(plant, controller, inst: Instruments, setup: TwinSetup) -> dict:
    from .twin_fast import twin_loop

    t0_wall = time.perf_counter()
    dt, n, nch = setup.dt, plant.n, plant.B_a.shape[1]
    nt, lag, Phi, Gam, noise, z = _run_setup(plant, inst, setup)
    iv = _instrument_vectors(inst, dt, lag)
    empty2, empty1 = np.zeros((0, 0)), np.zeros(0)
    if isinstance(controller, OpenLoopTorque):
        mode, tau_seq, smc, target, Ad, Bd, Cv, nc = 0, controller.sequence(np.arange(nt) * dt), empty1, 0.0, \
            empty2, empty1, np.zeros((nch, 0)), 0
    elif isinstance(controller, SmcPpfController) and hasattr(controller.law, "gains"):
        g, lim = controller.law.gains, controller.law.gains.torque_limit
        smc = np.array([g.lam, float(np.ravel(g.k)[0]), g.phi, controller.law.J_nom,
                        math.inf if lim is None else lim], float)
        if g.adaptive:
            raise ValueError("twin fast backend: an adaptive law has no compiled form; use backend reference")
        mode, tau_seq, target = 1, empty1, float(controller.target)
        if controller.ppf is None:
            Ad, Bd, Cv, nc = empty2, empty1, np.zeros((nch, 0)), 0
        else:
            Ad, Bd, Cv, nc = controller.Ad, controller.Bd, np.ascontiguousarray(controller.Cv), controller.ppf.n_c
    else:
        raise ValueError(f"twin fast backend: no compiled form of {type(controller).__name__}; use backend reference")
    args = (np.ascontiguousarray(Phi), np.ascontiguousarray(Gam), z, nt, dt, int(setup.record_every),
            np.asarray(plant.root_strain, float), np.asarray(plant.tip, float), n, nch, noise)
    # every array C-contiguous (Bd of discrete_ppf is a strided column): one compiled twin_loop for all cases
    kw = dict(mode=mode, tau_seq=np.asarray(tau_seq, float), smc=smc, target=target, Ad=np.ascontiguousarray(Ad),
              Bd=np.ascontiguousarray(Bd, float), Cv=Cv, nc=int(nc), drag_quadratic=float(setup.drag_quadratic), **iv)
    from ..core.kernel_lock import call_kernel
    from . import twin_fast
    R, RV, RE = call_kernel(twin_loop, twin_fast.__file__, *args, **kw)
    rec: dict[str, Any] = dict(zip(RECORDED, R))
    rec["V"], rec["eta"] = RV, RE
    rec["t"] = np.arange(0, nt, setup.record_every) * dt
    rec["wall_s"] = time.perf_counter() - t0_wall
    return rec
