"""Coupling of an FE wing (the solar-wing artefact interface) into the spacecraft model:
modal integrals C_s, D_h, S, J_h, G, K_W, f_c of Eq 2.121-2.127 and the ``fe`` parameter set."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .kinematics import E_X, skew
from .model import Part, SpacecraftModel


def _mode_type(desc: str) -> str:
    d = desc.lower()
    if "tors" in d:
        return "torsion"
    if "in-plane" in d or "in_plane" in d or "inplane" in d:
        return "in_plane"
    if "out" in d or "flap" in d or "bend" in d:
        return "out_of_plane"
    return "other"

def _ds(art, key):
    """A dataset or a root attribute of an artefact."""
    if key in art:
        return np.asarray(art[key])
    if key in art.attrs:
        return np.asarray(art.attrs[key])
    raise KeyError(key)

def wing_blocks(M, xyz, dof_map, Phi, G1=None, K_Omega=None, f_c=None, tip_node=None) -> dict:
    """Modal coupling integrals of one wing (wing frame, about the hinge) from its mass
    matrix, node coordinates and mass-normalised modes (Eq 2.121-2.127).

    Every integral int f(rho).u dm of a field f that is linear in rho is evaluated as
    F^T M u with F the nodal vector of f: translations f(x_node) and, where the node has
    rotation DOFs, the rotations of a lamina in the x_s-y_s plane (theta_x = df_z/dy,
    theta_y = -df_z/dx, theta_z = (df_y/dx - df_x/dy)/2; exact for rigid rotations, the
    plate/beam kinematics for bending fields).  Rigid translations and rotations give C_s,
    D_h, m, S, J_h exactly for the FE interpolation.
    """
    M = M.toarray() if hasattr(M, "toarray") else np.asarray(M, float)
    xyz = np.asarray(xyz, float)
    dof_map = np.asarray(dof_map, int)
    Phi = np.asarray(Phi, float)
    nf = M.shape[0]

    def field(L, c=None):
        """Nodal vector of f(rho) = L rho + c (c = 0 when None)."""
        if c is None:
            c = np.zeros(3)
        F = np.zeros(nf)
        vals = xyz @ L.T + c
        rot = np.array([L[2, 1], -L[2, 0], 0.5 * (L[1, 0] - L[0, 1])])
        for a in range(3):
            idx = dof_map[:, a]
            ok = idx >= 0
            F[idx[ok]] = vals[ok, a]
            idx = dof_map[:, 3 + a]
            ok = idx >= 0
            F[idx[ok]] = rot[a]
        return F

    Rtr = np.stack([field(np.zeros((3, 3)), np.eye(3)[a]) for a in range(3)], axis=1)
    Rrot = np.stack([field(skew(np.eye(3)[a])) for a in range(3)], axis=1)
    MPhi = M @ Phi
    C = Rtr.T @ MPhi
    Dh = Rrot.T @ MPhi
    mass = float(np.trace(Rtr.T @ M @ Rtr)) / 3.0
    # first moment S: rigid rotation theta gives int (theta x rho).t dm = t.(theta x S)
    RtM = Rtr.T @ M @ Rrot           # [a, b] = e_a . (e_b x S) = -skew(S)[a, b]
    S = np.array([RtM[1, 2] - RtM[2, 1], RtM[2, 0] - RtM[0, 2], RtM[0, 1] - RtM[1, 0]]) / 2.0
    J_h = Rrot.T @ M @ Rrot
    # Y[k, j, mode] = int rho_k phi_j dm
    n = Phi.shape[1]
    Y = np.zeros((3, 3, n))
    for k in range(3):
        for j in range(3):
            L = np.zeros((3, 3))
            L[j, k] = 1.0
            Y[k, j] = field(L) @ MPhi
    out = dict(mass=mass, S=S, J_h=J_h, C=C, Dh=Dh, Y=Y)
    out["G"] = Phi.T @ (G1.toarray() if hasattr(G1, "toarray") else G1) @ Phi if G1 is not None else np.zeros((n, n))
    out["K_W"] = (Phi.T @ (K_Omega.toarray() if hasattr(K_Omega, "toarray") else K_Omega) @ Phi
                  if K_Omega is not None else np.zeros((n, n)))
    out["f_c"] = Phi.T @ np.asarray(f_c, float).ravel() if f_c is not None else np.zeros(n)
    tip = np.zeros((3, n))
    if tip_node is not None:
        for a in range(3):
            i = dof_map[tip_node, a]
            if i >= 0:
                tip[a] = Phi[i]
    out["tip"] = tip
    return out

def _part_from_blocks(bl: dict, P: np.ndarray, r: np.ndarray, name: str) -> Part:
    es = P @ E_X                     # spin axis in wing axes (+-e_x)
    s = float(es[0])
    Y = bl["Y"]
    trY = np.einsum("kkn->n", Y)
    # E = d(J_h e)/d eta = 2 e (rho.phi) - phi (rho.e) - rho (phi.e)
    E = 2 * np.outer(es, trY) - np.einsum("k,kjn->jn", es, Y) - np.einsum("jkn,k->jn", Y, es)
    g10 = es @ bl["Dh"]
    return Part(P=P, r=np.asarray(r, float), mass=bl["mass"], S=bl["S"], J_h=bl["J_h"], C=bl["C"],
                Dh=bl["Dh"], E=E, G=s * bl["G"], K_W=bl["K_W"], f_c=bl["f_c"], g10=g10,
                tip=bl["tip"], name=name)

def _tip_node(xyz: np.ndarray) -> int:
    """Point A: the node of the panel's free end (largest x_s) nearest the span axis' line
    through the tip edge's centre (y_s mid, z_s = 0)."""
    xmax = xyz[:, 0].max()
    tol = 1e-6 * max(1.0, abs(xmax))
    cand = np.flatnonzero(xyz[:, 0] > xmax - tol)
    ymid = 0.5 * (xyz[cand, 1].min() + xyz[cand, 1].max())
    return int(cand[np.argmin(np.abs(xyz[cand, 1] - ymid) + np.abs(xyz[cand, 2]))])

