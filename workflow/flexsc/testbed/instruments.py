"""Instrument models of the air-bearing testbed (book 7.2, Table 7.1).

Every model has an ``enabled`` switch; switched off it is ideal (the sensor returns the true
value, the actuator applies its command), so that the twin with every instrument off is the
ideal simulation sampled by the controller.

* :class:`FOG` (VG910): output voltage = SF_nom (1 + e_SF) (omega + bias + noise),
  SF_nom = 46.9 mV/(deg/s); the controller divides by SF_nom (the scale-factor error e_SF is
  then seen as a rate error), and the attitude is the integral of the measured rate.
* :class:`StrainChain` (BF350-3AA gauge, quarter bridge, MP30 amplifier): dR/R = GF eps,
  bridge output V_ex GF eps / 4 (linearised quarter bridge), amplifier gain A, additive output
  noise; the controller inverts with the nominal GF.
* :class:`ADC` (DS2002): quantisation to ``bits`` over +-``full_scale`` V, clipping.
* :class:`LowPass`: Butterworth low-pass of order ``order`` and cut-off ``cutoff_hz``, as a
  discrete filter at the controller rate (bilinear transform, scipy.signal.butter(fs=...)),
  stepped one sample at a time (its phase lag is felt by the controllers).
* :class:`Wheel` (4 N m s, +-5000 rpm, 0.1 N m): command delay of ``delay_steps`` samples
  (the serial port), saturation +-``torque_limit``, first-order torque lag ``time_constant``
  (in the twin's linear ZOH step), momentum limit ``h_max``.
* :class:`Amplifier` (E-500 piezo driver): D/A quantisation, gain ``gain`` V/V, output clipped to
  ``v_limits`` (the MFC range [-500, 1500] V of 6.4.3).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["FOG", "StrainChain", "ADC", "LowPass", "Wheel", "Amplifier", "Biquads"]

DEG = np.pi / 180.0


@dataclass(frozen=True)
class FOG:
    scale_factor_mV_per_dps: float = 46.9
    scale_factor_error: float = 0.0      # relative (Table 7.1: stability 0.1 %)
    bias_dps: float = 0.0
    noise_dps: float = 0.0               # white-noise std per sample, deg/s
    enabled: bool = True

    @property
    def sf(self) -> float:
        """Nominal scale factor, V per rad/s."""
        return self.scale_factor_mV_per_dps * 1e-3 / DEG

    def volts(self, omega: float, noise: float = 0.0) -> float:
        """Output voltage for the true rate omega (rad/s); ``noise`` a standard normal draw."""
        return self.sf * (1.0 + self.scale_factor_error) * (omega + (self.bias_dps + self.noise_dps * noise) * DEG)

    def rate(self, volts: float) -> float:
        """The controller's rate estimate (rad/s) from the voltage, nominal scale factor."""
        return volts / self.sf


@dataclass(frozen=True)
class StrainChain:
    gauge_factor: float = 2.15
    gauge_factor_error: float = 0.0      # relative (Table 7.1: +-1 %)
    excitation_V: float = 5.0
    amplifier_gain: float = 1000.0
    noise_V: float = 0.0                 # output noise std per sample, V
    enabled: bool = True

    @property
    def volts_per_strain(self) -> float:
        return self.excitation_V * self.gauge_factor / 4.0 * self.amplifier_gain

    def volts(self, strain: float, noise: float = 0.0) -> float:
        gf = self.gauge_factor * (1.0 + self.gauge_factor_error)
        return self.excitation_V * gf * strain / 4.0 * self.amplifier_gain + self.noise_V * noise

    def strain(self, volts: float) -> float:
        return volts / self.volts_per_strain


