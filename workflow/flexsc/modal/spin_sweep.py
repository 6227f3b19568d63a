"""Complex modes of a spinning structure over a range of spin speeds (book 3.2.1.4).

The matrices' spin dependence is explicit (C = D + Omega G1, K = K0 - Omega^2 K_Omega),
so a sweep costs one sparse LU and one shift-invert Arnoldi run per speed, warm-started
from the previous speed's modes.  Modes are tracked from speed to speed by the modal
assurance criterion (MAC), not by sorting, and the critical spin speed (the first speed at
which a rotating-frame frequency reaches zero and the beam diverges) is the smallest root
of det(K0 - Omega^2 K_Omega) = 0, refined by Brent's method on the smallest eigenvalue of
the effective stiffness.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
import scipy.linalg as la
import scipy.sparse.linalg as spla
from threadpoolctl import threadpool_limits

from ..core.errors import NumericalFailure
from ..modal.complex_modes import ComplexModes, complex_modes

_log = logging.getLogger(__name__)

__all__ = ["SweepResult", "spin_sweep", "lowest_frequency", "mac_matrix", "track_branches", "critical_spin_speed",
           "check_mac"]


@dataclass
class SweepResult:
    Omega: np.ndarray          # (ns,) rad/s
    lam: np.ndarray            # (ns, 2n) eigenvalues, 1/s
    Phi: np.ndarray            # (ns, 2N, 2n) right state eigenvectors
    Psi: np.ndarray            # (ns, 2N, 2n) left state eigenvectors, Psi^T A Phi = I
    frequency: np.ndarray      # (ns, n) rotating-frame circular frequency, rad/s (nan if unstable)
    stable: np.ndarray         # (ns, n) bool
    branch: np.ndarray         # (ns, n) tracked branch id of each (|lam|-sorted) mode
    mac: np.ndarray            # (ns,) smallest MAC of the tracking step into this speed


def mac_matrix(Ua: np.ndarray, Ub: np.ndarray) -> np.ndarray:
    """Modal assurance criterion |ua^H ub|^2 / (|ua|^2 |ub|^2) between columns."""
    na = np.sum(np.abs(Ua) ** 2, axis=0)
    nb = np.sum(np.abs(Ub) ** 2, axis=0)
    return np.abs(Ua.conj().T @ Ub) ** 2 / np.outer(na, nb)


def track_branches(lams: np.ndarray, shapes: list[np.ndarray], max_cost: float = 1.5):
    """Branch ids of the mode pairs along a sweep.

    Every eigenvalue (both members of each pair, Eq 2.65 layout) is followed from speed to
    speed by a Hungarian assignment whose cost is 1 - MAC plus the eigenvalue's distance
    from its linear extrapolation.  The eigenvalue term separates modes whose shapes
    coincide (the forward and backward whirl of a symmetric beam), the MAC term modes that
    cross in frequency; both members are followed, so a mode whose frequency passes through
    zero (its members swap sides of the real axis) keeps its branch.  A pair's id is the
    smaller of its members' ids.  An assignment costing more than ``max_cost`` (shape lost
    and eigenvalue off its path: a mode entering the retained window) starts a new branch;
    the MAC alone is no criterion, since near-degenerate modes mix quickly with spin.
    Returns (branch (ns, n), smallest MAC of the assignment per speed).
    """
    from scipy.optimize import linear_sum_assignment

    ns, n2 = lams.shape
    n = n2 // 2
    full = np.zeros((ns, n2), dtype=np.int64)
    full[0] = np.arange(n2)
    min_mac = np.ones(ns)
    next_id = n2
    order = np.arange(n2)               # order[j][k]: column at speed j of tracked slot k
    prev_cols = prev_cols_2 = order.copy()
    lam_floor = 0.05 * max(np.abs(lams[0]).min(), 1e-300)
    for j in range(1, ns):
        lam_prev = lams[j - 1, prev_cols]
        lam_pred = lam_prev if j < 2 else 2 * lam_prev - lams[j - 2, prev_cols_2]
        # tolerance of the eigenvalue path: relative, plus the last step (fast near a
        # critical speed, where omega ~ sqrt(Omega_c - Omega)), plus a floor at rest scale
        scale = (0.05 * np.abs(lam_pred) + 2 * np.abs(lam_pred - lam_prev) + lam_floor)[:, None]
        mac = mac_matrix(shapes[j - 1][:, prev_cols], shapes[j])
        cost = (1.0 - mac) + np.abs(lams[j][None, :] - lam_pred[:, None]) / scale
        rows, cols = linear_sum_assignment(cost)
        new_cols = np.empty(n2, dtype=np.int64)
        new_cols[rows] = cols
        for a, b in zip(rows, cols):
            lost = cost[a, b] > max_cost
            full[j, b] = next_id if lost else full[j - 1, prev_cols[a]]
            next_id += lost
        min_mac[j] = mac[rows, cols].min()
        prev_cols_2, prev_cols = prev_cols, new_cols
    branch = np.minimum(full[:, :n], full[:, n:])
    return branch, min_mac


def check_mac(mac, Omegas, min_mac_allowed: float, on_low_mac: str = "warn", label: str = "") -> list[int]:
    """Speeds whose tracking step has a smallest MAC below ``min_mac_allowed``: logged as a warning
    (``on_low_mac="warn"``) or raised as :class:`~flexsc.core.errors.NumericalFailure` (``"raise"``).
    Returns the indices of the low speeds."""
    mac = np.asarray(mac, float)
    low = [int(j) for j in np.flatnonzero(mac < min_mac_allowed)]
    if low:
        worst = low[int(np.argmin(mac[low]))]
        what = (f"mode tracking{' of ' + label if label else ''}: smallest MAC {mac[worst]:.4g} at Omega = "
                f"{Omegas[worst]:.6g} rad/s is below {min_mac_allowed:g} ({len(low)} of {mac.size} speeds low: "
                + ", ".join(f"{Omegas[j]:.4g} rad/s MAC {mac[j]:.3g}" for j in low[:8]) + ")")
        if on_low_mac == "raise":
            raise NumericalFailure(what, {"min_mac": min_mac_allowed})
        _log.warning("%s", what)
    return low


def lowest_frequency(mats) -> float:
    """Lowest natural frequency of the non-spinning structure [rad/s]."""
    val = spla.eigsh(mats.K0, k=1, M=mats.M, sigma=0.0, which="LM", v0=np.ones(mats.M.shape[0]))[0]
    return float(np.sqrt(val[0]))


def spin_sweep(mats, Omegas, n_pairs: int, damping=None, tol: float = 1e-8,
               shift_fraction: float = 0.5, *, min_mac: float | None = None, on_low_mac: str = "warn",
               label: str = "", lu_options: dict | None = None, omega_lowest: float | None = None) -> SweepResult:
    """Complex modes at every spin speed in ``Omegas`` [rad/s] (``mats``: see beam_fe.BeamMatrices).

    The shift-invert pole sits at -shift_fraction times the lowest non-spinning frequency:
    near the critical speed an eigenvalue passes through zero and a pole at zero would
    make that one mode swamp the Krylov space.

    ``lu_options`` go to the pencil's sparse LU (:func:`flexsc.modal.complex_modes.complex_modes`);
    ``omega_lowest`` is the lowest non-spinning frequency [rad/s] if the caller has it
    (default: :func:`lowest_frequency`).

    Failures: an eigen-solver that does not converge to ``tol`` raises
    :class:`~flexsc.core.errors.NumericalFailure` naming the speed.  With ``min_mac`` given, a
    tracking step whose smallest MAC is below it is logged as a warning (``on_low_mac="warn"``,
    naming ``label``, the speed and the MAC) or raises (``on_low_mac="raise"``).
    """
    if on_low_mac not in ("warn", "raise"):
        raise ValueError(f"on_low_mac must be 'warn' or 'raise', got {on_low_mac!r}")
    Omegas = np.asarray(Omegas, dtype=float)
    results: list[ComplexModes] = []
    v0 = None
    with threadpool_limits(limits=1, user_api="blas"):  # tiny dense kernels: threads only cost
        sigma = -shift_fraction * (lowest_frequency(mats) if omega_lowest is None else float(omega_lowest))
        for Om in Omegas:
            M, C, K = mats.at_spin(Om, damping)
            try:
                cm = complex_modes(M, C, K, n_pairs, sigma=sigma, tol=tol, v0=v0, lu_options=lu_options)
            except (spla.ArpackNoConvergence, spla.ArpackError) as err:
                raise NumericalFailure(f"spin sweep{' of ' + label if label else ''} at Omega = {Om:.6g} rad/s: "
                                       f"shift-invert Arnoldi did not converge ({err})",
                                       {"tol": tol, "n_pairs": n_pairs, "shift_fraction": shift_fraction}) from err
            results.append(cm)
            # warm start: the previous modes span most of the next speed's invariant subspace
            v0 = np.real(cm.Phi.sum(axis=1)) + 1e-3 * np.ones(cm.Phi.shape[0])
    n = n_pairs
    lam = np.stack([r.lam for r in results])
    stable = np.stack([r.stable() for r in results])
    freq = np.where(stable, np.abs(lam[:, :n].imag), np.nan)
    N = results[0].Phi.shape[0] // 2
    branch, step_mac = track_branches(lam, [r.Phi[N:] for r in results])
    if min_mac is not None:
        check_mac(step_mac, Omegas, min_mac_allowed=min_mac, on_low_mac=on_low_mac, label=label)
    return SweepResult(Omega=Omegas, lam=lam, Phi=np.stack([r.Phi for r in results]),
                       Psi=np.stack([r.Psi for r in results]), frequency=freq, stable=stable,
                       branch=branch, mac=step_mac)


def _lambda_min(mats, Omega: float) -> float:
    K = (mats.K0 - Omega**2 * mats.K_Omega).toarray()
    return float(la.eigh(K, mats.M.toarray(), eigvals_only=True, subset_by_index=[0, 0])[0])


def critical_spin_speed(mats) -> float:
    """First spin speed [rad/s] at which the effective stiffness K0 - Omega^2 K_Omega becomes
    singular (a rotating-frame frequency reaches zero).  ``inf`` if it never does."""
    from scipy.optimize import brentq

    K0, KO = mats.K0.toarray(), mats.K_Omega.toarray()
    with threadpool_limits(limits=1, user_api="blas"):
        nu = la.eigh(KO, K0, eigvals_only=True)[-1]   # det(K0 - mu K_O) = 0  <=>  nu = 1/mu
        if nu <= 0:
            return float("inf")
        guess = 1.0 / np.sqrt(nu)
        lo, hi = 0.999 * guess, 1.001 * guess
        try:
            return float(brentq(lambda Om: _lambda_min(mats, Om), lo, hi, xtol=1e-13 * guess, rtol=1e-14))
        except (ValueError, RuntimeError) as err:   # no sign change in the bracket / no convergence
            raise NumericalFailure(f"critical spin speed: Brent's method failed on [{lo:.6g}, {hi:.6g}] rad/s "
                                   f"around the generalized-eigenvalue guess {guess:.6g} rad/s ({err})",
                                   {"bracket": [lo, hi]}) from err
