"""Plate and 3-D beam elements of the solar wing (book 2.3.3.2, Eq 2.89-2.100).

Both elements have six DOF per node in the order (u, v, w, theta_x, theta_y, theta_z) with
right-handed rotations, so theta_x = dw/dy and theta_y = -dw/dx for a plate in its x-y plane
and theta_z = dv/dx, theta_y = -dw/dx for a beam along its local x axis (as in
:mod:`flexsc.beam_fe`, Eq 2.31).

Plate (4 nodes i, j, k, l at (-a,-b), (a,-b), (a,b), (-a,b); element 2a x 2b, Fig 2.14):

- bending: the 12-DOF non-conforming ACM (Adini-Clough-Melosh) rectangle, w a 12-term
  polynomial (1, x, y, x^2, xy, y^2, x^3, x^2 y, x y^2, y^3, x^3 y, x y^3) interpolating
  (w, theta_x, theta_y) at the corners: the element of Eq 2.97-2.99 (whose printed shape
  functions are garbled; they are rebuilt here by inverting the interpolation conditions).
  It passes the constant-curvature patch test on rectangles.
- membrane: bilinear u, v (Eq 2.97 N_k..N_n), plane stress, 2x2 Gauss.
- drilling: theta_z tied to the in-plane rotation (dv/dx - du/dy)/2 by a penalty
  ``drill * G * t`` per unit area (2x2 Gauss, bilinear theta_z); rigid-body modes are exact.
- mass: consistent translational mass of the membrane (bilinear) and bending (ACM) fields
  for the areal density rho t + non-structural mass (Eq 2.104, M_s), integrated with 4x4
  Gauss (exact); plus a lumped rotary inertia rho t^3/12 * A/4 per node on theta_x,
  theta_y (Mindlin rotary inertia) and the same small value on the drilling DOF so that M
  is positive definite.

Beam (yoke, Eq 2.90-2.93): axial and torsion linear, bending in both planes cubic Hermite
(reusing :mod:`flexsc.elements`), consistent translational mass plus polar rotary inertia
rho I_p for torsion; no warping (as the book says).  The local-to-wing transformation
(Eq 2.89) is the rotation whose columns are the local axes in the wing frame.

Every element also returns quadrature samples of its translational shape matrix N (3 x
n_dof) with the mass weight of each point, from which the spin matrices of Eq 2.104
(gyroscopic G7 - G7^T, softening G8 and the centrifugal load G9) are integrated in the wing
frame (:func:`spin_integrals`).  Rotary-inertia terms are left out of the spin terms (they
are O(t^2) smaller than the translational ones).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..fe import elements as el

__all__ = ["gauss", "acm_shape", "bilinear_shape", "PlateElement", "plate_element",
           "BeamElement", "beam_element", "beam_frame", "transform", "spin_integrals",
           "rigid_body_vectors", "P_SPIN", "E_SPIN"]

# spin about x: omega~^T omega~ / Omega^2 = I - e_x e_x^T, omega~ / Omega = skew(e_x)
P_SPIN = np.diag([0.0, 1.0, 1.0])
E_SPIN = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])

_CORNERS = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])


@lru_cache(maxsize=16)
def _leggauss(n: int):
    x, w = np.polynomial.legendre.leggauss(n)
    x.flags.writeable = w.flags.writeable = False
    return x, w


def gauss(n: int):
    """Gauss-Legendre points and weights on [-1, 1] (computed once per n, as the solar-wing
    calibration builds its elements hundreds of times; copies, which callers may modify)."""
    x, w = _leggauss(int(n))
    return x.copy(), w.copy()


def _gauss2(n: int):
    x, w = _leggauss(int(n))
    X, Y = np.meshgrid(x, x, indexing="ij")
    W = np.outer(w, w)
    return X.ravel(), Y.ravel(), W.ravel()


def _acm_poly(x, y):
    """Monomials of the ACM element and their x, y, xx, yy, xy derivatives, (n, 12) each."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    o, z = np.ones_like(x), np.zeros_like(x)
    p = np.stack([o, x, y, x**2, x * y, y**2, x**3, x**2 * y, x * y**2, y**3, x**3 * y, x * y**3], -1)
    px = np.stack([z, o, z, 2 * x, y, z, 3 * x**2, 2 * x * y, y**2, z, 3 * x**2 * y, y**3], -1)
    py = np.stack([z, z, o, z, x, 2 * y, z, x**2, 2 * x * y, 3 * y**2, x**3, 3 * x * y**2], -1)
    pxx = np.stack([z, z, z, 2 * o, z, z, 6 * x, 2 * y, z, z, 6 * x * y, z], -1)
    pyy = np.stack([z, z, z, z, z, 2 * o, z, z, 2 * x, 6 * y, z, 6 * x * y], -1)
    pxy = np.stack([z, z, z, z, o, z, z, 2 * x, 2 * y, z, 3 * x**2, 3 * y**2], -1)
    return p, px, py, pxx, pyy, pxy


