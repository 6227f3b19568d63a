"""Sliding-mode control in complex mode space with input saturation (book 4.4, Eq 4.62-4.91).

The book's text for 4.4.4 (results) is missing and its equations are garbled; this is the
standard construction (Utkin; Edwards & Spurgeon) applied to the complex-mode model:

1. State transformation (4.4.1): the conjugate-structured complex state x = [x1; x1*] is
   mapped to real coordinates z_r = [Re x1; Im x1] (x = W z_r, W = [[I, iI], [I, -iI]]), in
   which A_r = W^-1 A W and B_r = W^-1 B are real; an orthogonal T (QR of B_r) brings the
   system to regular form z = T z_r = [z1; z2], z1' = A11 z1 + A12 z2,
   z2' = A21 z1 + A22 z2 + B2 u with B2 square and invertible.
2. Sliding surface (4.4.2): sigma = z2 + F z1 (real, as the book requires of its switching
   function); on sigma = 0 the reduced dynamics z1' = (A11 - A12 F) z1 have the poles
   placed by eigenvalue assignment (scipy.signal.place_poles).
3. Reaching law under saturation (4.4.3, Eq 4.87): sigma' = -k sat(sigma / Phi) - lam sigma,
   u = B2^-1 (-(A21 + F A11) z1 - (A22 + F A12) z2 - k sat(sigma/Phi) - lam sigma), then
   clipped to +-u_max (the saturated actuator).
"""
from __future__ import annotations

import numpy as np

from ..core.errors import NumericalFailure, check_solve_ivp

__all__ = ["real_coordinates", "smc_design", "smc_control", "boundary_layer_loop", "simulate_feedback"]


def real_coordinates(A, B):
    n = A.shape[0] // 2
    I = np.eye(n)
    W = np.block([[I, 1j * I], [I, -1j * I]])
    Wi = np.linalg.inv(W)
    Ar, Br = Wi @ A @ W, Wi @ B
    imag = max(np.abs(Ar.imag).max() / np.abs(Ar).max(), np.abs(Br.imag).max() / np.abs(Br).max())
    if imag > 1e-9:
        raise ValueError(f"model is not conjugate-structured (relative imaginary part {imag:.3g})")
    return Ar.real, Br.real, W, Wi


def smc_design(A, B, poles):
    """Regular form and sliding surface.  Returns a dict with T, F, the blocks and checks."""
    from scipy.signal import place_poles

    Ar, Br, W, Wi = real_coordinates(A, B)
    nx, m = Br.shape
    Qf, _ = np.linalg.qr(Br, mode="complete")
    T = np.vstack([Qf[:, m:].T, Qf[:, :m].T])           # T Br = [0; B2]
    At, Bt = T @ Ar @ T.T, T @ Br
    k1 = nx - m
    A11, A12, A21, A22 = At[:k1, :k1], At[:k1, k1:], At[k1:, :k1], At[k1:, k1:]
    B2 = Bt[k1:]
    if np.abs(Bt[:k1]).max() > 1e-10 * np.abs(Bt).max():
        raise RuntimeError("regular form failed")
    if np.linalg.matrix_rank(B2) < m:
        raise ValueError("B2 is singular: the inputs are not independent")
    poles = np.asarray(poles, dtype=float)
    pp = place_poles(A11, A12, poles)
    F = pp.gain_matrix
    placed = np.sort_complex(np.linalg.eigvals(A11 - A12 @ F))
    miss = float(np.abs(placed - np.sort_complex(poles.astype(complex))).max() / np.abs(poles).max())
    if not miss <= 1e-6:
        raise NumericalFailure(f"sliding-surface pole placement missed the requested poles by {miss:.3g} "
                               f"(relative): placed {placed}", {"poles": poles.tolist()})
    return {"T": T, "W": W, "Wi": Wi, "A11": A11, "A12": A12, "A21": A21, "A22": A22, "B2": B2, "F": F,
            "sliding_eig": np.linalg.eigvals(A11 - A12 @ F), "k1": k1}


def smc_control(d, x, k, Phi, lam, u_max):
    z = d["T"] @ (d["Wi"] @ x).real
    z1, z2 = z[: d["k1"]], z[d["k1"]:]
    sigma = z2 + d["F"] @ z1
    v = (-(d["A21"] + d["F"] @ d["A11"]) @ z1 - (d["A22"] + d["F"] @ d["A12"]) @ z2
         - k * np.clip(sigma / Phi, -1.0, 1.0) - lam * sigma)
    u = np.linalg.solve(d["B2"], v)
    return np.clip(u, -u_max, u_max), sigma


def boundary_layer_loop(d, k, Phi, lam):
    """The linear closed loop of :func:`smc_control` inside the boundary layer |sigma| < Phi,
    unsaturated: sat(sigma / Phi) = sigma / Phi, so with g = k / Phi + lam (Eq 4.87)
    u = -Kz z, Kz = B2^-1 [A21 + F A11 + g F, A22 + F A12 + g I] in the regular-form coordinates z.

    Parameters
    ----------
    d : dict
        The design of :func:`smc_design`.
    k, Phi, lam : float
        Reaching-law gain, boundary-layer width and linear gain (as in :func:`smc_control`).

    Returns
    -------
    (ndarray, ndarray)
        Kz and the eigenvalues of the closed loop A_z - B_z Kz (regular form).
    """
    k1 = d["k1"]
    g = k / Phi + lam
    Kz = np.linalg.solve(d["B2"], np.hstack([d["A21"] + d["F"] @ d["A11"] + g * d["F"],
                                             d["A22"] + d["F"] @ d["A12"] + g * np.eye(d["B2"].shape[0])]))
    At = np.block([[d["A11"], d["A12"]], [d["A21"], d["A22"]]])
    Bt = np.vstack([np.zeros((k1, d["B2"].shape[1])), d["B2"]])
    return Kz, np.linalg.eigvals(At - Bt @ Kz)


def simulate_feedback(A, B, Ctip, law, x0, t_eval, rtol=1e-8, atol=1e-12):
    """x' = A x + B law(x) (law returns real saturated voltages), by solve_ivp (RK45)."""
    from scipy.integrate import solve_ivp

    def rhs(t, x):
        return A @ x + B @ law(x)

    sol = solve_ivp(rhs, (t_eval[0], t_eval[-1]), x0.astype(complex), t_eval=t_eval, rtol=rtol, atol=atol)
    check_solve_ivp(sol, "saturated feedback closed loop (RK45)", t_end=float(t_eval[-1]), rtol=rtol, atol=atol)
    X = sol.y.T
    U = np.array([law(x) for x in X])
    return X, U, (X @ Ctip.T).real
