"""Exact natural frequencies of a spinning clamped-free beam with a mono-symmetric section.

Continuous (distributed-parameter) solution of book Eqs. 2.10-2.26 (Wang & Li 2021),
used as an independent check of the finite-element model.

Model (SI units, rotating frame, beam along x spinning at constant rate ``Omega`` about
its shear-centre axis).  q = (v, w, phi): bending in y (EI_z), bending in z (EI_y),
torsion about the shear centre.  The centroid is offset by ``e_y`` from the shear centre
(e_z = 0); ``I_s`` is the polar mass moment per length about the shear centre (it already
contains m e_y^2).  Equations of motion (Eqs. 2.10-2.15)::

    Mc q_tt + Gc q_t + Kop(q) - Sc q = 0
    Mc = [[m, 0, 0], [0, m, m e_y], [0, m e_y, I_s]]
    Gc = 2 m Omega [[0, -1, -e_y], [1, 0, 0], [e_y, 0, 0]]
    Sc = m Omega^2 [[1, 0, 0], [0, 1, e_y], [0, e_y, 0]]
    Kop(q) = (EI_z v'''', EI_y w'''', EGamma phi'''' - GJ phi'')

Harmonic motion q = Q(x) exp(i w t) gives Kop(Q) + H(w) Q = 0 with
H = -w^2 Mc + i w Gc - Sc (Eqs. 2.16-2.17).  With Q = diag(1, i, i) Qr the problem is real:
Hr = -w^2 Mc - Sc + 2 m Omega w [[0, 1, e_y], [1, 0, 0], [e_y, 0, 0]].

Instead of the closed-form roots of the characteristic polynomial (Eqs. 2.18-2.22) the
spatial ODE is integrated exactly as a first-order system in xi = x / L through the
transfer matrix T = expm(A(w)); the tip boundary conditions applied to T give the real
boundary-condition matrix whose determinant (Eq. 2.26) vanishes at the natural
frequencies.  The two formulations have the same roots; the transfer matrix avoids
case distinctions between real/complex characteristic roots.

Limitations
-----------
* Roots are found from sign changes of the (normalised) determinant on a grid whose step
  follows the expected root spacing, plus a search at local minima of the smallest
  singular value, which catches pairs of roots closer than the grid step and exactly
  double roots (e.g. EI_y == EI_z, e_y = 0, Omega = 0).  Roots closer than ~1e-8
  relative are reported as one double root (listed twice).
* With spin, the lowest frequency decreases to zero at the critical speed and beyond it
  that mode diverges (no real frequency).  Only the real roots in (0, omega_max] are
  returned; a root exactly at 0 (critical speed) is not reported.  Roots come in +-w
  pairs in the rotating frame, so the positive ones are the complete set.
* Very small but non-zero EGamma (sqrt(GJ L^2 / EGamma) >> 30) makes the torsion ODE
  stiff and the transfer matrix ill-conditioned; use EGamma = 0 (Saint-Venant) instead.
"""

from __future__ import annotations

import warnings

import numpy as np
from scipy.linalg import expm

# Roots of 1 + cos(b) cosh(b) (clamped-free Euler-Bernoulli beam), used for grid sizing.
_CANTILEVER_BETA = np.array([1.875104069, 4.694091133, 7.854757438, 10.99554073])


def _validate(EI_y, EI_z, GJ, EGamma, I_s, m, L, e_y, Omega):
    for name, val in (("EI_y", EI_y), ("EI_z", EI_z), ("GJ", GJ), ("m", m), ("L", L)):
        if not np.isfinite(val) or val <= 0:
            raise ValueError(f"{name} must be positive and finite, got {val!r}")
    for name, val in (("EGamma", EGamma), ("I_s", I_s)):
        if not np.isfinite(val) or val < 0:
            raise ValueError(f"{name} must be non-negative and finite, got {val!r}")
    for name, val in (("e_y", e_y), ("Omega", Omega)):
        if not np.isfinite(val):
            raise ValueError(f"{name} must be finite, got {val!r}")
    if I_s <= m * e_y**2:
        raise ValueError(
            f"I_s = {I_s!r} must exceed m*e_y^2 = {m * e_y**2!r} "
            "(I_s is about the shear centre and includes m*e_y^2)"
        )


