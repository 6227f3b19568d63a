"""Robust H-infinity attitude control (book 6.2): DGKF against SLICOT and
hinfsyn, Riccati residuals, closed-loop norm below the level (computed independently), the
state-feedback design, the time-varying (frozen-gamma) check and the config checks."""
import copy

import numpy as np
import pytest

from flexsc.control import hinf as H
from flexsc.io.config import ConfigError
from flexsc.stages import attitude_hinf as st
from flexsc.stages import hub_plate as hstage
from flexsc.stages.spacecraft import book_model_from_config


@pytest.fixture(scope="module")
def cfg(default_config):
    return copy.deepcopy(default_config["attitude_hinf"])


@pytest.fixture(scope="module")
def hub(default_config):
    c = copy.deepcopy(default_config["hub_plate"])
    hp, _ = hstage.build(c, mesh={"n_length": 12, "n_width": 4})
    return hp


@pytest.fixture(scope="module")
def hub_design(hub, cfg):
    c = cfg["hub_plate"]
    P0 = st._plant(hub.J_total, hub.D, hub.omega, hub.zeta, c["weights"], tip=hub.tip[None])
    return st.design_constant(P0, cfg, c["hinfsyn_initial_level"])


@pytest.fixture(scope="module")
def model(default_config):
    m = book_model_from_config(default_config["spacecraft"])
    return m


def test_independent_norm_on_known_system():
    """hinf_norm against a closed form: G = 1/(s^2 + 2 zeta w s + w^2) peaks at
    1/(2 zeta w^2 sqrt(1 - zeta^2)); and it agrees with SLICOT AB13DD."""
    w, z = 3.0, 0.02
    A = np.array([[0, 1], [-w * w, -2 * z * w]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[1.0, 0.0]])
    D = np.zeros((1, 1))
    exact = 1 / (2 * z * w * w * np.sqrt(1 - z * z))
    assert H.hinf_norm(A, B, C, D) == pytest.approx(exact, rel=1e-6)
    assert H.slicot_norm(A, B, C, D) == pytest.approx(exact, rel=1e-6)
    assert H.hinf_norm(-A, B, C, D) == np.inf


def test_dgkf_riccati_and_level(hub_design, cfg):
    d = hub_design
    r = d["dgkf"]
    assert r.residual_X < 1e-8 and r.residual_Y < 1e-8
    assert np.linalg.eigvalsh(r.X).min() > -1e-9 * np.abs(r.X).max()
    assert np.linalg.eigvalsh(r.Y).min() > -1e-9 * np.abs(r.Y).max()
    assert r.rho < d["gamma"] ** 2
    # closed loop stable, its norm (two independent computations) below the level
    assert H.is_stable(d["cl"][0])
    assert d["norm_own"] < d["gamma"]
    assert d["norm_own"] == pytest.approx(d["norm_slicot"], rel=1e-6)
    # just below the bisected optimum the level is not achievable
    assert H.dgkf(d["P"], d["gamma_opt"] * (1 - 1e-3)) is None
    assert H.dgkf(d["P"], d["gamma_opt"] * (1 + 1e-3)) is not None


def test_dgkf_agrees_with_slicot_and_hinfsyn(hub_design, cfg):
    """Own DGKF (6.15-6.17) against SLICOT SB10FD at the same level: equal closed-loop norm and
    equal controller frequency response (the central controller is unique); the bisected optimal
    level against python-control's hinfsyn (SB10AD)."""
    d = hub_design
    assert abs(d["norm_own"] - d["norm_sb10fd"]) / d["norm_own"] < cfg["agreement_rtol"]
    K1, K2 = d["K"], d["K_sb10fd"]
    for w in (0.01, 0.3, 2.0, 20.0, 150.0):
        G1 = K1.C @ np.linalg.solve(1j * w * np.eye(len(K1.A)) - K1.A, K1.B) + K1.D
        G2 = K2.C @ np.linalg.solve(1j * w * np.eye(len(K2.A)) - K2.A, K2.B) + K2.D
        assert np.abs(G1 - G2).max() < 1e-6 * np.abs(G1).max()
    assert d["gamma_hinfsyn"] == pytest.approx(d["gamma_opt"], rel=1e-3)
    Pcl = H.closed_loop_ss(d["P"], d["K_hinfsyn"])
    assert H.hinf_norm(*Pcl) <= d["gamma_hinfsyn"] * (1 + 1e-3)


