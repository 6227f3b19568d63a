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
:class:`flexsc.beam_fe.BeamMatrices`, so :func:`flexsc.complex_modes.complex_modes` and
:func:`flexsc.spin_sweep.spin_sweep` apply unchanged.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..fe.beam import BeamMatrices
from ..fe.plate import (beam_element, beam_frame, plate_element, rigid_body_vectors, spin_integrals,
                    transform)

__all__ = ["GEOMETRY_KEYS", "GEOMETRY_UNITS", "Material", "WingMesh", "build_mesh", "assemble", "restrict",
           "mass_properties", "cantilever_modes", "classify_modes", "describe",
           "geometric_mass_properties", "wing_from_config", "mode_families", "NDOF", "DOF_NAMES"]

NDOF = 6
DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")
GEOMETRY_KEYS = ("panel_length", "panel_width", "panel_thickness", "nonstructural_mass",
                 "yoke_length", "yoke_root_half_spacing", "yoke_tip_fraction",
                 "yoke_tube_radius", "yoke_tube_wall", "joint_gap", "joint_thickness",
                 "joint_nonstructural_mass")
GEOMETRY_UNITS = {"panel_length": "m", "panel_width": "m", "panel_thickness": "m",
                  "nonstructural_mass": "kg/m^2", "yoke_length": "m", "yoke_root_half_spacing": "m",
                  "yoke_tip_fraction": "1", "yoke_tube_radius": "m", "yoke_tube_wall": "m",
                  "joint_gap": "m", "joint_thickness": "m",
                  "joint_nonstructural_mass": "kg/m^2"}


@dataclass(frozen=True)
class Material:
    E: float        # Pa
    nu: float       # 1
    rho: float      # kg/m^3

    @property
    def G(self) -> float:
        return self.E / (2 * (1 + self.nu))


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
    geometry: dict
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
        lookup = {tuple(k): i for i, k in enumerate(key)}
        out = np.array([lookup.get((k[0], -k[1], k[2]), -1) for k in key])
        if np.any(out < 0):
            raise ValueError("the wing mesh is not mirror-symmetric about y = 0")
        return out


def _tube(r: float, tw: float):
    """Thin-walled circular tube: A, I (each axis), J (= 2 I) [m^2, m^4]."""
    ri = r - tw
    A = np.pi * (r**2 - ri**2)
    Ib = np.pi / 4 * (r**4 - ri**4)
    return A, Ib, 2 * Ib


def build_mesh(geometry: dict, mesh_cfg: dict, yoke: Material, panel: Material,
               drill: float = 1e-3) -> WingMesh:
    """Structured mesh of the wing (see the module docstring for the layout).

    mesh_cfg: n_span (plate elements along x_s per panel), n_width_inner (across the strip
    between the arm tips), n_width_outer (each strip outside them; 0 when the arms end at
    the panel edges) and n_arm (beam elements per arm)."""
    g = {k: float(geometry[k]) for k in GEOMETRY_KEYS}
    Ly, W, Lp = g["yoke_length"], g["panel_width"], g["panel_length"]
    ct, cr = g["yoke_tip_fraction"] * W / 2, g["yoke_root_half_spacing"]
    if g["yoke_tip_fraction"] > 1.0:
        raise ValueError("yoke_tip_fraction must not exceed 1")
    ns, ni, no, na = (int(mesh_cfg[k]) for k in ("n_span", "n_width_inner", "n_width_outer", "n_arm"))
    if ni % 2:
        raise ValueError("n_width_inner must be even (the mesh is mirror-symmetric)")
    edge = ct >= W / 2 - 1e-9
    ys = [np.linspace(-ct, ct, ni + 1)]
    if not edge and no > 0:
        ys = [np.linspace(-W / 2, -ct, no + 1)[:-1]] + ys + [np.linspace(ct, W / 2, no + 1)[1:]]
    elif not edge:
        raise ValueError("n_width_outer must be >= 1 when the arms end inside the panel width")
    y = np.concatenate(ys)
    gap = g["joint_gap"]
    seg = [Ly + np.linspace(0.0, Lp, ns + 1)]
    for k in (1, 2):
        seg.append(Ly + k * (Lp + gap) + np.linspace(0.0, Lp, ns + 1))
    x = np.concatenate(seg)
    X, Y = np.meshgrid(x, y, indexing="ij")
    nx, ny = x.size, y.size
    xyz = [np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])]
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
    roots = []
    for m, (tip, yr) in enumerate(((grid[0, jt1], cr), (grid[0, jt0], -cr))):
        s = np.linspace(0.0, 1.0, na + 1)[:-1]
        p0 = np.array([0.0, yr, 0.0])
        pts = p0 + s[:, None] * (xyz[0][tip] - p0)
        ids = np.arange(n, n + na)
        xyz.append(pts)
        roots.append(ids[0])
        chain = np.concatenate([ids, [tip]])
        beams.append(np.column_stack([chain[:-1], chain[1:]]))
        member.append(np.full(na, m))
        n += na
    xyz = np.vstack(xyz)
    roots = np.array(roots)
    if cr == 0.0:
        raise ValueError("yoke_root_half_spacing must be > 0")
    active = np.ones((xyz.shape[0], NDOF), dtype=bool)
    active[roots] = False
    dof_map = -np.ones(active.shape, dtype=np.int64)
    dof_map[active] = np.arange(active.sum())
    return WingMesh(xyz=xyz, plates=plates, plate_panel=panel_id, beams=np.vstack(beams),
                    beam_member=np.concatenate(member), dof_map=dof_map, root_nodes=roots, geometry=g,
                    yoke=yoke, panel=panel, drill=drill)


