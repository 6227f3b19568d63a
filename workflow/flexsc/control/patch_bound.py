"""What the patch could do at best: the least in-slew strain oscillation that any patch voltage
history within the amplifier's limits leaves under a known hub torque (book 7.4, the twin's
first swing).

The loop is Eq 6.65 with the hub free (:func:`flexsc.control.coupling_ppf.torque_response`):
the torque history is given, and the voltage enters as the modal force B_a V of Eq 6.61 with no
PPF.  The strain at every sample is linear in the held voltages, and so is its oscillation (the
strain minus its one-period moving average, :func:`flexsc.control.metrics.detrend`), so
the least peak-to-peak of that oscillation over a window is a linear programme (scipy's HiGHS).
The whole torque history is known in advance, the model is exact and nothing is measured: the
optimum bounds from below what any controller driving the patch, causal or not, can reach on
this model under this torque.
"""
from __future__ import annotations

import math

import numpy as np

from ..core.errors import NumericalFailure
from . import coupling_ppf as cp
from . import metrics as mt

__all__ = ["least_oscillation_voltage"]


def least_oscillation_voltage(plant, tau, dt: float, hold: float, v_limits, period: float, window,
                              strain_bound: float | None = None, drag: float = 0.0, sensor=None) -> dict:
    """The patch voltage, held over steps of ``hold`` s (a multiple of ``dt``) within
    ``v_limits`` = (lo, hi) V, that minimises the oscillation p2p over ``window`` = (t0, t1) s
    (:func:`flexsc.control.metrics.oscillation_p2p_in_window`, trend over one ``period`` s) of the
    sensor signal ``sensor`` . eta (default the root strain) under the hub torque ``tau``
    (n_steps,), N m, held over ``dt`` s, viscous hub drag ``drag`` N m s/rad, from rest.  With
    ``strain_bound``, the signal's own peak-to-peak over the window (trend included) is at most
    that many times the value without voltage.

    Linear programme on x = [V / v_max; u; l (; p; q)]: minimise u - l subject to l <= r_k <= u
    for every sample k in the window, r = the oscillation normalised by the one without voltage
    (and p - q <= strain_bound with q <= e_k <= p, e normalised likewise).  The optimal set is a
    face of the polytope, so a second programme picks from it (u - l within 1e-7 of the optimum)
    the voltage of least peak |V|, a well-defined answer to "how many volts".  It is simulated
    again (exact zero-order hold); the rule fails
    (:class:`~flexsc.core.errors.NumericalFailure`) unless HiGHS reports optimal and the simulated
    metric equals the programme's value to 1e-6 of the value without voltage (the voltage clipped
    to its limits first, which the interior point may pass by round-off).

    Returns ``voltage`` (n_steps,) V and ``t`` (n_steps + 1,) s, ``signal`` and ``signal_ref``
    (n_steps + 1,), with and without the voltage, the
    metrics ``osc`` and ``p2p`` with and ``osc_ref``, ``p2p_ref`` without voltage, and ``lp`` (the
    programme's optimum times ``osc_ref``)."""
    from scipy.optimize import linprog

    if plant.B_a.shape[1] != 1:
        raise ValueError("the voltage bound is written for one patch channel")
    tau = np.asarray(tau, float).ravel()
    m = int(round(hold / dt))
    if m < 1 or abs(m * dt - hold) > 1e-9 * hold:
        raise ValueError(f"hold {hold} s is not a multiple of the torque step {dt} s")
    lo, hi = (float(v) for v in v_limits)
    n = tau.size
    nv = -(-n // m)                                      # held voltage steps covering the record
    B_s = plant.root_strain if sensor is None else np.asarray(sensor, float)
    t = dt * np.arange(n + 1)
    sel = (t >= window[0]) & (t <= window[1])
    e0 = cp.torque_response(plant, None, tau, dt, drag) @ B_s
    step = cp.torque_response(plant, None, np.zeros(n), dt, drag, voltage=np.ones(n)) @ B_s
    # column j: the signal per volt held on [j hold, (j + 1) hold) = step(t - j hold) - step(t - (j + 1) hold)
    H = np.zeros((n + 1, nv))
    for j in range(nv):
        a, b = j * m, min((j + 1) * m, n)
        H[a:, j] += step[:n + 1 - a]
        if b < n:
            H[b:, j] -= step[:n + 1 - b]

    r0 = mt.detrend(t, e0, period)
    osc_ref = mt.oscillation_p2p_in_window(t, e0, window[0], window[1], period)
    p2p_ref = mt.peak_to_peak_in_window(t, e0, window[0], window[1])
    vmax = max(abs(lo), abs(hi))
    R = np.column_stack([mt.detrend(t, H[:, j], period) for j in range(nv)])[sel] * (vmax / osc_ref)
    r0s = r0[sel] / osc_ref
    k = int(sel.sum())
    ones, zeros = np.ones((k, 1)), np.zeros((k, 1))
    blocks = [np.hstack([R, -ones, zeros]), np.hstack([-R, zeros, ones])]      # r <= u, l <= r
    rhs = [-r0s, r0s]
    n_extra = 2
    if strain_bound is not None:
        E, e0s = H[sel] * (vmax / p2p_ref), e0[sel] / p2p_ref
        blocks = [np.hstack([b, np.zeros((k, 2))]) for b in blocks]
        blocks += [np.hstack([E, zeros, zeros, -ones, zeros]), np.hstack([-E, zeros, zeros, zeros, ones]),
                   np.r_[np.zeros(nv + 2), 1.0, -1.0][None, :]]
        rhs += [-e0s, e0s, [float(strain_bound)]]
        n_extra = 4
    c = np.zeros(nv + n_extra)
    c[nv], c[nv + 1] = 1.0, -1.0
    A, b = np.vstack(blocks), np.concatenate(rhs)
    bounds = [(lo / vmax, hi / vmax)] * nv + [(None, None)] * n_extra
    args = {"hold": hold, "v_limits": (lo, hi), "strain_bound": strain_bound, "window": tuple(window)}

    def solve(c, A, b, bounds):
        res = linprog(c, A_ub=A, b_ub=b, bounds=bounds, method="highs-ipm")
        if res.status != 0:
            raise NumericalFailure(f"least-oscillation patch voltage: HiGHS status {res.status}, {res.message}", args)
        return res

    best = solve(c, A, b, bounds).fun
    # the optimal set is a face, not a point: of its voltages, the one of least peak |V| (variable w)
    eye, col = np.eye(nv), np.zeros((nv, n_extra))
    A2 = np.vstack([np.hstack([A, np.zeros((A.shape[0], 1))]),
                    np.r_[np.zeros(nv), 1.0, -1.0, np.zeros(n_extra - 2), 0.0][None, :],      # u - l <= best
                    np.hstack([eye, col, -np.ones((nv, 1))]), np.hstack([-eye, col, -np.ones((nv, 1))])])
    b2 = np.r_[b, best * (1 + 1e-7), np.zeros(2 * nv)]
    x = solve(np.r_[np.zeros(nv + n_extra), 1.0], A2, b2, bounds + [(0.0, None)]).x
    V = np.repeat(np.clip(x[:nv] * vmax, lo, hi), m)[:n]        # the interior point's ~1e-8 past a bound
    signal = cp.torque_response(plant, None, tau, dt, drag, voltage=V) @ B_s
    osc = mt.oscillation_p2p_in_window(t, signal, window[0], window[1], period)
    p2p = mt.peak_to_peak_in_window(t, signal, window[0], window[1])
    if not math.isclose(osc, best * osc_ref, rel_tol=0.0, abs_tol=1e-6 * osc_ref):
        raise NumericalFailure(f"least-oscillation patch voltage: the simulated optimum {osc:.9g} is not the "
                               f"programme's {best * osc_ref:.9g}", args)
    return {"voltage": V, "t": t, "signal": signal, "signal_ref": e0, "osc": osc, "p2p": p2p, "osc_ref": osc_ref,
            "p2p_ref": p2p_ref, "lp": float(best * osc_ref)}
