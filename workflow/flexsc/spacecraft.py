"""Spacecraft with two rotating flexible wings: hybrid-coordinate model (book 2.4, 3.3).

Geometry and frames (Fig 2.15, 3.16)
------------------------------------
Body frame ``oxyz`` of the rigid platform, origin ``o`` (the system's mass centre for the
undeformed, symmetric spacecraft).  Wing ``i`` is hinged at ``r_os,i`` (body components) and
rotates relative to the platform about the body x axis by the prescribed angle gamma(t).  Its
floating frame ``o_s x_s y_s z_s`` (origin at the hinge, x_s along the wing's span) is reached
from the body frame by ``T_sb,i(gamma) = P_i R_x(gamma)`` (Eq 2.115 with phi_s = gamma and the
other two Euler angles zero), where ``R_x(g) = [[1,0,0],[0,c,s],[0,-s,c]]`` maps body components
to rotated components and ``P_i`` is the constant mounting rotation (identity for the wing at
+x, R_z(pi) for its mirror image at -x, so both wings span outwards along their own x_s).
With this convention the wings' relative angular velocity is ``omega_f = gamma' e_x`` (body,
Eq 2.116: T_sb' = -omega_f~ T_sb in these components) and Eq 3.4/3.5 come out with the printed
signs (``J_yz(45 deg) = -53.7``, ``D_y1 = 63.5 cos gamma``, ``D_y2 = -67.3 sin gamma``).

Kinetic energy (Eq 2.119-2.128), attitude only
-----------------------------------------------
The translation of o is skipped, as in Eq 2.134 (``o`` held inertially: the constraint force
acts at o, so the angular momentum about o is the invariant).  A point of wing i at
``rho + u`` (wing frame, u = Phi eta elastic) is at ``r = r_os + T^T (rho + u)`` (Eq 2.113);
with omega, eta, eta' small (first order) and gamma' of order one, the kinetic energy kept to
second order in the small quantities is

    T = 1/2 w^T J(g) w + w^T [ D(g) eta' + g' B(g) eta + g' h(g) ] + 1/2 eta'^T eta'
        - 1/2 g' eta^T G eta' + 1/2 g'^2 eta^T K_W eta + g'^2 f_c^T eta + g' g10^T eta' + T0

with (sums over the wings, Eq 2.122, 2.127 in this notation)

- ``J(g) = J_platform + sum [T^T J_h T + m(|r|^2 I - r r^T) + 2(r.S)I - r S^T - S r^T]``
  (S = T^T S_s the first moment about the hinge in body axes): Eq 2.122 J_s;
- ``D(g) = sum [r~ T^T C_s + T^T D_h]``: Eq 2.122 D_s with C_s = int phi dm (translational
  coupling, Eq 2.121 C_s), D_h = int rho x phi dm (G_2 of Eq 2.123);
- ``h(g) = sum [r x (e_x x S) + T^T J_h e_s]``: the wings' own spin momentum per unit gamma'
  (D_1 of Eq 2.127 through G_5, G_6);
- ``B(g) = sum [r~ e_x~ T^T C_s + T^T E_s]`` with E_s = d(J_h e_s)/d eta: the D_2 terms of
  Eq 2.127 (through G_3, G_4), i.e. the change of the spin momentum with the deformation;
- ``G`` the gyroscopic matrix (G_7 - G_7^T of Eq 2.107 per unit rate), ``K_W`` the softening
  (G_8 per rate^2), ``f_c`` the centrifugal load (G_9), ``g10`` (G_10), e_s = T e_x the spin
  axis in wing axes.

Equations of motion (Lagrange in quasi-coordinates, Eq 2.131)
-------------------------------------------------------------
With ``H = dT/dw = J w + D eta' + g'(B eta + h)`` (angular momentum about o, body axes):

    H' + w x H = M_ext                                  (rotation, Eq 2.132 first row)
    d/dt(dT/deta') - dT/deta + Lambda^2 eta + C_d eta' = 0   (elastic)

The **first-order model** (Eq 2.132) keeps every derivative of T_sb: in H' the terms
``g' J_g w + g' D_g eta' + g'^2 B_g eta + g'^2 h_g`` (J_g = dJ/dgamma etc.: the Sdot_s, D1dot,
Cdot, D2dot terms of Eq 2.133 for the attitude-only model) and in the elastic equation
``g' D_g^T w``.  The **zero-order model** (Eq 2.134) drops exactly these terms.  The first-order
model is the Euler-Lagrange system of the kinetic energy above, so the inertial angular
momentum ``R(q) H`` is conserved to solver precision; the zero-order model is not
Lagrangian and drifts (book 3.3.4).

Attitude: quaternion q = [q0, q1, q2, q3] (scalar first), R(q) maps body to inertial
components, q' = 1/2 q (x) [0, w].  Euler angles only for plots: the 3-2-1 sequence
R = R_z(yaw) R_y(pitch) R_x(roll).

Two parameter sets
------------------
- ``book``: J(gamma) = J_fixed + T^T J_w T with J_w = 2 diag(53.6, 1607.9, 1661.6) (both wings)
  and J_fixed from Eq 3.4 at gamma = 0; D(gamma) = T^T D_0 with D_0 = Eq 3.5 at gamma = 0; six
  modes at the Table 3.8 frequencies.  Its first-order terms are g' dJ/dgamma and
  g' dD/dgamma (B = G = K_W = f_c = 0: the printed data carry no mode shapes).  The six
  coordinates are the two-wing combinations that couple with the attitude.
- ``fe``: both wings from the solar-wing FE artefact (M, modes, node coordinates), every
  matrix above computed from it (:func:`wing_from_artefact`).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from .config import ConfigError

__all__ = ["Part", "SpacecraftModel", "Rx", "dRx", "skew", "book_model", "fe_model",
           "wing_from_artefact", "wing_blocks", "check_spacecraft", "linear_modes",
           "state_space", "simulate", "rhs_factory", "quat_to_dcm", "dcm_to_euler321",
           "static_tip_initial", "momentum_inertial", "coefficient_grid", "MODE_TYPES"]

MODE_TYPES = {
    "out_of_plane": "out-of-plane bending (about y_s)",
    "in_plane": "in-plane bending (about z_s)",
    "torsion": "torsion (about x_s)",
    "other": "other",
}
E_X = np.array([1.0, 0.0, 0.0])


def skew(v) -> np.ndarray:
    """Cross-product matrix: skew(a) @ b = a x b."""
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def Rx(g: float) -> np.ndarray:
    """Body -> wing-frame rotation about x by gamma (Eq 2.115 with phi_s = gamma)."""
    c, s = np.cos(g), np.sin(g)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def dRx(g: float) -> np.ndarray:
    c, s = np.cos(g), np.sin(g)
    return np.array([[0.0, 0.0, 0.0], [0.0, -s, c], [0.0, -c, -s]])


@dataclass
class Part:
    """One rotating part (a wing, or the book's lumped pair of wings), constant in its frame.

    Wing-frame quantities about the hinge: ``mass``, first moment ``S`` (3,), inertia ``J_h``
    (3x3), ``C`` = int phi dm (3xn), ``Dh`` = int rho x phi dm (3xn), ``E`` = d(J_h e_s)/d eta
    (3xn), ``G`` gyroscopic per unit rate (nxn skew), ``K_W`` softening per rate^2, ``f_c``
    centrifugal load per rate^2 (n), ``g10`` = int (e_s x rho).phi dm (n); all with the spin
    axis e_s = P e_x of this part.  ``P`` mounting rotation, ``r`` hinge position (body).
    ``tip`` (3xn): displacement of the tip point A (wing frame) per modal coordinate.
    """

    P: np.ndarray
    r: np.ndarray
    mass: float
    S: np.ndarray
    J_h: np.ndarray
    C: np.ndarray
    Dh: np.ndarray
    E: np.ndarray
    G: np.ndarray
    K_W: np.ndarray
    f_c: np.ndarray
    g10: np.ndarray
    tip: np.ndarray
    name: str = "wing"

    @property
    def n(self) -> int:
        return self.C.shape[1]


@dataclass
class SpacecraftModel:
    """Platform + rotating parts; modal coordinates are the parts' coordinates stacked."""

    J_fixed: np.ndarray
    parts: list[Part]
    omega: np.ndarray                     # rad/s, cantilever frequencies of the coordinates
    mode_types: list[str]                 # keys of MODE_TYPES, per coordinate
    labels: list[str] = field(default_factory=list)
    zeta: np.ndarray | None = None        # modal damping ratios (default 0)
    name: str = ""

    def __post_init__(self):
        self.omega = np.asarray(self.omega, float)
        self.N = int(sum(p.n for p in self.parts))
        if self.zeta is None:
            self.zeta = np.zeros(self.N)
        self.zeta = np.broadcast_to(np.asarray(self.zeta, float), (self.N,)).copy()
        if not self.labels:
            self.labels = [f"mode {k + 1}" for k in range(self.N)]
        self._slices = []
        k = 0
        for p in self.parts:
            self._slices.append(slice(k, k + p.n))
            k += p.n
        # gamma-independent elastic blocks (block diagonal over the parts)
        self.G = np.zeros((self.N, self.N))
        self.K_W = np.zeros((self.N, self.N))
        self.f_c = np.zeros(self.N)
        self.g10 = np.zeros(self.N)
        for p, sl in zip(self.parts, self._slices):
            self.G[sl, sl] = p.G
            self.K_W[sl, sl] = p.K_W
            self.f_c[sl] = p.f_c
            self.g10[sl] = p.g10
        self.Lam2 = np.diag(self.omega ** 2)
        self._fit_harmonics()

    # ---------------------------------------------------------------- coefficients
    _KEYS = ("J", "D", "B", "h")

    def _fit_harmonics(self) -> None:
        """Every coefficient is a trigonometric polynomial of degree 2 in gamma (T_sb enters
        linearly or bilinearly): fit [1, cos g, sin g, cos 2g, sin 2g] exactly once, so the
        right-hand side evaluates J, D, B, h and their derivatives with one small product."""
        gs = np.linspace(0.0, 2 * np.pi, 11, endpoint=False)
        rows = []
        for g in gs:
            c = self.coefficients(g, derivatives=False)
            rows.append(np.concatenate([np.ravel(c[k]) for k in self._KEYS]))
        Y = np.array(rows)
        basis = np.stack([self._basis(g)[0] for g in gs])
        F, *_ = np.linalg.lstsq(basis, Y, rcond=None)
        self._F = np.ascontiguousarray(F.T)                       # (n_flat, 5)
        err = np.abs(basis @ F - Y).max()
        if err > 1e-9 * max(1.0, np.abs(Y).max()):
            raise AssertionError(f"coefficients are not a degree-2 trigonometric polynomial (residual {err:.3g})")
        sizes = [9, 3 * self.N, 3 * self.N, 3]
        self._cuts = np.cumsum([0] + sizes)

    @staticmethod
    def _basis(g: float):
        c, s, c2, s2 = np.cos(g), np.sin(g), np.cos(2 * g), np.sin(2 * g)
        return np.array([1.0, c, s, c2, s2]), np.array([0.0, -s, c, -2 * s2, 2 * c2])

    def fast_coefficients(self, g: float):
        """(J, D, B, h, J_g, D_g, B_g, h_g) from the fitted harmonics (same values as
        :meth:`coefficients` to rounding)."""
        b, db = self._basis(g)
        y = self._F @ b
        yg = self._F @ db
        k = self._cuts
        N = self.N
        return (y[:9].reshape(3, 3), y[k[1]:k[2]].reshape(3, N), y[k[2]:k[3]].reshape(3, N), y[k[3]:],
                yg[:9].reshape(3, 3), yg[k[1]:k[2]].reshape(3, N), yg[k[2]:k[3]].reshape(3, N), yg[k[3]:])

    def coefficients(self, g: float, derivatives: bool = True) -> dict:
        """J, D, B, h, C (translational coupling), S (first moment) at gamma and their
        gamma-derivatives (``J_g`` ...): the first-order terms of Eq 2.133 are gamma' times
        these derivatives."""
        J = self.J_fixed.copy()
        D = np.zeros((3, self.N))
        B = np.zeros((3, self.N))
        C = np.zeros((3, self.N))
        h = np.zeros(3)
        S = np.zeros(3)
        if derivatives:
            Jg = np.zeros((3, 3)); Dg = np.zeros((3, self.N)); Bg = np.zeros((3, self.N))
            Cg = np.zeros((3, self.N)); hg = np.zeros(3); Sg = np.zeros(3)
        R, dR = Rx(g), dRx(g)
        ex = skew(E_X)
        I3 = np.eye(3)
        for p, sl in zip(self.parts, self._slices):
            Q = p.P @ R
            r = p.r
            rt = skew(r)
            Sb = Q.T @ p.S
            es = p.P @ E_X
            Jb = Q.T @ p.J_h @ Q
            J += Jb + p.mass * (r @ r * I3 - np.outer(r, r)) + 2 * (r @ Sb) * I3 - np.outer(r, Sb) - np.outer(Sb, r)
            QC = Q.T @ p.C
            D[:, sl] = rt @ QC + Q.T @ p.Dh
            B[:, sl] = rt @ ex @ QC + Q.T @ p.E
            C[:, sl] = QC
            h += rt @ (ex @ Sb) + Q.T @ (p.J_h @ es)
            S += p.mass * r + Sb
            if derivatives:
                dQ = p.P @ dR
                dSb = dQ.T @ p.S
                Jg += dQ.T @ p.J_h @ Q + Q.T @ p.J_h @ dQ + 2 * (r @ dSb) * I3 - np.outer(r, dSb) - np.outer(dSb, r)
                dQC = dQ.T @ p.C
                Dg[:, sl] = rt @ dQC + dQ.T @ p.Dh
                Bg[:, sl] = rt @ ex @ dQC + dQ.T @ p.E
                Cg[:, sl] = dQC
                hg += rt @ (ex @ dSb) + dQ.T @ (p.J_h @ es)
                Sg += dSb
        out = dict(J=J, D=D, B=B, h=h, C=C, S=S)
        if derivatives:
            out.update(J_g=Jg, D_g=Dg, B_g=Bg, h_g=hg, C_g=Cg, S_g=Sg)
        return out

    def tip_displacement(self, eta: np.ndarray, part: int = 0) -> np.ndarray:
        """Tip (point A) displacement of a part in its own frame, (..., 3)."""
        p = self.parts[part]
        return np.asarray(eta)[..., self._slices[part]] @ p.tip.T


# ------------------------------------------------------------------ parameter sets
def book_model(cfg: dict) -> SpacecraftModel:
    """The ``book`` set: Eq 3.4 (J) and Eq 3.5 (D) as printed, Table 3.8 frequencies.

    J(gamma) = J_fixed + R_x^T J_w R_x with J_w = 2 diag(hinge inertia) and J_fixed = Eq 3.4
    at gamma = 0 minus J_w; D(gamma) = R_x^T D_0 (Eq 3.5 at gamma = 0).  The spin momentum
    per unit gamma' is J_w e_x (wing centroids on the x_s axes).  ``tip`` (m per modal
    coordinate, z_s displacement of wing 1's tip) is an assumption of the config: the printed
    data carry no mode shapes; ``tip_modal_displacement_y`` likewise for y_s (in-plane modes).
    """
    b = cfg["book"]
    Jw = 2.0 * np.diag(cfg["wing"]["hinge_inertia"])
    J0 = np.asarray(b["J_gamma0"], float)
    D0 = np.asarray(b["D_gamma0"], float)
    n = D0.shape[1]
    tip = np.zeros((3, n))
    tip[2] = np.asarray(b["tip_modal_displacement"], float)
    tip[1] = np.asarray(b.get("tip_modal_displacement_y", np.zeros(n)), float)
    z = np.zeros((3, n))
    part = Part(P=np.eye(3), r=np.zeros(3), mass=0.0, S=np.zeros(3), J_h=Jw, C=z.copy(), Dh=D0,
                E=z.copy(), G=np.zeros((n, n)), K_W=np.zeros((n, n)), f_c=np.zeros(n),
                g10=D0[0].copy(), tip=tip, name="wings (book Eq 3.5)")
    # g10 = e_x . int rho x phi dm = row x of D_h (torsion modes); enters only with gamma''
    return SpacecraftModel(J_fixed=J0 - Jw, parts=[part],
                           omega=2 * np.pi * np.asarray(b["frequency_hz"], float),
                           mode_types=list(b["mode_types"]),
                           labels=[f"{k + 1}" for k in range(n)],
                           zeta=cfg.get("damping_ratio", 0.0), name="book")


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

    def field(L, c=np.zeros(3)):
        """Nodal vector of f(rho) = L rho + c."""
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
    out["K_W"] = Phi.T @ (K_Omega.toarray() if hasattr(K_Omega, "toarray") else K_Omega) @ Phi if K_Omega is not None else np.zeros((n, n))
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
        raise ConfigError(f"config key 'spacecraft.fe.n_modes': {n_modes} exceeds the {f.size} "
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


def fe_model(cfg: dict, blocks: dict, omega: np.ndarray, descriptions: Sequence[str]) -> SpacecraftModel:
    """The ``fe`` set: two identical wings (blocks from :func:`wing_blocks`) hinged at
    +r_os (P = I) and -r_os (P = R_z(pi), its mirror image), 2 n modal coordinates."""
    r = np.asarray(cfg["wing"]["r_os"], float)
    Pz = np.diag([-1.0, -1.0, 1.0])
    parts = [_part_from_blocks(blocks, np.eye(3), r, "wing +x"),
             _part_from_blocks(blocks, Pz, -r, "wing -x")]
    n = len(omega)
    types = [_mode_type(d) for d in descriptions] * 2
    labels = [f"{k + 1}" for k in range(n)] * 2          # the same cantilever mode on either wing
    return SpacecraftModel(J_fixed=np.diag(np.asarray(cfg["platform_inertia"], float)), parts=parts,
                           omega=np.concatenate([omega, omega]), mode_types=types, labels=labels,
                           zeta=cfg.get("damping_ratio", 0.0), name="fe")


# ------------------------------------------------------------------ config checks
def check_spacecraft(cfg: dict) -> None:
    """Semantic checks of (a subtree of) the ``spacecraft`` config section: every check runs
    on the keys present; raises ConfigError naming the dotted key and the allowed range."""
    def fail(key, msg):
        raise ConfigError(f"config key 'spacecraft.{key}': {msg}")

    if "parameter_set" in cfg and cfg["parameter_set"] not in ("book", "fe"):
        fail("parameter_set", f"{cfg['parameter_set']!r} not allowed; allowed: one of ['book', 'fe']")
    if "platform_inertia" in cfg:
        Jp = np.asarray(cfg["platform_inertia"], float)
        if Jp.shape != (3,) or np.any(Jp <= 0):
            fail("platform_inertia", f"{Jp.tolist()} not allowed; allowed: 3 values > 0 (kg m^2)")
        if not (Jp[0] + Jp[1] >= Jp[2] and Jp[1] + Jp[2] >= Jp[0] and Jp[0] + Jp[2] >= Jp[1]):
            fail("platform_inertia", f"{Jp.tolist()} violates the triangle inequality of a rigid body")
    if "wing" in cfg:
        w = cfg["wing"]
        if not w["mass"] > 0:
            fail("wing.mass", f"{w['mass']} not allowed; allowed: > 0 (kg)")
        Jh = np.asarray(w["hinge_inertia"], float)
        if Jh.shape != (3,) or np.any(Jh <= 0):
            fail("wing.hinge_inertia", f"{Jh.tolist()} not allowed; allowed: 3 values > 0 (kg m^2)")
        if np.linalg.norm(w["r_os"]) == 0:
            fail("wing.r_os", "must not be zero (the two hinges would coincide)")
    if "book" in cfg:
        b = cfg["book"]
        J0 = np.asarray(b["J_gamma0"], float)
        D0 = np.asarray(b["D_gamma0"], float)
        f = np.asarray(b["frequency_hz"], float)
        if J0.shape != (3, 3) or not np.allclose(J0, J0.T):
            fail("book.J_gamma0", "must be a symmetric 3x3 matrix (kg m^2)")
        if np.any(np.linalg.eigvalsh(J0) <= 0):
            fail("book.J_gamma0", "must be positive definite")
        if D0.ndim != 2 or D0.shape[0] != 3 or D0.shape[1] != f.size:
            fail("book.D_gamma0", f"shape {D0.shape} not allowed; allowed: 3 x len(book.frequency_hz) = 3 x {f.size}")
        if np.any(f <= 0):
            fail("book.frequency_hz", f"{f.tolist()} not allowed; allowed: all > 0 (Hz)")
        if len(b["mode_types"]) != f.size:
            fail("book.mode_types", f"needs {f.size} entries (one per mode), has {len(b['mode_types'])}")
        for key in ("tip_modal_displacement", "tip_modal_displacement_y"):
            if key in b and len(b[key]) != f.size:
                fail(f"book.{key}", f"needs {f.size} entries (one per mode), has {len(b[key])}")
        if "wing" in cfg:
            Jfix = J0 - 2 * np.diag(cfg["wing"]["hinge_inertia"])
            if np.any(np.linalg.eigvalsh(Jfix) <= 0):
                fail("book.J_gamma0", "J_gamma0 - 2 diag(wing.hinge_inertia) is not positive definite")
        if np.any(np.linalg.eigvalsh(J0 - D0 @ D0.T) <= 0):
            fail("book.D_gamma0", "J - D D^T is not positive definite (coupling exceeds the inertia)")
    if "gamma_grid_deg" in cfg:
        gg = cfg["gamma_grid_deg"]
        if gg["stop"] <= gg["start"]:
            fail("gamma_grid_deg.stop", f"{gg['stop']} not allowed; allowed: > gamma_grid_deg.start {gg['start']}")
    if "bode" in cfg and cfg["bode"]["f_max_hz"] <= cfg["bode"]["f_min_hz"]:
        fail("bode.f_max_hz", f"{cfg['bode']['f_max_hz']} not allowed; allowed: > bode.f_min_hz")
    if "simulation" in cfg:
        sim = cfg["simulation"]
        if sim["output_step"] > sim["duration"]:
            fail("simulation.output_step", f"{sim['output_step']} not allowed; allowed: <= simulation.duration "
                 f"{sim['duration']}")
        q = np.asarray(sim["initial"]["attitude_quaternion"], float)
        if abs(np.linalg.norm(q) - 1.0) > 1e-6:
            fail("simulation.initial.attitude_quaternion", f"{q.tolist()} not allowed; allowed: unit norm")


def initial_state(model: SpacecraftModel, sim: dict) -> np.ndarray:
    """Initial modal coordinates of the ``simulation.initial`` config (quasi-static tip)."""
    ini = sim["initial"]
    return static_tip_initial(model, ini["tip_deflection"], "xyz".index(ini["direction"]), ini["wing_pattern"])


def gamma_grid(gg: dict) -> np.ndarray:
    """The gamma grid (deg) of ``gamma_grid_deg`` {start, stop, step}, stop included."""
    n = int(np.floor((gg["stop"] - gg["start"]) / gg["step"] + 1e-9)) + 1
    return gg["start"] + gg["step"] * np.arange(n)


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


# ------------------------------------------------------------------ kinematics
def quat_to_dcm(q: np.ndarray) -> np.ndarray:
    """R(q): body -> inertial components, q = [q0, q1, q2, q3] scalar first (unit)."""
    q = np.asarray(q, float)
    q0, q1, q2, q3 = np.moveaxis(q, -1, 0)
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3
    R[..., 0, 1] = 2 * (q1 * q2 - q0 * q3)
    R[..., 0, 2] = 2 * (q1 * q3 + q0 * q2)
    R[..., 1, 0] = 2 * (q1 * q2 + q0 * q3)
    R[..., 1, 1] = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3
    R[..., 1, 2] = 2 * (q2 * q3 - q0 * q1)
    R[..., 2, 0] = 2 * (q1 * q3 - q0 * q2)
    R[..., 2, 1] = 2 * (q2 * q3 + q0 * q1)
    R[..., 2, 2] = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3
    return R


def dcm_to_euler321(R: np.ndarray) -> np.ndarray:
    """(roll, pitch, yaw) in rad of R = R_z(yaw) R_y(pitch) R_x(roll) (3-2-1, body -> inertial)."""
    roll = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    pitch = -np.arcsin(np.clip(R[..., 2, 0], -1.0, 1.0))
    yaw = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    return np.stack([roll, pitch, yaw], axis=-1)


# ------------------------------------------------------------------ nonlinear dynamics
def _profile(gamma0: float, rate: float):
    def gam(t):
        return gamma0 + rate * t, rate, 0.0
    return gam


def rhs_factory(model: SpacecraftModel, gamma: Callable[[float], tuple] | float, order: int = 1,
                torque: Callable[[float, np.ndarray], np.ndarray] | None = None,
                rate: float | None = None, fast: bool = True):
    """Right-hand side of the nonlinear time-varying model (one code, ``order`` = 1: first-order
    model Eq 2.132; 0: zero-order model Eq 2.134).  State x = [q (4), w (3), eta (N), eta' (N)].

    ``gamma``: callable t -> (gamma, gamma', gamma'') of the prescribed wing angle, or a start
    angle with ``rate`` (rad/s).  ``torque``: optional callable (t, x) -> body torque (N m) on
    the platform (for later stages: slews, control).  Modal damping from ``model.zeta``.
    ``fast=False`` evaluates the coefficients from their definitions at every call (the
    reference the benchmark compares the fitted harmonics with).
    """
    if not callable(gamma):
        gamma = _profile(float(gamma), float(rate or 0.0))
    N = model.N
    G, K_W, f_c, g10, Lam2 = model.G, model.K_W, model.f_c, model.g10, model.Lam2
    Cd = 2 * model.zeta * model.omega
    fo = 1.0 if order == 1 else 0.0
    if order not in (0, 1):
        raise ValueError("order must be 0 (zero-order model) or 1 (first-order model)")

    def f(t, x):
        q0, q1, q2, q3 = x[0], x[1], x[2], x[3]
        w = x[4:7]
        eta = x[7:7 + N]
        deta = x[7 + N:]
        g, gd, gdd = gamma(t)
        if fast:
            J, D, B, h, J_g, D_g, B_g, h_g = model.fast_coefficients(g)
        else:
            c = model.coefficients(g)
            J, D, B, h, J_g, D_g, B_g, h_g = (c[k] for k in ("J", "D", "B", "h", "J_g", "D_g", "B_g", "h_g"))
        Beh = B @ eta + h
        H = J @ w + D @ deta + gd * Beh
        wxH = np.array([w[1] * H[2] - w[2] * H[1], w[2] * H[0] - w[0] * H[2], w[0] * H[1] - w[1] * H[0]])
        rw = -wxH - gd * (B @ deta) - gdd * Beh
        # elastic: eta'' + D^T w' = re
        re = (-gd * (G @ deta) - (Lam2 - (gd * gd) * K_W) @ eta + (gd * gd) * f_c
              + gd * (B.T @ w) - Cd * deta)
        if gdd != 0.0:
            re -= gdd * (0.5 * (G @ eta) + g10)
        if fo:
            rw -= gd * (J_g @ w + D_g @ deta) + (gd * gd) * (B_g @ eta + h_g)
            re -= gd * (D_g.T @ w)
        if torque is not None:
            rw = rw + torque(t, x)
        # [[J, D], [D^T, I]] [w'; eta''] = [rw; re]  (Schur complement on the 3x3 block)
        dw = np.linalg.solve(J - D @ D.T, rw - D @ re)
        out = np.empty_like(x)
        out[0] = 0.5 * (-q1 * w[0] - q2 * w[1] - q3 * w[2])
        out[1] = 0.5 * (q0 * w[0] + q2 * w[2] - q3 * w[1])
        out[2] = 0.5 * (q0 * w[1] + q3 * w[0] - q1 * w[2])
        out[3] = 0.5 * (q0 * w[2] + q1 * w[1] - q2 * w[0])
        out[4:7] = dw
        out[7:7 + N] = deta
        out[7 + N:] = re - D.T @ dw
        return out

    return f


def kinetic_energy(model: SpacecraftModel, g: float, gd: float, w, eta, deta) -> float:
    """The model's kinetic energy (module docstring), including T0 = 1/2 g'^2 sum e_s^T J_h e_s."""
    c = model.coefficients(g, derivatives=False)
    w, eta, deta = (np.asarray(a, float) for a in (w, eta, deta))
    T0 = 0.5 * gd * gd * sum((p.P @ E_X) @ p.J_h @ (p.P @ E_X) for p in model.parts)
    return float(0.5 * w @ c["J"] @ w + w @ (c["D"] @ deta + gd * (c["B"] @ eta + c["h"]))
                 + 0.5 * deta @ deta - 0.5 * gd * eta @ model.G @ deta + 0.5 * gd * gd * eta @ model.K_W @ eta
                 + gd * gd * model.f_c @ eta + gd * model.g10 @ deta + T0)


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
    """A nested dict read like an :class:`flexsc.artefacts.Artefact` (``art['a/b']``)."""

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


def angular_momentum_body(model: SpacecraftModel, x: np.ndarray, g: float, gd: float) -> np.ndarray:
    """H = dT/dw = J w + D eta' + gamma'(B eta + h) about o in body axes (consistent with T)."""
    N = model.N
    c = model.coefficients(g, derivatives=False)
    w, eta, deta = x[4:7], x[7:7 + N], x[7 + N:]
    return c["J"] @ w + c["D"] @ deta + gd * (c["B"] @ eta + c["h"])


def momentum_inertial(model: SpacecraftModel, t: np.ndarray, X: np.ndarray, gamma) -> np.ndarray:
    """Inertial angular momentum R(q) H along a trajectory X (nt, 4+3+2N)."""
    out = np.empty((len(t), 3))
    for k, (tk, x) in enumerate(zip(t, X)):
        g, gd, _ = gamma(tk)
        q = x[:4] / np.linalg.norm(x[:4])
        out[k] = quat_to_dcm(q) @ angular_momentum_body(model, x, g, gd)
    return out


def static_tip_initial(model: SpacecraftModel, deflection: float, direction: int = 2,
                       pattern: str = "antisymmetric") -> np.ndarray:
    """Initial modal coordinates of a quasi-static tip deflection: the static shape under a
    tip force along wing axis ``direction`` (eta = Lambda^-2 tip^T F), scaled so that wing
    1's tip moves ``deflection`` (m).  For two wings: ``antisymmetric`` (the second wing
    deflected -deflection in its own frame, the shape that couples with the attitude),
    ``symmetric`` or ``single``."""
    eta = np.zeros(model.N)
    signs = {"antisymmetric": [1.0, -1.0], "symmetric": [1.0, 1.0], "single": [1.0, 0.0]}[pattern]
    for k, (p, sl) in enumerate(zip(model.parts, model._slices)):
        sgn = signs[k] if k < 2 else 0.0
        eta[sl] = sgn * p.tip[direction] / model.omega[sl] ** 2
    d1 = model.tip_displacement(eta, 0)[direction]
    if abs(d1) < 1e-300:
        raise ValueError("the tip point has no displacement along the chosen direction in these modes")
    return eta * (deflection / d1)


@dataclass
class SimResult:
    t: np.ndarray
    X: np.ndarray
    gamma: np.ndarray
    H_inertial: np.ndarray
    euler: np.ndarray
    tip: np.ndarray
    nfev: int
    seconds: float


def simulate(model: SpacecraftModel, *, rate: float, duration: float, order: int, eta0: np.ndarray,
             q0=(1.0, 0.0, 0.0, 0.0), w0=(0.0, 0.0, 0.0), gamma0: float = 0.0, output_step: float = 0.02,
             method: str = "DOP853", rtol: float = 1e-10, atol: float = 1e-12, torque=None,
             fast: bool = True) -> SimResult:
    """Integrate the nonlinear model (solve_ivp) at constant wing rate ``rate`` (rad/s)."""
    import time
    from scipy.integrate import solve_ivp

    gam = _profile(gamma0, rate)
    f = rhs_factory(model, gam, order=order, torque=torque, fast=fast)
    N = model.N
    x0 = np.concatenate([np.asarray(q0, float), np.asarray(w0, float), np.asarray(eta0, float), np.zeros(N)])
    t_eval = np.arange(0.0, duration + 0.5 * output_step, output_step)
    t_eval = t_eval[t_eval <= duration]
    t0 = time.perf_counter()
    sol = solve_ivp(f, (0.0, duration), x0, method=method, t_eval=t_eval, rtol=rtol, atol=atol)
    sec = time.perf_counter() - t0
    if not sol.success:
        raise RuntimeError(f"integration failed: {sol.message}")
    X = sol.y.T
    Hn = momentum_inertial(model, sol.t, X, gam)
    qn = X[:, :4] / np.linalg.norm(X[:, :4], axis=1, keepdims=True)
    eul = dcm_to_euler321(quat_to_dcm(qn))
    tip = model.tip_displacement(X[:, 7:7 + N], 0)
    return SimResult(t=sol.t, X=X, gamma=gamma0 + rate * sol.t, H_inertial=Hn, euler=eul, tip=tip,
                     nfev=int(sol.nfev), seconds=sec)


# ------------------------------------------------------------------ artefact round trip
_PART_UNITS = {"P": ("1", "mounting rotation (body -> wing frame at gamma = 0)"),
               "r": ("m", "hinge position r_os in body axes"),
               "mass": ("kg", "mass"), "S": ("kg m", "first moment about the hinge, wing axes"),
               "J_h": ("kg m^2", "inertia about the hinge, wing axes"),
               "C": ("kg^0.5", "translational coupling int phi dm (wing axes)"),
               "Dh": ("kg^0.5 m", "rotational coupling about the hinge int rho x phi dm (wing axes)"),
               "E": ("kg^0.5 m", "d(J_h e_s)/d eta: deformation-dependent spin momentum (D2 terms)"),
               "G": ("1", "gyroscopic matrix per unit wing rate (G7 - G7^T), modal"),
               "K_W": ("1", "softening per wing rate^2 (G8), modal"),
               "f_c": ("kg^0.5 m", "centrifugal load per wing rate^2 (G9), modal"),
               "g10": ("kg^0.5 m", "int (e_s x rho).phi dm (G10), modal"),
               "tip": ("m kg^-0.5", "tip point A displacement per modal coordinate (wing axes)")}


def model_to_h5(model: SpacecraftModel, gammas_deg: np.ndarray) -> dict:
    """Datasets of a system artefact: the model's blocks and its coefficients on a gamma grid."""
    from .artefacts import Q
    grid = coefficient_grid(model, np.radians(gammas_deg))
    N = model.N
    parts = {}
    for k, p in enumerate(model.parts):
        d = {key: Q(np.asarray(getattr(p, key), float), *_PART_UNITS[key]) for key in _PART_UNITS}
        d["name"] = Q(p.name, "1", "part name")
        parts[f"part_{k}"] = d
    units = {"J": "kg m^2", "D": "kg^0.5 m", "B": "kg^0.5 m", "h": "kg m^2", "C": "kg^0.5", "S": "kg m"}
    desc = {"J": "inertia matrix J(gamma) about o, body axes (Eq 2.122, 3.4)",
            "D": "rotational coupling D(gamma) (Eq 2.122, 3.5)",
            "B": "D2 per unit wing rate: spin momentum change with eta (Eq 2.127)",
            "h": "D1 per unit wing rate: the wings' spin momentum (Eq 2.127)",
            "C": "translational coupling C(gamma) (Eq 2.122)",
            "S": "first moment of the wings about o (S_s of Eq 2.122)"}
    coeff = {}
    for key in units:
        coeff[key] = Q(grid[key], units[key], desc[key] + "; leading axis gamma")
        coeff[key + "_g"] = Q(grid[key + "_g"], units[key] + "/rad",
                              "d/dgamma of " + key + ": gamma' times it is the first-order term (Eq 2.133)")
    return {
        "gamma_deg": Q(np.asarray(gammas_deg, float), "deg", "wing angle grid"),
        "coefficients": coeff,
        "modal": {"omega": Q(model.omega, "rad/s", "cantilever circular frequencies of the coordinates"),
                  "frequency_hz": Q(model.omega / (2 * np.pi), "Hz", "cantilever frequencies"),
                  "zeta": Q(model.zeta, "1", "modal damping ratios"),
                  "mode_types": Q(list(model.mode_types), "1", "type of each coordinate"),
                  "labels": Q(list(model.labels), "1", "label of each coordinate")},
        "J_fixed": Q(model.J_fixed, "kg m^2", "platform (and, book set, the constant part of Eq 3.4)"),
        "parts": parts,
        "n_modes": Q(N, "1", "modal coordinates"),
    }


def model_from_artefact(art) -> SpacecraftModel:
    """Rebuild the model written by :func:`model_to_h5`."""
    parts = []
    k = 0
    while f"parts/part_{k}" in art:
        d = art[f"parts/part_{k}"]
        kw = {key: np.asarray(d[key], float) for key in _PART_UNITS}
        kw["mass"] = float(kw["mass"])
        parts.append(Part(name=str(d["name"]), **kw))
        k += 1
    return SpacecraftModel(J_fixed=np.asarray(art["J_fixed"], float), parts=parts,
                           omega=np.asarray(art["modal/omega"], float),
                           mode_types=list(art["modal/mode_types"]), labels=list(art["modal/labels"]),
                           zeta=np.asarray(art["modal/zeta"], float), name=str(art.attrs.get("parameter_set", "")))
