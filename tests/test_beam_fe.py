"""Spinning-beam FE model (book 2.3.1.3): matrix structure, exact laws, analytic solver."""
from dataclasses import replace

import numpy as np
import pytest

from conftest import EXAMPLES, SYMMETRIC
from flexsc.fe import beam_analytic as ba
from flexsc.fe.beam import assemble, build_mesh, element_matrices, omega0
from flexsc.modal.complex_modes import complex_modes
from flexsc.modal.spin_sweep import lowest_frequency

BETA = [1.875104068712, 4.694091132974, 7.854757438238]


def _modes(section, L, n_el, omega_star=0.0, n=6, root_warping="clamped"):
    mesh = build_mesh(section, L, n_el, root_warping=root_warping)
    mats = assemble(mesh)
    w0 = omega0(section, L)
    sigma = -0.5 * lowest_frequency(mats)
    return complex_modes(*mats.at_spin(omega_star * w0), n, sigma=sigma), w0


@pytest.mark.parametrize("name", ["example_1", "example_3"])
def test_matrix_symmetries(name):
    section, L = EXAMPLES[name]
    mats = assemble(build_mesh(replace(section, EA=1e7), L, 12))
    for X in (mats.M, mats.K0, mats.K_Omega):
        assert abs(X - X.T).max() <= 1e-14 * abs(X).max()
    assert abs(mats.G1 + mats.G1.T).max() <= 1e-14 * abs(mats.G1).max()
    assert abs(mats.G1).max() > 0
    # clamped beam: M and K0 positive definite
    for X in (mats.M, mats.K0):
        assert np.linalg.eigvalsh(X.toarray()).min() > 0


def test_element_rigid_body_motions_are_strain_free():
    section, _ = EXAMPLES["example_1"]
    section = replace(section, EA=1e7)
    l = 0.3
    K = element_matrices(section, l)["K0"]
    M = element_matrices(section, l)["M"]
    # node DOFs: u, v, w, theta_x, theta_y, theta_z, warp; node j at x = l
    rigid = {
        "u": np.r_[1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0],
        "v": np.r_[0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0],
        "w": np.r_[0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0],
        "twist": np.r_[0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0],
        "rot_z": np.r_[0, 0, 0, 0, 0, 1, 0, 0, l, 0, 0, 0, 1, 0],     # v = x, theta_z = v' = 1
        "rot_y": np.r_[0, 0, 0, 0, 1, 0, 0, 0, 0, -l, 0, 1, 0, 0],    # w = -x, theta_y = -w' = 1
    }
    for name, r in rigid.items():
        assert abs(r @ K @ r) < 1e-9, name
    # kinetic energy of a rigid translation: the element's mass
    for name in ("u", "v", "w"):
        assert rigid[name] @ M @ rigid[name] == pytest.approx(section.m * l, rel=1e-12)
    # a rigid twist of the eccentric section: I_s l
    assert rigid["twist"] @ M @ rigid["twist"] == pytest.approx(section.I_s * l, rel=1e-12)


def test_cantilever_bending_frequencies():
    section, L = SYMMETRIC
    cm, w0 = _modes(replace(section, EI_y=2 * section.EI_z), L, 50, n=6)
    f = np.sort(cm.frequency)
    expected = np.sort([b**2 * np.sqrt(EI / (section.m * L**4)) for b in BETA for EI in (2 * section.EI_z, section.EI_z)])
    np.testing.assert_allclose(f, expected[:6], rtol=1e-6)


@pytest.mark.parametrize("s", [0.0, 0.7, 2.0, 3.5, 4.0, 6.0])
def test_symmetric_beam_exact_spin_law(s):
    """EI_y = EI_z, no eccentricity: rotating-frame frequencies are exactly |omega_n -+ Omega|."""
    section, L = SYMMETRIC
    cm, w0 = _modes(section, L, 50, omega_star=s, n=4)
    got = np.sort(cm.frequency / w0)
    b2 = np.array(BETA[:2]) ** 2
    expected = np.sort(np.abs(np.concatenate([b2 - s, b2 + s])))
    np.testing.assert_allclose(got, expected[:4], rtol=2e-6, atol=2e-6)
    assert cm.stable().all()   # equal stiffnesses: no divergence band