@lru_cache(maxsize=256)
def _acm_inverse(a: float, b: float) -> np.ndarray:
    xc, yc = a * _CORNERS[:, 0], b * _CORNERS[:, 1]
    p, px, py, *_ = _acm_poly(xc, yc)
    C = np.empty((12, 12))
    C[0::3] = p            # w
    C[1::3] = py           # theta_x = dw/dy
    C[2::3] = -px          # theta_y = -dw/dx
    return np.linalg.inv(C)


def acm_shape(x, y, a: float, b: float):
    """ACM shape functions at local points (x, y) of a 2a x 2b rectangle.

    Returns (N, Nxx, Nyy, Nxy), each (n, 12), for the nodal vector
    (w, theta_x, theta_y) of nodes i, j, k, l."""
    Ci = _acm_inverse(float(a), float(b))
    p, _, _, pxx, pyy, pxy = _acm_poly(x, y)
    return p @ Ci, pxx @ Ci, pyy @ Ci, pxy @ Ci


def bilinear_shape(xi, eta):
    """Bilinear N (n, 4) and dN/dxi, dN/deta on the reference square (Eq 2.97 N_k..N_n)."""
    xi, eta = np.asarray(xi, float), np.asarray(eta, float)
    cx, cy = _CORNERS[:, 0], _CORNERS[:, 1]
    N = 0.25 * (1 + cx * xi[:, None]) * (1 + cy * eta[:, None])
    dxi = 0.25 * cx * (1 + cy * eta[:, None])
    deta = 0.25 * cy * (1 + cx * xi[:, None])
    return N, dxi, deta


@dataclass
class PlateElement:
    """Element matrices (24 x 24, local = wing axes) and mass-weighted samples of N."""

    K: np.ndarray
    M: np.ndarray
    N: np.ndarray            # (nq, 3, 24) translational shape matrix at the samples
    weight: np.ndarray       # (nq,) mass of each sample [kg]
    xy: np.ndarray           # (nq, 2) local sample positions [m]


