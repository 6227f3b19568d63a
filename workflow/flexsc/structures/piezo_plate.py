"""MFC piezo patches bonded on the hub-plate (book 6.4.3, Table 6.3; testbed Table 7.1).

The plate of :mod:`flexsc.structures.hub_plate` is a clamped (at the yoke) aluminium plate
whose first out-of-plane modes are known on the FE mesh.  Patches of Macro Fiber Composite
M-8514-P1 (85 x 14 x 0.3 mm; E 30.336 GPa, nu 0.31, rho 5440 kg/m^3, d33 460 pC/N,
d31 -210 pC/N, Table 6.3) are bonded near the root with their fibres along the plate axis x.

Model (the book only says "the stiffness and the mass of the piezoelectric layers are
incorporated into the model", 6.4.3):

* Mass and stiffness: a Rayleigh-Ritz correction in the basis of the bare plate's modes
  phi_i (mass-normalised, frequencies omega_i).  Each patch is a thin layer of areal density
  rho_p t_p and bending stiffness about the plate mid-plane
  D_p = E_p / (1 - nu_p^2) * t_p (z_c^2 + t_p^2 / 12), z_c = (h + t_p)/2, added over its
  footprint:
      M_r = I + rho_p t_p int phi_i phi_j dA,
      K_r = Omega^2 + D_p int [w_xx w_xx + w_yy w_yy + nu (w_xx w_yy + w_yy w_xx) + 2 (1 - nu) w_xy w_xy] dA
  (isotropic approximation of the orthotropic MFC layer).  The generalised eigenproblem
  K_r u = w^2 M_r u gives the new modes psi = Phi U (U^T M_r U = I); D, tip and root strain
  are transformed with U, and the patches' own contribution to D (rho_p t_p int (r0 + x)
  phi dA) and to J_total is added.
* Actuation (d33, interdigitated electrodes of pitch p): the field is V / p along the fibres,
  the blocked fibre stress sigma_a = E_p d33 V / p, and the induced-strain (uniform strain,
  perfect bond) model gives the virtual work of the patch on mode i
      f_i / V = s E_p d33 / p * t_p z_c * int_patch u_i,xx dA,
  u the TANGENTIAL displacement (-z, the direction in which a positive hub rotation moves the
  plate, the convention of :mod:`flexsc.structures.hub_plate`), s = +1 for a patch on the +z
  face, -1 on the -z face (the strain of the +z face is +z_c u_xx).  This is the modal force per volt of
  Eq 6.58 (B_a).  Patches of one channel share a voltage (wired in parallel).
* Sensor: the root strain gauge (collocated with the patches, 7.2); its modal row is the
  hub-plate's ``root_strain`` (surface strain per unit modal coordinate) transformed by U.

All geometry is in the plate frame: x from the clamped root (m), y across the width from
the mid-line (m), z out of plane.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg as la

__all__ = ["MFC", "PatchSite", "PlateModes", "PiezoHubPlate", "add_patches", "plate_modes_from_grid",
           "plate_modes_from_fe", "patch_mass"]


@dataclass(frozen=True)
class MFC:
    """One MFC patch type (Table 6.3 defaults are M-8514-P1; pitch: the maker's P1 IDE pitch)."""

    length: float = 0.085        # m, along the fibres (plate x)
    width: float = 0.014         # m
    thickness: float = 0.3e-3    # m
    E: float = 30.336e9          # Pa
    nu: float = 0.31
    rho: float = 5440.0          # kg/m^3
    d33: float = 460e-12         # C/N = m/V
    d31: float = -210e-12        # C/N (not used by the d33 patch model; kept for the record)
    pitch: float = 0.5e-3        # m, interdigitated electrode pitch (not in the book)

    @property
    def areal_density(self) -> float:
        return self.rho * self.thickness


@dataclass(frozen=True)
class PatchSite:
    """Where a patch sits: root-side edge x0 (m from the clamped root), centre y_c (m from the
    mid-line), face +1 (top, +z) or -1 (bottom), voltage channel."""

    x0: float
    y_c: float
    face: int = 1
    channel: int = 0


@dataclass(frozen=True)
class PlateModes:
    """The bare plate's basis modes as smooth fields on the plate (for the patch integrals)."""

    x: np.ndarray                # (nx,) m
    y: np.ndarray                # (ny,) m
    w: np.ndarray                # (n_basis, nx, ny) tangential (-z) displacement per unit modal coordinate
    omega: np.ndarray            # (n_basis,) rad/s
    D: np.ndarray                # (n_basis,) kg^0.5 m
    tip: np.ndarray              # (n_basis,) m per unit modal coordinate
    root_strain: np.ndarray      # (n_basis,) 1 per unit modal coordinate
    thickness: float             # m, plate thickness h
    r0: float                    # m, root offset from the hub axis
    J_total: float               # kg m^2, rigid inertia of hub + yoke + bare plate
    zeta: float = 0.01

    def splines(self):
        from scipy.interpolate import RectBivariateSpline

        return [RectBivariateSpline(self.x, self.y, wi, kx=3, ky=3, s=0) for wi in self.w]


def plate_modes_from_grid(x, y, w, omega, D, tip, root_strain, thickness, r0, J_total, zeta=0.01) -> PlateModes:
    return PlateModes(np.asarray(x, float), np.asarray(y, float), np.asarray(w, float), np.asarray(omega, float),
                      np.asarray(D, float), np.asarray(tip, float), np.asarray(root_strain, float),
                      float(thickness), float(r0), float(J_total), float(zeta))


def plate_modes_from_fe(xyz, w_nodes, omega, D, tip, root_strain, thickness, r0, J_total, zeta=0.01,
                        decimals: int = 9) -> PlateModes:
    """From FE node coordinates (n_nodes, 3; x from the root, y across) and the modal tangential
    displacements u = -w at the nodes (n_nodes, n_basis) of a structured (tensor-product) mesh."""
    xyz = np.asarray(xyz, float)
    xs = np.unique(np.round(xyz[:, 0], decimals))
    ys = np.unique(np.round(xyz[:, 1], decimals))
    if xs.size * ys.size != xyz.shape[0]:
        raise ValueError(f"plate mesh is not a tensor-product grid: {xyz.shape[0]} nodes, "
                         f"{xs.size} x {ys.size} distinct coordinates")
    ix = np.searchsorted(xs, np.round(xyz[:, 0], decimals))
    iy = np.searchsorted(ys, np.round(xyz[:, 1], decimals))
    w_nodes = np.asarray(w_nodes, float)
    grid = np.zeros((w_nodes.shape[1], xs.size, ys.size))
    grid[:, ix, iy] = w_nodes.T
    return plate_modes_from_grid(xs, ys, grid, omega, D, tip, root_strain, thickness, r0, J_total, zeta)


@dataclass(frozen=True)
class PiezoHubPlate:
    """Hub-plate with the patches: the single-axis model of Eq 6.58 / 6.63,

        J theta'' + D^T eta'' = tau,   D theta'' + eta'' + 2 zeta Omega eta' + Omega^2 eta = B_a V.
    """

    J_total: float
    omega: np.ndarray            # (n,) rad/s (with the patches)
    D: np.ndarray                # (n,)
    tip: np.ndarray              # (n,) m per unit eta
    root_strain: np.ndarray      # (n,) gauge strain per unit eta (B_s of the gauge)
    B_a: np.ndarray              # (n, n_channels) modal force per volt, kg^0.5 m s^-2 / V
    zeta: float
    patch_mass: float = 0.0      # kg, all patches
    omega_bare: np.ndarray | None = None

    @property
    def n(self) -> int:
        return self.omega.size

    def truncated(self, n: int) -> "PiezoHubPlate":
        return replace(self, omega=self.omega[:n], D=self.D[:n], tip=self.tip[:n], root_strain=self.root_strain[:n],
                       B_a=self.B_a[:n], omega_bare=None if self.omega_bare is None else self.omega_bare[:n])

    def with_damping(self, zeta: float) -> "PiezoHubPlate":
        return replace(self, zeta=float(zeta))

    def with_frequency_scale(self, scale: float) -> "PiezoHubPlate":
        """Every plate frequency times ``scale`` (a stiffness error E -> scale^2 E; mode shapes,
        D and B_a unchanged): the off-design plants of the 7.3 sensitivity study."""
        if not scale > 0:
            raise ValueError(f"frequency scale must be > 0, got {scale}")
        return replace(self, omega=self.omega * float(scale),
                       omega_bare=None if self.omega_bare is None else self.omega_bare * float(scale))

    def mass_matrix(self) -> np.ndarray:
        n = self.n
        M = np.eye(n + 1)
        M[0, 0] = self.J_total
        M[0, 1:] = self.D
        M[1:, 0] = self.D
        return M

    def state_space(self, drag: float = 0.0):
        """(A, B) on x = [theta; eta; theta'; eta'], inputs u = [tau; V (n_channels)];
        ``drag`` a viscous torque -c theta' on the hub (N m s/rad)."""
        n, nc = self.n, self.B_a.shape[1]
        M = self.mass_matrix()
        K = np.diag(np.r_[0.0, self.omega**2])
        C = np.diag(np.r_[drag, 2 * self.zeta * self.omega])
        F = np.zeros((n + 1, 1 + nc))
        F[0, 0] = 1.0
        F[1:, 1:] = self.B_a
        Mi = np.linalg.inv(M)
        A = np.block([[np.zeros((n + 1, n + 1)), np.eye(n + 1)], [-Mi @ K, -Mi @ C]])
        B = np.vstack([np.zeros((n + 1, 1 + nc)), Mi @ F])
        return A, B


def patch_mass(mfc: MFC, sites) -> float:
    return len(sites) * mfc.areal_density * mfc.length * mfc.width


def _patch_quadrature(mfc: MFC, site: PatchSite, n_gx: int = 8, n_gy: int = 4):
    gx, wx = np.polynomial.legendre.leggauss(n_gx)
    gy, wy = np.polynomial.legendre.leggauss(n_gy)
    xs = site.x0 + (gx + 1) / 2 * mfc.length
    ys = site.y_c + gy / 2 * mfc.width
    W = np.outer(wx * mfc.length / 2, wy * mfc.width / 2)
    return xs, ys, W


def add_patches(pm: PlateModes, mfc: MFC, sites, n_modes: int) -> PiezoHubPlate:
    """The hub-plate with ``sites`` patches of type ``mfc``; the first ``n_modes`` modes kept
    (Rayleigh-Ritz in all the basis modes of ``pm``)."""
    sites = list(sites)
    nb = pm.omega.size
    if n_modes > nb:
        raise ValueError(f"n_modes {n_modes} > {nb} basis modes")
    L, hw = pm.x.max(), 0.5 * (pm.y.max() - pm.y.min())
    for k, s in enumerate(sites):
        if s.x0 < pm.x.min() - 1e-12 or s.x0 + mfc.length > L + 1e-12 or abs(s.y_c) + mfc.width / 2 > hw + 1e-12:
            raise ValueError(f"patch {k} ({s}) does not lie on the plate (length {L} m, half width {hw} m)")
        if s.face not in (1, -1):
            raise ValueError(f"patch {k}: face must be +1 or -1, got {s.face}")
    h, tp = pm.thickness, mfc.thickness
    zc = 0.5 * (h + tp)
    Dp = mfc.E / (1 - mfc.nu**2) * tp * (zc**2 + tp**2 / 12)
    e_act = mfc.E * mfc.d33 / mfc.pitch * tp * zc          # induced moment per unit width per volt
    n_ch = 1 + max((s.channel for s in sites), default=0)
    spl = pm.splines()
    dM = np.zeros((nb, nb))
    dK = np.zeros((nb, nb))
    dD = np.zeros(nb)
    dJ = 0.0
    Ba = np.zeros((nb, n_ch))
    for s in sites:
        xs, ys, W = _patch_quadrature(mfc, s)
        w = np.array([f(xs, ys) for f in spl])               # (nb, gx, gy)
        wxx = np.array([f(xs, ys, dx=2) for f in spl])
        wyy = np.array([f(xs, ys, dy=2) for f in spl])
        wxy = np.array([f(xs, ys, dx=1, dy=1) for f in spl])
        mu = mfc.areal_density
        dM += mu * np.einsum("igh,jgh,gh->ij", w, w, W)
        nu = mfc.nu
        dK += Dp * (np.einsum("igh,jgh,gh->ij", wxx, wxx, W) + np.einsum("igh,jgh,gh->ij", wyy, wyy, W)
                    + nu * (np.einsum("igh,jgh,gh->ij", wxx, wyy, W) + np.einsum("igh,jgh,gh->ij", wyy, wxx, W))
                    + 2 * (1 - nu) * np.einsum("igh,jgh,gh->ij", wxy, wxy, W))
        r = pm.r0 + xs
        dD += mu * np.einsum("igh,g,gh->i", w, r, W)
        dJ += mu * float(np.einsum("g,gh->", r**2, W))
        Ba[:, s.channel] += s.face * e_act * np.einsum("igh,gh->i", wxx, W)
    Mr = np.eye(nb) + dM
    Kr = np.diag(pm.omega**2) + dK
    lam, U = la.eigh(Kr, Mr)
    U = U[:, :n_modes]
    # sign convention: keep each new mode's dominant basis component positive
    U = U * np.sign(U[np.abs(U).argmax(axis=0), np.arange(n_modes)])
    if np.any(lam[:n_modes] <= 0):
        raise RuntimeError("patched plate has a non-positive eigenvalue")
    return PiezoHubPlate(J_total=pm.J_total + dJ, omega=np.sqrt(lam[:n_modes]), D=U.T @ (pm.D + dD),
                         tip=U.T @ pm.tip, root_strain=U.T @ pm.root_strain, B_a=U.T @ Ba, zeta=pm.zeta,
                         patch_mass=patch_mass(mfc, sites), omega_bare=pm.omega[:n_modes].copy())
