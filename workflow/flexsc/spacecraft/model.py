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

import numpy as np

from .kinematics import E_X, Rx, dRx, skew


MODE_TYPES = {
    "out_of_plane": "out-of-plane bending (about y_s)",
    "in_plane": "in-plane bending (about z_s)",
    "torsion": "torsion (about x_s)",
    "other": "other",
}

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

    def fast_arrays(self) -> tuple:
        """Arrays of the compiled right-hand side (flexsc.spacecraft.fast): the harmonics
        F (9 + 6N + 3, 5) of J, D, B, h (row-major, the order of :meth:`fast_coefficients`),
        G, K_W, f_c, g10, the squared frequencies and the damping 2 zeta omega, each a
        contiguous float64 array."""
        assert self.zeta is not None            # __post_init__ replaces the default None by zeros
        c = np.ascontiguousarray
        return (c(self._F, dtype=float), c(self.G, dtype=float), c(self.K_W, dtype=float),
                c(self.f_c, dtype=float), c(self.g10, dtype=float), c(self.omega ** 2, dtype=float),
                c(2 * self.zeta * self.omega, dtype=float))

    def harmonic_coefficients(self, g) -> dict:
        """J (..., 3, 3), D, B (..., 3, N) and h (..., 3) at an array of angles from the fitted
        harmonics (vectorised :meth:`fast_coefficients`, no derivatives)."""
        g = np.asarray(g, float)
        b = np.stack([np.ones_like(g), np.cos(g), np.sin(g), np.cos(2 * g), np.sin(2 * g)], axis=-1)
        y = b @ self._F.T
        k, N = self._cuts, self.N
        sh = g.shape
        return {"J": y[..., :9].reshape(sh + (3, 3)), "D": y[..., k[1]:k[2]].reshape(sh + (3, N)),
                "B": y[..., k[2]:k[3]].reshape(sh + (3, N)), "h": y[..., k[3]:]}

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
            Jg = np.zeros((3, 3))
            Dg = np.zeros((3, self.N))
            Bg = np.zeros((3, self.N))
            Cg = np.zeros((3, self.N))
            hg = np.zeros(3)
            Sg = np.zeros(3)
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
def _frozen_array(values) -> np.ndarray:
    a = np.array(values, dtype=float)
    a.flags.writeable = False
    return a


@dataclass(frozen=True, eq=False)
class BookParams:
    """The data of the ``book`` parameter set as printed (3.3.1-3.3.3; config ``spacecraft.book``,
    with ``spacecraft.wing.hinge_inertia`` and ``spacecraft.damping_ratio``).

    Parameters
    ----------
    J_gamma0 : array_like, (3, 3)
        Inertia J(gamma = 0) of Eq 3.4 [kg m^2].
    D_gamma0 : array_like, (3, n)
        Rotational coupling D(gamma = 0) of Eq 3.5 [kg^0.5 m].
    frequency_hz : array_like, (n,)
        Cantilever frequencies of the wing modes, Table 3.8 [Hz].
    mode_types : sequence of str, (n,)
        Type of each mode (:data:`MODE_TYPES`).
    tip_modal_displacement : array_like, (n,)
        z_s displacement of wing 1's tip per modal coordinate [m kg^-0.5]: an assumption, the
        printed data carry no mode shapes.
    hinge_inertia : array_like, (3,)
        Each wing's inertia about its hinge, wing axes (diagonal) [kg m^2] (3.3.1).
    tip_modal_displacement_y : array_like, (n,), optional
        The same for y_s (in-plane modes); zero when not given.
    damping_ratio : float, optional
        Modal damping ratio of every mode [1] (the book: zero).
    """

    J_gamma0: np.ndarray
    D_gamma0: np.ndarray
    frequency_hz: np.ndarray
    mode_types: tuple[str, ...]
    tip_modal_displacement: np.ndarray
    hinge_inertia: np.ndarray
    tip_modal_displacement_y: np.ndarray | None = None
    damping_ratio: float = 0.0

    def __post_init__(self):
        for name in ("J_gamma0", "D_gamma0", "frequency_hz", "tip_modal_displacement", "hinge_inertia"):
            object.__setattr__(self, name, _frozen_array(getattr(self, name)))
        if self.tip_modal_displacement_y is not None:
            object.__setattr__(self, "tip_modal_displacement_y", _frozen_array(self.tip_modal_displacement_y))
        object.__setattr__(self, "mode_types", tuple(str(t) for t in self.mode_types))
        object.__setattr__(self, "damping_ratio", float(self.damping_ratio))


def book_model(p: BookParams) -> SpacecraftModel:
    """The ``book`` set: Eq 3.4 (J) and Eq 3.5 (D) as printed, Table 3.8 frequencies.

    J(gamma) = J_fixed + R_x^T J_w R_x with J_w = 2 diag(hinge inertia) and J_fixed = Eq 3.4
    at gamma = 0 minus J_w; D(gamma) = R_x^T D_0 (Eq 3.5 at gamma = 0).  The spin momentum
    per unit gamma' is J_w e_x (wing centroids on the x_s axes).  ``tip`` (m per modal
    coordinate, z_s displacement of wing 1's tip) is an assumption of the config: the printed
    data carry no mode shapes; ``tip_modal_displacement_y`` likewise for y_s (in-plane modes).
    """
    Jw = 2.0 * np.diag(p.hinge_inertia)
    J0 = np.array(p.J_gamma0)
    D0 = np.array(p.D_gamma0)
    n = D0.shape[1]
    tip = np.zeros((3, n))
    tip[2] = p.tip_modal_displacement
    tip[1] = np.zeros(n) if p.tip_modal_displacement_y is None else p.tip_modal_displacement_y
    z = np.zeros((3, n))
    part = Part(P=np.eye(3), r=np.zeros(3), mass=0.0, S=np.zeros(3), J_h=Jw, C=z.copy(), Dh=D0,
                E=z.copy(), G=np.zeros((n, n)), K_W=np.zeros((n, n)), f_c=np.zeros(n),
                g10=D0[0].copy(), tip=tip, name="wings (book Eq 3.5)")
    # g10 = e_x . int rho x phi dm = row x of D_h (torsion modes); enters only with gamma''
    return SpacecraftModel(J_fixed=J0 - Jw, parts=[part],
                           omega=2 * np.pi * np.array(p.frequency_hz),
                           mode_types=list(p.mode_types),
                           labels=[f"{k + 1}" for k in range(n)],
                           zeta=np.asarray(p.damping_ratio), name="book")
