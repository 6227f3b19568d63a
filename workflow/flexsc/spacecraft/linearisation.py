"""Linearised spacecraft at a frozen wing angle (Eq 2.135): free-free modes, mode classes,
state space and coefficient grids."""
from __future__ import annotations

import numpy as np

from .model import MODE_TYPES, SpacecraftModel


# ------------------------------------------------------------------ linearised system
def linear_modes(model: SpacecraftModel, g: float):
    """Free-free linearised modes at a frozen gamma (Eq 2.135):
    [[J, D], [D^T, I]] [th''; eta''] + [[0, 0], [0, Lambda^2]] [th; eta] = 0.
    Returns (frequency_hz (N,), vectors (3+N, N) mass-normalised, attitude fraction (N,))."""
    c = model.coefficients(g, derivatives=False)
    N = model.N
    Mm = np.block([[c["J"], c["D"]], [c["D"].T, np.eye(N)]])
    Kk = np.zeros((3 + N, 3 + N))
    Kk[3:, 3:] = model.Lam2
    from scipy.linalg import eigh
    lam, V = eigh(Kk, Mm)
    order = np.argsort(lam)
    lam, V = lam[order], V[:, order]
    el = lam > 1e-9 * model.Lam2.max()
    lam, V = lam[el], V[:, el]
    # fraction of the modal kinetic energy in the platform rotation
    frac = np.einsum("ik,ij,jk->k", V[:3], c["J"], V[:3])
    return np.sqrt(lam) / (2 * np.pi), V, frac

def classify(model: SpacecraftModel, V: np.ndarray) -> list[str]:
    """Description of each system mode: the type of its dominant cantilever coordinate."""
    out = []
    for k in range(V.shape[1]):
        j = int(np.argmax(np.abs(V[3:, k])))
        t = model.mode_types[j]
        out.append(f"{MODE_TYPES.get(t, t)}; dominant cantilever mode {model.labels[j]}")
    return out

def state_space(model: SpacecraftModel, g: float):
    """Linear open loop at frozen gamma: input body torques (N m), output attitude angles
    (rad, small-angle rotation vector), state [th, eta, th', eta'] (Eq 2.135)."""
    import control
    c = model.coefficients(g, derivatives=False)
    N = model.N
    Mm = np.block([[c["J"], c["D"]], [c["D"].T, np.eye(N)]])
    Kk = np.zeros((3 + N, 3 + N))
    Kk[3:, 3:] = model.Lam2
    Cd = np.zeros((3 + N, 3 + N))
    assert model.zeta is not None       # SpacecraftModel.__post_init__ replaces the default None by zeros
    Cd[3:, 3:] = np.diag(2 * model.zeta * model.omega)
    Mi = np.linalg.inv(Mm)
    n = 3 + N
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ Kk, -Mi @ Cd]])
    Bf = np.zeros((n, 3))
    Bf[:3] = np.eye(3)
    B = np.vstack([np.zeros((n, 3)), Mi @ Bf])
    C = np.zeros((3, 2 * n))
    C[:, :3] = np.eye(3)
    return control.ss(A, B, C, np.zeros((3, 3)))

def coefficient_grid(model: SpacecraftModel, gammas: np.ndarray) -> dict:
    """Coefficients and their gamma-derivatives on a gamma grid (arrays with a leading axis)."""
    rows = [model.coefficients(float(g)) for g in gammas]
    return {k: np.stack([r[k] for r in rows]) for k in rows[0]}
