"""Complex-mode LQR (book 4.2.1): Riccati residual, conjugate structure (Eq 4.7), real control,
closed-loop stability, agreement with python-control on the equivalent real system."""
import control
import numpy as np
import pytest

from flexsc.control.lqr import block_swap, complex_lqr, energy_weight
from flexsc.structures.smart_beam import reduced_model
from flexsc.stages.smart_beam import lqr_data, smart_beam


@pytest.fixture(scope="module")
def cfg(smart_beam_cfg):
    return smart_beam_cfg


@pytest.fixture(scope="module")
def design(cfg):
    sb = smart_beam(cfg)
    rm = reduced_model(sb, 3.0, 3, actuators=["a_root_z", "a_root_y"], zeta=0.005)
    Q = 1e4 * energy_weight(rm, sb.mats)
    R = 1e-6 * np.eye(2)
    return rm, Q, R, complex_lqr(rm.A, rm.B, Q, R)


def test_riccati_residual_and_stability(design):
    rm, Q, R, (K, P, eig, res) = design
    assert res < 1e-8
    assert np.all(eig.real < 0)
    assert np.all(np.linalg.eigvalsh(P) > 0)


def test_conjugate_block_structure(design):
    rm, Q, R, (K, P, eig, res) = design
    T = block_swap(rm.n)
    assert np.abs(T @ Q.conj() @ T - Q).max() <= 1e-12 * np.abs(Q).max()        # Eq 4.6
    assert np.abs(T @ P.conj() @ T - P).max() <= 1e-9 * np.abs(P).max()         # Eq 4.7


def test_control_is_real(design):
    rm, Q, R, (K, P, eig, res) = design
    z = np.random.default_rng(3).standard_normal((10, rm.n)) * (1 + 1j)
    x = np.hstack([z, z.conj()])
    u = -(x @ K.T)
    assert np.abs(u.imag).max() <= 1e-10 * np.abs(u).max()


def test_agrees_with_real_design_by_python_control(design):
    rm, Q, R, (K, P, eig, res) = design
    n = rm.n
    I = np.eye(n)
    W = np.block([[I, 1j * I], [I, -1j * I]])          # x = W [Re x1; Im x1]
    Wi = np.linalg.inv(W)
    Ar, Br, Qr = (Wi @ rm.A @ W), (Wi @ rm.B), (W.conj().T @ Q @ W)
    for X in (Ar, Br, Qr):
        assert np.abs(X.imag).max() <= 1e-10 * np.abs(X).max()
    Kr, _, _ = control.lqr(Ar.real, Br.real, Qr.real, R)
    np.testing.assert_allclose((K @ W).real, Kr, rtol=1e-6, atol=1e-9 * np.abs(Kr).max())


def test_stage_lqr_artefact_checks(cfg):
    data, attrs = lqr_data(cfg)
    assert attrs["riccati_residual"] < 1e-8 and attrs["max_real_eig"] < 0
    assert data["structure_error"].value < 1e-9
