"""Hub-plate system (book 6.2.2.1, 7.2; docs/attitude.md, "Hub-plate"): FE plate, cantilever
modes, r0 calibration, the hybrid-coordinate model and its dynamics."""
import copy

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.integrate import solve_ivp

from flexsc.io.config import ConfigError
from flexsc.stages import hub_plate as stage
from flexsc.structures import hub_plate as hpm


@pytest.fixture(scope="module")
def hp_cfg(default_config):
    return copy.deepcopy(default_config["hub_plate"])


@pytest.fixture(scope="module")
def model(hp_cfg):
    return stage.build(hp_cfg)


def test_calibration_hits_total_inertia(model, hp_cfg):
    hp, d = model
    assert abs(hp.J_total - hp_cfg["target_total_inertia"]) < hp_cfg["calibration_tol"]
    assert hp.J_hub == 7.33
    # geometric check of the FE plate inertia: uniform plate (r0 + x)^2 + width term + rotary
    s = stage.plate_spec(hp_cfg)
    r0, L, b, h = d["r0"], s.length, s.width, s.thickness
    J_geo = s.mass * ((r0 + L / 2) ** 2 + L ** 2 / 12) + s.rho * h ** 3 / 12 * L * b
    assert d["J_plate"] == pytest.approx(J_geo, rel=1e-6)
    assert 0.2 < r0 < 0.3
    assert s.mass == pytest.approx(2.268)


def test_calibration_refuses_unreachable_target(model, hp_cfg):
    _, d = model
    with pytest.raises(ValueError, match="same sign"):
        hpm.calibrate_r0(d["mesh"], d["M"], 7.33, 0.0, 30.0, (0.0, 1.0))


def test_modes_classified_and_bending_kept(model):
    hp, d = model
    fam = d["families"]
    keep = d["keep"]
    assert np.all(fam[keep] == 0) and keep.size == 4
    # torsion modes do not couple with the hub rotation (symmetric R) and vanish at mid-width
    tors = np.flatnonzero(fam == 1)
    assert tors.size >= 2
    assert np.abs(d["D_all"][tors]).max() < 1e-8 * np.abs(hp.D).max()
    assert np.abs(d["tip_all"][tors]).max() < 1e-8
    assert d["residuals"].max() < 1e-6
    # frequencies of the bending modes: the cantilever ratios 1 : 6.27 : 17.5 : 34.4 (approximately)
    f = hp.omega / 2 / np.pi
    assert f[0] == pytest.approx(0.520, abs=0.005)
    assert f[1:] / f[0] == pytest.approx([6.267, 17.55, 34.39], rel=0.02)
    assert hp.tip[0] > 0 and hp.D[0] > 0 and hp.root_strain[0] > 0


def test_mesh_convergence_and_euler_bernoulli(hp_cfg):
    """f1 converges with the mesh and lies between the Euler-Bernoulli beam (EI = E b h^3/12)
    and the plate-rigidity beam (EI = D b = E b h^3 / 12 (1 - nu^2)) values."""
    f = []
    for nx, ny in ((8, 2), (16, 4), (32, 8)):
        hp, _ = stage.build(hp_cfg, mesh={"n_length": nx, "n_width": ny})
        f.append(hp.omega / 2 / np.pi)
    f = np.array(f)
    s = stage.plate_spec(hp_cfg)
    lo, hi = hpm.euler_bernoulli_f1(s, plate_rigidity=False), hpm.euler_bernoulli_f1(s)
    assert lo < f[-1, 0] < hi
    assert hi == pytest.approx(0.5365, abs=1e-3)
    assert abs(f[-1, 0] / f[-2, 0] - 1) < 1e-3
    assert np.all(np.abs(f[-1] / f[-2] - 1) < 1e-2)
    # modes 2-4 converge monotonically (mode 1 is converged to 1e-4 already on the coarsest mesh)
    assert np.all(np.abs(f[-1, 1:] / f[-2, 1:] - 1) < np.abs(f[-2, 1:] / f[0, 1:] - 1))


def test_mass_matrix_consistent_with_fe(model):
    """M = [[J, D^T], [D, I]] is the FE kinetic energy in hybrid coordinates: SPD, J - D^T D > 0,
    and D is the projection of the FE mass on the rigid rotation (completeness over all modes:
    sum_i D_i^2 = (M R)_f^T M_ff^-1 (M R)_f, checked on a small mesh with dense eigenvectors)."""
    hp, d = model
    M, _, _ = hp.matrices()
    assert np.allclose(M, M.T) and np.linalg.eigvalsh(M).min() > 0
    assert hp.residual_inertia > 0
    R = d["R"]
    Phi = d["Phi_all"][:, d["keep"]]
    assert np.allclose(Phi.T @ (d["M"] @ R), hp.D)
    assert np.allclose(Phi.T @ (d["M"] @ Phi), np.eye(4), atol=1e-9)
    # small mesh: all modes
    spec = d["mesh"].spec
    mesh = hpm.build_plate_mesh(spec, 4, 2)
    K, Mf = hpm.assemble_plate(mesh)
    idx = np.flatnonzero(mesh.dof_map.ravel() >= 0)
    from scipy.linalg import eigh
    lam, V = eigh(K[idx][:, idx].toarray(), Mf[idx][:, idx].toarray())
    Rm = hpm.rigid_rotation_vector(mesh, d["r0"])
    MR = (Mf @ Rm)[idx]
    Dall = V.T @ MR
    assert np.sum(Dall ** 2) == pytest.approx(MR @ np.linalg.solve(Mf[idx][:, idx].toarray(), MR), rel=1e-9)
    assert np.sum(Dall ** 2) < Rm @ (Mf @ Rm)


