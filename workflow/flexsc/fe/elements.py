"""Shared one-dimensional element integrals (book Eq 2.32-2.33, 2.36, 2.39).

Shape functions on an element of length ``l`` with local coordinate x in [0, l]:
linear N1 = 1 - x/l, N2 = x/l for axial motion, and the cubic Hermite set
N = [H1, H2, H3, H4] interpolating (f_i, f'_i, f_j, f'_j).  The book writes the same
cubics as N3..N6 with N4 = -H2 and N6 = -H4 and flips the slope signs per field
(Eq 2.32: theta_y = -w'); the beam model applies those signs through DOF sign vectors,
so that the integrals below are shared by every field and every beam-type element.

All functions accept ``l`` as a scalar or an array of element lengths and return
arrays of shape ``(..., n, n)``.
"""
from __future__ import annotations

import numpy as np

__all__ = ["linear_mass", "linear_stiffness", "hermite_mass", "hermite_stiffness",
           "hermite_geometric", "hermite_load", "hermite_shape"]


def _l(l):
    return np.asarray(l, dtype=float)[..., None, None]


def linear_mass(l):
    """int N^T N dx for the linear pair (consistent mass of a bar)."""
    return _l(l) / 6.0 * np.array([[2.0, 1.0], [1.0, 2.0]])


def linear_stiffness(l):
    """int N'^T N' dx for the linear pair."""
    return 1.0 / _l(l) * np.array([[1.0, -1.0], [-1.0, 1.0]])


def hermite_mass(l):
    """int H^T H dx (consistent mass of an Euler-Bernoulli element, per unit m)."""
    L = _l(l)
    a = np.array([[156.0, 0, 54.0, 0], [0, 0, 0, 0], [54.0, 0, 156.0, 0], [0, 0, 0, 0]])
    b = np.array([[0, 22.0, 0, -13.0], [22.0, 0, 13.0, 0], [0, 13.0, 0, -22.0], [-13.0, 0, -22.0, 0]])
    c = np.array([[0, 0, 0, 0], [0, 4.0, 0, -3.0], [0, 0, 0, 0], [0, -3.0, 0, 4.0]])
    return (L * a + L**2 * b + L**3 * c) / 420.0


def hermite_stiffness(l):
    """int H''^T H'' dx (bending stiffness per unit EI; warping stiffness per unit E Gamma)."""
    L = _l(l)
    a = np.array([[12.0, 0, -12.0, 0], [0, 0, 0, 0], [-12.0, 0, 12.0, 0], [0, 0, 0, 0]])
    b = np.array([[0, 6.0, 0, 6.0], [6.0, 0, -6.0, 0], [0, -6.0, 0, -6.0], [6.0, 0, -6.0, 0]])
    c = np.array([[0, 0, 0, 0], [0, 4.0, 0, 2.0], [0, 0, 0, 0], [0, 2.0, 0, 4.0]])
    return a / L**3 + b / L**2 + c / L


def hermite_geometric(l):
    """int H'^T H' dx (Saint-Venant torsion per unit GJ; geometric stiffness per unit force)."""
    L = _l(l)
    a = np.array([[36.0, 0, -36.0, 0], [0, 0, 0, 0], [-36.0, 0, 36.0, 0], [0, 0, 0, 0]])
    b = np.array([[0, 3.0, 0, 3.0], [3.0, 0, -3.0, 0], [0, -3.0, 0, -3.0], [3.0, 0, -3.0, 0]])
    c = np.array([[0, 0, 0, 0], [0, 4.0, 0, -1.0], [0, 0, 0, 0], [0, -1.0, 0, 4.0]])
    return (a / L + b + c * L) / 30.0


def hermite_load(l):
    """int H dx: consistent nodal load of a unit distributed load."""
    L = np.asarray(l, dtype=float)[..., None]
    return np.concatenate([L / 2, L**2 / 12, L / 2, -(L**2) / 12], axis=-1)


def hermite_shape(xi, l):
    """Hermite shape functions and the first derivative at local coordinates xi in [0, 1].

    Returns ``(H, dH)`` of shape ``(len(xi), 4)``; dH is d/dx (not d/dxi).
    """
    xi = np.asarray(xi, dtype=float)
    H = np.stack([1 - 3 * xi**2 + 2 * xi**3, l * (xi - 2 * xi**2 + xi**3),
                  3 * xi**2 - 2 * xi**3, l * (-(xi**2) + xi**3)], axis=-1)
    dH = np.stack([(-6 * xi + 6 * xi**2) / l, 1 - 4 * xi + 3 * xi**2,
                   (6 * xi - 6 * xi**2) / l, -2 * xi + 3 * xi**2], axis=-1)
    return H, dH