@pytest.mark.parametrize("name,omega_star", [("example_1", 0.0), ("example_2", 0.0), ("example_3", 0.0),
                                              ("example_3", 1.0), ("example_1", 1.5), ("example_2", 2.0)])
def test_fe_matches_analytic_solver(name, omega_star):
    section, L = EXAMPLES[name]
    cm, w0 = _modes(section, L, 50, omega_star=omega_star, n=5)
    exact = ba.natural_frequencies(EI_y=section.EI_y, EI_z=section.EI_z, GJ=section.GJ, EGamma=section.EGamma,
                                   I_s=section.I_s, m=section.m, L=L, e_y=section.e_y,
                                   Omega=omega_star * w0, n_modes=5)
    np.testing.assert_allclose(np.sort(cm.frequency), exact, rtol=2e-5)


def test_saint_venant_fe_matches_analytic():
    section, L = EXAMPLES["example_2"]
    sv = replace(section, EGamma=0.0)
    cm, _ = _modes(sv, L, 100, n=5, root_warping="free")
    exact = ba.natural_frequencies(EI_y=sv.EI_y, EI_z=sv.EI_z, GJ=sv.GJ, EGamma=0.0, I_s=sv.I_s, m=sv.m,
                                   L=L, e_y=sv.e_y, n_modes=5)
    np.testing.assert_allclose(np.sort(cm.frequency), exact, rtol=1e-4)


def test_mesh_convergence():
    """20/50/100 elements: frequencies converge from above, errors shrink ~h^4 (Table 3.4 case)."""
    section, L = EXAMPLES["example_3"]
    f = {n: np.sort(_modes(section, L, n, omega_star=1.0, n=5)[0].frequency) for n in (20, 50, 100)}
    exact = ba.natural_frequencies(EI_y=section.EI_y, EI_z=section.EI_z, GJ=section.GJ, EGamma=section.EGamma,
                                   I_s=section.I_s, m=section.m, L=L, e_y=section.e_y,
                                   Omega=omega0(section, L), n_modes=5)
    d20, d50 = np.abs(f[20] - f[100]), np.abs(f[50] - f[100])
    assert np.all(d50 < d20 / 10)                         # ~ (50/20)^4 = 39 for cubic elements
    assert np.abs(f[50] / exact - 1).max() < 1e-5


def test_spin_free_beam_has_no_gyroscopic_coupling():
    section, L = EXAMPLES["example_1"]
    mats = assemble(build_mesh(section, L, 10))
    M, C, K = mats.at_spin(0.0)
    assert abs(C).max() == 0.0
    assert abs(K - mats.K0).max() == 0.0


def test_spin_effect_switches():
    """Without softening the symmetric beam's frequencies are sqrt(w_n^2 + Omega^2) -+ Omega
    (pure Coriolis splitting); without the Coriolis term they are sqrt(w_n^2 - Omega^2)."""
    section, L = SYMMETRIC
    mats = assemble(build_mesh(section, L, 40))
    w0 = omega0(section, L)
    wn, s = BETA[0] ** 2, 1.5
    no_soft = mats.switched(softening=False)
    cm = complex_modes(*no_soft.at_spin(s * w0), 2, sigma=-0.5 * lowest_frequency(mats))
    np.testing.assert_allclose(np.sort(cm.frequency) / w0, [np.hypot(wn, s) - s, np.hypot(wn, s) + s], rtol=1e-6)
    no_gyro = mats.switched(gyroscopic=False)
    cm = complex_modes(*no_gyro.at_spin(s * w0), 2, sigma=-0.5 * lowest_frequency(mats))
    np.testing.assert_allclose(cm.frequency / w0, [np.sqrt(wn**2 - s**2)] * 2, rtol=1e-6)
