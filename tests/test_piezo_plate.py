"""MFC patches on the hub-plate (flexsc.structures.piezo_plate): added mass/stiffness and the
actuator influence against closed-form beam results, on a synthetic plate whose basis modes are
Euler-Bernoulli cantilever modes (uniform across the width)."""
import numpy as np
import pytest

from flexsc.structures import piezo_plate as pp

BETA_L = np.array([1.8751040687, 4.6940911330, 7.8547574382, 10.9955407349, 14.1371683910, 17.2787595320])


def beam_plate_modes(n_basis=6, L=1.5, b=0.4, h=1.4e-3, E=70e9, nu=0.3, rho=2700.0, r0=0.35, J_total=10.0,
                     x_g=0.03, zeta=0.01, nx=301, ny=9):
    """PlateModes of a cantilever strip: mass-normalised beam modes phi_i(x), uniform in y."""
    m = rho * h * b
    EI = E * b * h**3 / (12 * (1 - nu**2))
    x = np.linspace(0, L, nx)
    y = np.linspace(-b / 2, b / 2, ny)
    bl = BETA_L[:n_basis]
    beta = bl / L
    sig = (np.cosh(bl) + np.cos(bl)) / (np.sinh(bl) + np.sin(bl))

    def phi(xx, d=0):
        bx = np.outer(beta, xx)
        f = [np.cosh(bx) - np.cos(bx) - sig[:, None] * (np.sinh(bx) - np.sin(bx)),
             np.sinh(bx) + np.sin(bx) - sig[:, None] * (np.cosh(bx) - np.cos(bx)),
             np.cosh(bx) + np.cos(bx) - sig[:, None] * (np.sinh(bx) + np.sin(bx))][d]
        return f * beta[:, None]**d / np.sqrt(m * L)

    w = np.repeat(phi(x)[:, :, None], ny, axis=2)
    xq = np.linspace(0, L, 4001)
    D = np.trapezoid(m * (r0 + xq) * phi(xq), xq, axis=1)
    omega = beta**2 * np.sqrt(EI / m)
    tip = phi(np.array([L]))[:, 0]
    strain = (h / 2) * phi(np.array([x_g]), 2)[:, 0]
    return pp.plate_modes_from_grid(x, y, w, omega, D, tip, strain, h, r0, J_total, zeta), dict(
        m=m, EI=EI, phi=phi, L=L, b=b, h=h, E=E, nu=nu)


def synthetic_plant(n_modes=4, n_patches=4, **kw):
    pm, _ = beam_plate_modes(**kw)
    sites = [pp.PatchSite(x0=0.005, y_c=yc, face=1) for yc in np.linspace(-0.15, 0.15, n_patches)]
    return pp.add_patches(pm, pp.MFC(), sites, n_modes)


def test_no_patch_keeps_the_bare_plate():
    pm, _ = beam_plate_modes()
    hp = pp.add_patches(pm, pp.MFC(), [], 4)
    np.testing.assert_allclose(hp.omega, pm.omega[:4], rtol=1e-12)
    np.testing.assert_allclose(np.abs(hp.D), np.abs(pm.D[:4]), rtol=1e-12)
    assert hp.J_total == pm.J_total and hp.patch_mass == 0.0


def test_actuator_influence_is_the_slope_difference():
    """One patch on a beam-like plate: f_i/V = E d33/p t_p z_c w_p (phi_i'(x1) - phi_i'(x0)),
    the stiff-bond induced-moment result (Crawley & de Luis); the mass/stiffness shifts are small
    and positive-mass / positive-stiffness."""
    pm, a = beam_plate_modes()
    mfc = pp.MFC()
    site = pp.PatchSite(x0=0.01, y_c=0.0, face=1)
    zc = 0.5 * (a["h"] + mfc.thickness)
    e = mfc.E * mfc.d33 / mfc.pitch * mfc.thickness * zc * mfc.width
    slope = a["phi"](np.array([site.x0, site.x0 + mfc.length]), 1)
    expected = e * (slope[:, 1] - slope[:, 0])[:4]
    # the patch stiffness changes the basis slightly; compare in the bare basis via a stiffless patch
    hp0 = pp.add_patches(pm, pp.MFC(rho=1e-12, E=1e-3, d33=mfc.d33 * mfc.E / 1e-3, nu=mfc.nu), [site], 4)
    np.testing.assert_allclose(hp0.B_a[:, 0], expected, rtol=2e-3)
    # the real patch: frequencies rise a little (stiffness dominates at the root), mass added
    hp1 = pp.add_patches(pm, mfc, [site], 4)
    assert hp1.patch_mass == pytest.approx(5440 * 0.085 * 0.014 * 0.3e-3)
    assert np.all(np.abs(hp1.omega / pm.omega[:4] - 1) < 0.05)
    assert hp1.omega[0] > pm.omega[0]
    assert hp1.J_total > pm.J_total


