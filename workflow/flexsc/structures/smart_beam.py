"""Spinning smart beam: PZT patches on the 7-DOF spinning beam (book 2.3.2, Eq 2.67-2.87).

Each patch (length l_p, width b, thickness t_p, Young's modulus E_p, density rho_p) is bonded
flat on one face of the host beam: face ``z`` (normal along z, it bends with w and adds to
EI_y) or face ``y`` (bends with v, adds to EI_z), on the positive or negative side.

* Mass (Eq 2.68-2.70): the patch mass per length m_p = rho_p b t_p is added over the patch
  length, with the translational, spin-softening and Coriolis terms of the beam (Eq 2.44-2.46)
  and the eccentric coupling of its own centroid (p_y, p_z) measured from the shear centre;
  its polar moment about the shear centre m_p (p_y^2 + p_z^2 + (b^2 + t_p^2)/12) is added to
  the torsional inertia.  (The book keeps only the beam's eccentricity in Eq 2.68; using the
  patch's own offset is the consistent generalisation and equals it on a z face.)
* Stiffness (Eq 2.72-2.74): k_p = E_p b t_p (z_s^2 + z_s t_p + t_p^2/3) int N''^T N'' dx,
  z_s the distance from the bending neutral axis to the bonded surface.
* Electromechanics (Eq 2.75-2.78): with V = t_p E_3 the generalised force of an actuator is
  chi^T V with chi = -e31 b (z_s + t_p/2) int_{l_p} N''(x) dx (a uniform moment
  e31 b (z_s + t_p/2) V over the patch), and a sensor's voltage is V_s = gamma^-1 chi q
  with its capacitance gamma = eps33 b l_p / t_p (Eq 2.78, 2.82-2.83).
* Partial elements: a patch need not coincide with an element; the integrals are taken over
  the overlap of patch and element by Gauss-Legendre quadrature (exact for the polynomials).

The host beam geometry the book does not print (distance to the bonded surface) defaults to
the radius of the slit circular tube of Example III, R = e_y / 2 (shear centre of a thin slit
tube at 2R from its centre), see config ``smart_beam.patch.surface_distance``.
The permittivity eps33 is not in Table 4.1: a typical PZT value is configured.

Reduced complex-mode model (Eq 2.84-2.87): the first n pairs of complex modes of
M q'' + (D + Omega G1) q' + (K0 - Omega^2 K_Omega) q = P + chi_a^T u, with the partners
set to the exact complex conjugates, so that x = [x_1..n; x*_1..n],
A = diag(lam, lam*), B = Psi_c^T [0; chi_a^T] (rows n..2n-1 the conjugates of rows 0..n-1)
and V_s = C x with C = gamma^-1 chi_s Phi_c(displacement rows).  A real input then gives a
conjugate-structured state and real outputs exactly.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
from threadpoolctl import threadpool_limits

from ..fe.beam import (NDOF, BeamMatrices, BeamSection, add_bending, add_inertia, assemble, bending_dofs,
                      build_mesh)
from ..modal.complex_modes import complex_modes, first_order_matrices

__all__ = ["Patch", "PatchMaterial", "SmartBeamSpec", "SmartBeam", "ReducedModel", "build_smart_beam", "host_frequencies",
           "spin_frequencies",
           "modal_damping", "reduced_model", "real_modal_basis", "tip_dofs",
           "DAMPING_MODELS", "complex_modal_damping", "spinning_modal_damping", "damping_ratios", "damped_model"]

#: how the structural damping ratio enters (config ``smart_beam.ppf.damping_model``):
#: ``nonspinning``: modal damping of the non-spinning modes, D = M Phi diag(2 zeta omega) Phi^T M
#: (the damping coefficients keep their Omega = 0 values, so the ratios change with the spin);
#: ``complex_reduced``: ratio zeta on every retained complex mode at the operating speed, set on
#: the eigenvalues of the undamped reduced complex-mode model (Eq 2.62-2.64 with damped lam_r);
#: ``complex_full``: its full-model equivalent, a real symmetric D = M Phi diag(c) Phi^T M whose
#: coefficients c make the FE model's complex modes at the operating speed have the ratio zeta;
#: ``complex_rate``: the book's 0.005 read as a decay rate, Re(lam_r) = -0.005 1/s on every
#: retained complex mode of the reduced model (the same envelope decay exp(-0.005 t) for all);
#: ``complex_rate_full``: its full-model equivalent (D = M Phi diag(c) Phi^T M as for
#: ``complex_full``, target ratios 0.005 / omega_r; close to mass-proportional D = 0.01 M).
DAMPING_MODELS = ("nonspinning", "complex_reduced", "complex_full", "complex_rate", "complex_rate_full")

_GAUSS = np.polynomial.legendre.leggauss(5)


@dataclass(frozen=True)
class Patch:
    name: str
    role: str          # "actuator" | "sensor"
    face: str          # "y" | "z"
    side: int          # +1 | -1
    x_start: float     # m, from the root


@dataclass(frozen=True)
class PatchMaterial:
    """The PZT patches' geometry and material (4.2.3.1, Table 4.1), SI units."""

    length: float            # m, along the beam
    width: float             # m
    thickness: float         # m
    E: float                 # Pa, Young's modulus
    rho: float               # kg/m^3
    e31: float               # C/m^2, piezoelectric stress constant (Eq 2.75)
    eps33: float             # F/m, permittivity (Eq 2.78)
    surface_distance: float  # m, bending neutral axis to the bonded surface
    d31: float | None = None       # m/V, not used by the model (Table 4.1)
    max_field: float | None = None  # V/m, largest field (Table 4.1)


