"""Simulations of the smart beam (book 4.2.3, 4.3.2): exact discretisation of LTI segments.

A linear time-invariant system z' = A z + B f with f held constant over each step dt
(zero-order hold) is advanced exactly by z_{k+1} = Ad z_k + Bd f_k with
[[Ad, Bd], [0, I]] = expm([[A, B], [0, 0]] dt).  Complex modal states stay complex; the
physical outputs are their real parts (exactly real up to round-off for conjugate-structured
states).
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as la

from ..fe.errors import NumericalFailure

__all__ = ["zoh", "simulate_lti", "envelope_reduction", "impulse_load", "random_load"]


def zoh(A, B, dt):
    n, m = A.shape[0], B.shape[1]
    E = np.zeros((n + m, n + m), dtype=np.result_type(A, B, float))
    E[:n, :n], E[:n, n:] = A * dt, B * dt
    X = la.expm(E)
    return X[:n, :n], X[:n, n:]


def simulate_lti(A, B, z0, f, dt):
    """States at t_k = k dt, k = 0..len(f): f is (n_steps, m), held over each step."""
    Ad, Bd = zoh(A, B, dt)
    f = np.asarray(f)
    Z = np.empty((f.shape[0] + 1, A.shape[0]), dtype=np.result_type(Ad, Bd, z0))
    Z[0] = z0
    Bf = f @ Bd.T
    for k in range(f.shape[0]):
        Z[k + 1] = Ad @ Z[k] + Bf[k]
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