def wing_from_artefact(art, n_modes: int) -> tuple[dict, np.ndarray, list[str]]:
    """Blocks of one wing from the solar-wing artefact (interface of results/modal/solar_wing.h5)."""
    M = art["matrices/M"]
    xyz = np.asarray(art["nodes/xyz"], float)
    dof_map = np.asarray(art["dof_map"], int)
    f = np.asarray(art["cantilever/frequency_hz"], float)
    Phi = np.asarray(art["cantilever/Phi"], float)
    if n_modes > f.size:
        raise ValueError(f"n_modes = {n_modes} exceeds the {f.size} "
                          "cantilever modes of the wing artefact")
    desc = art["cantilever/description"] if "cantilever/description" in art else ["other"] * f.size
    if isinstance(desc, str):
        desc = [desc]
    Phi = Phi[:, :n_modes]
    opt = {k: (art[f"matrices/{k}"] if f"matrices/{k}" in art else None) for k in ("G1", "K_Omega", "f_c")}
    bl = wing_blocks(M, xyz, dof_map, Phi, opt["G1"], opt["K_Omega"], opt["f_c"], tip_node=_tip_node(xyz))
    # The rigid-body integrals of the whole wing come from the artefact when it gives them:
    # M holds only the free DOFs, so F^T M F misses the mass of the elements' shares on the
    # clamped root DOFs (the coupling integrals F^T M phi do not: phi = 0 there, up to the
    # root elements' M_cf phi_f terms, see docs/spacecraft.md).
    bl["from_M"] = {"mass": bl["mass"], "S": bl["S"], "J_h": bl["J_h"]}
    for key, name in (("mass_kg", "mass"), ("first_moment_kg_m", "S"), ("hinge_inertia_kg_m2", "J_h")):
        try:
            ref = _ds(art, key)
        except KeyError:
            continue
        bl[name] = float(ref) if name == "mass" else np.asarray(ref, float)
    return bl, 2 * np.pi * f[:n_modes], [str(d) for d in list(desc)[:n_modes]]

@dataclass(frozen=True, eq=False)
class FeParams:
    """What the ``fe`` set takes besides the wing (3.3.1; config ``spacecraft.platform_inertia``,
    ``spacecraft.wing.r_os``, ``spacecraft.damping_ratio``).

    Parameters
    ----------
    platform_inertia : array_like, (3,)
        Principal inertia of the rigid platform about o, body axes [kg m^2].
    r_os : array_like, (3,)
        Hinge of wing 1 in body axes [m] (wing 2 at -r_os, mirrored).
    damping_ratio : float, optional
        Modal damping ratio of every mode [1] (the book: zero).
    """

    platform_inertia: np.ndarray
    r_os: np.ndarray
    damping_ratio: float = 0.0

    def __post_init__(self):
        for name in ("platform_inertia", "r_os"):
            a = np.array(getattr(self, name), dtype=float)
            a.flags.writeable = False
            object.__setattr__(self, name, a)
        object.__setattr__(self, "damping_ratio", float(self.damping_ratio))


def fe_model(p: FeParams, blocks: dict, omega: np.ndarray, descriptions: Sequence[str]) -> SpacecraftModel:
    """The ``fe`` set: two identical wings (blocks from :func:`wing_blocks`) hinged at
    +r_os (P = I) and -r_os (P = R_z(pi), its mirror image), 2 n modal coordinates."""
    r = np.array(p.r_os)
    Pz = np.diag([-1.0, -1.0, 1.0])
    parts = [_part_from_blocks(blocks, np.eye(3), r, "wing +x"),
             _part_from_blocks(blocks, Pz, -r, "wing -x")]
    n = len(omega)
    types = [_mode_type(d) for d in descriptions] * 2
    labels = [f"{k + 1}" for k in range(n)] * 2          # the same cantilever mode on either wing
    return SpacecraftModel(J_fixed=np.diag(p.platform_inertia), parts=parts,
                           omega=np.concatenate([omega, omega]), mode_types=types, labels=labels,
                           zeta=np.asarray(p.damping_ratio), name="fe")
