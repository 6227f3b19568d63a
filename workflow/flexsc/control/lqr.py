"""Complex-mode LQR (book 4.2.1, Lemma 4.1, Theorem 4.1, Eq 4.3-4.17).

For the reduced complex-mode model x' = A x + B u (Eq 2.86, x = [x_1..n; x*_1..n]) the
Hermitian Riccati equation P A + A^H P - P B R^-1 B^H P + Q = 0 is solved in complex
arithmetic with scipy.linalg.solve_continuous_are (python-control's lqr/care cast to real).
With Q of the conjugate block structure of Eq 4.6 (T Q* T = Q, T the block swap of Eq 4.11)
the stabilising solution has the structure of Eq 4.7 (T P* T = P), so u = -R^-1 B^H P x is
real for every conjugate-structured state (Eq 4.16-4.17).

The state weight is the beam's mechanical energy in the rotating frame,
Q = q_E Phi_c^H blkdiag(M, K0 - Omega^2 K_Omega) Phi_c (Hermitian, positive definite below
the critical speed and of the structure of Eq 4.6 because the columns of Phi_c come in exact
conjugate pairs); R = r I (1/V^2).
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as la

from ..core.errors import NumericalFailure

__all__ = ["block_swap", "energy_weight", "complex_lqr", "riccati_residual"]


def block_swap(n: int) -> np.ndarray:
    """T of Eq 4.11: [[0, I], [I, 0]] (n x n blocks)."""
    Z, I = np.zeros((n, n)), np.eye(n)
    return np.block([[Z, I], [I, Z]])


def energy_weight(model, mats) -> np.ndarray:
    """Q_E = Phi_c^H blkdiag(M, K_eff) Phi_c: x^H Q_E x = 2 x (kinetic + strain energy)."""
    N = mats.M.shape[0]
    M, K = mats.M.toarray(), (mats.K0 - model.Omega**2 * mats.K_Omega).toarray()
    V, U = model.Phi[:N], model.Phi[N:]
    Q = V.conj().T @ M @ V + U.conj().T @ K @ U
    return 0.5 * (Q + Q.conj().T)


def riccati_residual(A, B, Q, R, P) -> float:
    """Relative residual of P A + A^H P - P B R^-1 B^H P + Q = 0 (Frobenius norms)."""
    S = B @ np.linalg.solve(R, B.conj().T)
    terms = (P @ A, A.conj().T @ P, P @ S @ P, Q)
    res = terms[0] + terms[1] - terms[2] + terms[3]
    return float(np.linalg.norm(res) / sum(np.linalg.norm(t) for t in terms))


RICCATI_RTOL = 1e-10      # stated tolerance of the relative Riccati residual (measured: ~1e-13)


def complex_lqr(A, B, Q, R, *, check: bool = True, residual_tol: float = RICCATI_RTOL,
                stability_margin: float = 0.0):
    """(K, P, closed-loop eigenvalues, residual) with u = -K x, K = R^-1 B^H P.

    With ``check`` (default) raise :class:`~flexsc.core.errors.NumericalFailure` if the Riccati
    solver fails, the relative residual (:func:`riccati_residual`) exceeds ``residual_tol`` or the
    closed loop is not stable, max Re eig(A - B K) >= -``stability_margin`` (Theorem 4.1)."""
    A, B, Q, R = (np.asarray(X, dtype=complex) for X in (A, B, Q, R))
    try:
        P = la.solve_continuous_are(A, B, Q, R)
    except (np.linalg.LinAlgError, ValueError) as err:
        raise NumericalFailure(f"complex LQR: the Riccati solver failed ({err})",
                               {"|Q|": float(np.linalg.norm(Q)), "|R|": float(np.linalg.norm(R))}) from err
    P = 0.5 * (P + P.conj().T)
    K = np.linalg.solve(R, B.conj().T @ P)
    eig = np.linalg.eigvals(A - B @ K)
    res = riccati_residual(A, B, Q, R, P)
    if check:
        if not res <= residual_tol:
            raise NumericalFailure(f"complex LQR: relative Riccati residual {res:.3g} exceeds the tolerance "
                                   f"{residual_tol:.3g}", {"residual_tol": residual_tol})
        mre = float(eig.real.max())
        if not mre < -stability_margin:
            raise NumericalFailure(f"complex LQR: closed loop not stable, max Re eig(A - B K) = {mre:.6g} 1/s "
                                   f"(required < {-stability_margin:g})", {"stability_margin": stability_margin})
    return K, P, eig, res