def _layout(EGamma):
    """State size, warping flag, and the states left unknown by the clamped root.

    State in xi = x/L: (v, v', v'', v''', w, w', w'', w''', phi, phi' [, phi'', phi'''])."""
    warping = EGamma > 0
    n = 12 if warping else 10
    unknown = [2, 3, 6, 7, 10, 11] if warping else [2, 3, 6, 7, 9]
    return n, warping, unknown


def _system_matrices(omegas, EI_y, EI_z, GJ, EGamma, I_s, m, L, e_y, Omega):
    """A(w) of d(state)/d(xi) = A state for each w in ``omegas`` (shape (N, n, n))."""
    n, warping, _ = _layout(EGamma)
    w = np.asarray(omegas, dtype=float)[:, None, None]
    Mc = np.array([[m, 0, 0], [0, m, m * e_y], [0, m * e_y, I_s]])
    Sc = m * Omega**2 * np.array([[1, 0, 0], [0, 1, e_y], [0, e_y, 0]])
    Gr = 2 * m * Omega * np.array([[0, 1, e_y], [1, 0, 0], [e_y, 0, 0]])
    Hr = -(w**2) * Mc - Sc + w * Gr  # real form of H after Q = diag(1, i, i) Qr

    A = np.zeros((w.shape[0], n, n))
    idx = np.arange(n - 1)
    A[:, idx, idx + 1] = 1.0  # chain rule: d/dxi of each derivative is the next one
    A[:, 3, 4] = A[:, 7, 8] = 0.0  # ...but not across field boundaries
    q = [0, 4, 8]  # state positions of v, w, phi
    L4 = L**4
    A[:, 3, q] = -L4 / EI_z * Hr[:, 0, :]  # v'''' = -(Hr Q)_v / EI_z
    A[:, 7, q] = -L4 / EI_y * Hr[:, 1, :]
    if warping:  # EGamma phi'''' = GJ phi'' - (Hr Q)_phi
        A[:, 11, q] = -L4 / EGamma * Hr[:, 2, :]
        A[:, 11, 10] += GJ * L**2 / EGamma
    else:  # Saint-Venant: GJ phi'' = (Hr Q)_phi
        A[:, 9, q] = L**2 / GJ * Hr[:, 2, :]
    return A


def _tip_rows(omegas, p):
    """Tip conditions applied to the transfer matrix, all columns: (C T, T), (N, ., n)."""
    warping = _layout(p["EGamma"])[1]
    T = expm(_system_matrices(omegas, **p))  # transfer matrix root -> tip (xi: 0 -> 1)
    if warping:  # v''=v'''=w''=w'''=phi''=0, GJ phi' - EGamma phi''' = 0 (times L^3)
        torque = p["GJ"] * p["L"] ** 2 * T[:, 9, :] - p["EGamma"] * T[:, 11, :]
        return np.concatenate([T[:, [2, 3, 6, 7, 10], :], torque[:, None, :]], axis=1), T
    return T[:, [2, 3, 6, 7, 9], :], T  # Saint-Venant free end: phi' = 0


def characteristic_matrix(omega, *, EI_y, EI_z, GJ, EGamma, I_s, m, L, e_y, Omega):
    """Real boundary-condition matrix of the spinning clamped-free beam (book Eq. 2.26).

    Rows are the free-tip conditions (v'', v''', w'', w''', and phi'', GJ phi' - EGamma
    phi''' with warping, or phi' for Saint-Venant torsion), columns the root values left
    free by the clamped root (v'', v''', w'', w''', phi'', phi''' resp. phi'), derivatives
    taken with respect to xi = x/L.  Its determinant vanishes exactly at the
    rotating-frame natural frequencies (the roots of the characteristic equation of
    Eqs. 2.18-2.22 combined with the boundary conditions).

    Parameters are SI (see module docstring); ``omega`` is the rotating-frame circular
    frequency [rad/s].  Returns a 6x6 (EGamma > 0) or 5x5 (EGamma == 0) real array,
    unscaled (entries may differ by many orders of magnitude).
    """
    _validate(EI_y, EI_z, GJ, EGamma, I_s, m, L, e_y, Omega)
    p = dict(EI_y=EI_y, EI_z=EI_z, GJ=GJ, EGamma=EGamma, I_s=I_s, m=m, L=L, e_y=e_y, Omega=Omega)
    CT, _ = _tip_rows([float(omega)], p)
    return CT[0][:, _layout(EGamma)[2]]