def _element_data(mesh: WingMesh):
    """Per-element (K, M, G1, K_Omega, f_c) in the wing frame and the element DOF indices."""
    g = mesh.geometry
    out = {k: [] for k in ("K", "M", "G1", "KO", "fc", "dofs")}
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
        e = plate_element(dx / 2, dy / 2, g["joint_thickness"] if jt else g["panel_thickness"], pm.E,
                          pm.nu, pm.rho, g["joint_nonstructural_mass"] if jt else g["nonstructural_mass"],
                          mesh.drill)
        G1, KO, f0 = spin_integrals(e.N, e.weight, np.column_stack([e.xy, np.zeros(len(e.weight))]))
        A = np.einsum("q,qia,ij->aj", e.weight, e.N, np.diag([0.0, 1.0, 1.0]))   # f_c per centre shift
        sel = np.flatnonzero(inv == u)
        k = sel.size
        out["K"].append(np.broadcast_to(e.K, (k, 24, 24)))
        out["M"].append(np.broadcast_to(e.M, (k, 24, 24)))
        out["G1"].append(np.broadcast_to(G1, (k, 24, 24)))
        out["KO"].append(np.broadcast_to(KO, (k, 24, 24)))
        out["fc"].append(f0[None, :] + centre[sel] @ A.T)
        out["dofs"].append((mesh.plates[sel][:, :, None] * NDOF + np.arange(NDOF)).reshape(k, -1))
    # yoke beams
    A_, I_, J_ = _tube(g["yoke_tube_radius"], g["yoke_tube_wall"])
    ym = mesh.yoke
    for b, (n0, n1) in enumerate(mesh.beams):
        p0, p1 = mesh.xyz[n0], mesh.xyz[n1]
        L = float(np.linalg.norm(p1 - p0))
        e = beam_element(L, ym.E, ym.G, ym.rho, A_, I_, I_, J_)
        T = beam_frame(p0, p1)
        Lam = transform(T, 2)
        Nw = np.einsum("ij,qjb,bc->qic", T, e.N, Lam)
        r = p0 + np.outer(e.x, T[:, 0])
        G1, KO, fc = spin_integrals(Nw, e.weight, r)
        out["K"].append((Lam.T @ e.K @ Lam)[None])
        out["M"].append((Lam.T @ e.M @ Lam)[None])
        out["G1"].append(G1[None])
        out["KO"].append(KO[None])
        out["fc"].append(fc[None])
        out["dofs"].append(np.concatenate([n0 * NDOF + np.arange(NDOF), n1 * NDOF + np.arange(NDOF)])[None])
    return out


def _coo(blocks, dofs, n):
    rows, cols, vals = [], [], []
    for B, d in zip(blocks, dofs):
        rows.append(np.broadcast_to(d[:, :, None], B.shape).ravel())
        cols.append(np.broadcast_to(d[:, None, :], B.shape).ravel())
        vals.append(np.ascontiguousarray(B).ravel())
    A = sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    A.sum_duplicates()
    return A


def assemble(mesh: WingMesh, full: bool = False):
    """Global matrices.  Returns a :class:`BeamMatrices` on the free DOFs, or, with
    ``full=True``, a dict of the unconstrained (all-node) matrices."""
    d = _element_data(mesh)
    nt = mesh.n_nodes * NDOF
    mats = {k: _coo(d[k], d["dofs"], nt) for k in ("K", "M", "G1", "KO")}
    fc = np.zeros(nt)
    for f, dd in zip(d["fc"], d["dofs"]):
        np.add.at(fc, dd.ravel(), f.ravel())
    mats["fc"] = fc
    if full:
        return mats
    return restrict(mesh, mats)


