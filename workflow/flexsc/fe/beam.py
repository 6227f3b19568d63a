"""Finite-element model of a spinning beam with an asymmetric cross-section (book 2.3.1.3).

Seven DOF per node (Eq 2.27): u, v, w, theta_x, theta_y, theta_z and the warping angle
vartheta = theta_x' (Eq 2.28).  Axial motion u uses linear shape functions, bending v
(theta_z = v') and w (theta_y = -w') and torsion (theta_x, vartheta) use cubic Hermite
functions (Eq 2.31-2.33).  The beam spins at a constant rate Omega about its shear-centre
axis x; the centroid lies at (e_y, e_z) from the shear centre.

The equations of motion (Eq 2.43-2.49) are written with the spin dependence explicit,

    M q'' + (D + Omega G1) q' + (K0 - Omega^2 K_Omega) q = Omega^2 f_c + P,

with M the consistent mass (Eq 2.44; I_s is the polar mass moment per length about the
shear centre, so the m e^2 term of Eq 2.44 is already in it), G1 the skew gyroscopic
matrix per unit spin (Eq 2.45), K0 the elastic stiffness with Saint-Venant torsion GJ
and warping rigidity E Gamma (Eq 2.39), K_Omega the spin-softening matrix per unit
Omega^2 (Eq 2.46) and f_c the centrifugal load of the eccentric mass (Eq 2.37, 2.47).
"""
from __future__ import annotations

from dataclasses import dataclass, field, asdict
from typing import Any, Optional

import numpy as np
import scipy.sparse as sp

from ..fe import elements as el

__all__ = ["DOF_NAMES", "BeamSection", "BeamMesh", "BeamMatrices", "build_mesh", "assemble",
           "element_matrices", "add_inertia", "add_bending", "bending_dofs", "omega0", "expand", "mesh_from_artefact"]

DOF_NAMES = ("u", "v", "w", "theta_x", "theta_y", "theta_z", "warp")
NDOF = 7
# local indices of each field in the 14-DOF element vector (node i then node j)
_IU = np.array([0, 7])
_IV = np.array([1, 5, 8, 12])          # v_i, theta_z,i, v_j, theta_z,j
_IW = np.array([2, 4, 9, 11])          # w_i, theta_y,i, w_j, theta_y,j
_IT = np.array([3, 6, 10, 13])         # theta_x,i, vartheta_i, theta_x,j, vartheta_j
_SW = np.array([1.0, -1.0, 1.0, -1.0])  # theta_y = -w'  (Eq 2.31)
_ONE = np.ones(4)


@dataclass(frozen=True)
class BeamSection:
    """Uniform section properties (SI).  ``None`` switches a field off (its DOFs are removed)."""

    EI_y: float                     # N m^2, bending in the x-z plane (deflection w)
    EI_z: float                     # N m^2, bending in the x-y plane (deflection v)
    m: float                        # kg/m, mass per length
    GJ: Optional[float] = None      # N m^2, Saint-Venant torsion; None: torsion not modelled
    EGamma: float = 0.0             # N m^4, warping rigidity used by the model
    I_s: Optional[float] = None     # kg m, polar mass moment per length about the shear centre
    e_y: float = 0.0                # m, centroid offset from the shear centre along y
    e_z: float = 0.0                # m, along z
    EA: Optional[float] = None      # N, axial stiffness; None: axial motion not modelled

    @property
    def torsion(self) -> bool:
        return self.GJ is not None


@dataclass
class BeamMesh:
    """Nodes, elements, DOF map (free index or -1 where constrained) and the section."""

    x: np.ndarray
    elements: np.ndarray
    dof_map: np.ndarray
    section: BeamSection
    length: float
    root_warping: str = "clamped"
    n_free: int = field(init=False)

    def __post_init__(self):
        self.n_free = int((self.dof_map >= 0).sum())


@dataclass
class BeamMatrices:
    """Sparse (CSC) matrices on the free DOFs; see the module docstring for the equation."""

    M: sp.csc_matrix
    G1: sp.csc_matrix
    K0: sp.csc_matrix
    K_Omega: sp.csc_matrix
    f_c: np.ndarray

    def switched(self, gyroscopic: bool = True, softening: bool = True) -> "BeamMatrices":
        """The same model with the Coriolis (G1) or spin-softening (K_Omega, f_c) terms
        switched off, to isolate each spin effect."""
        zero = sp.csc_matrix(self.M.shape)
        return BeamMatrices(M=self.M, G1=self.G1 if gyroscopic else zero, K0=self.K0,
                            K_Omega=self.K_Omega if softening else zero,
                            f_c=self.f_c if softening else np.zeros_like(self.f_c))

    def at_spin(self, Omega: float, damping: Optional[sp.spmatrix] = None):
        """(M, C, K) at spin rate Omega [rad/s]: C = D + Omega G1, K = K0 - Omega^2 K_Omega."""
        C = Omega * self.G1 if damping is None else damping + Omega * self.G1
        return self.M, sp.csc_matrix(C), sp.csc_matrix(self.K0 - Omega**2 * self.K_Omega)


