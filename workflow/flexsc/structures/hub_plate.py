"""The hub-plate system: a rigid hub turning about its vertical axis y with a cantilever
aluminium plate clamped to it through a yoke (book 6.2.2.1 / 6.3.2.1 / 6.4 and the chapter 7
testbed, 7.2; the hub-plate parameters of the book (Table 6.1) are on the missing pages).

Geometry (a choice; see docs/attitude.md "Hub-plate"): plate frame with x radial from the
plate root, y vertical (parallel to the hub axis), the plate a lamina in the x-y plane with
normal z, width centred on y = 0.  The hub axis is the line x = -r0, z = 0 (r0: the root
offset of the yoke).  A rigid hub rotation theta about +y moves a plate point by
u = theta e_y x (p + r0 e_x): w = -(r0 + x) theta, theta_y = theta.  The *tangential*
direction, in which a positive hub rotation moves the plate, is therefore -z; the tip and
strain rows below are given in that direction, so that mode 1 has tip > 0 and D_1 > 0.

Hybrid coordinates (Eq 6.1 with one axis; the book's Eq 2.135 zero-order model): the plate
displacement is u = R theta + Phi eta with R the rigid rotation vector about the hub axis
and Phi the mass-normalised clamped-root (cantilever) modes, so the kinetic energy
1/2 (R theta' + Phi eta')^T M (R theta' + Phi eta') gives exactly

    [J_total  D^T] [theta'']   [0      0          ] [theta']   [0  0      ] [theta]   [tau]
    [D        I  ] [eta''  ] + [0  2 zeta Lambda  ] [eta'  ] + [0  Lambda^2] [eta  ] = [0  ]

with J_total = J_hub + J_yoke + R^T M R and D_i = phi_i^T M R = int rho (r0 + x) phi_i dA
(the tangential modal displacement weighted by the distance to the axis, plus the plate's
rotary inertia terms of the FE mass).  Sign convention: J theta'' + D^T eta'' = tau (the
interface agreed for chapters 6-7; the book's 6.1 writes the same with D and D^T swapped
by the book's own definition of D as a row).

Mode families: the plate's out-of-plane modes are symmetric (bending) or antisymmetric
(torsion) about its mid-width y = 0; the rigid rotation R is symmetric, so every torsion
mode has D_i = 0 exactly on the symmetric mesh (it is neither excited by the hub torque nor
seen in the hub rate, and has zero displacement and strain at mid-width).  The model keeps
the first ``n_modes`` out-of-plane *bending* modes, as the issue asks ("first four
out-of-plane bending modes"); dropping torsion is therefore exact for the single-axis model.
In-plane modes (u, v) have D_i = 0 as well (R has no in-plane part) and lie far above.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..fe.plate import acm_shape, plate_element, rigid_body_vectors

__all__ = ["PlateSpec", "PlateMesh", "HubPlate", "build_plate_mesh", "assemble_plate", "plate_modes",
           "classify_plate_modes", "rigid_rotation_vector", "plate_inertia", "calibrate_r0",
           "modal_rows", "build_hub_plate", "hub_plate_model", "mesh_from_arrays", "hub_plate_rhs", "hub_plate_energy",
           "hub_plate_from_artefact",
           "euler_bernoulli_f1", "NDOF", "FAMILIES"]

NDOF = 6
FAMILIES = ("out-of-plane bending", "torsion", "in-plane")


@dataclass(frozen=True)
class PlateSpec:
    """Uniform isotropic plate: length L (radial, x), width b (y), thickness h [m], E [Pa],
    nu [1], rho [kg/m^3]."""

    length: float
    width: float
    thickness: float
    E: float
    nu: float
    rho: float

    @property
    def mass(self) -> float:
        return self.rho * self.length * self.width * self.thickness

    @property
    def bending_stiffness(self) -> float:
        """Plate flexural rigidity D = E h^3 / (12 (1 - nu^2)) [N m]."""
        return self.E * self.thickness**3 / (12 * (1 - self.nu**2))


def euler_bernoulli_f1(p: PlateSpec, plate_rigidity: bool = True) -> float:
    """First clamped-free frequency [Hz] of the plate as an Euler-Bernoulli beam,
    EI = D b (plate rigidity, plate_rigidity=True) or E b h^3 / 12 (beam)."""
    EI = p.bending_stiffness * p.width if plate_rigidity else p.E * p.width * p.thickness**3 / 12
    mu = p.rho * p.width * p.thickness
    return 1.8751040687**2 / (2 * np.pi * p.length**2) * np.sqrt(EI / mu)


@dataclass
class PlateMesh:
    xyz: np.ndarray            # (n_nodes, 3) m, plate frame
    plates: np.ndarray         # (n_el, 4) node ids i, j, k, l (counter-clockwise)
    grid: np.ndarray           # (n_x + 1, n_y + 1) node ids
    dof_map: np.ndarray        # (n_nodes, 6) free DOF index or -1 (clamped root)
    spec: PlateSpec

    @property
    def n_nodes(self) -> int:
        return self.xyz.shape[0]

    @property
    def n_free(self) -> int:
        return int((self.dof_map >= 0).sum())

    @property
    def a(self) -> float:
        return self.spec.length / (self.grid.shape[0] - 1) / 2

    @property
    def b(self) -> float:
        return self.spec.width / (self.grid.shape[1] - 1) / 2


def build_plate_mesh(spec: PlateSpec, n_x: int, n_y: int) -> PlateMesh:
    """Structured n_x x n_y mesh of equal rectangles, root edge x = 0 clamped (all six DOFs).
    n_y must be even so that the mid-width line y = 0 is a row of nodes (mirror symmetry)."""
    if n_x < 1 or n_y < 2 or n_y % 2:
        raise ValueError(f"plate mesh: n_x >= 1 and even n_y >= 2 required, got {n_x}, {n_y}")
    x = np.linspace(0.0, spec.length, n_x + 1)
    y = np.linspace(-spec.width / 2, spec.width / 2, n_y + 1)
    X, Y = np.meshgrid(x, y, indexing="ij")
    xyz = np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    grid = np.arange(X.size).reshape(X.shape)
    plates = np.column_stack([grid[:-1, :-1].ravel(), grid[1:, :-1].ravel(), grid[1:, 1:].ravel(),
                              grid[:-1, 1:].ravel()])
    active = np.ones((xyz.shape[0], NDOF), bool)
    active[grid[0]] = False
    dof_map = -np.ones(active.shape, np.int64)
    dof_map[active] = np.arange(active.sum())
    return PlateMesh(xyz=xyz, plates=plates, grid=grid, dof_map=dof_map, spec=spec)


def assemble_plate(mesh: PlateMesh, drill: float = 1e-3):
    """Unconstrained (all-node) stiffness and mass matrices (sparse CSC, 6 DOF per node) from
    :func:`flexsc.fe.plate.plate_element` (all elements equal, so one element matrix)."""
    s = mesh.spec
    e = plate_element(mesh.a, mesh.b, s.thickness, s.E, s.nu, s.rho, 0.0, drill)
    dofs = (mesh.plates[:, :, None] * NDOF + np.arange(NDOF)).reshape(len(mesh.plates), -1)
    rows = np.repeat(dofs, 24, axis=1).ravel()
    cols = np.tile(dofs, (1, 24)).ravel()
    n = mesh.n_nodes * NDOF
    ne = len(mesh.plates)
    K = sp.csc_matrix((np.tile(e.K.ravel(), ne), (rows, cols)), shape=(n, n))
    M = sp.csc_matrix((np.tile(e.M.ravel(), ne), (rows, cols)), shape=(n, n))
    K.sum_duplicates()
    M.sum_duplicates()
    return K, M


def _free(mesh: PlateMesh):
    return np.flatnonzero(mesh.dof_map.ravel() >= 0)


def plate_modes(mesh: PlateMesh, K, M, n_eig: int, residual_tol: float = 1e-6):
    """Lowest ``n_eig`` clamped-root modes: (omega [rad/s], Phi_full (6 n_nodes, n_eig),
    relative eigen-residuals).  Phi is mass-normalised and zero on the clamped DOFs.
    Raises RuntimeError when a residual ||K phi - lam M phi|| / ||K phi|| exceeds the tol."""
    idx = _free(mesh)
    Kf = sp.csc_matrix(K[idx][:, idx])
    Mf = sp.csc_matrix(M[idx][:, idx])
    k = min(n_eig, len(idx) - 2)
    lam, V = spla.eigsh(Kf, k=k, M=Mf, sigma=-1.0, which="LM", v0=np.ones(len(idx)))
    order = np.argsort(lam)
    lam, V = lam[order], V[:, order]
    V = V / np.sqrt(np.einsum("ij,ij->j", V, Mf @ V))
    res = np.linalg.norm(Kf @ V - (Mf @ V) * lam, axis=0) / np.linalg.norm(Kf @ V, axis=0)
    if np.any(res > residual_tol) or np.any(lam <= 0):
        raise RuntimeError(f"plate_modes: eigen-residuals {res.max():.2e} > {residual_tol:g} or lam <= 0")
    Phi = np.zeros((mesh.n_nodes * NDOF, k))
    Phi[idx] = V
    return np.sqrt(lam), Phi, res


def classify_plate_modes(mesh: PlateMesh, M, Phi):
    """Family of each mode (0 out-of-plane bending, 1 torsion, 2 in-plane) from its kinetic
    energy in the out-of-plane DOFs (w, theta_x, theta_y), split into the part symmetric and
    the part antisymmetric about y = 0 (mirror y -> -y); returns (families, fractions (n, 3))."""
    key = np.round(mesh.xyz * 1e9).astype(np.int64)
    lookup = {tuple(k): i for i, k in enumerate(key)}
    mir = np.array([lookup[(k[0], -k[1], k[2])] for k in key])
    sign = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])      # y -> -y of (u, v, w, tx, ty, tz)
    F = Phi.reshape(mesh.n_nodes, NDOF, -1)
    S = F[mir] * sign[None, :, None]
    oop = np.zeros(NDOF, bool)
    oop[[2, 3, 4]] = True
    fr = np.zeros((Phi.shape[1], 3))
    for c, (part, sym) in enumerate(((oop, 1.0), (oop, -1.0), (~oop, None))):
        G = F.copy() if sym is None else 0.5 * (F + sym * S)
        G[:, ~part] = 0.0
        g = G.reshape(-1, Phi.shape[1])
        fr[:, c] = np.einsum("ij,ij->j", g, M @ g)
    fr /= fr.sum(axis=1, keepdims=True)
    return np.argmax(fr, axis=1), fr


def rigid_rotation_vector(mesh: PlateMesh, r0: float) -> np.ndarray:
    """Nodal DOF vector of a unit rigid rotation about the hub axis (+y through x = -r0)."""
    return rigid_body_vectors(mesh.xyz, about=(-r0, 0.0, 0.0))[:, 4]


def plate_inertia(mesh: PlateMesh, M, r0: float) -> float:
    """The plate's inertia about the hub axis, R^T M R [kg m^2] (FE mass, rotary terms included)."""
    R = rigid_rotation_vector(mesh, r0)
    return float(R @ (M @ R))