def plate_element(a: float, b: float, t: float, E: float, nu: float, rho: float,
                  nsm: float = 0.0, drill: float = 1e-3) -> PlateElement:
    """Plate element of size 2a x 2b, thickness t [m], E [Pa], nu, rho [kg/m^3], non-structural
    mass nsm [kg/m^2] (mass only), drilling penalty factor ``drill`` (times G t)."""
    if min(a, b, t, E, rho) <= 0 or not (-1.0 < nu < 0.5) or nsm < 0 or drill <= 0:
        raise ValueError("plate_element: a, b, t, E, rho and drill must be > 0, nsm >= 0, -1 < nu < 0.5")
    G = E / (2 * (1 + nu))
    Dm = E * t / (1 - nu**2) * np.array([[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]])
    Db = Dm * t**2 / 12.0
    iu = np.arange(4) * 6
    iv, iw, irx, iry, irz = iu + 1, iu + 2, iu + 3, iu + 4, iu + 5
    ib = np.column_stack([iw, irx, iry]).ravel()          # ACM nodal order (w, tx, ty) per node
    K = np.zeros((24, 24))
    M = np.zeros((24, 24))
    # membrane and drilling, 2x2 Gauss
    xi, eta, w = _gauss2(2)
    N, dxi, deta = bilinear_shape(xi, eta)
    dx, dy = dxi / a, deta / b
    jac = a * b
    Bm = np.zeros((xi.size, 3, 24))
    Bm[:, 0, iu] = dx
    Bm[:, 1, iv] = dy
    Bm[:, 2, iu] = dy
    Bm[:, 2, iv] = dx
    K += np.einsum("q,qia,ij,qjb->ab", w * jac, Bm, Dm, Bm)
    Bd = np.zeros((xi.size, 24))                         # theta_z - (v_x - u_y) / 2
    Bd[:, irz] = N
    Bd[:, iv] -= 0.5 * dx
    Bd[:, iu] += 0.5 * dy
    K += drill * G * t * np.einsum("q,qa,qb->ab", w * jac, Bd, Bd)
    # bending, 4x4 Gauss (exact for the ACM products)
    xi, eta, w = _gauss2(4)
    Nw, Nxx, Nyy, Nxy = acm_shape(a * xi, b * eta, a, b)
    Bb = np.stack([Nxx, Nyy, 2 * Nxy], axis=1)            # (nq, 3, 12) curvatures
    K[np.ix_(ib, ib)] += np.einsum("q,qia,ij,qjb->ab", w * jac, Bb, Db, Bb)
    # translational shape matrix at the 4x4 samples and the consistent mass
    Nm, _, _ = bilinear_shape(xi, eta)
    Nt = np.zeros((xi.size, 3, 24))
    Nt[:, 0, iu] = Nm
    Nt[:, 1, iv] = Nm
    Nt[:, 2, ib] = Nw
    mass = (rho * t + nsm) * w * jac
    M += np.einsum("q,qia,qib->ab", mass, Nt, Nt)
    rot = rho * t**3 / 12.0 * (4 * a * b) / 4.0
    M[irx, irx] += rot
    M[iry, iry] += rot
    M[irz, irz] += rot
    return PlateElement(K=K, M=M, N=Nt, weight=mass, xy=np.column_stack([a * xi, b * eta]))


@dataclass
class BeamElement:
    """Local element matrices (12 x 12) and mass-weighted samples of N (local axes)."""

    K: np.ndarray
    M: np.ndarray
    N: np.ndarray            # (nq, 3, 12)
    weight: np.ndarray       # (nq,) [kg]
    x: np.ndarray            # (nq,) local axial position of the samples [m]


def beam_element(L: float, E: float, G: float, rho: float, A: float, Iy: float, Iz: float,
                 J: float) -> BeamElement:
    """12-DOF Euler-Bernoulli beam along local x (Eq 2.90-2.92): A [m^2], Iy (bending w, in
    the x-z plane) and Iz (bending v) [m^4], torsion constant J [m^4]; polar rotary inertia
    rho (Iy + Iz)."""
    if min(L, E, G, rho, A, Iy, Iz, J) <= 0:
        raise ValueError("beam_element: every property must be > 0")
    K = np.zeros((12, 12))
    M = np.zeros((12, 12))
    iu, itx = np.array([0, 6]), np.array([3, 9])
    iv, iw = np.array([1, 5, 7, 11]), np.array([2, 4, 8, 10])
    sw = np.array([1.0, -1.0, 1.0, -1.0])                  # theta_y = -w'
    K[np.ix_(iu, iu)] += E * A * el.linear_stiffness(L)
    K[np.ix_(itx, itx)] += G * J * el.linear_stiffness(L)
    Hs = el.hermite_stiffness(L)
    K[np.ix_(iv, iv)] += E * Iz * Hs
    K[np.ix_(iw, iw)] += E * Iy * Hs * np.outer(sw, sw)
    M[np.ix_(itx, itx)] += rho * (Iy + Iz) * el.linear_mass(L)
    xg, wg = gauss(4)
    xi = 0.5 * (xg + 1.0)
    H, _ = el.hermite_shape(xi, L)
    N = np.zeros((xi.size, 3, 12))
    N[:, 0, iu] = np.column_stack([1 - xi, xi])
    N[:, 1, iv] = H
    N[:, 2, iw] = H * sw
    mass = rho * A * 0.5 * L * wg
    M += np.einsum("q,qia,qib->ab", mass, N, N)
    return BeamElement(K=K, M=M, N=N, weight=mass, x=xi * L)


