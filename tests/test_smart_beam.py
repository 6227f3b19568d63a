"""Smart beam (book 2.3.2): patch matrices, coupling, validation, reduced complex-mode model,
critical speed, energy conservation."""
import copy

import numpy as np
import pytest
import scipy.linalg as la
import yaml

from flexsc.fe import elements as el
from flexsc.io.config import ConfigError
from flexsc.control.lqr import energy_weight
from flexsc.structures.smart_beam import _partial_integrals, reduced_model
from flexsc.stages.smart_beam import check_smart_beam, smart_beam
from flexsc.control.lti_sim import simulate_lti, zoh
from flexsc.modal.spin_sweep import critical_spin_speed


@pytest.fixture(scope="module")
def cfg(smart_beam_cfg):
    return smart_beam_cfg


@pytest.fixture(scope="module")
def sb(cfg):
    return smart_beam(cfg)


def test_partial_integrals_are_exact_and_additive():
    l = 0.37
    Hm, Hs, dd = _partial_integrals(0.0, l, 0.0, l)
    np.testing.assert_allclose(Hm, el.hermite_mass(l), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(Hs, el.hermite_stiffness(l), rtol=1e-12, atol=1e-12)
    _, dH1 = el.hermite_shape(np.array([1.0]), l)
    _, dH0 = el.hermite_shape(np.array([0.0]), l)
    np.testing.assert_allclose(dd, (dH1 - dH0)[0], atol=1e-12)      # int N'' = N'(b) - N'(a)
    a, b = _partial_integrals(0.0, l, 0.0, 0.1), _partial_integrals(0.0, l, 0.1, l)
    for k in range(3):
        np.testing.assert_allclose(a[k] + b[k], (Hm, Hs, dd)[k], rtol=1e-12, atol=1e-12)


def test_matrices_symmetric_and_patch_mass(sb, cfg):
    m = sb.mats
    for X in (m.M, m.K0, m.K_Omega):
        assert abs(X - X.T).max() <= 1e-12 * abs(X).max()
    assert abs(m.G1 + m.G1.T).max() <= 1e-12 * abs(m.G1).max()
    # added translational mass in w: a uniform unit w field of the free nodes is exact on the
    # elements away from the clamped root, where the non-root patches lie
    off_root = copy.deepcopy(cfg)
    off_root["patches"] = [q for q in cfg["patches"] if q["x_start"] > 0.5]
    sb2 = smart_beam(off_root)
    p = cfg["patch"]
    mp = p["rho"] * p["width"] * p["thickness"]
    u = np.zeros(sb2.mesh.n_free)
    dm = sb2.mesh.dof_map
    u[dm[1:, 2]] = 1.0
    dM = sb2.mats.M - sb2.bare.M
    assert u @ dM @ u == pytest.approx(len(off_root["patches"]) * mp * p["length"], rel=1e-10)


def test_patches_stiffen_and_chi_is_collocated(sb, cfg):
    w_bare = np.sqrt(la.eigh(sb.bare.K0.toarray(), sb.bare.M.toarray(), eigvals_only=True)[:3])
    w_smart = np.sqrt(la.eigh(sb.mats.K0.toarray(), sb.mats.M.toarray(), eigvals_only=True)[:3])
    assert np.all(np.abs(w_smart / w_bare - 1) < 0.1) and not np.allclose(w_smart, w_bare)
    names = [q.name for q in sb.patches]
    a, s = names.index("a_1_z"), names.index("s_1_z")
    np.testing.assert_allclose(sb.chi[s], -sb.chi[a])        # same place, opposite faces
    p = cfg["patch"]
    assert sb.gamma[0] == pytest.approx(p["eps33"] * p["width"] * p["length"] / p["thickness"])
    # y patch couples only v DOFs, z patch only w DOFs
    dm = sb.mesh.dof_map
    iy = names.index("a_root_y")
    assert np.all(sb.chi[iy][dm[:, 2][dm[:, 2] >= 0]] == 0) and np.any(sb.chi[iy][dm[:, 1][dm[:, 1] >= 0]] != 0)


@pytest.mark.parametrize("edit, key", [
    (lambda c: c["patches"].__setitem__(1, {**c["patches"][0], "name": "dup_pos"}), "smart_beam.patches[1].x_start"),
    (lambda c: c["patches"][2].__setitem__("x_start", 5.9), "smart_beam.patches[2].x_start"),
    (lambda c: c["patches"][3].__setitem__("x_start", -0.01), "smart_beam.patches[3].x_start"),
    (lambda c: c.__setitem__("voltage_limit", 0.0), "smart_beam.voltage_limit"),
])
def test_bad_config_names_the_key(cfg, edit, key):
    bad = copy.deepcopy(cfg)
    edit(bad)
    with pytest.raises(ConfigError, match=key.replace("[", r"\[").replace("]", r"\]")):
        check_smart_beam(bad)


def test_uncontrollable_pair_is_rejected(sb):
    # a y-face actuator alone cannot move the first (w-bending/torsion) mode at rest
    with pytest.raises(ValueError, match="uncontrollable"):
        reduced_model(sb, 0.0, 2, actuators=["a_root_y"])


def test_reduced_model_conjugate_structure_and_accuracy(sb):
    rm = reduced_model(sb, 2.5, 4, zeta=0.005)
    n = rm.n
    assert np.array_equal(rm.B[n:], rm.B[:n].conj()) and np.array_equal(rm.C[:, n:], rm.C[:, :n].conj())
    assert np.array_equal(rm.lam[n:], rm.lam[:n].conj())
    assert rm.biorth_error < 1e-8
    # a real input keeps the state conjugate-structured and the outputs real
    f = np.random.default_rng(0).standard_normal((50, 3))
    Z = simulate_lti(rm.A, rm.Bd, np.zeros(2 * n, complex), f, 0.05)
    assert np.abs((Z @ rm.C.T).imag).max() <= 1e-12 * np.abs(Z @ rm.C.T).max()
    # eigenvalues agree with the dense first-order system
    from flexsc.structures.smart_beam import modal_damping
    import scipy.sparse as sp
    M, C, K = sb.mats.at_spin(2.5, sp.csc_matrix(modal_damping(sb.mats, 0.005)))
    Md, Cd, Kd = M.toarray(), C.toarray(), K.toarray()
    N = Md.shape[0]
    S = np.block([[-la.solve(Md, Cd), -la.solve(Md, Kd)], [np.eye(N), np.zeros((N, N))]])
    w = la.eigvals(S)
    for lam in rm.lam:
        assert np.abs(w - lam).min() <= 1e-7 * abs(lam)


def test_critical_speed_with_patches(sb):
    Om_c = critical_spin_speed(sb.mats)
    assert 3.0 < Om_c < 4.5 and Om_c != critical_spin_speed(sb.bare)
    rm = reduced_model(sb, 0.98 * Om_c, 3)
    assert rm.frequency[0] < 0.3 * reduced_model(sb, 0.0, 3).frequency[0]
    with pytest.raises(ValueError, match="critical"):
        reduced_model(sb, 1.02 * Om_c, 3)


def test_zero_input_undamped_energy_conserved(sb):
    """Full FE, first-order form, exact discretisation: E = 1/2 q'Mq' + 1/2 q'K(Omega)q."""
    Om = 2.0
    M, C, K = (X.toarray() for X in sb.mats.at_spin(Om))
    N = M.shape[0]
    A = np.block([[-la.solve(M, C), -la.solve(M, K)], [np.eye(N), np.zeros((N, N))]])
    Ad, _ = zoh(A, np.zeros((2 * N, 1)), 0.05)
    rm = reduced_model(sb, Om, 3)
    z = np.real(rm.Phi @ np.array([1.0, 0.5j, 0.2, 1.0, -0.5j, 0.2]))
    z += 1e-3 * np.random.default_rng(1).standard_normal(2 * N) * np.abs(z).max()
    E = lambda z: 0.5 * z[:N] @ M @ z[:N] + 0.5 * z[N:] @ K @ z[N:]  # noqa: E731
    E0 = E(z)
    err = 0.0
    for _ in range(400):
        z = Ad @ z
        err = max(err, abs(E(z) - E0) / E0)
    assert err < 1e-6
    # the reduced complex-mode model conserves it too (x^H Q_E x / 2 is the energy)
    Q = energy_weight(rm, sb.mats)
    x0 = np.array([1.0, 0.5j, 0.2, 1.0, -0.5j, 0.2])
    X = simulate_lti(rm.A, np.zeros((6, 1)), x0.astype(complex), np.zeros((400, 1)), 0.05)
    En = np.einsum("ki,ij,kj->k", X.conj(), Q, X).real
    assert np.abs(En / En[0] - 1).max() < 1e-6


@pytest.mark.parametrize("path, value, key", [
    (("patches", 0, "face"), "x", "smart_beam.patches.0.face"),
    (("patch", "thickness"), -1e-3, "smart_beam.patch.thickness"),
    (("ppf", "de", "popsize"), 1, "smart_beam.ppf.de.popsize"),
    (("sim", "dt"), 0.0, "smart_beam.sim.dt"),
])
def test_schema_rejects_bad_values(root, path, value, key):
    from flexsc.io.config import validate_config

    full = yaml.safe_load(open(root / "config" / "config.yaml"))
    node = full["smart_beam"]
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        validate_config(full, root / "workflow" / "schemas" / "config.schema.yaml")