@dataclass(frozen=True)
class ADC:
    bits: int = 16
    full_scale_V: float = 10.0
    enabled: bool = True

    @property
    def lsb(self) -> float:
        return 2.0 * self.full_scale_V / 2**self.bits

    def __call__(self, v: float) -> float:
        if not self.enabled:
            return v
        v = min(max(v, -self.full_scale_V), self.full_scale_V - self.lsb)
        return round(v / self.lsb) * self.lsb


class Biquads:
    """A discrete IIR filter (second-order sections) stepped one sample at a time."""

    def __init__(self, sos: np.ndarray):
        self.sos = np.asarray(sos, float)
        self.z = np.zeros((self.sos.shape[0], 2))

    def reset(self, x0: float = 0.0):
        """Steady state for a constant input x0."""
        self.z[:] = 0.0
        if x0 != 0.0:
            from scipy.signal import sosfilt_zi
            self.z = sosfilt_zi(self.sos) * x0
        return self

    def step(self, x: float) -> float:
        for i, (b0, b1, b2, _, a1, a2) in enumerate(self.sos):
            z = self.z[i]
            y = b0 * x + z[0]
            z[0] = b1 * x - a1 * y + z[1]
            z[1] = b2 * x - a2 * y
            x = y
        return x


@dataclass(frozen=True)
class LowPass:
    order: int = 2
    cutoff_hz: float = 5.0
    enabled: bool = True

    def make(self, fs: float):
        """A fresh filter at sample rate fs (Hz), or None when disabled."""
        if not self.enabled:
            return None
        if not 0 < self.cutoff_hz < fs / 2:
            raise ValueError(f"low-pass cut-off {self.cutoff_hz} Hz must lie in (0, fs/2 = {fs / 2} Hz)")
        from scipy.signal import butter

        return Biquads(butter(self.order, self.cutoff_hz, btype="low", output="sos", fs=fs))

    def phase_lag_deg(self, f_hz: float, fs: float) -> float:
        """Phase lag of the discrete filter at frequency f (deg, positive = lag)."""
        from scipy.signal import butter, sosfreqz

        _, h = sosfreqz(butter(self.order, self.cutoff_hz, output="sos", fs=fs), worN=[f_hz], fs=fs)
        return float(-np.degrees(np.angle(h[0])))


@dataclass(frozen=True)
class Wheel:
    torque_limit: float = 0.1            # N m
    h_max: float = 4.0                   # N m s (+-5000 rpm)
    time_constant: float = 0.05          # s, first-order torque lag (0: none)
    delay_steps: int = 0                 # command delay in controller samples (serial port)
    enabled: bool = True

    @property
    def inertia(self) -> float:
        """Implied wheel inertia h_max / (5000 rpm), kg m^2."""
        return self.h_max / (5000 * 2 * np.pi / 60)

    def limit(self, cmd: float, h: float) -> float:
        """Saturated command; at the momentum limit the wheel cannot push further."""
        if not self.enabled:
            return cmd
        c = min(max(cmd, -self.torque_limit), self.torque_limit)
        # the hub torque is the reaction of the wheel: wheel momentum h_w = -int tau
        if (h >= self.h_max and c < 0) or (h <= -self.h_max and c > 0):
            return 0.0
        return c


@dataclass(frozen=True)
class Amplifier:
    gain: float = 200.0                  # V/V
    v_limits: tuple = (-500.0, 1500.0)   # V at the patch
    dac_bits: int = 16
    dac_full_scale_V: float = 10.0
    enabled: bool = True

    def __call__(self, v_cmd: float) -> float:
        """Patch voltage for a commanded patch voltage (through the D/A and the amplifier)."""
        lo, hi = self.v_limits
        if not self.enabled:
            return min(max(v_cmd, lo), hi)          # the patch limits hold in every simulation
        lsb = 2.0 * self.dac_full_scale_V / 2**self.dac_bits
        d = min(max(v_cmd / self.gain, -self.dac_full_scale_V), self.dac_full_scale_V - lsb)
        d = round(d / lsb) * lsb
        return min(max(self.gain * d, lo), hi)