def test_rigid_body_limit(hp_cfg):
    """Plate stiffness -> infinity: the hub-plate responds as the rigid body J_total theta'' = tau
    (the modes statically follow the hub, eta = -D theta''/omega^2 -> 0)."""
    hp, _ = stage.build(hp_cfg, mesh={"n_length": 10, "n_width": 4}, E_factor=1e8)
    A, B = hp.state_space()
    M, C, K = hp.matrices()
    for w in (0.1, 1.0, 5.0):
        G = np.linalg.solve(-(w ** 2) * M + 1j * w * C + K, np.eye(hp.n + 1)[:, 0])[0]
        assert G == pytest.approx(-1.0 / (hp.J_total * w ** 2), rel=1e-6)
    # time domain: a torque step
    tau = 0.1
    sol = solve_ivp(lambda t, x: hpm.hub_plate_rhs(hp, x, tau), (0, 5.0), np.zeros(2 * (hp.n + 1)),
                    method="Radau", rtol=1e-10, atol=1e-14, t_eval=[5.0])
    assert sol.status == 0
    assert sol.y[0, -1] == pytest.approx(tau * 25 / (2 * hp.J_total), rel=1e-5)
    # and the flexible plate does not (it lags: residual flexibility)
    hpf, _ = stage.build(hp_cfg, mesh={"n_length": 10, "n_width": 4})
    Gf = np.linalg.solve(-(5.0 ** 2) * hpf.matrices()[0] + hpf.matrices()[2], np.eye(hpf.n + 1)[:, 0])[0]
    assert abs(Gf * hpf.J_total * 25 + 1) > 1e-3


def test_free_energy_conserved(model):
    hp, _ = model
    hp0 = hp.with_damping(0.0)
    x0 = np.zeros(2 * (hp.n + 1))
    x0[hp.n + 1] = np.radians(2.0)       # hub rate
    x0[1] = 1e-3                         # mode 1 deflected
    x0[2] = -2e-4
    sol = solve_ivp(lambda t, x: hpm.hub_plate_rhs(hp0, x, 0.0), (0, 20.0), x0, method="DOP853",
                    rtol=1e-12, atol=1e-14, dense_output=False, t_eval=np.linspace(0, 20, 201))
    assert sol.status == 0
    E = hpm.hub_plate_energy(hp0, sol.y.T)
    assert np.abs(E / E[0] - 1).max() < 1e-9
    # angular momentum J theta' + D^T eta' is conserved too
    H = hp0.J_total * sol.y[hp.n + 1] + hp0.D @ sol.y[hp.n + 2:]
    assert np.abs(H - H[0]).max() < 1e-10 * abs(H[0])
    # with damping the energy decays
    sol = solve_ivp(lambda t, x: hpm.hub_plate_rhs(hp, x, 0.0), (0, 20.0), x0, rtol=1e-10, atol=1e-14)
    E1 = hpm.hub_plate_energy(hp, sol.y[:, -1])
    assert E1 < E[0]


def test_state_space_matches_rhs(model):
    hp, _ = model
    A, B = hp.state_space()
    rng = np.random.default_rng(3)
    x = rng.standard_normal(2 * (hp.n + 1))
    f = rng.standard_normal(hp.n)
    assert np.allclose(A @ x + B[:, 0] * 0.3, hpm.hub_plate_rhs(hp, x, 0.3))
    # modal force enters the eta rows
    d = hpm.hub_plate_rhs(hp, x, 0.0, f) - hpm.hub_plate_rhs(hp, x, 0.0)
    M, _, _ = hp.matrices()
    assert np.allclose(d[hp.n + 1:], np.linalg.solve(M, np.r_[0.0, f]))
    t = hp.truncated(2)
    assert t.n == 2 and t.J_total == hp.J_total and np.allclose(t.D, hp.D[:2])


def test_artefact_round_trip(model, tmp_path, hp_cfg):
    from flexsc.io.artefacts import load, write_h5
    hp, d = model
    p = write_h5(tmp_path / "hp.h5", stage.model_to_h5(hp, d), config=hp_cfg)
    art = load(p)
    hp2 = hpm.hub_plate_from_artefact(art)
    assert hp2.J_total == hp.J_total and np.allclose(hp2.D, hp.D) and np.allclose(hp2.omega, hp.omega)
    assert art.units["/D"] == "kg^0.5 m" and art.units["/r0"] == "m"
    assert sp.issparse(art["matrices/M"])
    rows = stage.parameter_rows(hp, d["r0"], d["mesh"].spec.mass, {"J_total": 10.0})
    q = {r["quantity"]: r for r in rows}
    assert {"J_hub", "J_total", "plate_mass", "r0", "f1", "f4", "D1", "D4"} <= set(q)
    assert q["J_total"]["book"] == 10.0 and np.isnan(q["f1"]["book"])


@pytest.mark.parametrize("path,value,words", [
    (("hub_inertia",), -1.0, ["hub_plate.hub_inertia", "-1.0"]),
    (("target_total_inertia",), 7.0, ["hub_plate.target_total_inertia", "7.0"]),
    (("mesh", "n_width"), 3, ["hub_plate.mesh.n_width", "even"]),
    (("n_eig",), 5, ["hub_plate.n_eig", "2 n_modes"]),
    (("gauge_x",), 2.0, ["hub_plate.gauge_x", "plate.length"]),
    (("plate", "nu"), 0.6, ["hub_plate.plate.nu", "0.6"]),
])
def test_check_hub_plate_refuses(hp_cfg, path, value, words):
    bad = copy.deepcopy(hp_cfg)
    node = bad
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    with pytest.raises(ConfigError) as err:
        stage.check_hub_plate(bad)
    for w in words:
        assert w in str(err.value)
    stage.check_hub_plate(hp_cfg)