@dataclass(frozen=True)
class SmartBeamSpec:
    """What the FE model of the smart beam is built from (Eq 2.69-2.81): the host beam's section
    and length, its mesh, the patch material and the patch layout."""

    section: BeamSection
    L: float                 # m
    n_elements: int
    patch: PatchMaterial
    patches: tuple[Patch, ...]


@dataclass
class SmartBeam:
    mesh: object
    mats: BeamMatrices           # beam + patches
    bare: BeamMatrices           # beam alone (same mesh)
    patches: list
    chi: np.ndarray              # (n_patches, N) electromechanical coupling rows [C]
    gamma: np.ndarray            # (n_patches,) capacitances [F]
    tip: dict                    # free-DOF index of v, w, theta_x at the tip

    def rows(self, role: str, names=None) -> np.ndarray:
        idx = [i for i, p in enumerate(self.patches) if p.role == role and (names is None or p.name in names)]
        if names is not None:
            order = {n: k for k, n in enumerate(names)}
            idx.sort(key=lambda i: order[self.patches[i].name])
        return np.asarray(idx, dtype=int)


def _hermite(xi, l):
    H = np.stack([1 - 3 * xi**2 + 2 * xi**3, l * (xi - 2 * xi**2 + xi**3),
                  3 * xi**2 - 2 * xi**3, l * (-(xi**2) + xi**3)], axis=-1)
    ddH = np.stack([(-6 + 12 * xi) / l**2, (-4 + 6 * xi) / l, (6 - 12 * xi) / l**2, (-2 + 6 * xi) / l], axis=-1)
    return H, ddH


def _partial_integrals(x0, l, a, b):
    """int_a^b N^T N dx, int_a^b N''^T N'' dx and int_a^b N'' dx on the element [x0, x0 + l]."""
    g, w = _GAUSS
    x = 0.5 * (b - a) * g + 0.5 * (a + b)
    wx = 0.5 * (b - a) * w
    H, ddH = _hermite((x - x0) / l, l)
    return (np.einsum("q,qi,qj->ij", wx, H, H), np.einsum("q,qi,qj->ij", wx, ddH, ddH),
            np.einsum("q,qi->i", wx, ddH))


