"""Plate and 3-D beam elements of the solar wing: patch tests, rigid-body modes, symmetry."""
import numpy as np
import pytest

from flexsc.fe.plate import (acm_shape, beam_element, beam_frame, plate_element, rigid_body_vectors,
                          spin_integrals, transform)

MAT = dict(E=28e9, nu=0.3, rho=150.0)


def _patch():
    """2 x 2 patch of unequal rectangles: nodes, elements (i, j, k, l), centre node."""
    x = np.array([0.0, 0.7, 1.6])
    y = np.array([0.0, 0.45, 1.2])
    X, Y = np.meshgrid(x, y, indexing="ij")
    xyz = np.column_stack([X.ravel(), Y.ravel(), np.zeros(9)])
    g = np.arange(9).reshape(3, 3)
    els = [(g[i, j], g[i + 1, j], g[i + 1, j + 1], g[i, j + 1]) for i in range(2) for j in range(2)]
    return xyz, els, g[1, 1]


def _assemble_patch(t=0.02):
    xyz, els, centre = _patch()
    K = np.zeros((54, 54))
    for e in els:
        p = xyz[list(e)]
        a, b = (p[2, 0] - p[0, 0]) / 2, (p[2, 1] - p[0, 1]) / 2
        d = (np.array(e)[:, None] * 6 + np.arange(6)).ravel()
        K[np.ix_(d, d)] += plate_element(a, b, t, **MAT).K
    return xyz, K, centre


def test_membrane_patch_constant_strain():
    xyz, K, c = _assemble_patch()
    a0, a1, a2, b0, b1, b2 = 1e-3, 2e-4, -3e-4, 2e-3, 5e-4, 1e-4
    q = np.zeros((9, 6))
    q[:, 0] = a0 + a1 * xyz[:, 0] + a2 * xyz[:, 1]
    q[:, 1] = b0 + b1 * xyz[:, 0] + b2 * xyz[:, 1]
    q[:, 5] = 0.5 * (b1 - a2)                       # the rigid in-plane rotation: no drilling strain
    f = (K @ q.ravel()).reshape(9, 6)
    assert np.abs(f[c]).max() < 1e-10 * np.abs(K).max() * np.abs(q).max()   # interior node in equilibrium
    t, E, nu = 0.02, MAT["E"], MAT["nu"]
    Dm = E * t / (1 - nu**2) * np.array([[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]])
    eps = np.array([a1, b2, a2 + b1])
    exact = 0.5 * eps @ Dm @ eps * 1.6 * 1.2
    assert 0.5 * q.ravel() @ K @ q.ravel() == pytest.approx(exact, rel=1e-10)


def test_bending_patch_constant_curvature():
    xyz, K, c = _assemble_patch()
    kx, ky, kxy, w0, gx, gy = 2e-3, -1e-3, 1.5e-3, 1e-3, 2e-4, -1e-4
    x, y = xyz[:, 0], xyz[:, 1]
    q = np.zeros((9, 6))
    q[:, 2] = w0 + gx * x + gy * y + 0.5 * kx * x**2 + 0.5 * ky * y**2 + kxy * x * y
    q[:, 3] = gy + ky * y + kxy * x                 # theta_x = dw/dy
    q[:, 4] = -(gx + kx * x + kxy * y)              # theta_y = -dw/dx
    f = (K @ q.ravel()).reshape(9, 6)
    scale = np.abs(K).max() * np.abs(q).max()
    assert np.abs(f[c]).max() < 1e-10 * scale
    t, E, nu = 0.02, MAT["E"], MAT["nu"]
    Db = E * t**3 / (12 * (1 - nu**2)) * np.array([[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]])
    kap = np.array([kx, ky, 2 * kxy])
    exact = 0.5 * kap @ Db @ kap * 1.6 * 1.2
    assert 0.5 * q.ravel() @ K @ q.ravel() == pytest.approx(exact, rel=1e-10)