def restrict(mesh: WingMesh, mats: dict) -> BeamMatrices:
    """The free-DOF :class:`BeamMatrices` of the unconstrained matrices of :func:`assemble`."""
    free = mesh.dof_map.ravel()
    idx = np.flatnonzero(free >= 0)
    sub = lambda A: sp.csc_matrix(A[idx][:, idx])  # noqa: E731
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
    Ly, W, Lp, t = g["yoke_length"], g["panel_width"], g["panel_length"], g["panel_thickness"]
    gap, tj = g["joint_gap"], g["joint_thickness"]
    J = np.zeros((3, 3))
    S = np.zeros(3)
    m = 0.0
    strips = [(Ly + k * (Lp + gap), Lp, t, mesh.panel.rho * t + g["nonstructural_mass"]) for k in range(3)]
    strips += [(Ly + k * (Lp + gap) + Lp, gap, tj, mesh.panel.rho * tj + g["joint_nonstructural_mass"])
               for k in range(2)]
    for x0, length, th, mu in strips:
        x1 = x0 + length
        Ixx2 = mu * length * W**3 / 12          # int y^2 dm
        Iyy2 = mu * W * (x1**3 - x0**3) / 3     # int x^2 dm
        rot = mesh.panel.rho * th**3 / 12 * W * length
        J += np.diag([Ixx2 + rot, Iyy2 + rot, Ixx2 + Iyy2 + rot])
        S += np.array([mu * W * (x1**2 - x0**2) / 2, 0.0, 0.0])
        m += mu * W * length
    A, I_, _ = _tube(g["yoke_tube_radius"], g["yoke_tube_wall"])
    lam = mesh.yoke.rho * A
    ct, cr = g["yoke_tip_fraction"] * W / 2, g["yoke_root_half_spacing"]
    segs = [((0, cr, 0), (Ly, ct, 0)), ((0, -cr, 0), (Ly, -ct, 0)), ((Ly, -ct, 0), (Ly, ct, 0))]
    for p0, p1 in segs:
        p0, p1 = np.array(p0, float), np.array(p1, float)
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


def cantilever_modes(mats: BeamMatrices, n_modes: int):
    """Lowest n_modes modes at rest: frequencies [Hz] and mass-normalised shapes."""
    n = min(n_modes, mats.M.shape[0] - 2)
    lam, Phi = spla.eigsh(mats.K0, k=n, M=mats.M, sigma=-1e-2, which="LM",
                          v0=np.ones(mats.M.shape[0]))
    order = np.argsort(lam)
    lam, Phi = lam[order], Phi[:, order]
    Phi = Phi / np.sqrt(np.einsum("ij,ij->j", Phi, mats.M @ Phi))
    k = np.argmax(np.abs(Phi), axis=0)
    Phi = Phi * np.sign(Phi[k, np.arange(n)])
    return np.sqrt(np.maximum(lam, 0.0)) / (2 * np.pi), Phi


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
    fr = np.zeros((Phi.shape[1], 4))
    for c, (part, sym) in enumerate(((oop, 1), (oop, -1), (~oop, -1), (~oop, 1))):
        G = 0.5 * (F + sym * S)
        G[:, ~part] = 0.0
        g = G.reshape(mesh.n_nodes * NDOF, -1)[free >= 0]
        fr[:, c] = np.einsum("ij,ij->j", g, M_free @ g)
    fr /= fr.sum(axis=1, keepdims=True)
    fam = np.argmax(fr, axis=1)
    fam[fr.max(axis=1) < purity] = -1
    return fam, fr


def _ordinal(k: int) -> str:
    return {1: "1st", 2: "2nd", 3: "3rd"}.get(k, f"{k}th")


def describe(families) -> list[str]:
    """'1st out-of-plane bending', '1st torsion', ... in frequency order."""
    count = {}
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


def wing_from_config(cfg: dict, geometry: dict | None = None, mesh_cfg: dict | None = None) -> WingMesh:
    """The wing mesh of a ``solar_wing`` config subtree (geometry and mesh overridable)."""
    mat = cfg["materials"]
    return build_mesh(geometry or cfg["geometry"], mesh_cfg or cfg["mesh"],
                      Material(**{k: float(mat["yoke"][k]) for k in ("E", "nu", "rho")}),
                      Material(**{k: float(mat["panel"][k]) for k in ("E", "nu", "rho")}),
                      drill=float(cfg.get("drilling_factor", 1e-3)))