def omega0(section: BeamSection, length: float) -> float:
    """Reference frequency of Eq 3.2 [rad/s]: sqrt( sqrt(EI_y EI_z) / (m L^4) )."""
    return float(np.sqrt(np.sqrt(section.EI_y * section.EI_z) / (section.m * length**4)))


def build_mesh(section: BeamSection, length: float, n_elements: int,
               root_warping: str = "clamped") -> BeamMesh:
    """Uniform clamped-free mesh.  The root node is clamped in all DOFs; its warping DOF is
    left free when ``root_warping == "free"`` (free Saint-Venant torsion, E Gamma = 0)."""
    if n_elements < 1:
        raise ValueError(f"n_elements must be >= 1, got {n_elements}")
    if root_warping not in ("clamped", "free"):
        raise ValueError(f"root_warping must be 'clamped' or 'free', got {root_warping!r}")
    x = np.linspace(0.0, length, n_elements + 1)
    elements = np.column_stack([np.arange(n_elements), np.arange(1, n_elements + 1)])
    active = np.ones((n_elements + 1, NDOF), dtype=bool)
    active[0, :] = False
    if root_warping == "free":
        active[0, 6] = True
    if section.EA is None:
        active[:, 0] = False
    if not section.torsion:
        active[:, [3, 6]] = False
    dof_map = -np.ones(active.shape, dtype=np.int64)
    dof_map[active] = np.arange(active.sum())
    return BeamMesh(x=x, elements=elements, dof_map=dof_map, section=section, length=float(length),
                    root_warping=root_warping)


def _add(E, I, J, coef, block, si=_ONE, sj=_ONE):
    E[..., I[:, None], J[None, :]] += coef * (si[:, None] * block * sj[None, :])


def bending_dofs(plane: str):
    """Local indices of a bending field in the 14-DOF element vector and the signs that map
    the Hermite slope DOF onto the node rotation (theta_z = v', theta_y = -w', Eq 2.31)."""
    return (_IV, _ONE) if plane == "v" else (_IW, _SW)


def add_bending(K, EI, H, plane: str) -> None:
    """Add EI times a Hermite integral block H to the bending field ``plane`` ('v' or 'w')."""
    I, sgn = bending_dofs(plane)
    _add(K, I, I, EI, H, sgn, sgn)


def add_inertia(E: dict, m, I_s, e_y, e_z, Hm, torsion: bool) -> None:
    """Add the inertia of a mass m per length, with polar moment I_s about the shear centre and
    centroid at (e_y, e_z), over the span whose Hermite mass integral is Hm: mass (Eq 2.44),
    spin softening per Omega^2 (Eq 2.46) and Coriolis coupling per Omega (Eq 2.45), to the
    blocks E["M"], E["K_Omega"], E["G1"].  Shared by the beam element and bonded patches."""
    M, KO, G1 = E["M"], E["K_Omega"], E["G1"]
    for X in (M, KO):
        _add(X, _IV, _IV, m, Hm)
        _add(X, _IW, _IW, m, Hm, _SW, _SW)
    _add(G1, _IV, _IW, -2.0 * m, Hm, _ONE, _SW)
    _add(G1, _IW, _IV, 2.0 * m, Hm, _SW, _ONE)
    if not torsion:
        return
    _add(M, _IT, _IT, I_s, Hm)
    # eccentricity: inertial, softening and Coriolis coupling of bending and torsion
    for e, I, sI, sgn in ((e_y, _IW, _SW, 1.0), (e_z, _IV, _ONE, -1.0)):
        if e == 0.0:
            continue
        for X in (M, KO):
            _add(X, I, _IT, sgn * m * e, Hm, sI, _ONE)
            _add(X, _IT, I, sgn * m * e, Hm, _ONE, sI)
    if e_y != 0.0:
        _add(G1, _IV, _IT, -2.0 * m * e_y, Hm)
        _add(G1, _IT, _IV, 2.0 * m * e_y, Hm)
    if e_z != 0.0:
        _add(G1, _IW, _IT, -2.0 * m * e_z, Hm, _SW, _ONE)
        _add(G1, _IT, _IW, 2.0 * m * e_z, Hm, _ONE, _SW)