def _scaled_bc_matrices(omegas, p):
    """BC matrices with each row divided by the norm of the full row of C T and each
    column by the norm of the full column of T.

    Those norms never vanish (T is invertible), so the scaling is positive and continuous:
    sign changes of the determinant are kept, and a decoupled row that passes through
    zero at a root is not blown up to O(1) (which would fake a jump)."""
    CT, T = _tip_rows(np.atleast_1d(omegas), p)
    unknown = _layout(p["EGamma"])[2]
    B = CT[:, :, unknown] / np.linalg.norm(CT, axis=-1, keepdims=True)
    return B / np.linalg.norm(T[:, :, unknown], axis=-2, keepdims=True)


def _det_and_smin(omegas, p):
    """Signed scaled determinant and smallest singular value of the scaled BC matrix."""
    B = _scaled_bc_matrices(omegas, p)
    return np.linalg.det(B), np.linalg.svd(B, compute_uv=False)[:, -1]


def _grid(w_hi, p):
    """Scan grid with a step well below the expected spacing of uncoupled roots."""
    c = np.sqrt(min(p["EI_y"], p["EI_z"]) / (p["m"] * p["L"] ** 4))  # bending scale
    dw_tors = np.pi / p["L"] * np.sqrt(p["GJ"] / p["I_s"])  # Saint-Venant spacing (lower bound)
    w_floor = _CANTILEVER_BETA[0] ** 2 * c
    frac = 1.0 / 30.0
    pts = [1e-6 * c]
    while pts[-1] < w_hi:
        # bending roots w = c (beta L)^2, spaced pi in beta L -> dw ~ 2 pi sqrt(c w)
        dw_bend = 2 * np.pi * np.sqrt(c * max(pts[-1], w_floor))
        pts.append(pts[-1] + frac * min(dw_bend, dw_tors))
    pts[-1] = w_hi
    return np.array(pts)


def _roots_in(w_hi, p):
    """All real roots in (0, w_hi], ascending, double roots listed twice."""
    from scipy.optimize import brentq, minimize_scalar

    def det(x):
        return _det_and_smin(x, p)[0][0]

    def smin(x):
        return _det_and_smin(x, p)[1][0]

    w = _grid(w_hi, p)
    f, s = _det_and_smin(w, p)
    roots = []
    crossing = np.signbit(f[:-1]) != np.signbit(f[1:])
    for i in np.flatnonzero(crossing):
        r = brentq(det, w[i], w[i + 1], xtol=1e-14 * w[i + 1], rtol=1e-14)
        # det is entire, so a sign change must be a root; verify anyway
        if smin(r) < max(1e-6, 1e-3 * max(s[i], s[i + 1])):
            roots.append(r)
        else:
            warnings.warn(f"sign change at {r:.6g} rad/s is not a root; ignored", stacklevel=2)
    # local minima of smin away from sign changes: close root pairs or double roots
    for i in range(1, len(w) - 1):
        if not (s[i] < s[i - 1] and s[i] <= s[i + 1]) or crossing[i - 1] or crossing[i]:
            continue
        sgn = 1.0 if f[i] > 0 else -1.0
        res = minimize_scalar(
            lambda x, sgn=sgn: sgn * det(x), bounds=(w[i - 1], w[i + 1]), method="bounded",
            options={"xatol": 1e-13 * w[i + 1]},
        )
        if sgn * det(res.x) < 0:  # det dips through zero twice between grid points
            roots.append(brentq(det, w[i - 1], res.x, xtol=1e-14 * w[i + 1], rtol=1e-14))
            roots.append(brentq(det, res.x, w[i + 1], xtol=1e-14 * w[i + 1], rtol=1e-14))
            continue
        tol = 1e-4 * max(s[i - 1], s[i + 1])
        sv = np.linalg.svd(_scaled_bc_matrices(res.x, p)[0], compute_uv=False)
        mult = int(np.sum(sv < tol))
        if mult >= 2:  # even multiplicity: touches zero without a sign change
            # det ~ (w - r)^2 locates r only to ~sqrt(eps); the mult smallest singular
            # values vanish linearly (V-shaped), which pins r down much more tightly
            # (offset variable t: fminbound's tolerance is relative to |t|, not to |w|)
            def at(t, x0=res.x):
                return x0 * (1.0 + 1e-6 * t)

            def sv_sum(t, at=at, mult=mult):
                return np.linalg.svd(_scaled_bc_matrices(at(t), p)[0], compute_uv=False)[-mult:].sum()

            t = minimize_scalar(sv_sum, bounds=(-1.0, 1.0), method="bounded",
                                options={"xatol": 1e-8}).x
            roots.extend([at(t)] * mult)
    return np.sort(np.array(roots))


