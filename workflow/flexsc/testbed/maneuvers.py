"""Open-loop maneuvers of the testbed experiment 7.3: the bang-bang torque and a
variable-amplitude (VA) shaped torque for the same slew (book 7.3.1, Fig 7.4).

Bang-bang (7.3.1, Fig 7.4a): +tau_b on [t0, t_s), -tau_b on [t_s, t_e), zero elsewhere.

Shaped torque [invented design; the book gives none]: the chapter 5 VA shaper
(:func:`flexsc.shaping.shapers.solve_va_shaper`, Eq 5.16-5.31: piecewise-constant acceleration
profile chi a0 over n intervals, zero residual vibration of the designed modes, zero final rate,
the attitude end state, minimum of the smoothness function 5.30) on the hub-plate.  For the free
hub-plate driven by a hub torque tau, the flexible modes that a torque staircase excites are the
*free-hub* modes (eigenvalues of K q = nu^2 M q with M = [[J, D^T], [D, I]]), not the clamped
plate's; their residual vibration vanishes iff R(s_j) = sum_k f_k exp(-s_j t_k) = 0 for the torque
increments f_k (the same condition whatever the modal input gain).  So the design uses the
free-hub frequencies nu_j and the modal damping, and the torque is tau = J_total chi a0 (the rigid
"mean" angle (J theta + D^T eta)/J follows tau/J exactly, and eta = 0 after the slew, so the
final angle is the rigid one).

Robust shaped torque [invented design]: the VA profile is zero-vibration only at the design
frequencies; its residual grows fast with a frequency error (a long staircase has large
higher moments int F t^2 e^{-s t}).  :func:`robust_torque` convolves it with a classic ZV/ZVD/ZVDD
shaper (Eq 5.32-5.41 binomial impulses, amplitudes > 0 summing to 1) on one free-hub mode: the
residual of the convolution is the product of the two residual functions, so the ZVD's flat
zero at the design frequency makes the product small over a band; the peak torque cannot grow
(a convex combination of shifted copies), the final angle is unchanged, and the profile is
longer by the shaper's duration (one damped period for the ZVD).

The chapter 5 solver is three-axis (quaternion end state).  An axis with a0_i = 0 gives a zero
rate-constraint row that its normalisation divides by zero (NaN), so the single-axis slew is
posed as the same rotation about the eigen-axis e = (1, 1, 1)/sqrt 3 of a body with equal axes
(a0 = |a0| e, every axis the same coupling row): by symmetry the three chi rows coincide (checked)
and their common value is the hub profile.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as la

from ..core.errors import NumericalFailure

from ..shaping import shapers as sh
from ..spacecraft.kinematics import axis_angle_to_quat

__all__ = ["BangBang", "bang_bang", "free_hub_modes", "VATorque", "design_va_torque", "bang_bang_angle", "RobustTorque",
           "robust_torque"]


@dataclass(frozen=True)
class BangBang:
    """tau(t) of the 7.3 bang-bang torque: +level on [t0, t_switch), -level on [t_switch, t_end)."""

    t0: float
    t_switch: float
    t_end: float
    level: float

    def __call__(self, t: float) -> float:
        if self.t0 <= t < self.t_switch:
            return self.level
        if self.t_switch <= t < self.t_end:
            return -self.level
        return 0.0

    def sample(self, t: np.ndarray) -> np.ndarray:
        """The torque at the times ``t`` (the scalar call, vectorised)."""
        t = np.asarray(t, float)
        return np.where((self.t0 <= t) & (t < self.t_switch), self.level,
                        np.where((self.t_switch <= t) & (t < self.t_end), -self.level, 0.0))


def bang_bang(t0: float, t_switch: float, t_end: float, level: float) -> BangBang:
    """tau(t) of the 7.3 bang-bang torque."""
    return BangBang(t0, t_switch, t_end, level)


def bang_bang_angle(J: float, t0: float, t_switch: float, t_end: float, level: float) -> float:
    """Rigid rest-to-rest angle of a symmetric bang-bang (rad)."""
    if abs((t_switch - t0) - (t_end - t_switch)) > 1e-12:
        raise ValueError("bang-bang halves differ: not rest to rest")
    return level / J * (t_switch - t0) ** 2


def free_hub_modes(plant):
    """Frequencies (rad/s) of the free hub-plate's flexible modes (rigid mode dropped)."""
    M = plant.mass_matrix()
    K = np.diag(np.r_[0.0, plant.omega**2])
    lam = la.eigh(K, M, eigvals_only=True)
    return np.sqrt(np.clip(lam[1:], 0, None))


