"""Shared element integrals against Gauss quadrature of the shape functions."""
import numpy as np
import pytest

from flexsc.fe import elements as el


def _quad(l, fn, n=8):
    xg, wg = np.polynomial.legendre.leggauss(n)
    xi = (xg + 1) / 2
    total = 0.0
    for x, w in zip(xi, wg):
        total = total + w * l / 2 * fn(x)
    return total


@pytest.mark.parametrize("l", [0.1, 1.0, 2.7])
def test_hermite_integrals_match_quadrature(l):
    def H(xi):
        return el.hermite_shape(np.array([xi]), l)[0][0]

    def dH(xi):
        return el.hermite_shape(np.array([xi]), l)[1][0]

    def d2H(xi):
        return np.array([(-6 + 12 * xi) / l**2, (-4 + 6 * xi) / l, (6 - 12 * xi) / l**2, (-2 + 6 * xi) / l])

    np.testing.assert_allclose(el.hermite_mass(l), _quad(l, lambda x: np.outer(H(x), H(x))), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(el.hermite_geometric(l), _quad(l, lambda x: np.outer(dH(x), dH(x))), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(el.hermite_stiffness(l), _quad(l, lambda x: np.outer(d2H(x), d2H(x))), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(el.hermite_load(l), _quad(l, H), rtol=1e-12, atol=1e-14)


def test_vectorised_over_lengths():
    ls = np.array([0.5, 1.5])
    stack = el.hermite_stiffness(ls)
    assert stack.shape == (2, 4, 4)
    np.testing.assert_allclose(stack[1], el.hermite_stiffness(1.5))


def test_rigid_modes_have_no_strain_energy():
    l = 0.7
    translation = np.array([1.0, 0.0, 1.0, 0.0])
    rotation = np.array([0.0, 1.0, l, 1.0])      # f = x
    for r in (translation, rotation):
        assert abs(r @ el.hermite_stiffness(l) @ r) < 1e-12
    assert abs(translation @ el.hermite_geometric(l) @ translation) < 1e-12
    # a unit translation has the element's length as "mass"
    assert translation @ el.hermite_mass(l) @ translation == pytest.approx(l)
    assert np.ones(2) @ el.linear_stiffness(l) @ np.ones(2) == pytest.approx(0.0, abs=1e-12)
