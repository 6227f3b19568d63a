"""Complex modes of a gyroscopic system in first-order form (book Eq 2.50-2.66).

For M q'' + C q' + K q = P the book's state form (Eq 2.50-2.51) is

    A x' + B x = P_x,   x = [q'; q],   A = [[0, M], [M, C]],   B = [[-M, 0], [0, K]].

Right eigenvectors solve (lam A + B) phi = 0, left eigenvectors (lam A^T + B^T) psi = 0
(Eq 2.55).  They are bi-orthonormalised so that Psi^T A Phi = I and Psi^T B Phi = -Lambda
(Eq 2.59-2.60 with a_r = 1), which gives the decoupled modal equations
x_q' = Lambda x_q + Psi^T P_x (Eq 2.62-2.64).

The eigenpairs nearest a shift sigma come from ARPACK in shift-invert mode.  The operator
(sigma A + B)^-1 A needs only one sparse LU of the quadratic pencil
P(sigma) = sigma^2 M + sigma C + K, reused for every Arnoldi step and (with a transposed
solve) for the left eigenvectors: one factorisation per spin speed.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla

__all__ = ["ComplexModes", "first_order_matrices", "complex_modes", "dense_complex_modes",
           "pair_modes"]


@dataclass
class ComplexModes:
    """Eigenvalues ``lam`` (2n,), right ``Phi`` and left ``Psi`` state eigenvectors (2N, 2n).

    Columns 0..n-1 are one member of each pair (Im >= 0; for a real pair the positive root),
    columns n..2n-1 the partners (complex conjugates; for a real pair -lam), as in Eq 2.65.
    Phi is scaled so that the displacement part has its largest entry equal to 1;
    Psi^T A Phi = I.
    """

    lam: np.ndarray
    Phi: np.ndarray
    Psi: np.ndarray
    sigma: float

    @property
    def n_pairs(self) -> int:
        return self.lam.size // 2

    @property
    def frequency(self) -> np.ndarray:
        """Rotating-frame circular frequency of each pair [rad/s] (|Im lam|)."""
        return np.abs(self.lam[: self.n_pairs].imag)

    def stable(self, rtol: float = 1e-7) -> np.ndarray:
        """True where neither member of the pair grows (Re lam <= rtol |lam|)."""
        n = self.n_pairs
        lam = self.lam
        tol = rtol * np.maximum(np.abs(lam[:n]), 1e-300)
        return (lam[:n].real <= tol) & (lam[n:].real <= tol)

    def displacement(self) -> np.ndarray:
        """Displacement part of the right eigenvectors of the first n columns (N, n)."""
        N = self.Phi.shape[0] // 2
        return self.Phi[N:, : self.n_pairs]


def first_order_matrices(M, C, K):
    """A and B of Eq 2.51 (sparse)."""
    Z = sp.csc_matrix(M.shape)
    A = sp.bmat([[Z, M], [M, C]], format="csc")
    B = sp.bmat([[-M, Z], [Z, K]], format="csc")
    return A, B


def pair_modes(lam: np.ndarray, n_pairs: int, rtol: float = 1e-6) -> np.ndarray:
    """Order of eigenvalues putting one member of each pair first (sorted by |lam|), then
    the partners.  A pair is a complex-conjugate pair or, for divergence, a real +-a pair."""
    lam = np.asarray(lam)
    order = np.argsort(np.abs(lam), kind="stable")
    used = np.zeros(lam.size, dtype=bool)
    first, second = [], []
    scale = max(np.abs(lam).max(), 1e-300)
    for i in order:
        if used[i]:
            continue
        used[i] = True
        target = np.conj(lam[i]) if abs(lam[i].imag) > rtol * abs(lam[i]) + 1e-14 * scale else -lam[i]
        cand = np.where(~used)[0]
        if cand.size == 0:
            break
        j = cand[np.argmin(np.abs(lam[cand] - target))]
        used[j] = True
        a, b = (i, j) if (lam[i].imag > lam[j].imag or (lam[i].imag == lam[j].imag and lam[i].real >= lam[j].real)) else (j, i)
        first.append(a)
        second.append(b)
        if len(first) == n_pairs:
            break
    return np.array(first + second, dtype=np.int64)


def _real_times(A, X):
    """A @ X for a real sparse A and a dense complex X (n, m): one real product with X's
    interleaved real and imaginary parts, (n, 2m), instead of scipy's complex product, which
    first copies A to complex.  The same products and sums, so the same result, in half the
    time."""
    if not np.iscomplexobj(X) or np.iscomplexobj(A.data) or X.ndim != 2:
        return A @ X
    X = np.ascontiguousarray(X, dtype=np.complex128)
    Y = np.ascontiguousarray(A @ X.view(np.float64))
    return Y.view(np.complex128)


def _normalise(lam, Phi, Psi, A):
    N = Phi.shape[0] // 2
    disp = Phi[N:]
    k = np.argmax(np.abs(disp), axis=0)
    Phi = Phi / disp[k, np.arange(disp.shape[1])]
    W = Psi.T @ _real_times(A, Phi)
    Psi = Psi @ np.linalg.inv(W).T          # Psi^T A Phi = I, also across (near-)repeated roots
    return lam, Phi, Psi


def _factorise(M, C, K, sigma, lu_options=None):
    # P(sigma) is singular only when sigma is an eigenvalue (sigma = 0 at a critical spin
    # speed): move the shift by a small fraction of the lowest-frequency scale and retry.
    scale = np.sqrt(abs(K.diagonal()).min() / max(M.diagonal().max(), 1e-300))
    for s in (sigma, sigma - 1e-3 * scale, sigma - 1e-2 * scale):
        try:
            lu = spla.splu(sp.csc_matrix(s * s * M + s * C + K), **(lu_options or {}))
        except RuntimeError:
            continue
        d = np.abs(lu.U.diagonal())
        if np.all(np.isfinite(d)) and d.min() > 0:
            return lu, s
    raise RuntimeError("complex_modes: the pencil is singular at every trial shift")


def _refine(lam, U, Bv, M, C, K, skew: bool):
    """Two-sided Rayleigh quotient of the quadratic pencil: the root of
    b^T (lam^2 M + lam C + K) u = 0 nearest the Arnoldi estimate.  For an undamped
    gyroscopic system (b = conj(u), C skew) the coefficients are real, imaginary, real,
    so a stable mode comes out with a real part of exactly zero."""
    a2 = np.einsum("ij,ij->j", Bv, _real_times(M, U))
    a1 = np.einsum("ij,ij->j", Bv, _real_times(C, U))
    a0 = np.einsum("ij,ij->j", Bv, _real_times(K, U))
    if skew:
        a2, a1, a0 = a2.real + 0j, 1j * a1.imag, a0.real + 0j
    disc = np.sqrt(a1 * a1 - 4 * a2 * a0)
    r1, r2 = (-a1 + disc) / (2 * a2), (-a1 - disc) / (2 * a2)
    return np.where(np.abs(r1 - lam) <= np.abs(r2 - lam), r1, r2)


def complex_modes(M, C, K, n_pairs: int, sigma: float = 0.0, tol: float = 1e-8,
                  v0=None, lu_options: dict | None = None) -> ComplexModes:
    """The ``n_pairs`` mode pairs nearest the real shift ``sigma`` [1/s] by sparse
    shift-invert Arnoldi on the first-order pencil, refined by the pencil's two-sided
    Rayleigh quotient.  A shift of a fraction of the lowest frequency, on the negative real
    axis, keeps the solve well conditioned near a critical spin speed.

    ``lu_options``: keyword arguments of :func:`scipy.sparse.linalg.splu` for the pencil's
    factorisation (default: SuperLU's, COLAMD order and partial pivoting).  A structure whose
    DOF numbering is already banded (the solar wing's grid) factors several times faster,
    and with a smaller backward error, in its natural order with threshold pivoting
    (``{"permc_spec": "NATURAL", "diag_pivot_thresh": 0.1}``)."""
    from scipy.optimize import linear_sum_assignment

    M, C, K = (sp.csc_matrix(X) for X in (M, C, K))
    N = M.shape[0]
    k = min(2 * n_pairs + 2, 2 * N - 2)
    lu, sigma = _factorise(M, C, K, sigma, lu_options)

    # the velocity half is scaled by 1/s: with s near the frequencies sought both halves of
    # an eigenvector have similar norms, so Arnoldi's residual controls the displacements
    s = abs(sigma) if sigma != 0 else np.sqrt(abs(K.diagonal()).min() / M.diagonal().max())

    def make_op(trans: str, Cm):
        def matvec(z):
            z1, z2 = s * z[:N], z[N:]
            x2 = lu.solve(np.ascontiguousarray(M @ z1 + Cm @ z2 + sigma * (M @ z2)), trans=trans)
            return np.concatenate([(sigma * x2 - z2) / s, x2])
        return spla.LinearOperator((2 * N, 2 * N), matvec=matvec, dtype=float)

    if v0 is None:
        v0 = np.ones(2 * N)
    ncv = min(2 * N, max(2 * k + 1, 40))
    nu, Phi = spla.eigs(make_op("N", C), k=k, which="LM", tol=tol, v0=v0, ncv=ncv)
    lam = sigma - 1.0 / nu
    order = pair_modes(lam, n_pairs)
    lam, U = lam[order], Phi[N:, order]
    skew = abs(C + C.T).sum() <= 1e-12 * max(abs(C).sum(), 1e-300)
    if skew:
        # undamped gyroscopic: P(lam) is Hermitian on the imaginary axis, left = conj(right)
        lam = _refine(lam, U, np.conj(U), M, C, K, skew=True)
    if not skew or np.any(lam.real != 0.0):
        nuT, PhiT = spla.eigs(make_op("T", sp.csc_matrix(C.T)), k=k, which="LM", tol=tol, v0=v0, ncv=ncv)
        lamT = sigma - 1.0 / nuT
        _, match = linear_sum_assignment(np.abs(lam[:, None] - lamT[None, :]))
        Bv = PhiT[N:, match]
        lam = _refine(lam, U, Bv, M, C, K, skew=False)
    else:
        Bv = np.conj(U)
    A, _ = first_order_matrices(M, C, K)
    Phi = np.vstack([lam * U, U])
    Psi = np.vstack([lam * Bv, Bv])
    lam, Phi, Psi = _normalise(lam, Phi, Psi, A)
    return ComplexModes(lam=lam, Phi=Phi, Psi=Psi, sigma=float(sigma))


def dense_complex_modes(M, C, K, n_pairs: int) -> ComplexModes:
    """Baseline: dense eigen-decomposition of the full first-order system.

    The pencil of Eq 2.51 is used in its standard form S = -A^-1 B =
    [[-M^-1 C, -M^-1 K], [I, 0]], whose eigenproblem LAPACK balances (the pencil itself
    mixes kg and N/m blocks badly).  Right eigenvectors of S are those of the pencil; a
    left eigenvector y of S gives psi = A^-T conj(y).  Only M is ever factorised."""
    Md, Cd, Kd = (np.asarray(sp.csc_matrix(X).toarray()) for X in (M, C, K))
    N = Md.shape[0]
    chol = la.cho_factor(Md)
    S = np.block([[-la.cho_solve(chol, Cd), -la.cho_solve(chol, Kd)], [np.eye(N), np.zeros((N, N))]])
    w, vl, vr = la.eig(S, left=True, right=True)
    order = pair_modes(w, n_pairs)
    lam, Phi = w[order], vr[:, order]
    c = np.conj(vl[:, order])
    psi2 = la.cho_solve(chol, c[:N])                  # A^T psi = c, A^T = [[0, M], [M, C^T]]
    Psi = np.vstack([la.cho_solve(chol, c[N:] - Cd.T @ psi2), psi2])
    A, _ = first_order_matrices(sp.csc_matrix(M), sp.csc_matrix(C), sp.csc_matrix(K))
    lam, Phi, Psi = _normalise(lam, Phi, Psi, A)
    return ComplexModes(lam=lam, Phi=Phi, Psi=Psi, sigma=0.0)