def beam_frame(p0, p1, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """T of Eq 2.89: columns are the local axes (x along p0 -> p1, z as close to ``up`` as
    possible) in the wing frame, so u_wing = T u_local."""
    ex = np.asarray(p1, float) - np.asarray(p0, float)
    ex /= np.linalg.norm(ex)
    up = np.asarray(up, float)
    ez = up - ex * (ex @ up)
    if np.linalg.norm(ez) < 1e-9:
        raise ValueError("beam_frame: the beam is parallel to the reference 'up' direction")
    ez /= np.linalg.norm(ez)
    ey = np.cross(ez, ex)
    return np.column_stack([ex, ey, ez])


def transform(T: np.ndarray, n_nodes: int) -> np.ndarray:
    """Lambda with q_local = Lambda q_wing: block-diag(T^T) over the (u, theta) triads."""
    return np.kron(np.eye(2 * n_nodes), T.T)


def spin_integrals(N: np.ndarray, weight: np.ndarray, r: np.ndarray):
    """Spin terms of Eq 2.104 for rotation about the wing's x axis, per unit spin rate.

    N (nq, 3, n) translational shape matrix in the wing frame, weight (nq,) sample masses,
    r (nq, 3) sample positions.  Returns (G1, K_Omega, f_c):
    G1 = 2 sum m N^T skew(e_x) N (= (G7 - G7^T)/Omega, skew), K_Omega = sum m N^T P N
    (= G8/Omega^2) and f_c = sum m N^T P r (= G9/Omega^2), with P = I - e_x e_x^T."""
    # as matrix products over the stacked (point, direction) rows: BLAS instead of a 4-operand
    # einsum loop (the solar-wing calibration assembles the wing hundreds of times)
    N = np.asarray(N, float)
    n = N.shape[2]
    wN = (np.asarray(weight, float)[:, None, None] * N).reshape(-1, n)
    G1 = 2.0 * (wN.T @ np.einsum("ij,qjb->qib", E_SPIN, N).reshape(-1, n))
    KO = wN.T @ np.einsum("ij,qjb->qib", P_SPIN, N).reshape(-1, n)
    fc = wN.T @ (np.asarray(r, float) @ P_SPIN.T).ravel()
    return G1, KO, fc


def rigid_body_vectors(xyz: np.ndarray, about=(0.0, 0.0, 0.0)) -> np.ndarray:
    """(6 n_nodes, 6) nodal DOF vectors of unit rigid translations x, y, z and unit rigid
    rotations about x, y, z through ``about`` (u = theta x (p - about))."""
    xyz = np.asarray(xyz, float) - np.asarray(about, float)
    n = xyz.shape[0]
    R = np.zeros((n, 6, 6))
    for k in range(3):
        R[:, k, k] = 1.0
        e = np.zeros(3)
        e[k] = 1.0
        R[:, :3, 3 + k] = np.cross(e, xyz)
        R[:, 3 + k, 3 + k] = 1.0
    return R.reshape(6 * n, 6)
