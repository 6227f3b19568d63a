"""Error norm and step-size control of scipy's explicit Runge-Kutta integrators (``scipy.integrate._ivp.rk``),
compiled: shared by the project's compiled DOP853 (flexsc.spacecraft.fast) and RK45
(flexsc.structures.spin_ramp_fast), which take scipy's steps to rounding; their Butcher tableaus
are in :mod:`flexsc.core.tableaus`."""
from __future__ import annotations

import numpy as np
from numba import njit

SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0


@njit(cache=True)
def rms(v):
    """Root mean square of a vector (scipy's ``norm(x) / sqrt(n)`` error and step-size norm)."""
    s = 0.0
    for i in range(v.shape[0]):
        s += v[i] * v[i]
    return np.sqrt(s) / np.sqrt(v.shape[0])


@njit(cache=True)
def step_factor(err, rejected, err_exp):
    """(factor, accepted) after a step with error norm ``err`` (1 = the tolerance), as
    ``RungeKutta._step_impl``: accepted for err < 1, factor SAFETY err^err_exp bounded by
    MAX_FACTOR (MAX_FACTOR for err = 0; at most 1 right after a rejection); rejected otherwise,
    factor at least MIN_FACTOR with Python's max semantics (a NaN norm shrinks the step by
    MIN_FACTOR until it is too small, and the integration then fails)."""
    if err < 1.0:
        if err == 0.0:
            factor = MAX_FACTOR
        else:
            factor = SAFETY * err ** err_exp
            if not factor < MAX_FACTOR:
                factor = MAX_FACTOR
        if rejected and not factor < 1.0:
            factor = 1.0
        return factor, True
    factor = SAFETY * err ** err_exp
    if not factor > MIN_FACTOR:
        factor = MIN_FACTOR
    return factor, False