def build_smart_beam(spec: SmartBeamSpec) -> SmartBeam:
    """FE matrices of the beam with its patches (Eq 2.69-2.74, 2.80-2.81), chi and gamma (Eq 2.78)."""
    section, pc = spec.section, spec.patch
    mesh = build_mesh(section, spec.L, spec.n_elements, root_warping="clamped")
    bare = assemble(mesh)
    lp, bw, tp, zs = pc.length, pc.width, pc.thickness, pc.surface_distance
    Ep, rho, e31, eps = pc.E, pc.rho, pc.e31, pc.eps33
    mp = rho * bw * tp
    zbar = zs + tp / 2
    kp = Ep * bw * tp * (zs**2 + zs * tp + tp**2 / 3)
    patches = list(spec.patches)
    N = mesh.n_free
    trip: dict[str, tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]] = \
        {k: ([], [], []) for k in ("M", "G1", "K0", "K_Omega")}
    chi = np.zeros((len(patches), N))
    x = mesh.x
    for ip, p in enumerate(patches):
        a, b = p.x_start, p.x_start + lp
        py = section.e_y + (p.side * zbar if p.face == "y" else 0.0)
        pz = section.e_z + (p.side * zbar if p.face == "z" else 0.0)
        Ip = mp * (py**2 + pz**2 + (bw**2 + tp**2) / 12)
        for i, j in mesh.elements:
            lo, hi = max(a, x[i]), min(b, x[j])
            if hi - lo <= 1e-12:
                continue
            l = x[j] - x[i]
            Hm, Hs, dd = _partial_integrals(x[i], l, lo, hi)
            E = {k: np.zeros((2 * NDOF, 2 * NDOF)) for k in trip}
            add_inertia(E, mp, Ip, py, pz, Hm, section.torsion)
            # the patch bends with w (face z: strain -z w'', stiffens EI_y) or v (face y)
            plane = "w" if p.face == "z" else "v"
            add_bending(E["K0"], kp, Hs, plane)
            idx, sgn = bending_dofs(plane)
            fv = np.zeros(2 * NDOF)
            fv[idx] = -p.side * e31 * bw * zbar * dd * sgn
            edofs = np.concatenate([i * NDOF + np.arange(NDOF), j * NDOF + np.arange(NDOF)])
            free = mesh.dof_map.ravel()[edofs]
            keep = free >= 0
            rr, cc = np.meshgrid(free[keep], free[keep], indexing="ij")
            for k in trip:
                blk = E[k][np.ix_(keep, keep)]
                trip[k][0].append(rr.ravel())
                trip[k][1].append(cc.ravel())
                trip[k][2].append(blk.ravel())
            chi[ip, free[keep]] += fv[keep]
    add = {}
    for k, (r, c, v) in trip.items():
        add[k] = sp.csc_matrix((np.concatenate(v), (np.concatenate(r), np.concatenate(c))), shape=(N, N))
    mats = BeamMatrices(M=sp.csc_matrix(bare.M + add["M"]), G1=sp.csc_matrix(bare.G1 + add["G1"]),
                        K0=sp.csc_matrix(bare.K0 + add["K0"]),
                        K_Omega=sp.csc_matrix(bare.K_Omega + add["K_Omega"]), f_c=bare.f_c.copy())
    gamma = np.full(len(patches), eps * bw * lp / tp)
    return SmartBeam(mesh=mesh, mats=mats, bare=bare, patches=patches, chi=chi, gamma=gamma,
                     tip=tip_dofs(mesh))


def tip_dofs(mesh) -> dict:
    last = mesh.dof_map[-1]
    return {"v": int(last[1]), "w": int(last[2]), "theta_x": int(last[3])}


def modal_damping(mats: BeamMatrices, zeta: float) -> np.ndarray:
    """Damping matrix D = M Phi diag(2 zeta omega) Phi^T M (every non-spinning mode has the
    damping ratio zeta; Phi mass-normalised).  Dense (N x N)."""
    M, K = mats.M.toarray(), mats.K0.toarray()
    w2, Phi = la.eigh(K, M)
    MP = M @ Phi
    return (MP * (2 * zeta * np.sqrt(np.maximum(w2, 0.0)))) @ MP.T


def real_modal_basis(mats: BeamMatrices, n: int):
    """First n mass-normalised real modes of the non-spinning beam: (omega^2, Phi (N, n))."""
    w2, Phi = la.eigh(mats.K0.toarray(), mats.M.toarray(), subset_by_index=[0, n - 1])
    return w2, Phi


@dataclass
class ReducedModel:
    """x' = A x + B u + Bd f, V_s = C x, tip = Ctip x (Eq 2.86-2.87), x = [x_1..n; conj]."""

    Omega: float
    lam: np.ndarray        # (2n,)
    A: np.ndarray          # (2n, 2n) diagonal
    B: np.ndarray          # (2n, na)
    Bd: np.ndarray         # (2n, 3) tip forces in y, z and a tip torque
    C: np.ndarray          # (ns, 2n) sensor voltages
    Ctip: np.ndarray       # (3, 2n) tip v, w [m], theta_x [rad]
    Phi: np.ndarray        # (2N, 2n)
    Psi: np.ndarray        # (2N, 2n)
    biorth_error: float    # max |Psi_c^T A_fo Phi_c - I|
    actuators: list
    sensors: list

    @property
    def n(self) -> int:
        return self.lam.size // 2

    @property
    def frequency(self) -> np.ndarray:
        return np.abs(self.lam[: self.n].imag)


