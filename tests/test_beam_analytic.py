"""Tests of the exact spinning clamped-free beam solver (book Eqs. 2.10-2.26)."""

import numpy as np
import pytest

from flexsc.fe.beam_analytic import characteristic_matrix, natural_frequencies

BETA = np.array([1.875104069, 4.694091133, 7.854757438])  # cantilever beta_n L
HZ = 2 * np.pi

EX1 = dict(EI_y=6380.0, EI_z=2.702e4, GJ=43.46, EGamma=0.10473, I_s=0.501e-3, m=0.835, L=0.82,
           e_y=0.0155)
EX2 = dict(EI_y=1.436e5, EI_z=2.367e5, GJ=346.71, EGamma=536.51, I_s=3.17e-2, m=4.256, L=2.7,
           e_y=0.0735)
EX3 = dict(EI_y=185.5, EI_z=1670.0, GJ=0.022, EGamma=0.057, I_s=6.739e-5, m=0.1134, L=5.91,
           e_y=0.0218)

SYM = dict(EI_y=582.996, EI_z=582.996, GJ=1e6, EGamma=0.0, I_s=1e-3, m=2.87, L=1.29)
W0_SYM = np.sqrt(582.996 / (2.87 * 1.29**4))


def test_uncoupled_cantilever_bending_and_saint_venant_torsion():
    p = dict(EI_y=100.0, EI_z=300.0, GJ=50.0, EGamma=0.0, I_s=0.02, m=1.3, L=0.9)
    bend = [BETA**2 * np.sqrt(EI / (p["m"] * p["L"] ** 4)) for EI in (p["EI_y"], p["EI_z"])]
    tors = (2 * np.arange(1, 4) - 1) * np.pi / (2 * p["L"]) * np.sqrt(p["GJ"] / p["I_s"])
    expected = np.sort(np.concatenate(bend + [tors]))[:6]
    got = natural_frequencies(**p, n_modes=6)
    # make sure the case really mixes all three families in the first six modes
    assert {np.argmin(abs(np.concatenate(bend + [tors]) - g)) // 3 for g in got} == {0, 1, 2}
    np.testing.assert_allclose(got, expected, rtol=1e-8)


def test_symmetric_spinning_beam_rotating_frame_shift():
    got = natural_frequencies(**SYM, Omega=2.0 * W0_SYM, n_modes=4) / W0_SYM
    expected = [3.51601527 - 2, 3.51601527 + 2, 22.0344916 - 2, 22.0344916 + 2]
    np.testing.assert_allclose(got, expected, rtol=1e-7)


def test_close_pair_and_double_root_are_found():
    # slow spin splits each double bending root by 2*Omega, far below the grid step
    got = natural_frequencies(**SYM, Omega=1e-3 * W0_SYM, n_modes=4) / W0_SYM
    np.testing.assert_allclose(got, [3.51501527, 3.51701527, 22.0334916, 22.0354916], rtol=1e-7)
    # no spin: exact double roots (no sign change of the determinant)
    got = natural_frequencies(**SYM, n_modes=4) / W0_SYM
    np.testing.assert_allclose(got, [3.51601527, 3.51601527, 22.0344916, 22.0344916], rtol=1e-7)


def test_example_I_bending_torsion_coupling_with_warping():
    got = natural_frequencies(**EX1, n_modes=6) / HZ
    np.testing.assert_allclose(got, [63.79, 137.7, 149.7, 278.4, 484.8, 663.8], rtol=5e-3)
    # 149.7 Hz is the uncoupled v-bending mode in EI_z
    v1 = BETA[0] ** 2 * np.sqrt(EX1["EI_z"] / (EX1["m"] * EX1["L"] ** 4)) / HZ
    assert got[2] == pytest.approx(v1, rel=1e-8)


def test_example_II():
    got = natural_frequencies(**EX2, n_modes=7) / HZ
    np.testing.assert_allclose(got, [11.03, 18.10, 39.02, 58.19, 113.4, 152.4, 209.4], rtol=5e-3)


@pytest.mark.parametrize(
    "spin, expected",
    [(0.0, [0.565, 1.947, 2.491, 3.185, 7.321]), (1.0, [0.448, 2.027, 2.531, 3.203, 7.316])],
)
def test_example_III_spinning(spin, expected):
    w0 = np.sqrt(np.sqrt(EX3["EI_y"] * EX3["EI_z"]) / (EX3["m"] * EX3["L"] ** 4))
    got = natural_frequencies(**EX3, Omega=spin * w0, n_modes=5) / HZ
    np.testing.assert_allclose(got, expected, rtol=1e-2)


def _hadamard_ratio(B):
    """|det B| / product of row norms: 1 for orthogonal rows, 0 for a singular matrix."""
    return abs(np.linalg.det(B)) / np.prod(np.linalg.norm(B, axis=1))


def test_characteristic_matrix_is_real_square_and_singular_at_roots():
    for EGamma, size in ((EX1["EGamma"], 6), (0.0, 5)):
        p = dict(EX1, EGamma=EGamma, Omega=30.0)
        roots = natural_frequencies(**p, n_modes=3)
        off_root = _hadamard_ratio(characteristic_matrix(0.5 * (roots[0] + roots[1]), **p))
        for r in roots:
            B = characteristic_matrix(r, **p)
            assert B.shape == (size, size) and np.isrealobj(B)
            assert _hadamard_ratio(B) < 1e-6 * off_root


def test_omega_max_limits_the_search():
    got = natural_frequencies(**EX1, n_modes=6, omega_max=200 * HZ) / HZ
    np.testing.assert_allclose(got, [63.79, 137.7, 149.7], rtol=5e-3)


@pytest.mark.parametrize(
    "name, value",
    [("m", 0.0), ("L", -1.0), ("EI_y", 0.0), ("EI_z", -5.0), ("GJ", 0.0), ("EGamma", -1e-3),
     ("I_s", -1.0)],
)
def test_invalid_inputs_raise(name, value):
    with pytest.raises(ValueError, match=name):
        natural_frequencies(**dict(EX1, **{name: value}))
    with pytest.raises(ValueError, match=name):
        characteristic_matrix(100.0, **dict(EX1, Omega=0.0, **{name: value}))


def test_unphysical_section_inertia_raises():
    with pytest.raises(ValueError, match="I_s"):
        natural_frequencies(**dict(EX1, I_s=0.5 * EX1["m"] * EX1["e_y"] ** 2))