def calibrate_r0(mesh: PlateMesh, M, J_hub: float, J_yoke: float, J_target: float,
                 bracket: tuple[float, float], tol: float = 1e-10) -> tuple[float, dict]:
    """Root offset r0 [m] with J_hub + J_yoke + J_plate(r0) = J_target (brentq on the bracket);
    raises ValueError if the bracket does not contain a root or the tolerance is missed."""
    from scipy.optimize import brentq

    f = lambda r: J_hub + J_yoke + plate_inertia(mesh, M, r) - J_target  # noqa: E731
    lo, hi = bracket
    if f(lo) * f(hi) > 0:
        raise ValueError(f"calibrate_r0: J_total - J_target has the same sign at r0 = {lo} and {hi} m "
                         f"({f(lo):.4g}, {f(hi):.4g} kg m^2): no offset in the bracket gives the target")
    r0, info = brentq(f, lo, hi, xtol=1e-14, rtol=1e-14, full_output=True)
    err = f(r0)
    if not info.converged or abs(err) > tol:
        raise ValueError(f"calibrate_r0: residual {err:.3e} kg m^2 > tol {tol:g}")
    return float(r0), {"iterations": info.iterations, "residual": err, "J_plate": plate_inertia(mesh, M, r0)}


def _node(mesh: PlateMesh, x: float) -> int:
    """Mid-width node nearest to radial position x."""
    i = int(np.argmin(np.abs(mesh.xyz[mesh.grid[:, 0], 0] - x)))
    return int(mesh.grid[i, mesh.grid.shape[1] // 2])


def modal_rows(mesh: PlateMesh, Phi: np.ndarray, x_gauge: float) -> tuple[np.ndarray, np.ndarray]:
    """(tip, root_strain) rows per unit modal coordinate: the tangential (-z) displacement of the
    mid-width tip node [m], and the bending strain eps_xx = -(h/2) d^2w/dx^2 on the +z face at
    (x_gauge, 0) (for a tangential tip deflection the +z face is the tension face, so mode 1
    with tip > 0 has strain > 0), averaged over the two elements beside y = 0 (the ACM element
    is non-conforming: its curvature jumps slightly across element edges)."""
    tip = -Phi[_node(mesh, mesh.spec.length) * NDOF + 2]
    nx, ny = mesh.grid.shape[0] - 1, mesh.grid.shape[1] - 1
    a, b = mesh.a, mesh.b
    ix = min(int(x_gauge // (2 * a)), nx - 1)
    xc = (ix + 0.5) * 2 * a
    strain = np.zeros(Phi.shape[1])
    for iy, yl in ((ny // 2 - 1, b), (ny // 2, -b)):        # elements below and above y = 0
        el = mesh.plates[ix * ny + iy]
        dof = (el[:, None] * NDOF + np.array([2, 3, 4])).ravel()    # (w, tx, ty) per node
        _, Nxx, _, _ = acm_shape(np.array([x_gauge - xc]), np.array([yl]), a, b)
        wxx = Nxx[0] @ Phi[dof]
        strain += 0.5 * (-(mesh.spec.thickness / 2) * wxx)
    return tip, strain


@dataclass(frozen=True)
class HubPlate:
    """Single-axis hub-plate model in hybrid coordinates q = [theta; eta] (module docstring)."""

    J_total: float        # kg m^2: hub + yoke + plate rigid inertia about the hub axis y
    J_hub: float          # kg m^2: the hub alone (7.33)
    omega: np.ndarray     # (n,) rad/s cantilever frequencies
    D: np.ndarray         # (n,) coupling D_i, kg^0.5 m
    tip: np.ndarray       # (n,) plate-tip tangential displacement (mid-width) per unit eta, m
    root_strain: np.ndarray  # (n,) surface strain at the root gauge per unit eta
    zeta: float           # modal damping ratio

    def __post_init__(self):
        for k in ("omega", "D", "tip", "root_strain"):
            object.__setattr__(self, k, np.atleast_1d(np.asarray(getattr(self, k), float)))
        n = self.omega.size
        if any(getattr(self, k).size != n for k in ("D", "tip", "root_strain")):
            raise ValueError("HubPlate: omega, D, tip and root_strain need one entry per mode")

    @property
    def n(self) -> int:
        return self.omega.size

    def truncated(self, n: int) -> "HubPlate":
        return replace(self, omega=self.omega[:n], D=self.D[:n], tip=self.tip[:n],
                       root_strain=self.root_strain[:n])

    def with_damping(self, zeta: float) -> "HubPlate":
        return replace(self, zeta=float(zeta))

    def with_frequency_scale(self, scale: float) -> "HubPlate":
        """Every plate frequency times ``scale`` (a stiffness error E -> scale^2 E; mode shapes
        and D unchanged): a Monte Carlo sample's off-design plate."""
        if not scale > 0:
            raise ValueError(f"frequency scale must be > 0, got {scale}")
        return replace(self, omega=self.omega * float(scale))

    @property
    def residual_inertia(self) -> float:
        """J_total - D^T D (> 0: the inertia the truncated modes leave rigid)."""
        return float(self.J_total - self.D @ self.D)

    def matrices(self):
        n = self.n
        M = np.eye(n + 1)
        M[0, 0] = self.J_total
        M[0, 1:] = self.D
        M[1:, 0] = self.D
        C = np.diag(np.concatenate([[0.0], 2 * self.zeta * self.omega]))
        K = np.diag(np.concatenate([[0.0], self.omega**2]))
        return M, C, K

    @cached_property
    def _minv(self):
        M, C, K = self.matrices()
        return np.linalg.inv(M), C, K

    def state_space(self):
        Mi, C, K = self._minv
        m = self.n + 1
        A = np.zeros((2 * m, 2 * m))
        A[:m, m:] = np.eye(m)
        A[m:, :m] = -Mi @ K
        A[m:, m:] = -Mi @ C
        B = np.zeros((2 * m, 1))
        B[m:, 0] = Mi[:, 0]
        return A, B


def hub_plate_rhs(hp: HubPlate, x: np.ndarray, tau: float, f_eta: np.ndarray | None = None) -> np.ndarray:
    """x' of the hub-plate on x = [theta; eta; theta'; eta'] for hub torque tau [N m] and an
    optional extra modal force f_eta (n,) (e.g. piezo actuation)."""
    Mi, C, K = hp._minv
    m = hp.n + 1
    q, qd = x[:m], x[m:]
    rhs = -C @ qd - K @ q
    rhs[0] += tau
    if f_eta is not None:
        rhs[1:] += f_eta
    return np.concatenate([qd, Mi @ rhs])


def hub_plate_energy(hp: HubPlate, x: np.ndarray) -> np.ndarray:
    """Mechanical energy 1/2 q'^T M q' + 1/2 q^T K q [J] of states x (..., 2(n+1))."""
    M, _, K = hp.matrices()
    m = hp.n + 1
    x = np.asarray(x)
    q, qd = x[..., :m], x[..., m:]
    return 0.5 * np.einsum("...i,ij,...j->...", qd, M, qd) + 0.5 * np.einsum("...i,ij,...j->...", q, K, q)


def build_hub_plate(spec: PlateSpec, n_x: int, n_y: int, *, drill: float = 1e-3, **kw):
    """Mesh and assemble the plate, then :func:`hub_plate_model`.  Returns (HubPlate, details)."""
    mesh = build_plate_mesh(spec, n_x, n_y)
    K, M = assemble_plate(mesh, drill)
    return hub_plate_model(mesh, K, M, **kw)


def hub_plate_model(mesh: PlateMesh, K, M, *, J_hub: float, J_yoke: float, J_target: float | None,
                    r0: float | None = None, r0_bracket=(0.0, 2.0), n_modes: int = 4, n_eig: int = 14,
                    zeta: float = 0.01, x_gauge: float = 0.03, residual_tol: float = 1e-6,
                    calib_tol: float = 1e-10):
    """Modes of the clamped plate, calibration of r0 (unless given) and the :class:`HubPlate` of
    the first ``n_modes`` out-of-plane bending modes.  Returns (HubPlate, details dict)."""
    omega, Phi, res = plate_modes(mesh, K, M, n_eig, residual_tol)
    fam, frac = classify_plate_modes(mesh, M, Phi)
    keep = np.flatnonzero(fam == 0)[:n_modes]
    if keep.size < n_modes:
        raise ValueError(f"hub_plate_model: only {keep.size} bending modes among the lowest {len(fam)}; "
                         f"raise n_eig")
    if r0 is None:
        if J_target is None:
            raise ValueError("hub_plate_model: give r0 or the J_target it is calibrated to")
        r0, cal = calibrate_r0(mesh, M, J_hub, J_yoke, J_target, r0_bracket, calib_tol)
    else:
        cal = {"iterations": 0, "residual": np.nan, "J_plate": plate_inertia(mesh, M, r0)}
    R = rigid_rotation_vector(mesh, r0)
    MR = M @ R
    J_plate = float(R @ MR)
    # mode signs: tangential tip displacement > 0 (torsion: zero at mid-width; then D >= 0)
    tip_all, strain_all = modal_rows(mesh, Phi, x_gauge)
    D_raw = Phi.T @ MR
    s = np.where(np.abs(tip_all) > 1e-9, np.sign(tip_all), np.where(D_raw < 0, -1.0, 1.0))
    Phi = Phi * s
    tip_all, strain_all = tip_all * s, strain_all * s
    D_all = Phi.T @ MR
    hp = HubPlate(J_total=J_hub + J_yoke + J_plate, J_hub=J_hub, omega=omega[keep], D=D_all[keep],
                  tip=tip_all[keep], root_strain=strain_all[keep], zeta=zeta)
    details = {"mesh": mesh, "K": K, "M": M, "omega_all": omega, "Phi_all": Phi, "families": fam,
               "fractions": frac, "residuals": res, "keep": keep, "D_all": D_all, "tip_all": tip_all,
               "strain_all": strain_all, "r0": r0, "J_plate": J_plate, "J_yoke": J_yoke,
               "calibration": cal, "R": R, "gauge_x": x_gauge}
    return hp, details


def mesh_from_arrays(spec: PlateSpec, xyz, plates, grid, dof_map) -> PlateMesh:
    """A :class:`PlateMesh` from its stored arrays (results/mesh/hub_plate.h5)."""
    return PlateMesh(xyz=np.asarray(xyz, float), plates=np.asarray(plates, np.int64),
                     grid=np.asarray(grid, np.int64), dof_map=np.asarray(dof_map, np.int64), spec=spec)


def hub_plate_from_artefact(art) -> HubPlate:
    """The :class:`HubPlate` stored in results/system/hub_plate.h5 (a loaded Artefact)."""
    g = lambda k: np.asarray(art[k], float)  # noqa: E731
    return HubPlate(J_total=float(g("J_total")), J_hub=float(g("J_hub")), omega=g("omega"), D=g("D"),
                    tip=g("tip"), root_strain=g("root_strain"), zeta=float(g("zeta")))
