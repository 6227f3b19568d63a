"""Spinning solar wing: yoke of three beams + three plate panels (book 2.3.3, 3.2.2).

Geometry (the book's Fig 3.8 is not in the text; this layout is a choice, calibrated to
Table 3.8 and the mass and hinge inertia of 3.3.1).  Wing frame o_s x_s y_s z_s: origin at
the hinge, x_s the span and the spin axis, the wing a lamina in the x_s-y_s plane with
normal z_s (the hinge inertia diag(53.6, 1607.9, 1661.6) kg m^2 has I_zz = I_xx + I_yy, the
signature of a planar body in x-y).

- Yoke: two arms from the root points (0, +-c_root, 0), where the wing is clamped, to
  (L_yoke, +-c_tip, 0) with c_tip = yoke_tip_fraction * W/2, and a cross bar along the
  panels' root edge x = L_yoke between the arm tips.  Arms and cross bar are circular
  aluminium tubes (outer radius r, wall t_w).  Local frames of the members by Eq 2.89
  (rotation about z_s by the member angle).
- Panels: three rectangular panels W x L_p, thickness t, in a row along x_s from x = L_yoke,
  centred on y = 0.  The yoke is rigidly connected to the first panel (the cross bar and the
  arm tips share its root-edge nodes).  Between panels a joint strip of width ``joint_gap``
  (panel material, thickness ``joint_thickness``, areal mass ``joint_nonstructural_mass``
  for the hinges) connects them continuously (shared nodes): the equivalent of the
  panel-to-panel hinge line, rigid in the book's sense (no mechanism) but with its own
  stiffness and mass.  A uniform panel cannot give Table 3.8's ratio f5/f4 = 2.51 (a
  uniform free-free beam has 2.76, a spring-supported one more); the joints' compliance
  and mass can.  A non-structural areal mass (cells, harness) on the panels adds mass,
  not stiffness.

Equations (Eq 2.102-2.108) for a constant spin rate Omega about x_s:

    M q'' + Omega G1 q' + (K0 - Omega^2 K_Omega) q = Omega^2 f_c,

with G1 = (G7 - G7^T)/Omega (skew), K_Omega = G8/Omega^2 (the spin softening) and
f_c = G9/Omega^2 (the centrifugal load).  As in the book, no geometric (membrane-stress)
stiffening by the centrifugal load is included.  The matrices are a
:class:`flexsc.fe.beam.BeamMatrices`, so :func:`flexsc.modal.complex_modes.complex_modes` and
:func:`flexsc.modal.spin_sweep.spin_sweep` apply unchanged.

Parameters are typed (:class:`WingParams`: :class:`WingGeometry`, :class:`WingMeshSpec` and
the two :class:`Material`); the ``solar_wing`` config section maps onto them in
:func:`flexsc.stages.solar_wing.wing_params_from_config`.

Numerics (the calibration study evaluates some 240 geometries, so each evaluation counts):

- assembly: the elements of equal size (plates) or equal length and direction (yoke
  members) share their matrices, computed once per block (and kept across geometries that
  leave them unchanged); the sparsity pattern and the scatter of element entries into it are
  kept per mesh connectivity, so an assembly is one sparse product for K, M, G1 and K_Omega;
- cantilever modes: shift-invert Lanczos on the symmetric standard form U^-T M U^-1 of the
  pencil, with K0 - sigma M = U^T U a banded Cholesky factor in reverse Cuthill-McKee order
  (:class:`_BandedShiftInvert`), converged to machine precision; the sign of each shape is
  fixed by its largest entry, the first of a mirror-tied pair (:func:`_shape_signs`);
- spin sweep: :data:`PENCIL_LU_OPTIONS` for the pencil's SuperLU factorisations.

The two lowest frequencies are determined by the double-precision matrices to ~1e-9 only
(a cantilever of stiff membrane and soft bending): the same solver on matrices that differ in
the last bit (another summation order) moves them by that much; the others agree to ~1e-12.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from functools import lru_cache

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.linalg.blas import dtbsv as _tbsv
from scipy.sparse.csgraph import reverse_cuthill_mckee

from ..fe.beam import BeamMatrices
from ..core.errors import NumericalFailure
from ..fe.plate import (P_SPIN, beam_element, beam_frame, plate_element, rigid_body_vectors,
                        spin_integrals, transform)

__all__ = ["Material", "WingGeometry", "WingMeshSpec", "WingParams", "WingMesh", "build_mesh", "assemble",
           "assemble_all", "restrict", "mass_properties", "cantilever_modes", "classify_modes", "describe",
           "geometric_mass_properties", "mode_families", "NDOF", "DOF_NAMES", "PENCIL_LU_OPTIONS"]

NDOF = 6
DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")
# SuperLU options of the spin sweep's pencil factorisations (flexsc.modal.spin_sweep): the grid
# numbering of build_mesh is already banded, so the natural order fills less than COLAMD, and
# threshold pivoting keeps the diagonal pivots of this nearly symmetric-definite pencil (3x
# faster factorisation, 2x faster solves and a smaller backward error than the defaults).
PENCIL_LU_OPTIONS = {"permc_spec": "NATURAL", "diag_pivot_thresh": 0.1}


def _coerce(obj, kind) -> None:
    """Store every field of the frozen dataclass ``obj`` as ``kind(value)`` (a Python float or
    int, whatever numeric type was given), so that the numerics see the same numbers from a
    config, an artefact or a caller."""
    for f in fields(obj):
        object.__setattr__(obj, f.name, kind(getattr(obj, f.name)))


@dataclass(frozen=True)
class Material:
    """Isotropic linear-elastic material of the yoke tubes or the panels.

    Parameters
    ----------
    E : float
        Young's modulus [Pa].
    nu : float
        Poisson's ratio [1].
    rho : float
        Density [kg/m^3].
    """

    E: float = field(metadata={"units": "Pa"})
    nu: float = field(metadata={"units": "1"})
    rho: float = field(metadata={"units": "kg/m^3"})

    def __post_init__(self):
        _coerce(self, float)

    @property
    def G(self) -> float:
        """Shear modulus E / (2 (1 + nu)) [Pa]."""
        return self.E / (2 * (1 + self.nu))


@dataclass(frozen=True)
class WingGeometry:
    """Dimensions of the yoke and the three panels (module docstring; calibrated to Table 3.8).

    Parameters
    ----------
    panel_length : float
        Span of each panel along x_s [m].
    panel_width : float
        Width W of the panels along y_s [m].
    panel_thickness : float
        Panel thickness t [m].
    nonstructural_mass : float
        Areal mass of cells and harness on the panels [kg/m^2] (mass, no stiffness).
    yoke_length : float
        Distance L_yoke from the hinge to the panels' root edge [m].
    yoke_root_half_spacing : float
        Half distance c_root of the two clamped root points [m], > 0.
    yoke_tip_fraction : float
        Arm tips at c_tip = yoke_tip_fraction * W/2 [1], in (0, 1].
    yoke_tube_radius, yoke_tube_wall : float
        Outer radius and wall of the yoke's circular tubes [m].
    joint_gap : float
        Width of the joint strip between panels along x_s [m].
    joint_thickness : float
        Thickness of the joint strips (panel material) [m].
    joint_nonstructural_mass : float
        Areal mass of the hinges on the joint strips [kg/m^2].
    """

    panel_length: float = field(metadata={"units": "m"})
    panel_width: float = field(metadata={"units": "m"})
    panel_thickness: float = field(metadata={"units": "m"})
    nonstructural_mass: float = field(metadata={"units": "kg/m^2"})
    yoke_length: float = field(metadata={"units": "m"})
    yoke_root_half_spacing: float = field(metadata={"units": "m"})
    yoke_tip_fraction: float = field(metadata={"units": "1"})
    yoke_tube_radius: float = field(metadata={"units": "m"})
    yoke_tube_wall: float = field(metadata={"units": "m"})
    joint_gap: float = field(metadata={"units": "m"})
    joint_thickness: float = field(metadata={"units": "m"})
    joint_nonstructural_mass: float = field(metadata={"units": "kg/m^2"})

    def __post_init__(self):
        _coerce(self, float)


@dataclass(frozen=True)
class WingMeshSpec:
    """Mesh density of :func:`build_mesh`.

    Parameters
    ----------
    n_span : int
        Plate elements along x_s per panel.
    n_width_inner : int
        Plate elements across the strip between the arm tips (even: the mesh is
        mirror-symmetric).
    n_width_outer : int
        Plate elements across each strip outside the arm tips (0 when the arms end at the
        panel edges).
    n_arm : int
        Beam elements per yoke arm.
    """

    n_span: int = field(metadata={"units": "1"})
    n_width_inner: int = field(metadata={"units": "1"})
    n_width_outer: int = field(metadata={"units": "1"})
    n_arm: int = field(metadata={"units": "1"})

    def __post_init__(self):
        _coerce(self, int)


@dataclass(frozen=True)
class WingParams:
    """Everything :func:`build_mesh` needs: geometry, mesh density, materials.

    Parameters
    ----------
    geometry : WingGeometry
        Dimensions of the yoke and the panels.
    mesh : WingMeshSpec
        Mesh density.
    yoke, panel : Material
        Materials of the yoke tubes and of the panels (and joint strips).
    drilling_factor : float, optional
        Drilling-DOF penalty of the plate elements per G t (:func:`flexsc.fe.plate.plate_element`).
    """

    geometry: WingGeometry
    mesh: WingMeshSpec
    yoke: Material
    panel: Material
    drilling_factor: float = 1e-3

    def __post_init__(self):
        object.__setattr__(self, "drilling_factor", float(self.drilling_factor))


@dataclass
class WingMesh:
    """Nodes (wing frame), plate and beam connectivity, DOF map and the model's data."""

    xyz: np.ndarray                  # (n_nodes, 3) m
    plates: np.ndarray               # (n_plates, 4) node ids i, j, k, l
    plate_panel: np.ndarray          # (n_plates,) panel 0..2
    beams: np.ndarray                # (n_beams, 2)
    beam_member: np.ndarray          # (n_beams,) 0, 1: arms, 2: cross bar
    dof_map: np.ndarray              # (n_nodes, 6) free index or -1
    root_nodes: np.ndarray
    geometry: WingGeometry
    yoke: Material
    panel: Material
    drill: float = 1e-3
    n_free: int = field(init=False)

    def __post_init__(self):
        self.n_free = int((self.dof_map >= 0).sum())

    @property
    def n_nodes(self) -> int:
        return self.xyz.shape[0]

    def mirror(self) -> np.ndarray:
        """Index of each node's mirror image in the x_s-z_s plane (y -> -y)."""
        key = np.round(self.xyz * 1e6).astype(np.int64)
        n = key.shape[0]
        _, inv = np.unique(np.vstack([key, key * np.array([1, -1, 1])]), axis=0, return_inverse=True)
        inv = inv.ravel()
        node = np.full(inv.max() + 1, -1)
        node[inv[:n]] = np.arange(n)
        out = node[inv[n:]]
        if np.any(out < 0):
            raise ValueError("the wing mesh is not mirror-symmetric about y = 0")
        return out