def test_python_control_hinfsyn_agrees(hub, cfg):
    """python-control's hinfsyn as shipped (SB10AD) on a small plant (2 modes): its optimal level
    equals the own DGKF bisection, and its closed-loop norm is below its level."""
    c = cfg["hub_plate"]
    h2 = hub.truncated(2)
    P = H.regularise(st._plant(h2.J_total, h2.D, h2.omega, h2.zeta, c["weights"]), cfg["epsilon"])
    g_own = H.bisect_gamma(lambda g: H.dgkf(P, g) is not None, 1e-4, 1e4, 1e-5)
    K, g = H.hinfsyn_design(P)
    assert g == pytest.approx(g_own, rel=1e-3)
    assert H.hinf_norm(*H.closed_loop_ss(P, K)) <= g * (1 + 1e-3)


def test_state_feedback_design(hub_design):
    d = hub_design
    assert d["sf_residual"] < 1e-8
    assert np.all(d["sf_poles"].real < 0)
    assert d["sf_norm"] < d["sf_gamma"]
    # state feedback can do at least as well as output feedback
    assert d["sf_gamma_opt"] <= d["gamma_opt"] * (1 + 1e-3)


def test_regularisation_keeps_orthogonality(hub, cfg):
    c = cfg["hub_plate"]
    P0 = st._plant(hub.J_total, hub.D, hub.omega, 0.0, c["weights"])
    P = H.regularise(P0, 1e-6)
    assert np.allclose(P.D12.T @ P.C1, 0) and np.allclose(P.B1 @ P.D21.T, 0)
    n, m1, m2, p1, p2 = P.dims
    assert np.linalg.matrix_rank(P.D12) == m2 and np.linalg.matrix_rank(P.D21) == p2
    # zero damping (modes on the imaginary axis) is fine once regularised
    g = H.bisect_gamma(lambda g: H.dgkf(P, g) is not None, 1e-4, 1e4, 1e-3)
    assert np.isfinite(g)


def test_hub_plate_slew_within_limits(hub, hub_design, cfg):
    c = copy.deepcopy(cfg["hub_plate"])
    c["duration"] = 50.0
    c["output_step"] = 0.1
    s = st.simulate_hub_plate(hub, hub_design["K"], c, slew_deg=10.0, tol=cfg["tolerances"])
    assert np.abs(s["torque"]).max() <= c["torque_limit"] + 1e-12
    assert abs(np.degrees(s["error"][-1])) < 0.1
    assert np.abs(s["tip"]).max() < 0.01


def test_uncertainty_basis_exact(model):
    def Ms(g):
        co = model.coefficients(g, False)
        return H.mass_matrix(co["J"], co["D"])

    gn = np.radians(45)
    Mn, Es, delta, fit = H.uncertainty_basis(Ms, gn)
    assert fit < 1e-12 and len(Es) == 4
    for g in np.radians([0, 17, 123, 301]):
        dl = delta(g)
        assert np.all(np.abs(dl) <= 1 + 1e-12)
        assert np.allclose(Mn + sum(di * E for di, E in zip(dl, Es)), Ms(g), atol=1e-9)
    # J(45 deg) of claim 1 (guide 5): diag 2774, 7241.4, 5641.4 with -53.7 off-diagonal
    assert np.allclose(Mn[:3, :3], [[2774, 0, 0], [0, 7241.35, -53.65], [0, -53.65, 5641.35]], atol=0.1)