def reduced_model(sb: SmartBeam, *args, **kw) -> "ReducedModel":
    """See :func:`_reduced_model` (run with single-threaded BLAS: tiny dense kernels)."""
    with threadpool_limits(limits=1, user_api="blas"):
        return _reduced_model(sb, *args, **kw)


def _reduced_model(sb: SmartBeam, Omega: float, n_pairs: int, zeta: float = 0.0, actuators=None,
                  sensors=None, D=None, tol: float = 1e-10) -> ReducedModel:
    """Reduced complex-mode state space of the smart beam at spin rate Omega [rad/s].

    Raises ValueError when a retained mode is divergent (real eigenvalue pair: Omega past
    the critical speed) and when a retained mode is uncontrollable."""
    if D is None and zeta > 0:
        D = modal_damping(sb.mats, zeta)
    M, C, K = sb.mats.at_spin(Omega, None if D is None else sp.csc_matrix(D))
    w1 = np.sqrt(la.eigh(sb.mats.K0.toarray(), sb.mats.M.toarray(), eigvals_only=True, subset_by_index=[0, 0])[0])
    cm = complex_modes(M, C, K, n_pairs, sigma=-0.5 * w1, tol=tol)
    n = n_pairs
    lam1 = cm.lam[:n]
    if np.any(np.abs(lam1.imag) <= 1e-9 * np.abs(lam1)) or np.any(cm.lam.real > 1e-9 * np.abs(cm.lam)):
        raise ValueError(f"smart beam at Omega = {Omega:.6g} rad/s has a divergent mode (real eigenvalues "
                         f"{lam1[np.abs(lam1.imag) <= 1e-9 * np.abs(lam1)]}): past the critical spin speed")
    Phi1, Psi1 = cm.Phi[:, :n], cm.Psi[:, :n]
    Phi = np.hstack([Phi1, Phi1.conj()])
    Psi = np.hstack([Psi1, Psi1.conj()])
    lam = np.concatenate([lam1, lam1.conj()])
    Afo, _ = first_order_matrices(M, C, K)
    err = float(np.abs(Psi.T @ (Afo @ Phi) - np.eye(2 * n)).max())
    N = M.shape[0]
    ia = sb.rows("actuator", actuators)
    isn = sb.rows("sensor", sensors)
    Fa = np.vstack([np.zeros((N, ia.size)), sb.chi[ia].T])
    B = Psi.T @ Fa
    Fd = np.zeros((2 * N, 3))
    for k, dof in enumerate(("v", "w", "theta_x")):
        Fd[N + sb.tip[dof], k] = 1.0
    Bd = Psi.T @ Fd
    Cs = (sb.chi[isn] / sb.gamma[isn, None]) @ Phi[N:]
    Ctip = Phi[N:][[sb.tip["v"], sb.tip["w"], sb.tip["theta_x"]]]
    names_a = [sb.patches[i].name for i in ia]
    rownorm = np.abs(B[:n]).max(axis=1)
    bad = np.where(rownorm <= 1e-9 * max(rownorm.max(), 1e-300))[0]
    if bad.size:
        raise ValueError(f"modes {list(bad + 1)} are uncontrollable by the "
                          f"actuators {names_a} at Omega = {Omega} rad/s (B row is zero)")
    return ReducedModel(Omega=float(Omega), lam=lam, A=np.diag(lam), B=B, Bd=Bd, C=Cs, Ctip=Ctip, Phi=Phi,
                        Psi=Psi, biorth_error=err, actuators=names_a,
                        sensors=[sb.patches[i].name for i in isn])