@dataclass(frozen=True)
class VATorque:
    t0: float
    duration: float
    levels: np.ndarray           # (n_intervals,) N m
    nu: np.ndarray               # designed free-hub frequencies, rad/s
    result: object               # the chapter 5 VAResult

    @property
    def dt(self) -> float:
        return self.duration / self.levels.size

    def __call__(self, t: float) -> float:
        k = int(np.floor((t - self.t0) / self.dt + 1e-9))
        return float(self.levels[k]) if 0 <= k < self.levels.size else 0.0

    def sample(self, t: np.ndarray) -> np.ndarray:
        """The torque at the times ``t`` (the scalar call, vectorised)."""
        k = np.floor((np.asarray(t, float) - self.t0) / self.dt + 1e-9).astype(np.int64)
        inside = (k >= 0) & (k < self.levels.size)
        out = np.zeros(k.shape)
        out[inside] = self.levels[k[inside]]
        return out


def design_va_torque(plant, angle: float, t0: float, duration: float, n_intervals: int, n_modes: int,
                     order: int = 1, tau_max: float = 0.1, formulation: str = "exact", tol: float = 1e-12,
                     maxiter: int = 300, max_residual: float = 1e-8) -> VATorque:
    """VA-shaped rest-to-rest torque for a slew of ``angle`` rad in ``duration`` s from ``t0``;
    raises ValueError if the optimiser misses its tolerances or the torque exceeds tau_max."""
    nu = free_hub_modes(plant)[:n_modes]
    e = np.ones(3) / np.sqrt(3.0)
    q = axis_angle_to_quat(e, angle)
    a0 = sh.eigenaxis_bang_bang(q, duration)
    coupling = np.ones((3, n_modes))
    prob = sh.VAProblem(duration=duration, n_intervals=n_intervals, a0=a0, q_target=q,
                        coupling=lambda t: coupling, omegas=nu, zetas=np.full(n_modes, float(plant.zeta)),
                        order=order, formulation=formulation)
    res = sh.solve_va_shaper(prob, tol=tol, maxiter=maxiter)
    spread = float(np.abs(res.chi - res.chi.mean(axis=0)).max())
    worst = max(res.residuals[k] for k in ("vibration", "final_rate", "attitude"))
    args = {"duration": duration, "n_intervals": n_intervals, "n_modes": n_modes, "tau_max": tau_max}
    if not res.success or worst > max_residual or spread > 1e-6:
        raise NumericalFailure(f"VA torque design failed (success {res.success}, {res.message!r}, residuals "
                               f"{res.residuals}, axis spread {spread:.2e}); change n_intervals / duration / n_modes",
                               {**args, "max_residual": max_residual})
    levels = plant.J_total * res.chi.mean(axis=0) * np.linalg.norm(a0)
    if np.abs(levels).max() > tau_max * (1 + 1e-9):
        raise NumericalFailure(f"VA torque peak {np.abs(levels).max():.4f} N m exceeds the wheel's {tau_max} N m on this "
                               f"plant (J_total {plant.J_total:.4g} kg m^2); lengthen the duration or use more intervals",
                               args)
    return VATorque(t0=t0, duration=duration, levels=levels, nu=nu, result=res)


@dataclass(frozen=True)
class RobustTorque:
    """A torque profile convolved with an impulse shaper: tau(t) = sum_i A_i base(t - t_i)."""
    base: VATorque
    shaper: sh.Shaper
    mode: int                    # 1-based free-hub mode the shaper is designed on

    @property
    def t0(self) -> float:
        return self.base.t0

    @property
    def duration(self) -> float:
        return self.base.duration + self.shaper.duration

    @property
    def levels(self) -> np.ndarray:
        """The VA base levels (N m per interval, before the convolution)."""
        return self.base.levels

    def __call__(self, t: float) -> float:
        return float(sum(a * self.base(t - ti) for a, ti in zip(self.shaper.amplitudes, self.shaper.times)))

    def sample(self, t: np.ndarray) -> np.ndarray:
        """The torque at the times ``t`` (the scalar call, vectorised, the same order of the sum)."""
        t = np.asarray(t, float)
        out = np.zeros(t.shape)
        for a, ti in zip(self.shaper.amplitudes, self.shaper.times):
            out = out + a * self.base.sample(t - ti)
        return out


def robust_torque(base: VATorque, plant, order: int, mode: int = 1) -> RobustTorque | VATorque:
    """``base`` convolved with the classic shaper of ``order`` (1 ZV, 2 ZVD, 3 ZVDD; 0: ``base``
    itself) on free-hub mode ``mode`` (1-based) with the plant's modal damping."""
    if order == 0:
        return base
    if order not in (1, 2, 3):
        raise ValueError(f"robust shaper order must be 0, 1, 2 or 3, got {order}")
    nu = free_hub_modes(plant)
    if not 1 <= mode <= nu.size:
        raise ValueError(f"robust shaper mode must be in [1, {nu.size}], got {mode}")
    return RobustTorque(base=base, shaper=sh.classic_shaper(order, float(nu[mode - 1]), float(plant.zeta)), mode=mode)