def _tube(r: float, tw: float):
    """Thin-walled circular tube: A, I (each axis), J (= 2 I) [m^2, m^4]."""
    ri = r - tw
    A = np.pi * (r**2 - ri**2)
    Ib = np.pi / 4 * (r**4 - ri**4)
    return A, Ib, 2 * Ib


def build_mesh(params: WingParams) -> WingMesh:
    """Structured mesh of the wing (see the module docstring for the layout).

    Parameters
    ----------
    params : WingParams
        Geometry, mesh density (:class:`WingMeshSpec`), materials and drilling factor.

    Returns
    -------
    WingMesh
        Nodes in the wing frame, plate and beam connectivity, the DOF map with the two yoke
        root nodes clamped.

    Raises
    ------
    ValueError
        For a layout the mesh cannot represent: arm tips beyond the panel edge
        (``yoke_tip_fraction > 1``), an odd ``n_width_inner``, no outer strip for inset arms,
        or coincident root points.
    """
    g, spec = params.geometry, params.mesh
    Ly, W, Lp = g.yoke_length, g.panel_width, g.panel_length
    ct, cr = g.yoke_tip_fraction * W / 2, g.yoke_root_half_spacing
    if g.yoke_tip_fraction > 1.0:
        raise ValueError("yoke_tip_fraction must not exceed 1")
    ns, ni, no, na = spec.n_span, spec.n_width_inner, spec.n_width_outer, spec.n_arm
    if ni % 2:
        raise ValueError("n_width_inner must be even (the mesh is mirror-symmetric)")
    edge = ct >= W / 2 - 1e-9
    ys = [np.linspace(-ct, ct, ni + 1)]
    if not edge and no > 0:
        ys = [np.linspace(-W / 2, -ct, no + 1)[:-1]] + ys + [np.linspace(ct, W / 2, no + 1)[1:]]
    elif not edge:
        raise ValueError("n_width_outer must be >= 1 when the arms end inside the panel width")
    y = np.concatenate(ys)
    gap = g.joint_gap
    seg = [Ly + np.linspace(0.0, Lp, ns + 1)]
    for k in (1, 2):
        seg.append(Ly + k * (Lp + gap) + np.linspace(0.0, Lp, ns + 1))
    x = np.concatenate(seg)
    X, Y = np.meshgrid(x, y, indexing="ij")
    nx, ny = x.size, y.size
    xyz_parts = [np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])]
    grid = np.arange(nx * ny).reshape(nx, ny)
    i0 = grid[:-1, :-1].ravel()
    plates = np.column_stack([i0, grid[1:, :-1].ravel(), grid[1:, 1:].ravel(), grid[:-1, 1:].ravel()])
    # panel 0, 1, 2 of each element row; -1 for the joint strips between panels
    row = np.arange(nx - 1)
    pid = np.where(row % (ns + 1) == ns, -1, row // (ns + 1))
    panel_id = np.repeat(pid, ny - 1)
    # cross bar: root-edge nodes between the arm tips
    jt0 = int(np.argmin(np.abs(y + ct)))
    jt1 = int(np.argmin(np.abs(y - ct)))
    bar = grid[0, jt0: jt1 + 1]
    beams = [np.column_stack([bar[:-1], bar[1:]])]
    member = [np.full(bar.size - 1, 2)]
    n = nx * ny
    root_list = []
    for m, (tip, yr) in enumerate(((grid[0, jt1], cr), (grid[0, jt0], -cr))):
        s = np.linspace(0.0, 1.0, na + 1)[:-1]
        p0 = np.array([0.0, yr, 0.0])
        pts = p0 + s[:, None] * (xyz_parts[0][tip] - p0)
        ids = np.arange(n, n + na)
        xyz_parts.append(pts)
        root_list.append(ids[0])
        chain = np.concatenate([ids, [tip]])
        beams.append(np.column_stack([chain[:-1], chain[1:]]))
        member.append(np.full(na, m))
        n += na
    xyz = np.vstack(xyz_parts)
    roots = np.array(root_list)
    if cr == 0.0:
        raise ValueError("yoke_root_half_spacing must be > 0")
    active = np.ones((xyz.shape[0], NDOF), dtype=bool)
    active[roots] = False
    dof_map = -np.ones(active.shape, dtype=np.int64)
    dof_map[active] = np.arange(active.sum())
    return WingMesh(xyz=xyz, plates=plates, plate_panel=panel_id, beams=np.vstack(beams),
                    beam_member=np.concatenate(member), dof_map=dof_map, root_nodes=roots, geometry=g,
                    yoke=params.yoke, panel=params.panel, drill=params.drilling_factor)


def _frozen(*arrays):
    for x in arrays:
        x.flags.writeable = False
    return arrays


@lru_cache(maxsize=64)
def _plate_blocks(a: float, b: float, t: float, E: float, nu: float, rho: float, nsm: float, drill: float):
    """One plate element of size 2a x 2b in the wing frame (its axes are the wing's): K, M, the
    spin terms G1, K_Omega (Eq 2.104) and the centrifugal load f_c = f0 + A r_centre, linear in
    the element's centre r_centre.  Kept for the calibration, whose Jacobian steps leave most
    element sizes and properties unchanged (read-only arrays)."""
    e = plate_element(a, b, t, E, nu, rho, nsm, drill)
    G1, KO, f0 = spin_integrals(e.N, e.weight, np.column_stack([e.xy, np.zeros(len(e.weight))]))
    A = np.einsum("q,qia,ij->aj", e.weight, e.N, P_SPIN)
    return _frozen(e.K, e.M, G1, KO, f0, A)


@lru_cache(maxsize=64)
def _beam_blocks(d: tuple, E: float, G: float, rho: float, A: float, I: float, J: float):
    """One yoke tube element from p0 to p0 + d in the wing frame (Eq 2.89-2.93): K, M, G1,
    K_Omega and f_c = f0 + A p0, linear in its first node p0 (r = p0 + x e_x), read-only."""
    dv = np.array(d)
    e = beam_element(float(np.linalg.norm(dv)), E, G, rho, A, I, I, J)
    T = beam_frame(np.zeros(3), dv)
    Lam = transform(T, 2)
    Nw = np.einsum("ij,qjb,bc->qic", T, e.N, Lam)
    G1, KO, f0 = spin_integrals(Nw, e.weight, np.outer(e.x, T[:, 0]))
    Af = np.einsum("q,qia,ij->aj", e.weight, Nw, P_SPIN)
    return _frozen(Lam.T @ e.K @ Lam, Lam.T @ e.M @ Lam, G1, KO, f0, Af)


def _element_data(mesh: WingMesh):
    """Blocks of elements that share their matrices: per block, the element's (K, M, G1,
    K_Omega) (m x m, wing frame), the (k, m) centrifugal loads f_c of its k elements and their
    (k, m) DOF indices."""
    g = mesh.geometry
    out: dict[str, list[np.ndarray]] = {k: [] for k in ("K", "M", "G1", "KO", "fc", "dofs")}

    def add(blocks, pos, nodes):
        for name, B in zip(("K", "M", "G1", "KO"), blocks[:4]):
            out[name].append(B)
        out["fc"].append(blocks[4][None, :] + pos @ blocks[5].T)
        out["dofs"].append((nodes[:, :, None] * NDOF + np.arange(NDOF)).reshape(nodes.shape[0], -1))

    # plates: elements of equal size share their matrices
    P = mesh.xyz[mesh.plates]                               # (ne, 4, 3)
    joint = (mesh.plate_panel < 0).astype(float)
    size = np.round(np.stack([P[:, 2, 0] - P[:, 0, 0], P[:, 2, 1] - P[:, 0, 1], joint], 1) * 1e9) / 1e9
    centre = P.mean(axis=1)
    uniq, inv = np.unique(size, axis=0, return_inverse=True)
    inv = inv.ravel()
    pm = mesh.panel
    for u, (dx, dy, jt) in enumerate(uniq):
        # joint strips: the panel material at the joint thickness, the hinges' mass as NSM
        blocks = _plate_blocks(float(dx / 2), float(dy / 2), float(g.joint_thickness if jt else g.panel_thickness),
                               pm.E, pm.nu, pm.rho,
                               float(g.joint_nonstructural_mass if jt else g.nonstructural_mass), float(mesh.drill))
        sel = np.flatnonzero(inv == u)
        add(blocks, centre[sel], mesh.plates[sel])
    # yoke beams: the members of equal length and direction (the elements of one arm, of the
    # cross bar) share their matrices; only the centrifugal load depends on the position, and
    # linearly: f_c = f_c(p0 = 0) + (sum m N^T P) p0 with r = p0 + x e_x (Eq 2.104, G9)
    A_, I_, J_ = _tube(g.yoke_tube_radius, g.yoke_tube_wall)
    ym = mesh.yoke
    p0 = mesh.xyz[mesh.beams[:, 0]]
    d = mesh.xyz[mesh.beams[:, 1]] - p0
    key = np.round(d / max(np.abs(d).max(), 1e-300) * 1e9)        # equal up to round-off
    _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
    inv = inv.ravel()
    for u, b0 in enumerate(first):
        sel = np.flatnonzero(inv == u)
        blocks = _beam_blocks(tuple(float(v) for v in d[b0]), ym.E, ym.G, ym.rho, float(A_), float(I_), float(J_))
        add(blocks, p0[sel], mesh.beams[sel])
    return out


_PATTERNS: dict = {}


def _remember(cache: dict, key, value, size: int = 8):
    if len(cache) >= size:
        cache.pop(next(iter(cache)))
    cache[key] = value
    return value


def _index_array(a):
    """Index arrays in the dtype scipy.sparse would pick, so that building a matrix on a kept
    pattern copies nothing."""
    return np.asarray(a, dtype=np.int32 if a.size == 0 or a.max() < np.iinfo(np.int32).max else np.int64)


def _csc_pattern(dofs, n: int):
    """CSC structure of the sum of element matrices on the DOF lists ``dofs`` (one (k, m) array
    per block of k elements that share one m x m matrix): (indptr, indices, S) with the scatter
    matrix S (nnz x sum m^2) such that the CSC data are S @ [B_0.ravel(), B_1.ravel(), ...].

    Every matrix of the wing (K, M, G1, K_Omega) shares it, and so does every geometry of a
    calibration on the same mesh: the sort is done once per connectivity and kept (a few
    connectivities at most); an assembly is one sparse product for all four matrices.
    Explicit zeros (e.g. the rotational entries of K_Omega) stay in the pattern, as in
    ``sum_duplicates``."""
    key = (n, tuple(d.shape for d in dofs), b"".join(np.ascontiguousarray(d, np.int64).tobytes() for d in dofs))
    hit = _PATTERNS.get(key)
    if hit is not None:
        return hit
    rows = np.concatenate([np.broadcast_to(d[:, :, None], d.shape + d.shape[1:]).ravel() for d in dofs])
    cols = np.concatenate([np.broadcast_to(d[:, None, :], d.shape[:1] + d.shape[1:] * 2).ravel() for d in dofs])
    uniq, slot = np.unique(cols.astype(np.int64) * n + rows, return_inverse=True)
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(uniq // n, minlength=n), out=indptr[1:])
    indptr, indices = _index_array(indptr), _index_array(uniq % n)
    offset = np.cumsum([0] + [d.shape[1] ** 2 for d in dofs])
    entry = np.concatenate([o + np.tile(np.arange(d.shape[1] ** 2), d.shape[0]) for o, d in zip(offset, dofs)])
    S = sp.csr_matrix((np.ones(slot.size), (slot.ravel(), entry)), shape=(uniq.size, offset[-1]))
    return _remember(_PATTERNS, key, (indptr, indices, S, {}))


_NAMES = ("K", "M", "G1", "KO")


def _assembled(mesh: WingMesh):
    """(CSC data of K, M, G1, K_Omega as the rows of a (4, nnz) array, their pattern
    (:func:`_csc_pattern`), f_c) of the unconstrained wing."""
    d = _element_data(mesh)
    nt = mesh.n_nodes * NDOF
    pattern = _csc_pattern(d["dofs"], nt)
    data = np.ascontiguousarray((pattern[2] @ np.column_stack([np.concatenate([B.ravel() for B in d[k]])
                                                               for k in _NAMES])).T)
    fc = np.bincount(np.concatenate([dd.ravel() for dd in d["dofs"]]),
                     weights=np.concatenate([f.ravel() for f in d["fc"]]), minlength=nt)
    return data, pattern, fc


def assemble(mesh: WingMesh, full: bool = False):
    """Global matrices.  Returns a :class:`BeamMatrices` on the free DOFs, or, with
    ``full=True``, a dict of the unconstrained (all-node) matrices."""
    mats, free = assemble_all(mesh)
    return mats if full else free


def assemble_all(mesh: WingMesh):
    """(dict of the unconstrained matrices as :func:`assemble` with ``full=True``, their
    free-DOF :class:`BeamMatrices`) from one assembly."""
    data, (indptr, indices, _, restrictions), fc = _assembled(mesh)
    nt = mesh.n_nodes * NDOF
    mats = {k: sp.csc_matrix((data[i], indices, indptr), shape=(nt, nt)) for i, k in enumerate(_NAMES)}
    mats["fc"] = fc
    idx = np.flatnonzero(mesh.dof_map.ravel() >= 0)
    pos, sub_indices, sub_indptr = _restriction(indptr, indices, idx, restrictions)
    sub_data = data[:, pos]
    sub = {k: sp.csc_matrix((sub_data[i], sub_indices, sub_indptr), shape=(idx.size, idx.size))
           for i, k in enumerate(_NAMES)}
    return mats, BeamMatrices(M=sub["M"], G1=sub["G1"], K0=sub["K"], K_Omega=sub["KO"], f_c=fc[idx])


_RESTRICTIONS: dict = {}


def _restriction(indptr, indices, idx, cache: dict):
    """(positions of the kept entries in the CSC data, indices, indptr) of A[idx][:, idx] for a
    CSC pattern (indptr, indices) with sorted indices and increasing idx (kept in ``cache``)."""
    key = idx.tobytes()
    hit = cache.get(key)
    if hit is not None:
        return hit
    n = indptr.size - 1
    new = np.full(n, -1, dtype=np.int64)
    new[idx] = np.arange(idx.size)
    col = np.repeat(np.arange(n), np.diff(indptr))
    pos = np.flatnonzero((new[indices] >= 0) & (new[col] >= 0))
    sub_indptr = np.zeros(idx.size + 1, dtype=np.int64)
    np.cumsum(np.bincount(new[col[pos]], minlength=idx.size), out=sub_indptr[1:])
    return _remember(cache, key, (pos, _index_array(new[indices[pos]]), _index_array(sub_indptr)), size=4)


def restrict(mesh: WingMesh, mats: dict) -> BeamMatrices:
    """The free-DOF :class:`BeamMatrices` of the unconstrained matrices of :func:`assemble`."""
    free = mesh.dof_map.ravel()
    idx = np.flatnonzero(free >= 0)

    def sub(A):
        A = sp.csc_matrix(A)
        if not A.has_sorted_indices:
            A = A.sorted_indices()                      # a copy: the caller's matrix is left alone
        key = (A.shape, A.indptr.tobytes(), A.indices.tobytes())
        cache = _RESTRICTIONS.get(key)
        if cache is None:
            cache = _remember(_RESTRICTIONS, key, {})
        pos, indices, indptr = _restriction(A.indptr, A.indices, idx, cache)
        return sp.csc_matrix((A.data[pos], indices, indptr), shape=(idx.size, idx.size))

    return BeamMatrices(M=sub(mats["M"]), G1=sub(mats["G1"]), K0=sub(mats["K"]), K_Omega=sub(mats["KO"]),
                        f_c=mats["fc"][idx])


def mass_properties(mesh: WingMesh, M_full=None) -> dict:
    """Mass, first moment and inertia about the hinge from the unconstrained FE mass matrix
    and the rigid-body vectors R: R^T M R = [[m I, -S~], [S~, J]]."""
    if M_full is None:
        M_full = assemble(mesh, full=True)["M"]
    R = rigid_body_vectors(mesh.xyz)
    Mr = R.T @ (M_full @ R)
    St = -Mr[:3, 3:]
    return {"mass_kg": float(Mr[0, 0]), "first_moment_kg_m": np.array([St[2, 1], St[0, 2], St[1, 0]]),
            "hinge_inertia_kg_m2": Mr[3:, 3:].copy(), "rigid_mass_matrix": Mr}


def geometric_mass_properties(mesh: WingMesh) -> dict:
    """Independent check of :func:`mass_properties` from the geometry: panels as uniform
    rectangles of areal density rho t + nsm (plus the rotary terms the element lumps), yoke
    members as uniform line masses rho A (plus the polar rotary inertia rho I_p)."""
    g = mesh.geometry
    Ly, W, Lp, t = g.yoke_length, g.panel_width, g.panel_length, g.panel_thickness
    gap, tj = g.joint_gap, g.joint_thickness
    J = np.zeros((3, 3))
    S = np.zeros(3)
    m = 0.0
    strips = [(Ly + k * (Lp + gap), Lp, t, mesh.panel.rho * t + g.nonstructural_mass) for k in range(3)]
    strips += [(Ly + k * (Lp + gap) + Lp, gap, tj, mesh.panel.rho * tj + g.joint_nonstructural_mass)
               for k in range(2)]
    for x0, length, th, mu in strips:
        x1 = x0 + length
        Ixx2 = mu * length * W**3 / 12          # int y^2 dm
        Iyy2 = mu * W * (x1**3 - x0**3) / 3     # int x^2 dm
        rot = mesh.panel.rho * th**3 / 12 * W * length
        J += np.diag([Ixx2 + rot, Iyy2 + rot, Ixx2 + Iyy2 + rot])
        S += np.array([mu * W * (x1**2 - x0**2) / 2, 0.0, 0.0])
        m += mu * W * length
    A, I_, _ = _tube(g.yoke_tube_radius, g.yoke_tube_wall)
    lam = mesh.yoke.rho * A
    ct, cr = g.yoke_tip_fraction * W / 2, g.yoke_root_half_spacing
    segs = [((0, cr, 0), (Ly, ct, 0)), ((0, -cr, 0), (Ly, -ct, 0)), ((Ly, -ct, 0), (Ly, ct, 0))]
    for end0, end1 in segs:
        p0, p1 = np.array(end0, float), np.array(end1, float)
        d = p1 - p0
        L = np.linalg.norm(d)
        ml = lam * L
        # int_0^1 (p0 + s d)(p0 + s d)^T ds
        PP = np.outer(p0, p0) + 0.5 * (np.outer(p0, d) + np.outer(d, p0)) + np.outer(d, d) / 3
        J += ml * (np.trace(PP) * np.eye(3) - PP)
        ex = d / L
        J += mesh.yoke.rho * 2 * I_ * L * np.outer(ex, ex)          # polar rotary inertia
        S += ml * (p0 + d / 2)
        m += ml
    return {"mass_kg": m, "first_moment_kg_m": S, "hinge_inertia_kg_m2": J}


_BANDS: dict = {}


def _same_pattern(A, B) -> bool:
    return A.shape == B.shape and np.array_equal(A.indptr, B.indptr) and np.array_equal(A.indices, B.indices)


def _pattern_key(A):
    return (A.format, A.shape, A.indptr.tobytes(), A.indices.tobytes())


def _nonzeros(A):
    """A copy of the CSC matrix A without its explicit zeros (A itself and the arrays it may
    share with other matrices are left alone, unlike ``eliminate_zeros``)."""
    keep = A.data != 0
    if keep.all():
        return A
    col = np.repeat(np.arange(A.shape[1]), np.diff(A.indptr))
    indptr = np.zeros(A.shape[1] + 1, dtype=A.indptr.dtype)
    np.cumsum(np.bincount(col[keep], minlength=A.shape[1]), out=indptr[1:])
    return sp.csc_matrix((A.data[keep], A.indices[keep], indptr), shape=A.shape)


def _band_layout(A):
    """For a CSC A with sorted indices (symmetric up to round-off): the reverse Cuthill-McKee
    order perm of its graph, the positions ``up`` in A.data of its upper triangle in that
    order, their index in the flattened (bw + 1, n) upper band storage and the bandwidth bw
    (kept per pattern).
    Raises ``ValueError`` when the band is too wide to pay against a sparse LU."""
    key = ("band",) + _pattern_key(A)
    hit = _BANDS.get(key)
    if hit is None:
        n = A.shape[0]
        G = sp.csr_matrix((np.ones(A.nnz), A.indices, A.indptr), shape=A.shape)
        perm = reverse_cuthill_mckee(G + G.T, symmetric_mode=True)   # the graph, symmetric in any case
        rank = np.empty(n, dtype=np.int64)
        rank[perm] = np.arange(n)
        r = rank[A.indices]
        c = rank[np.repeat(np.arange(n), np.diff(A.indptr))]
        up = np.flatnonzero(r <= c)
        bw = int((c[up] - r[up]).max(initial=0))
        hit = _remember(_BANDS, key, (perm, up, (bw + r[up] - c[up]) * n + c[up], bw))
    if (hit[3] + 1) * A.shape[0] > 4 * A.nnz + 64 * A.shape[0]:     # a wide band: SuperLU is cheaper
        raise ValueError(f"band {hit[3]} too wide for {A.shape[0]} DOF")
    return hit


def _permutation(M, perm):
    """(q, indices, indptr) with M[perm][:, perm] = csr((M.data[q], indices, indptr)) for a CSC
    M (kept per pattern and order)."""
    key = ("perm", perm.tobytes()) + _pattern_key(M)
    hit = _BANDS.get(key)
    if hit is None:
        pos = sp.csc_matrix((np.arange(1.0, M.nnz + 1.0), M.indices, M.indptr), shape=M.shape)
        P = sp.csr_matrix(pos)[perm][:, perm]
        P.sort_indices()
        hit = _remember(_BANDS, key, (P.data.astype(np.int64) - 1, P.indices, P.indptr))
    return hit


class _BandedShiftInvert:
    """Shift-invert operator of K phi = lam M phi for sparse symmetric K - sigma M > 0, in the
    symmetric standard form of the pencil: with K - sigma M = U^T U (banded Cholesky, LAPACK
    pbtrf, in the reverse Cuthill-McKee order of the graph),

        U^-T M U^-1 psi = nu psi,   lam = sigma + 1 / nu,   phi = U^-1 psi.

    Against ARPACK's generalized mode (an M inner product, so two to three M products per
    step besides the solve) each Lanczos step is one M product and two band triangular solves
    (BLAS tbsv).  The wing's structured mesh has a narrow band in that order (44 of 966 DOF on
    the 6 x 6 study mesh, 80 of 3222 on the default one), where the dense band kernels factor
    and solve several times faster than a sparse LU.  Raises ``ValueError`` when
    K - sigma M is not positive definite or its band too wide to pay (the caller then falls
    back to SuperLU)."""

    def __init__(self, K, M, sigma: float):
        K, M = (X if X.has_sorted_indices else X.sorted_indices() for X in (sp.csc_matrix(K), sp.csc_matrix(M)))
        if _same_pattern(K, M):                         # as assembled: one pattern, no sparse add
            A = sp.csc_matrix((K.data - sigma * M.data, K.indices, K.indptr), shape=K.shape)
        else:
            A = sp.csc_matrix(K - sigma * M).sorted_indices()
        # the element pattern holds exact zeros (membrane and bending do not couple in the flat
        # wing): the graph of the nonzeros has half the band
        A, M = _nonzeros(A), _nonzeros(M)
        perm, up, band, bw = _band_layout(A)
        n = A.shape[0]
        ab = np.zeros((bw + 1) * n)
        ab[band] = A.data[up]                          # upper band storage: ab[bw + i - j, j] = A[i, j]
        try:
            self.U = la.cholesky_banded(ab.reshape(bw + 1, n), lower=False, overwrite_ab=True,
                                        check_finite=False)
        except la.LinAlgError as err:
            raise ValueError(f"K - sigma M is not positive definite ({err})") from err
        self.bw, self.perm, self.sigma = bw, perm, float(sigma)
        q, indices, indptr = _permutation(M, perm)
        self.Mp = sp.csr_matrix((M.data[q], indices, indptr), shape=M.shape)    # M[perm][:, perm]

    def operator(self) -> spla.LinearOperator:
        U, bw, Mp = self.U, self.bw, self.Mp

        def matvec(psi):
            y = _tbsv(bw, U, np.ravel(psi))                       # U y = psi
            return _tbsv(bw, U, Mp @ y, trans=1)                  # U^T z = M y
        return spla.LinearOperator(Mp.shape, matvec=matvec, dtype=np.float64)

    def modes(self, nu, Psi):
        """(lam, Phi) in the original DOF order from the standard-form eigenpairs."""
        Phi = np.empty_like(Psi)
        for j in range(Psi.shape[1]):
            Phi[self.perm, j] = _tbsv(self.bw, self.U, Psi[:, j])
        return self.sigma + 1.0 / nu, Phi


def cantilever_modes(mats: BeamMatrices, n_modes: int):
    """Lowest n_modes modes at rest: frequencies [Hz] and mass-normalised shapes.

    K0 phi = omega^2 M phi (Eq 2.108 at Omega = 0) by shift-invert Lanczos (ARPACK, converged to
    machine precision) about sigma = -1e-2 s^-2, in the banded symmetric form of
    :class:`_BandedShiftInvert` (ARPACK's generalized mode with SuperLU when K0 is not
    positive definite or not banded)."""
    n = min(n_modes, mats.M.shape[0] - 2)
    sigma = -1e-2
    v0 = np.ones(mats.M.shape[0])
    try:
        try:
            si = _BandedShiftInvert(mats.K0, mats.M, sigma)
        except ValueError:
            lam, Phi = spla.eigsh(mats.K0, k=n, M=mats.M, sigma=sigma, which="LM", v0=v0)
        else:
            lam, Phi = si.modes(*spla.eigsh(si.operator(), k=n, which="LA", v0=v0))
    except (spla.ArpackNoConvergence, spla.ArpackError) as err:
        raise NumericalFailure(f"cantilever modes of the solar wing: shift-invert Lanczos did not converge to "
                               f"machine precision ({err})", {"n_modes": n_modes, "sigma": sigma}) from err
    order = np.argsort(lam)
    lam, Phi = lam[order], Phi[:, order]
    Phi = Phi / np.sqrt(np.einsum("ij,ij->j", Phi, mats.M @ Phi))
    return np.sqrt(np.maximum(lam, 0.0)) / (2 * np.pi), Phi * _shape_signs(Phi)


def _shape_signs(Phi, rtol: float = 1e-6):
    """+-1 per column: its largest entry positive.  On the mirror-symmetric wing the largest
    entry comes in pairs equal up to round-off (mirror nodes), opposite in sign for the
    antisymmetric modes; the first of the entries within ``rtol`` of the largest decides, so
    that the sign does not depend on the solver's round-off."""
    a = np.abs(Phi)
    k = np.argmax(a >= (1.0 - rtol) * a.max(axis=0), axis=0)
    return np.sign(Phi[k, np.arange(Phi.shape[1])])


FAMILIES = ("out-of-plane bending", "torsion", "in-plane bending", "in-plane extension")


def classify_modes(mesh: WingMesh, M_free, Phi, purity: float = 0.8):
    """Type of each mode by its kinetic energy in the four classes of a planar symmetric
    wing: out-of-plane (uz, rx, ry) or in-plane (ux, uy, rz) DOFs, times symmetric or
    antisymmetric about the x_s-z_s plane (mirror y -> -y).  Out-of-plane symmetric:
    bending; out-of-plane antisymmetric: torsion; in-plane antisymmetric: in-plane bending;
    in-plane symmetric: extension.  Returns (family index per mode, energy fractions
    (n, 4)); a mode whose largest fraction is below ``purity`` gets family -1 (mixed)."""
    Phi = np.asarray(Phi)
    mir = mesh.mirror()
    sign = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])      # reflection y -> -y of (u, theta)
    free = mesh.dof_map.ravel()
    full = np.zeros((mesh.n_nodes * NDOF, Phi.shape[1]))
    full[free >= 0] = Phi[free[free >= 0]]
    F = full.reshape(mesh.n_nodes, NDOF, -1)
    S = (F[mir] * sign[None, :, None])
    oop = np.zeros(NDOF, bool)
    oop[[2, 3, 4]] = True
    parts = []
    for part, sym in ((oop, 1), (oop, -1), (~oop, -1), (~oop, 1)):
        G = 0.5 * (F + sym * S)
        G[:, ~part] = 0.0
        parts.append(G.reshape(mesh.n_nodes * NDOF, -1)[free >= 0])
    g = np.hstack(parts)                                        # one sparse product for the four
    fr = np.einsum("ij,ij->j", g, M_free @ g).reshape(4, -1).T
    fr /= fr.sum(axis=1, keepdims=True)
    fam = np.argmax(fr, axis=1)
    fam[fr.max(axis=1) < purity] = -1
    return fam, fr


def _ordinal(k: int) -> str:
    return {1: "1st", 2: "2nd", 3: "3rd"}.get(k, f"{k}th")


def describe(families) -> list[str]:
    """'1st out-of-plane bending', '1st torsion', ... in frequency order."""
    count: dict[int, int] = {}
    out = []
    for f in families:
        if f < 0:
            out.append("mixed")
            continue
        count[f] = count.get(f, 0) + 1
        out.append(f"{_ordinal(count[f])} {FAMILIES[f]}")
    return out


def mode_families(descriptions) -> list[tuple[int, int]]:
    """(family index, ordinal) of descriptions such as '2nd torsion' or '1st in plane bending'."""
    out = []
    for d in descriptions:
        words = d.lower().replace("in plane", "in-plane").split(" ", 1)
        out.append((FAMILIES.index(words[1].strip()), int("".join(c for c in words[0] if c.isdigit()))))
    return out

