"""Test fixtures of the spacecraft model: a synthetic wing in the solar-wing artefact interface."""
from __future__ import annotations

import numpy as np

from flexsc.spacecraft.kinematics import E_X, skew


def synthetic_wing(rng: np.random.Generator, nx: int = 6, ny: int = 3, length: float = 6.0,
                   width: float = 1.6, mass: float = 118.6, f1_hz: float = 0.3) -> dict:
    """A small synthetic wing in the solar-wing artefact interface, for verification: point
    masses on an nx x ny grid in the x_s-y_s plane (translation DOFs only, rotations -1 in
    dof_map), a random SPD stiffness scaled to a first frequency f1_hz, and the exact spin
    matrices of point masses (G1 = 2 M e_x~, K_Omega = M P, f_c = M P rho, P = I - e_x e_x^T).
    Its coupling integrals are exact sums over the masses, so the model can be checked
    against a brute-force particle computation."""
    from scipy.linalg import eigh
    xs = np.linspace(length / nx, length, nx)
    ys = np.linspace(-width / 2, width / 2, ny)
    xyz = np.array([[x, y, 0.0] for x in xs for y in ys])
    nn = len(xyz)
    m = rng.uniform(0.5, 1.5, nn)
    m *= mass / m.sum()
    dof_map = -np.ones((nn, 6), int)
    dof_map[:, :3] = np.arange(3 * nn).reshape(nn, 3)
    M = np.diag(np.repeat(m, 3))
    A = rng.standard_normal((3 * nn, 3 * nn))
    K = A @ A.T + 3 * nn * np.eye(3 * nn)
    lam = eigh(K, M, eigvals_only=True)
    K *= (2 * np.pi * f1_hz) ** 2 / lam[0]
    lam, Phi = eigh(K, M)
    E = skew(E_X)
    Qn = np.kron(np.eye(nn), E)
    P = np.kron(np.eye(nn), np.diag([0.0, 1.0, 1.0]))
    G1 = 2 * M @ Qn
    KO = M @ P
    fc = M @ P @ xyz.ravel()
    S = (m[:, None] * xyz).sum(0)
    Jh = sum(mi * (ri @ ri * np.eye(3) - np.outer(ri, ri)) for mi, ri in zip(m, xyz))
    desc = ["other"] * len(lam)
    return {"matrices": {"M": M, "K0": K, "G1": G1, "K_Omega": KO, "f_c": fc},
            "nodes": {"xyz": xyz}, "dof_map": dof_map, "point_mass": m,
            "cantilever": {"frequency_hz": np.sqrt(lam) / (2 * np.pi), "Phi": Phi, "description": desc},
            "mass_kg": float(m.sum()), "first_moment_kg_m": S, "hinge_inertia_kg_m2": Jh}


class _DictArt(dict):
    """A nested dict read like an :class:`flexsc.io.artefacts.Artefact` (``art['a/b']``)."""

    attrs: dict = {}

    def __getitem__(self, key):
        node = dict(self)
        for part in key.strip("/").split("/"):
            node = node[part]
        return node

    def __contains__(self, key):
        try:
            self[key]
        except KeyError:
            return False
        return True