def spin_frequencies(mats: BeamMatrices, Omega: float, n: int) -> np.ndarray:
    """First ``n`` rotating-frame frequencies [rad/s] of the undamped beam ``mats`` at spin rate
    Omega (complex modes, Eq 2.50-2.66).  Raises ValueError past the beam's critical speed (a real
    eigenvalue pair among the first ``n``)."""
    with threadpool_limits(limits=1, user_api="blas"):
        M, C, K = mats.at_spin(Omega, None)
        w1 = np.sqrt(la.eigh(mats.K0.toarray(), mats.M.toarray(), eigvals_only=True, subset_by_index=[0, 0])[0])
        lam = complex_modes(M, C, K, n, sigma=-0.5 * w1, tol=1e-10).lam[:n]
    if np.any(np.abs(lam.imag) <= 1e-9 * np.abs(lam)):
        raise ValueError(f"beam at Omega = {Omega:.6g} rad/s has a divergent mode: past its critical spin speed")
    return np.abs(lam.imag)


def host_frequencies(sb: SmartBeam, Omega: float, n: int) -> np.ndarray:
    """First ``n`` rotating-frame frequencies [rad/s] of the bare host beam (``sb.bare``: the beam
    without its patches, same mesh) at spin rate Omega, undamped (:func:`spin_frequencies`).

    The book's compensators of 4.3.2 follow K_c = omega_i^2 of the Example III beam itself (its
    Table 3.4 row at Omega* = 0), so the filters can be tuned to these instead of the patched
    beam's modes.  Raises ValueError past the bare beam's critical speed."""
    return spin_frequencies(sb.bare, Omega, n)


def damping_ratios(lam) -> np.ndarray:
    """Modal damping ratios -Re(lam) / |lam| of complex eigenvalues."""
    lam = np.asarray(lam)
    return -lam.real / np.abs(lam)


def complex_modal_damping(rm: ReducedModel, zeta: float, kind: str = "ratio") -> ReducedModel:
    """Reduced complex-mode model with the damping ratio ``zeta`` on every retained mode.

    ``rm`` is the undamped model (lam_r = i omega_r, Omega-dependent omega_r); the modal
    equations x_r' = lam_r x_r + Psi_r^T P (Eq 2.62-2.64) get
    lam_r = omega_r (-zeta + i sqrt(1 - zeta^2)) (and the conjugates), i.e. the ratio zeta
    of the complex mode at the operating speed, the eigenvectors (B, C) unchanged.
    ``kind="rate"``: lam_r = -zeta + i omega_r, ``zeta`` a decay rate [1/s] instead."""
    from dataclasses import replace

    if not 0.0 <= zeta < 1.0:
        raise ValueError(f"damping ratio {zeta} outside [0, 1)")
    n = rm.n
    w = np.abs(rm.lam[:n])
    if kind == "rate":
        lam1 = -zeta + 1j * rm.lam[:n].imag
    elif kind == "ratio":
        lam1 = w * (-zeta + 1j * np.sign(rm.lam[:n].imag) * np.sqrt(1.0 - zeta**2))
    else:
        raise ValueError(f"kind {kind!r}: allowed 'ratio' or 'rate'")
    lam = np.concatenate([lam1, lam1.conj()])
    return replace(rm, lam=lam, A=np.diag(lam))