def test_collocated_gauge_and_patch_have_the_same_sign_pattern():
    hp = synthetic_plant()
    # gauge and patch both at the root on the +z face: B_a and the gauge row agree in sign
    assert np.all(np.sign(hp.B_a[:, 0]) == np.sign(hp.root_strain))
    A, B = hp.state_space()
    assert A.shape == (10, 10) and B.shape == (10, 2)
    # rigid mode: zero eigenvalues (theta), the rest are the damped modes
    ev = np.linalg.eigvals(A)
    assert np.sum(np.abs(ev) < 1e-8) == 2


def test_patch_off_the_plate_is_refused():
    pm, _ = beam_plate_modes()
    with pytest.raises(ValueError, match="does not lie on the plate"):
        pp.add_patches(pm, pp.MFC(), [pp.PatchSite(x0=1.45, y_c=0.0)], 4)
    with pytest.raises(ValueError, match="does not lie on the plate"):
        pp.add_patches(pm, pp.MFC(), [pp.PatchSite(x0=0.0, y_c=0.199)], 4)


def test_from_fe_grid_round_trip():
    pm, _ = beam_plate_modes(nx=31, ny=5)
    X, Y = np.meshgrid(pm.x, pm.y, indexing="ij")
    xyz = np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    w_nodes = pm.w.reshape(pm.w.shape[0], -1).T
    rng = np.random.default_rng(1)
    perm = rng.permutation(xyz.shape[0])
    pm2 = pp.plate_modes_from_fe(xyz[perm], w_nodes[perm], pm.omega, pm.D, pm.tip, pm.root_strain,
                                 pm.thickness, pm.r0, pm.J_total)
    np.testing.assert_allclose(pm2.w, pm.w)


def test_patches_on_the_hub_plate_fe_artefact_layout():
    """The stage reads the hub-plate artefact layout (mesh/xyz, modes/Phi with 6 nodal DOFs); on
    the real plate FE (coarse mesh) the collocated patches and gauge share their sign pattern and
    the patches stiffen the plate by well under 5 %."""
    from flexsc.io.artefacts import Artefact
    from flexsc.stages import coupling as stc
    from flexsc.structures import hub_plate as H
    spec = H.PlateSpec(length=1.5, width=0.4, thickness=1.4e-3, E=70e9, nu=0.3, rho=2700.0)
    hp, d = H.build_hub_plate(spec, 16, 4, J_hub=7.33, J_yoke=0.0, J_target=10.0, n_modes=4, n_eig=12)
    art = Artefact(data={"mesh": {"xyz": d["mesh"].xyz}, "modes": {"Phi": d["Phi_all"][:, d["keep"]]},
                         "omega": hp.omega, "D": hp.D, "tip": hp.tip, "root_strain": hp.root_strain,
                         "r0": d["r0"], "J_total": hp.J_total, "zeta": hp.zeta}, attrs={})
    pm = stc.plate_modes_from_artefact(art, 4, thickness=1.4e-3)
    assert pm.zeta == hp.zeta                  # the plate's damping is the artefact's (hub_plate.damping_ratio)
    sites = [pp.PatchSite(x0=0.005, y_c=yc) for yc in (-0.15, -0.05, 0.05, 0.15)]
    plant = pp.add_patches(pm, pp.MFC(), sites, 4)
    assert np.all(np.sign(plant.B_a[:, 0]) == np.sign(plant.root_strain))
    assert np.all((plant.omega / hp.omega > 1.0) & (plant.omega / hp.omega < 1.05))
    np.testing.assert_allclose(np.abs(plant.D), np.abs(hp.D), rtol=0.02)