def _initial_bound(p, n_modes):
    """Rough upper bound: n_modes-th uncoupled (non-spinning) frequency, with margin."""
    m, L = p["m"], p["L"]
    beta = np.concatenate([_CANTILEVER_BETA, (np.arange(5, n_modes + 1) - 0.5) * np.pi])
    est = [beta**2 * np.sqrt(EI / (m * L**4)) for EI in (p["EI_y"], p["EI_z"])]
    est.append((2 * np.arange(1, n_modes + 1) - 1) * np.pi / (2 * L) * np.sqrt(p["GJ"] / p["I_s"]))
    return 1.3 * np.sort(np.concatenate(est))[n_modes - 1] + abs(p["Omega"])


def natural_frequencies(
    *, EI_y, EI_z, GJ, EGamma, I_s, m, L, e_y=0.0, Omega=0.0, n_modes=6, omega_max=None
):
    """Lowest rotating-frame natural circular frequencies [rad/s] of the spinning beam.

    Exact continuous solution of book Eqs. 2.10-2.26 for a clamped-free beam with a
    mono-symmetric cross-section (bending-bending-torsion coupling through the centroid
    offset ``e_y`` and the spin rate ``Omega`` [rad/s]).  ``EGamma == 0`` selects
    Saint-Venant torsion (free tip: phi' = 0); ``EGamma > 0`` Vlasov torsion with warping
    restrained at the root (phi' = 0) and a free tip (phi'' = 0, GJ phi' - EGamma phi''' = 0).

    Returns up to ``n_modes`` ascending roots in (0, omega_max].  If ``omega_max`` is
    None the search bound is grown until ``n_modes`` roots are found.  Above a critical
    spin speed a mode has no real frequency; it is then simply absent from the result.
    Double roots (no sign change) are listed twice.
    """
    _validate(EI_y, EI_z, GJ, EGamma, I_s, m, L, e_y, Omega)
    if int(n_modes) < 1:
        raise ValueError(f"n_modes must be >= 1, got {n_modes!r}")
    n_modes = int(n_modes)
    p = dict(EI_y=EI_y, EI_z=EI_z, GJ=GJ, EGamma=EGamma, I_s=I_s, m=m, L=L, e_y=e_y, Omega=Omega)
    if EGamma > 0 and np.sqrt(GJ * L**2 / EGamma) > 30:
        warnings.warn("EGamma is very small relative to GJ L^2: ill-conditioned; consider EGamma=0", stacklevel=2)
    if omega_max is not None:
        if not omega_max > 0:
            raise ValueError(f"omega_max must be positive, got {omega_max!r}")
        return _roots_in(float(omega_max), p)[:n_modes]
    w_hi = _initial_bound(p, n_modes)
    for _ in range(30):
        roots = _roots_in(w_hi, p)
        if len(roots) >= n_modes:
            return roots[:n_modes]
        w_hi *= 2.0
    raise RuntimeError(f"found only {len(roots)} roots below {w_hi:.3g} rad/s")