def element_matrices(section: BeamSection, l) -> dict[str, np.ndarray]:
    """Element matrices (Eq 2.36-2.46) of shape (..., 14, 14) for element lengths ``l``."""
    s = section
    l = np.asarray(l, dtype=float)
    shape = l.shape + (2 * NDOF, 2 * NDOF)
    M, G1, K0, KO = (np.zeros(shape) for _ in range(4))
    Hm, Hs, Hg = el.hermite_mass(l), el.hermite_stiffness(l), el.hermite_geometric(l)
    f = np.zeros(l.shape + (2 * NDOF,))
    if s.EA is not None:
        _add(M, _IU, _IU, s.m, el.linear_mass(l), _ONE[:2], _ONE[:2])
        _add(K0, _IU, _IU, s.EA, el.linear_stiffness(l), _ONE[:2], _ONE[:2])
    add_inertia({"M": M, "G1": G1, "K_Omega": KO}, s.m, s.I_s, s.e_y, s.e_z, Hm, s.torsion)
    add_bending(K0, s.EI_z, Hs, "v")
    add_bending(K0, s.EI_y, Hs, "w")
    if s.torsion:
        _add(K0, _IT, _IT, s.GJ, Hg)
        _add(K0, _IT, _IT, s.EGamma, Hs)
    # centrifugal load of the eccentric mass per unit Omega^2 (Eq 2.37)
    q = el.hermite_load(l)
    f[..., _IV] += s.m * s.e_y * q
    f[..., _IW] += s.m * s.e_z * q * _SW
    return {"M": M, "G1": G1, "K0": K0, "K_Omega": KO, "f_c": f}


def assemble(mesh: BeamMesh) -> BeamMatrices:
    """Assemble the global matrices on the free DOFs (vectorised COO assembly)."""
    lengths = np.diff(mesh.x)[mesh.elements[:, 0]]
    mats = element_matrices(mesh.section, lengths)
    edofs = (mesh.elements[:, :, None] * NDOF + np.arange(NDOF)).reshape(len(lengths), -1)
    free = mesh.dof_map.ravel()[edofs]                      # (ne, 14): free index or -1
    rows = np.broadcast_to(free[:, :, None], free.shape + (free.shape[1],))
    cols = np.broadcast_to(free[:, None, :], rows.shape)
    keep = (rows >= 0) & (cols >= 0)
    n = mesh.n_free
    out = {}
    for name in ("M", "G1", "K0", "K_Omega"):
        out[name] = sp.csc_matrix((mats[name][keep], (rows[keep], cols[keep])), shape=(n, n))
        out[name].sum_duplicates()
        out[name].eliminate_zeros()
    fc = np.zeros(n)
    kf = free >= 0
    np.add.at(fc, free[kf], mats["f_c"][kf])
    return BeamMatrices(f_c=fc, **out)


def expand(mesh: BeamMesh, q: np.ndarray) -> np.ndarray:
    """Free-DOF vectors (n_free, ...) -> nodal array (n_nodes, 7, ...), zeros where constrained."""
    q = np.asarray(q)
    out = np.zeros(mesh.dof_map.shape + q.shape[1:], dtype=q.dtype)
    mask = mesh.dof_map >= 0
    out[mask] = q[mesh.dof_map[mask]]
    return out


def mesh_from_artefact(art) -> BeamMesh:
    """Rebuild a :class:`BeamMesh` from a mesh artefact (see workflow/scripts/mesh_beam.py)."""
    # NaN in the artefact stands for a field switched off (None); the required fields are never NaN
    sec: dict[str, Any] = {k: (None if (isinstance(v, float) and np.isnan(v)) else v)
           for k, v in ((k, float(np.asarray(v))) for k, v in art["section"].items())}
    section = BeamSection(**sec)
    mesh = BeamMesh(x=np.asarray(art["nodes/x"]), elements=np.asarray(art["elements"]),
                    dof_map=np.asarray(art["dof_map"]), section=section,
                    length=float(art.attrs["length_m"]), root_warping=str(art.attrs["root_warping"]))
    return mesh


def section_to_dict(section: BeamSection) -> dict[str, float]:
    """Section as floats, NaN for fields switched off (HDF5 has no None)."""
    return {k: (np.nan if v is None else float(v)) for k, v in asdict(section).items()}