def test_frozen_grid_stable_and_norm_bounded(model, cfg):
    """Constant design at gamma_nom: every frozen wing angle of the 0-360 deg grid (coarse here)
    is closed-loop stable with a finite norm; the robust design too."""
    c = copy.deepcopy(cfg["spacecraft"])
    c["frozen_grid_step_deg"] = 30.0
    m = copy.deepcopy(model)
    m.zeta = np.full(m.N, c["damping_ratio"])
    co = m.coefficients(np.radians(c["gamma_nominal_deg"]), False)
    P0 = st._plant(co["J"], co["D"], m.omega, c["damping_ratio"], c["weights"])
    P = H.regularise(P0, cfg["epsilon"])
    g = H.bisect_gamma(lambda g: H.dgkf(P, g) is not None, 1e-4, 1e4, 1e-3)
    K = H.dgkf(P, cfg["level_factor"] * g).K

    def P_of(gg):
        cc = m.coefficients(gg, False)
        return H.regularise(st._plant(cc["J"], cc["D"], m.omega, c["damping_ratio"], c["weights"]), cfg["epsilon"])

    gr = st.frozen_grid(m, K, c, P_of)
    assert gr["gamma_deg"][0] == 0 and gr["gamma_deg"][-1] == 360
    assert np.all(gr["abscissa"] < 0) and np.all(np.isfinite(gr["norm"]))
    r = st.design_robust(m, cfg, c)
    assert r["certified_radius"] > 0 and r["T_delta_norm"] <= r["gamma"] * (1 + 1e-6)
    # the box radius that contains a singular mass matrix bounds what small gain can certify
    assert r["rho_MinvE"].max() > 1
    gr = st.frozen_grid(m, r["K"], c, P_of)
    assert np.all(gr["abscissa"] < 0)


def test_attitude_error_small_angle():
    e = np.radians([2.0, -1.0, 0.5])
    from flexsc.spacecraft.kinematics import dcm_to_euler321, euler321_to_quat, quat_to_dcm
    q = euler321_to_quat(*e)
    err = st.attitude_error(q, np.array([1.0, 0, 0, 0]))
    assert np.allclose(err, e, atol=1e-3)
    assert np.allclose(dcm_to_euler321(quat_to_dcm(q)), e)
    assert np.allclose(st.attitude_error(q, q), 0)


@pytest.mark.parametrize("path,value,words", [
    (("level_factor",), 0.9, ["attitude_hinf.level_factor", "0.9"]),
    (("epsilon",), 0.0, ["attitude_hinf.epsilon"]),
    (("hub_plate", "torque_limit"), 0.0, ["attitude_hinf.hub_plate.torque_limit", "> 0"]),
    (("spacecraft", "weights", "torque"), 0.0, ["attitude_hinf.spacecraft.weights.torque"]),
    (("spacecraft", "uncertainty_radius"), 2.0, ["attitude_hinf.spacecraft.uncertainty_radius"]),
    (("gamma_bracket",), [10.0, 1.0], ["attitude_hinf.gamma_bracket"]),
])
def test_check_attitude_hinf_refuses(cfg, path, value, words):
    bad = copy.deepcopy(cfg)
    node = bad
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    with pytest.raises(ConfigError) as err:
        st.check_attitude_hinf(bad)
    for w in words:
        assert w in str(err.value)
    st.check_attitude_hinf(cfg)


def test_unreachable_level_refused(hub_design):
    with pytest.raises(ValueError, match="not achievable"):
        H.bisect_gamma(lambda g: H.dgkf(hub_design["P"], g) is not None, 1e-6, 1e-3)


def test_unreachable_bracket_names_the_key(hub, cfg):
    c = cfg["hub_plate"]
    P0 = st._plant(hub.J_total, hub.D, hub.omega, hub.zeta, c["weights"])
    bad = copy.deepcopy(cfg)
    bad["gamma_bracket"] = [1e-6, 1e-3]
    with pytest.raises(ConfigError, match="attitude_hinf.gamma_bracket"):
        st.design_constant(P0, bad, c["hinfsyn_initial_level"])