def test_acm_shape_functions_interpolate_the_nodal_values():
    a, b = 0.4, 0.25
    cx, cy = a * np.array([-1, 1, 1, -1.0]), b * np.array([-1, -1, 1, 1.0])
    N, _, _, _ = acm_shape(cx, cy, a, b)
    assert np.allclose(N[:, 0::3], np.eye(4), atol=1e-12)          # w_i
    assert np.allclose(N[:, 1::3], 0, atol=1e-12) and np.allclose(N[:, 2::3], 0, atol=1e-12)


def _n_zero(K, rel=1e-9):
    w = np.linalg.eigvalsh(K)
    return int(np.sum(np.abs(w) < rel * np.abs(w).max()))


def test_free_plate_element_has_six_rigid_body_modes():
    e = plate_element(0.3, 0.2, 0.015, nsm=4.0, **MAT)
    assert _n_zero(e.K) == 6
    xyz = np.array([[-0.3, -0.2, 0], [0.3, -0.2, 0], [0.3, 0.2, 0], [-0.3, 0.2, 0]]) + [1.0, 2.0, 0.0]
    R = rigid_body_vectors(xyz)
    assert np.abs(e.K @ R).max() < 1e-12 * np.abs(e.K).max()
    assert np.allclose(e.K, e.K.T) and np.allclose(e.M, e.M.T)
    assert np.linalg.eigvalsh(e.M).min() > 0
    # the consistent mass moves the element's whole mass in every rigid translation
    m = (150.0 * 0.015 + 4.0) * 0.6 * 0.4
    assert np.allclose(np.diag(R.T @ e.M @ R)[:3], m, rtol=1e-12)


def test_free_beam_element_has_six_rigid_body_modes_in_the_wing_frame():
    e = beam_element(0.8, 70e9, 70e9 / 2.6, 2700.0, 3e-4, 2e-8, 5e-8, 6e-8)
    p0, p1 = np.array([0.1, 0.2, 0.0]), np.array([0.7, 0.5, 0.0])
    p1 = p0 + 0.8 * (p1 - p0) / np.linalg.norm(p1 - p0)
    T = beam_frame(p0, p1)
    assert np.allclose(T.T @ T, np.eye(3)) and np.isclose(np.linalg.det(T), 1.0)
    L = transform(T, 2)
    K, M = L.T @ e.K @ L, L.T @ e.M @ L
    assert _n_zero(K) == 6
    R = rigid_body_vectors(np.vstack([p0, p1]))
    assert np.abs(K @ R).max() < 1e-12 * np.abs(K).max()
    assert np.allclose(K, K.T) and np.allclose(M, M.T) and np.linalg.eigvalsh(M).min() > 0
    assert np.allclose(np.diag(R.T @ M @ R)[:3], 2700.0 * 3e-4 * 0.8, rtol=1e-12)


def test_spin_integrals_skew_gyroscopic_and_symmetric_softening():
    e = plate_element(0.3, 0.2, 0.015, **MAT)
    r = np.column_stack([e.xy + [2.0, 0.5], np.zeros(len(e.weight))])
    G1, KO, fc = spin_integrals(e.N, e.weight, r)
    assert np.allclose(G1, -G1.T) and np.abs(G1).max() > 0
    assert np.allclose(KO, KO.T) and np.linalg.eigvalsh(KO).min() > -1e-12
    # softening acts on the y and z translations only: K_Omega = M there, nothing on x
    iu = np.arange(4) * 6
    assert np.allclose(KO[np.ix_(iu, iu)], 0.0)
    assert np.allclose(KO[np.ix_(iu + 2, iu + 2)], e.M[np.ix_(iu + 2, iu + 2)])
    # centrifugal load per Omega^2 of a rigid lamina in its plane: total y force = m * y_c
    assert np.isclose(fc[iu + 1].sum(), e.weight.sum() * 0.5)