def spinning_modal_damping(mats: BeamMatrices, Omega: float, zeta: float, n_match: int, n_iter: int = 6,
                           rtol: float = 1e-4, rate: bool = False):
    """Full-model equivalent of :func:`complex_modal_damping`: a real symmetric damping
    matrix D = M Phi diag(c) Phi^T M (Phi the mass-normalised non-spinning modes) with which
    the first ``n_match`` complex modes of M q'' + (D + Omega G1) q' + (K0 - Omega^2 K_Omega) q = 0
    have the damping ratio ``zeta`` (the other modes keep c_k = 2 zeta omega_k).

    For an undamped gyroscopic mode (lam = i w, right vector u) the first-order sensitivity
    gives zeta_r = u^H D u / Im(u^H (2 lam M + Omega G1) u) = sum_k c_k |Phi_k^T M u|^2 / den_r,
    a linear system for c_1..n_match; it is solved and re-solved with the targets corrected by
    the exact ratios of the damped model until they are met to ``rtol``.
    ``rate=True``: ``zeta`` is a decay rate sigma [1/s]; the targets are the ratios
    sigma / omega_r and the other modes keep c_k = 2 sigma (mass-proportional).
    Returns (D dense, c, achieved ratios of the first n_match modes)."""
    from scipy.optimize import nnls

    with threadpool_limits(limits=1, user_api="blas"):
        M, K = mats.M.toarray(), mats.K0.toarray()
        w2, Phi = la.eigh(K, M)
        w = np.sqrt(np.maximum(w2, 0.0))
        MP = M @ Phi
        Mu, Cg, Ku = mats.at_spin(Omega, None)
        sigma = -0.5 * w[0]
        cm = complex_modes(Mu, Cg, Ku, n_match, sigma=sigma, tol=1e-10)
        U = cm.displacement()
        lam0 = cm.lam[:n_match]
        den = np.array([np.imag(U[:, r].conj() @ ((2 * lam0[r] * Mu + Cg) @ U[:, r])) for r in range(n_match)])
        W = np.abs(MP.T @ U).T ** 2                         # (n_match, N): |Phi_k^T M u_r|^2
        c = 2 * zeta * (np.ones_like(w) if rate else w)
        goal = zeta / np.abs(lam0) if rate else zeta * np.ones(n_match)
        target = goal.copy()
        achieved = None
        for _ in range(n_iter):
            rhs = target * den - W[:, n_match:] @ c[n_match:]
            sol, _res = nnls(W[:, :n_match], rhs)
            c = np.concatenate([sol, c[n_match:]])
            D = (MP * c) @ MP.T
            Md, Cd, Kd = mats.at_spin(Omega, sp.csc_matrix(D))
            lam = complex_modes(Md, Cd, Kd, n_match, sigma=sigma, tol=1e-10).lam[:n_match]
            achieved = damping_ratios(lam)
            if np.abs(achieved / goal - 1).max() <= rtol:
                break
            target = target * goal / achieved
        else:
            raise RuntimeError(f"spinning_modal_damping: ratios {achieved} at Omega = {Omega} rad/s miss "
                               f"the targets {goal} by more than rtol = {rtol} after {n_iter} iterations")
    return D, c, achieved


def damped_model(sb: SmartBeam, Omega: float, n_pairs: int, damping_model: str, zeta: float,
                 D_nonspinning=None, actuators=None, sensors=None, n_match: int | None = None) -> ReducedModel:
    """Reduced complex-mode model at spin rate Omega with the structural damping ``zeta`` entering
    as ``damping_model`` (one of :data:`DAMPING_MODELS`, Eq 2.84-2.87).

    Parameters
    ----------
    sb : SmartBeam
        The beam with its patches.
    Omega : float
        Spin rate [rad/s].
    n_pairs : int
        Retained complex-mode pairs.
    damping_model : str
        ``nonspinning``: the damping matrix ``D_nonspinning`` (:func:`modal_damping` of ``zeta``
        when None) in the full model; ``complex_reduced`` / ``complex_rate``:
        :func:`complex_modal_damping` (ratio / rate) on the undamped reduced model;
        ``complex_full`` / ``complex_rate_full``: the full-model equivalent
        :func:`spinning_modal_damping` matched on the first ``n_match`` complex modes.
    zeta : float
        Damping ratio (a decay rate [1/s] for the ``*rate*`` models).
    D_nonspinning : ndarray, optional
        The non-spinning modal damping matrix, if at hand (``nonspinning`` only).
    actuators, sensors : list of str, optional
        Patch names of the inputs and outputs (all actuators / sensors when None).
    n_match : int, optional
        Complex modes whose ratio the full-model equivalents set (default ``n_pairs``).

    Returns
    -------
    ReducedModel
    """
    if damping_model == "nonspinning":
        D = modal_damping(sb.mats, zeta) if D_nonspinning is None else D_nonspinning
        return reduced_model(sb, Omega, n_pairs, D=D, actuators=actuators, sensors=sensors)
    if damping_model in ("complex_reduced", "complex_rate"):
        return complex_modal_damping(reduced_model(sb, Omega, n_pairs, actuators=actuators, sensors=sensors),
                                     zeta, "ratio" if damping_model == "complex_reduced" else "rate")
    if damping_model not in ("complex_full", "complex_rate_full"):
        raise ValueError(f"damping model {damping_model!r}: allowed {DAMPING_MODELS}")
    D, _, _ = spinning_modal_damping(sb.mats, Omega, zeta, n_pairs if n_match is None else n_match,
                                     rate=damping_model == "complex_rate_full")
    return reduced_model(sb, Omega, n_pairs, D=D, actuators=actuators, sensors=sensors)
