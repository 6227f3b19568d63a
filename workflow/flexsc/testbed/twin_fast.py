"""The compiled sample loop of the testbed twin (:func:`flexsc.testbed.twin.run_twin`, backend
``fast``): the same signal chain, controller and exact zero-order-hold step as the reference loop
of :mod:`flexsc.testbed.twin`, in one numba kernel.

The reference loop spends its time in the Python overhead of ~20 small operations per sample
(60 000 samples for a 60 s run at 1 kHz); the kernel runs the same arithmetic in the same order,
so the two agree to rounding: the instruments' quantisation (A/D, D/A) can round a value that
lies within an ulp of a step boundary to the other side, which changes that sample by one LSB
(``tests/test_testbed.py`` compares the histories; ``tests/benchmarks/bench_testbed.py`` times both).

The controller is one of the twin's two kinds, given as numbers: an open-loop torque sequence
(bang-bang, shaped: the torque at every sample, :meth:`OpenLoopTorque.sequence`) or the
single-axis sliding-mode law 6.67 (= 6.53, :func:`flexsc.control.attitude_smc.smc_torque` with
sigma_d = 0) with, optionally, the PPF compensators 6.59-6.60 discretised for a held input.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..control.hub_plate_loop import smc_torque_1axis

__all__ = ["twin_loop"]

DEG = math.pi / 180.0


@njit(cache=True)
def _adc(v, on, fs, lsb):
    if not on:
        return v
    v = min(max(v, -fs), fs - lsb)
    return np.rint(v / lsb) * lsb                # Python's round: half to even, as np.rint


@njit(cache=True)
def _biquads(sos, zs, x):
    for i in range(sos.shape[0]):
        y = sos[i, 0] * x + zs[i, 0]
        zs[i, 0] = sos[i, 1] * x - sos[i, 4] * y + zs[i, 1]
        zs[i, 1] = sos[i, 2] * x - sos[i, 5] * y
        x = y
    return x


@njit(cache=True)
def twin_loop(Phi, Gam, z, nt, dt, rec_every, rs, tip, n, nch, noise,
              fog, strain, adc, sos_rate, rate_on, sos_strain, strain_on, wheel, amp, v_lo, v_hi,
              drag_quadratic, mode, tau_seq, smc, target, Ad, Bd, Cv, nc):
    """One run; returns the recorded histories as arrays in the order of
    :data:`flexsc.testbed.twin.RECORDED` (every ``rec_every``-th sample).

    ``fog`` = [on, sf, sf_error, bias_dps, noise_dps], ``strain`` = [on, gauge factor, its error,
    excitation V, amplifier gain, noise V], ``adc`` = [on, full scale V, lsb V], ``wheel`` = [on,
    torque limit, h_max, lag s, delay samples], ``amp`` = [on, gain, dac full scale V, dac lsb V];
    ``mode`` 0: open-loop torque ``tau_seq`` (nt,), 1: sliding mode ``smc`` = [lam, k, phi, J_nom,
    torque limit (inf: none)] on the error theta_m - ``target``, with the PPF (Ad, Bd, Cv) when
    ``nc`` > 0."""
    nx = 2 * (n + 1)
    nz = z.size
    nu = Gam.shape[1]
    nk = (nt - 1) // rec_every + 1
    R = np.empty((13, nk))
    RV = np.empty((nk, nch))
    RE = np.empty((nk, n))
    zr = np.zeros((sos_rate.shape[0], 2))
    zst = np.zeros((sos_strain.shape[0], 2))
    fog_on, sf, sf_err, bias, fnoise = fog[0] > 0.5, fog[1], fog[2], fog[3], fog[4]
    st_on, gf0, gf_err, exc, gain, snoise = strain[0] > 0.5, strain[1], strain[2], strain[3], strain[4], strain[5]
    adc_on, afs, alsb = adc[0] > 0.5, adc[1], adc[2]
    wh_on, tlim, hmax, lag, nd = wheel[0] > 0.5, wheel[1], wheel[2], wheel[3], int(wheel[4])
    amp_on, again, dfs, dlsb = amp[0] > 0.5, amp[1], amp[2], amp[3]
    vps = exc * gf0 / 4.0 * gain
    gf = gf0 * (1.0 + gf_err)
    delay = np.zeros(max(nd, 1))
    use_delay = wh_on and nd > 0
    di = 0
    e = np.zeros(2 * nc)
    eps_new = np.zeros(2 * nc)
    V = np.zeros(nch)
    u = np.zeros(nu)
    znew = np.empty(nz)
    theta_m = z[0]
    j = 0
    for k in range(nt):
        th = z[0]
        om = z[n + 1]
        eps = 0.0
        for i in range(n):
            eps += rs[i] * z[1 + i]
        # --- sensors
        if fog_on:
            volts = sf * (1.0 + sf_err) * (om + (bias + fnoise * noise[k, 0]) * DEG)
            w_raw = _adc(volts, adc_on, afs, alsb) / sf
        else:
            w_raw = om
        if st_on:
            volts = exc * gf * eps / 4.0 * gain + snoise * noise[k, 1]
            e_raw = _adc(volts, adc_on, afs, alsb) / vps
        else:
            e_raw = eps
        w_f = _biquads(sos_rate, zr, w_raw) if rate_on else w_raw
        e_f = _biquads(sos_strain, zst, e_raw) if strain_on else e_raw
        th_m = theta_m if fog_on else th
        # --- controller
        if mode == 0:
            tau_c = tau_seq[k]
            s = np.nan
            for c in range(nch):
                V[c] = 0.0
        else:
            # Eq 6.53 on one axis, sigma_d = 0
            tau_c, s, _, _ = smc_torque_1axis(math.tan((th_m - target) / 4.0), w_f, smc[3], smc[0], smc[1], smc[2],
                                              0.0, False, smc[4])
            for c in range(nch):
                acc = 0.0
                for i in range(nc):
                    acc += Cv[c, i] * e[i]
                V[c] = acc
            if nc > 0:
                for i in range(2 * nc):
                    acc = 0.0
                    for m in range(2 * nc):
                        acc += Ad[i, m] * e[m]
                    eps_new[i] = acc + Bd[i] * e_f
                for i in range(2 * nc):
                    e[i] = eps_new[i]
        # --- actuators
        if use_delay:
            tau_d = delay[di]
            delay[di] = tau_c
            di = (di + 1) % nd
        else:
            tau_d = tau_c
        if wh_on:
            cl = min(max(tau_d, -tlim), tlim)
            h = z[nx + 1]
            tau_u = 0.0 if (h >= hmax and cl < 0) or (h <= -hmax and cl > 0) else cl
        else:
            tau_u = tau_d
        for c in range(nch):
            if amp_on:
                d = min(max(V[c] / again, -dfs), dfs - dlsb)
                d = np.rint(d / dlsb) * dlsb
                V[c] = min(max(again * d, v_lo), v_hi)
            else:
                V[c] = min(max(V[c], v_lo), v_hi)
        tau_q = -drag_quadratic * om * abs(om)
        if k % rec_every == 0:
            R[0, j], R[1, j], R[2, j] = th, om, th_m
            R[3, j], R[4, j] = w_raw, w_f
            R[5, j], R[6, j], R[7, j] = eps, e_raw, e_f
            R[8, j] = tau_c
            R[9, j] = z[nx] if lag > 0 else tau_u
            R[10, j], R[11, j] = z[nx + 1], s
            tp = 0.0
            for i in range(n):
                tp += tip[i] * z[1 + i]
            R[12, j] = tp
            for c in range(nch):
                RV[j, c] = V[c]
            for i in range(n):
                RE[j, i] = z[1 + i]
            j += 1
        u[0] = tau_u
        for c in range(nch):
            u[1 + c] = V[c]
        u[1 + nch] = tau_q
        for i in range(nz):
            acc = 0.0
            for m in range(nz):
                acc += Phi[i, m] * z[m]
            for m in range(nu):
                acc += Gam[i, m] * u[m]
            znew[i] = acc
        for i in range(nz):
            z[i] = znew[i]
        if fog_on:
            theta_m += w_raw * dt
    return R, RV, RE

