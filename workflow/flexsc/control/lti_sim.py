"""Simulations of the smart beam (book 4.2.3, 4.3.2): exact discretisation of LTI segments.

A linear time-invariant system z' = A z + B f with f held constant over each step dt
(zero-order hold) is advanced exactly by z_{k+1} = Ad z_k + Bd f_k with
[[Ad, Bd], [0, I]] = expm([[A, B], [0, 0]] dt).  Complex modal states stay complex; the
physical outputs are their real parts (exactly real up to round-off for conjugate-structured
states).  The step recursion is a compiled loop (numba; an LTI run of the testbed's 1 kHz
records has 60 000 steps, each a small matrix-vector product that numpy would dispatch from
Python).
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as la
from numba import njit

from ..core.errors import NumericalFailure
from ..core.kernel_lock import call_kernel

__all__ = ["zoh", "simulate_lti", "envelope_reduction", "impulse_load", "random_load", "random_tip_load",
           "open_closed_responses"]


def zoh(A, B, dt):
    n, m = A.shape[0], B.shape[1]
    E = np.zeros((n + m, n + m), dtype=np.result_type(A, B, float))
    E[:n, :n], E[:n, n:] = A * dt, B * dt
    X = la.expm(E)
    return X[:n, :n], X[:n, n:]


@njit(cache=True)
def _zoh_recursion(Ad, Bf, Z):
    """Z[k + 1] = Ad Z[k] + Bf[k] for k = 0..len(Bf) - 1, in place (Z[0] the initial state)."""
    n = Ad.shape[0]
    for k in range(Bf.shape[0]):
        for i in range(n):
            acc = Ad[i, 0] * Z[k, 0]
            for j in range(1, n):
                acc += Ad[i, j] * Z[k, j]
            Z[k + 1, i] = acc + Bf[k, i]


def simulate_lti(A, B, z0, f, dt):
    """States at t_k = k dt, k = 0..len(f): f is (n_steps, m), held over each step."""
    Ad, Bd = zoh(A, B, dt)
    f = np.asarray(f)
    dtype = np.result_type(Ad, Bd, z0, float)
    Z = np.empty((f.shape[0] + 1, A.shape[0]), dtype=dtype)
    Z[0] = z0
    # one kernel signature per dtype (float64, complex128): every array of the recursion alike
    call_kernel(_zoh_recursion, __file__, np.ascontiguousarray(Ad, dtype), np.ascontiguousarray(f @ Bd.T, dtype), Z)
    if not np.all(np.isfinite(Z)):
        bad = int(np.flatnonzero(~np.isfinite(Z).all(axis=1))[0])
        raise NumericalFailure(f"LTI simulation: non-finite state at step {bad} of {f.shape[0]} "
                               f"(spectral radius of the step matrix {np.abs(la.eigvals(Ad)).max():.6g})", {"dt": dt})
    return Z


def impulse_load(n_steps, dt, amplitude, duration, column, n_inputs=3):
    f = np.zeros((n_steps, n_inputs))
    k = int(round(duration / dt))
    f[:k, column] = amplitude
    return f


def random_load(n_steps, amplitude, column, seed, n_inputs=3):
    f = np.zeros((n_steps, n_inputs))
    f[:, column] = amplitude * np.random.default_rng(seed).standard_normal(n_steps)
    return f


def envelope_reduction(t, y, window):
    """1 - max|y| over the last ``window`` seconds / max|y| overall (fraction).  NaN for a response
    that is identically zero (no reduction exists), never a substitute number."""
    peak = np.abs(y).max()
    late = np.abs(y[t >= t[-1] - window]).max()
    return float(1.0 - late / peak) if peak > 0 else float("nan")


def random_tip_load(n_steps, dt, amplitude, direction, seed, band_hz=None, n_inputs=3):
    """Gaussian tip-load history (book 4.3.2.2, Fig 4.6) in y, z or both.

    Parameters
    ----------
    n_steps : int
        Number of load steps (each held over ``dt``).
    dt : float
        Step [s].
    amplitude : float
        Standard deviation of each load component [N].
    direction : {"y", "z", "yz"}
        Loaded inputs: column 0 (y), 1 (z) or both, as independent streams (seeds ``seed`` and
        ``seed + 1000``).
    seed : int
        Seed of the first stream (numpy's default generator).
    band_hz : float, optional
        Band-limited load: a 4th-order Butterworth low-pass at ``band_hz`` [Hz], the filtered
        stream rescaled to the same standard deviation.  White (held over dt) when None.
    n_inputs : int, optional
        Columns of the history (the tip force y, z and torque inputs of the smart beam).

    Returns
    -------
    ndarray, shape (n_steps, n_inputs)
    """
    from scipy.signal import butter, sosfilt

    cols = {"y": [0], "z": [1], "yz": [0, 1]}[direction]
    f = np.zeros((n_steps, n_inputs))
    for j, c in enumerate(cols):
        x = np.random.default_rng(seed + 1000 * j).standard_normal(n_steps)
        if band_hz is not None:
            x = sosfilt(butter(4, band_hz, fs=1.0 / dt, output="sos"), x)
            x = x / x.std()
        f[:, c] = amplitude * x
    return f


def open_closed_responses(rm, A, Bf, Cu, f, dt):
    """Open- and closed-loop responses of a reduced model to the same load history.

    Parameters
    ----------
    rm : structures.smart_beam.ReducedModel
        The open loop z' = rm.A z + rm.Bd f, tip = rm.Ctip z.
    A, Bf, Cu : ndarray
        The closed loop (control.ppf.ppf_closed_loop): the model's states first, the
        compensator's after them; load input matrix; control output matrix.
    f : ndarray, shape (n_steps, 3)
        Load history, held over each step (:func:`simulate_lti`).
    dt : float
        Step [s].

    Returns
    -------
    (ndarray, ndarray, ndarray)
        Open-loop tip, closed-loop tip (n_steps + 1, 3) and closed-loop control (n_steps + 1, n_u),
        complex (their imaginary parts vanish to rounding for conjugate-structured models).
    """
    from threadpoolctl import threadpool_limits

    nz = A.shape[0] - rm.A.shape[0]
    Ct = np.hstack([rm.Ctip, np.zeros((3, nz))])
    with threadpool_limits(limits=1, user_api="blas"):
        Zo = simulate_lti(rm.A, rm.Bd, np.zeros(rm.A.shape[0], complex), f, dt)
        Zc = simulate_lti(A, Bf, np.zeros(A.shape[0], complex), f, dt)
        return Zo @ rm.Ctip.T, Zc @ Ct.T, Zc @ Cu.T
