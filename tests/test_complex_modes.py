"""Complex modes (book Eq 2.50-2.66), spin sweeps, mode tracking and the critical speed."""
import numpy as np
import pytest
import scipy.sparse as sp

from conftest import EXAMPLES, SYMMETRIC
from flexsc.fe import beam_analytic as ba
from flexsc.fe.beam import assemble, build_mesh, omega0
from flexsc.modal.complex_modes import complex_modes, dense_complex_modes, first_order_matrices
from flexsc.modal.spin_sweep import _lambda_min, critical_spin_speed, lowest_frequency, spin_sweep


def _model(name="example_3", n_el=20):
    section, L = EXAMPLES[name]
    mats = assemble(build_mesh(section, L, n_el))
    return mats, omega0(section, L), -0.5 * lowest_frequency(mats)


def _check_biorthonormal(cm, M, C, K, tol=1e-9):
    A, B = first_order_matrices(M, C, K)
    n2 = cm.lam.size
    np.testing.assert_allclose(cm.Psi.T @ (A @ cm.Phi), np.eye(n2), atol=tol)
    np.testing.assert_allclose(cm.Psi.T @ (B @ cm.Phi), -np.diag(cm.lam), atol=tol * np.abs(cm.lam).max())
    # each column is an eigenvector: (lam A + B) phi = 0
    res = np.linalg.norm(A @ cm.Phi * cm.lam + B @ cm.Phi, axis=0)
    assert np.all(res <= 1e-6 * np.linalg.norm(B @ cm.Phi, axis=0))


@pytest.mark.parametrize("omega_star", [0.0, 0.5, 1.0])
def test_biorthogonality_undamped(omega_star):
    mats, w0, sigma = _model()
    M, C, K = mats.at_spin(omega_star * w0)
    cm = complex_modes(M, C, K, 6, sigma=sigma)
    _check_biorthonormal(cm, M, C, K)
    # undamped, below the critical speed: purely imaginary, conjugate pairs (Eq 2.56-2.57)
    assert np.all(cm.lam.real == 0.0) and cm.stable().all()
    np.testing.assert_allclose(cm.lam[6:], np.conj(cm.lam[:6]), rtol=1e-12)
    np.testing.assert_allclose(cm.Phi[:, 6:], np.conj(cm.Phi[:, :6]), atol=1e-8)


def test_biorthogonality_damped_and_dense_agreement():
    mats, w0, sigma = _model()
    D = sp.csc_matrix(1e-3 * mats.K0 + 0.01 * mats.M)           # Rayleigh damping
    M, C, K = mats.at_spin(0.8 * w0, damping=D)
    cm = complex_modes(M, C, K, 5, sigma=sigma)
    _check_biorthonormal(cm, M, C, K)
    assert np.all(cm.lam[:5].real < 0)
    ref = dense_complex_modes(M, C, K, 5)
    np.testing.assert_allclose(cm.lam, ref.lam, rtol=1e-8)


def test_modal_equations_reproduce_the_response():
    """x = Phi x_q with x_q = Psi^T A x (Eq 2.61-2.62): a real state expands exactly over
    the complete set of conjugate pairs and its modal coordinates reconstruct it as real."""
    mats, w0, sigma = _model(n_el=8)
    M, C, K = mats.at_spin(0.6 * w0)
    cm = dense_complex_modes(M, C, K, M.shape[0])                 # all modes: exact expansion
    A, B = first_order_matrices(M, C, K)
    rng = np.random.default_rng(0)
    x0 = rng.standard_normal(A.shape[0])
    xq0 = cm.Psi.T @ (A @ x0)
    np.testing.assert_allclose((cm.Phi @ xq0).imag, 0, atol=1e-6)   # a real state stays real
    np.testing.assert_allclose((cm.Phi @ xq0).real, x0, atol=1e-6)


def test_divergence_reported_unstable_and_critical_speed():
    mats, w0, sigma = _model("example_3", 30)
    Om_c = critical_spin_speed(mats)
    assert _lambda_min(mats, 0.999 * Om_c) > 0 > _lambda_min(mats, 1.001 * Om_c)
    below = complex_modes(*mats.at_spin(0.99 * Om_c), 4, sigma=sigma)
    above = complex_modes(*mats.at_spin(1.02 * Om_c), 4, sigma=sigma)
    assert below.stable().all() and below.frequency[0] < 0.2 * below.frequency[1]
    assert not above.stable()[0] and above.stable()[1:].all()
    assert above.lam[0].real > 0 and abs(above.lam[0].imag) < 1e-9 * abs(above.lam[0])
    # the analytic solver's lowest root falls to zero at the same speed
    s, L = EXAMPLES["example_3"]
    kw = dict(EI_y=s.EI_y, EI_z=s.EI_z, GJ=s.GJ, EGamma=s.EGamma, I_s=s.I_s, m=s.m, L=L, e_y=s.e_y, n_modes=1)
    exact = ba.natural_frequencies(Omega=0.99 * Om_c, **kw)[0]
    assert below.frequency[0] == pytest.approx(exact, rel=2e-3)


def test_critical_speed_of_symmetric_beam_is_first_frequency():
    section, L = SYMMETRIC
    mats = assemble(build_mesh(section, L, 50))
    assert critical_spin_speed(mats) / omega0(section, L) == pytest.approx(1.875104068712**2, rel=1e-7)


def test_sweep_tracks_branch_through_zero():
    """Symmetric beam: the backward whirl 3.516 - Omega* passes zero and returns; MAC tracking
    keeps it on one branch while sorting by frequency would swap it with nothing."""
    section, L = SYMMETRIC
    mats = assemble(build_mesh(section, L, 20))
    w0 = omega0(section, L)
    star = np.linspace(0.05, 6.0, 120)
    res = spin_sweep(mats, star * w0, 4)
    b0 = res.branch[0, 0]      # lowest mode at the start: 3.516 - Omega*
    curve = np.array([res.frequency[j, np.flatnonzero(res.branch[j] == b0)[0]] for j in range(star.size)]) / w0
    np.testing.assert_allclose(curve, np.abs(1.875104068712**2 - star), atol=5e-4)
    assert res.stable.all()


def test_sweep_is_deterministic():
    mats, w0, _ = _model(n_el=10)
    a = spin_sweep(mats, np.linspace(0, 1, 5) * w0, 4)
    b = spin_sweep(mats, np.linspace(0, 1, 5) * w0, 4)
    np.testing.assert_array_equal(a.lam, b.lam)
    np.testing.assert_array_equal(a.Phi, b.Phi)
