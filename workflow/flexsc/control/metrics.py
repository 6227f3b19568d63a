"""Time-response metrics of the smart-beam, attitude, coupling and testbed cases (book 4.2-4.4,
6.2-6.4, 7.3-7.4).

One function per metric, used for every case, so a number in ``attitude_metrics.csv``,
``coupling_metrics.csv`` or ``testbed_metrics.csv`` means the same thing everywhere (the
smart-beam settling times read the same :func:`settling_time` with a band relative to the peak
and the last-sample-outside convention, both explicit arguments).  Each takes
sampled histories (``t`` increasing, seconds) and returns a float; a metric that does not exist
for the response (it never settles, never enters the layer, the window is empty) is NaN, never
a substitute number such as the end time.
"""
from __future__ import annotations

import math
from typing import Mapping

import numpy as np

__all__ = ["settling_time", "SETTLING_SAMPLES", "boundary_layer_entry", "final_value", "peak_abs",
           "amplitude_in_window", "amplitude_at", "rate_jitter", "reached_time", "metric_rows", "moving_average",
           "peak_to_peak_in_window", "vibration_amplitude", "oscillation_p2p_in_window", "rate_jitter_p2p", "detrend"]


def _arrays(t, y):
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    if t.ndim != 1 or y.shape[0] != t.size:
        raise ValueError(f"histories do not match: t {t.shape}, y {y.shape}")
    return t, y


SETTLING_SAMPLES = ("first_inside", "last_outside")


def settling_time(t, err, tol: float, *, relative: bool = False, sample: str = "first_inside") -> float:
    """Settling time of ``err`` into the band |err| <= tol for the rest of the record.

    Parameters
    ----------
    t : array_like, shape (nt,)
        Sample times [s], increasing.
    err : array_like, shape (nt,) or (nt, k)
        The response; with several components the largest magnitude counts.
    tol : float
        Half-width of the band: in the units of ``err``, or with ``relative`` a fraction of the
        peak max |err| over the record.
    relative : bool, optional
        Band ``tol`` times the peak (the smart-beam responses of 4.2.3, 4.3.2.3 and 4.4, which
        settle from their own largest amplitude).  A response that is identically zero (no peak
        to settle from), empty or not finite then has no settling time: NaN.
    sample : {"first_inside", "last_outside"}, optional
        Which sample is the settling time: the first one from which the response stays inside
        the band (default: the attitude, coupling and testbed metrics of 6.2-7.4) or the last one
        outside it, one sample earlier (the smart-beam tables).

    Returns
    -------
    float
        The settling time [s]; ``t[0]`` if the response is never outside the band, NaN if the
        last sample is outside it (the end time is no settling time).
    """
    if sample not in SETTLING_SAMPLES:
        raise ValueError(f"settling sample {sample!r}: allowed one of {SETTLING_SAMPLES}")
    t, e = _arrays(t, err)
    mag = np.abs(e) if e.ndim == 1 else np.abs(e).max(axis=1)
    if relative:
        if mag.size == 0 or not np.all(np.isfinite(mag)) or not mag.max() > 0:
            return math.nan
        tol = tol * mag.max()
    outside = np.flatnonzero(mag > tol)
    if outside.size == 0:
        return float(t[0])
    if outside[-1] == t.size - 1:
        return math.nan
    return float(t[outside[-1] + (1 if sample == "first_inside" else 0)])


def boundary_layer_entry(t, s, phi: float) -> float:
    """First time at which every component of the sliding vector is inside the boundary layer,
    max_i |s_i| <= phi (Eq 6.51).  NaN if it never enters."""
    t, s = _arrays(t, s)
    mag = np.abs(s) if s.ndim == 1 else np.abs(s).max(axis=1)
    inside = np.flatnonzero(mag <= phi)
    return float(t[inside[0]]) if inside.size else math.nan


def final_value(t, y) -> float:
    """The last sample of y (the end of the record)."""
    _, y = _arrays(t, y)
    return float(y[-1])


def peak_abs(y) -> float:
    """max |y| over the record (all components)."""
    y = np.asarray(y, float)
    return float(np.abs(y).max()) if y.size else math.nan


def amplitude_in_window(t, y, t0: float, t1: float) -> float:
    """Half peak-to-peak of y on [t0, t1]; NaN if the window holds fewer than two samples."""
    t, y = _arrays(t, y)
    m = (t >= t0) & (t <= t1)
    if m.sum() < 2:
        return math.nan
    return float(0.5 * (y[m].max() - y[m].min()))


def amplitude_at(t, y, t_c: float, period: float) -> float:
    """Vibration amplitude at time t_c: half peak-to-peak over one period centred at t_c."""
    return amplitude_in_window(t, y, t_c - 0.5 * period, t_c + 0.5 * period)


def moving_average(t, y, window: float) -> np.ndarray:
    """Centred moving average of y over ``window`` seconds (an odd number of samples; the ends
    padded with the end values): the slow trend of a record."""
    t, y = _arrays(t, y)
    dt = float(np.median(np.diff(t)))
    n = max(int(round(window / dt)), 1)
    if n % 2 == 0:
        n += 1
    pad = n // 2
    yp = np.pad(y, pad, mode="edge")
    return np.convolve(yp, np.ones(n) / n, mode="valid")


def detrend(t, y, window: float) -> np.ndarray:
    """y minus its slow trend, the centred moving average over ``window`` seconds
    (:func:`moving_average`): the oscillation of a record about its drift.  Over one period of a
    mode, the trend keeps the quasi-static part and the difference is the vibration."""
    t, y = _arrays(t, y)
    return y - moving_average(t, y, window)


def peak_to_peak_in_window(t, y, t0: float, t1: float) -> float:
    """max(y) - min(y) on [t0, t1]; NaN if the window holds fewer than two samples."""
    return 2.0 * amplitude_in_window(t, y, t0, t1)


def rate_jitter(t, y, t0: float, t1: float, trend_window: float) -> float:
    """Half peak-to-peak on [t0, t1] of y minus its slow trend (centred moving average over
    ``trend_window`` seconds): the oscillation of a measured rate about its drift."""
    t, y = _arrays(t, y)
    return amplitude_in_window(t, detrend(t, y, trend_window), t0, t1)


def rate_jitter_p2p(t, y, t0: float, t1: float, trend_window: float) -> float:
    """Peak-to-peak on [t0, t1] of y minus its centred moving average over ``trend_window``
    seconds (twice :func:`rate_jitter`)."""
    t, y = _arrays(t, y)
    return peak_to_peak_in_window(t, detrend(t, y, trend_window), t0, t1)


def oscillation_p2p_in_window(t, y, t0: float, t1: float, period: float) -> float:
    """Peak-to-peak on [t0, t1] of the oscillation of y: y minus its centred moving average over
    one ``period`` (the average over one period of a sinusoid of that period is zero, so the
    trend keeps the quasi-static part and drops the vibration)."""
    t, y = _arrays(t, y)
    return peak_to_peak_in_window(t, detrend(t, y, period), t0, t1)


def vibration_amplitude(t, y, period: float) -> float:
    """The vibration amplitude excited by the maneuver: the largest peak-to-peak, over any
    window of one ``period`` in the record, of the oscillation of y (y minus its centred moving
    average over one period).  NaN if the record is shorter than one period."""
    t, y = _arrays(t, y)
    r = detrend(t, y, period)
    dt = float(np.median(np.diff(t)))
    n = int(round(period / dt)) + 1
    if n > r.size or n < 2:
        return math.nan
    w = np.lib.stride_tricks.sliding_window_view(r, n)
    return float((w.max(axis=1) - w.min(axis=1)).max())


def reached_time(t, angle, target: float, frac: float = 0.01, start: float = 0.0) -> float:
    """First time after which the angle stays within frac * |target - start| of the target
    (the slew 'reached' time); NaN if it is outside the band at the end."""
    t, a = _arrays(t, angle)
    return settling_time(t, a - target, frac * abs(target - start))


def metric_rows(case: str, values: Mapping[str, tuple[float, str]], book: Mapping[str, float] | None = None
                ) -> list[dict]:
    """Long-form rows ``case, metric, value, unit, book`` (book NaN where the book prints none)."""
    book = book or {}
    return [{"case": case, "metric": k, "value": float(v), "unit": u, "book": float(book.get(k, math.nan))}
            for k, (v, u) in values.items()]
