"""Sliding-mode attitude law on MRPs (book 6.3, Eqs 6.51-6.56): the rigid reaching time
(guide 2.3), the boundary-layer invariance on the rigid and the flexible hub-plate, the
robustness term delta of Eq 6.55 on a rigid 3-axis body with an inertia error, the adaptive
gain, gain and config validation."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from flexsc.control import attitude_smc as A
from flexsc.control import metrics as mt
from flexsc.io.config import ConfigError
from flexsc.spacecraft import kinematics as kin
from flexsc.spacecraft import mrp
from flexsc.stages.attitude_smc import check_attitude_smc
from flexsc.structures.hub_plate import HubPlate

PHI = 0.002
GAINS = A.SmcGains(lam=0.2, k=0.1, phi=PHI)


def synthetic_hub_plate(D=(0.8, 0.15, 0.05, 0.03), zeta=0.01):
    """The stand-in of the brief: J_total 10 kg m^2, 4 modes ~0.5/3.2/9/17.6 Hz."""
    f = np.array([0.5, 3.2, 9.0, 17.6])
    return HubPlate(J_total=10.0, J_hub=7.33, omega=2 * np.pi * f, D=np.asarray(D, float),
                    tip=np.array([0.66, -0.66, 0.66, -0.66]), root_strain=np.full(4, 1e-3), zeta=zeta)


@pytest.fixture(scope="module")
def rigid_run():
    return A.simulate_hub_plate(synthetic_hub_plate(D=(0.0, 0.0, 0.0, 0.0)), GAINS, theta0=math.radians(60.0),
                                duration=45.0, output_step=0.02)


@pytest.fixture(scope="module")
def flexible_run():
    return A.simulate_hub_plate(synthetic_hub_plate(), GAINS, theta0=math.radians(60.0), duration=45.0,
                                output_step=0.02)


def test_rigid_reaching_time_matches_analytic(rigid_run):
    # s(0) = lambda 2 sin(30 deg) = 0.2; J s' = -k -> t = J (s0 - Phi)/k = 19.80 s (guide 2.3)
    s0 = rigid_run.data["s"][0]
    assert s0 == pytest.approx(0.2, rel=1e-12)
    t_an = A.reaching_time_rigid(10.0, s0, 0.1, PHI)
    assert t_an == pytest.approx(19.80, abs=1e-12)
    t_bl = mt.boundary_layer_entry(rigid_run.t, rigid_run.data["s"], PHI)
    assert abs(t_bl - t_an) <= 0.02 + 1e-9                 # one output step
    # before the layer the torque is the law's -k plus the (small) nominal terms; s decreases linearly
    t, s = rigid_run.t, rigid_run.data["s"]
    m = t < 19.0
    np.testing.assert_allclose(s[m], 0.2 - 0.1 / 10.0 * t[m], atol=1e-7)
    # guide 2.3 consistency: omega_min ~ -2.90 deg/s, theta(40 s) ~ 0.27 deg
    assert np.degrees(rigid_run.data["rate"]).min() == pytest.approx(-2.90, abs=0.02)
    i40 = np.searchsorted(t, 40.0)
    assert np.degrees(rigid_run.data["theta"][i40]) == pytest.approx(0.27, abs=0.02)


def test_sliding_layer_invariant_rigid(rigid_run):
    t, s = rigid_run.t, rigid_run.data["s"]
    t_bl = mt.boundary_layer_entry(t, s, PHI)
    after = np.abs(s[t >= t_bl])
    assert after.max() <= PHI * (1 + 1e-9)                # exactly inside (up to rounding)
    # inside the layer J s' = -(k/Phi) s: exponential decay at k/(J Phi) = 5 1/s
    i = np.searchsorted(t, t_bl + 2.0)
    assert abs(s[i]) < PHI * math.exp(-5.0 * 2.0) * 1.05


def test_sliding_layer_invariant_flexible(flexible_run):
    """With the plate, J s' = -k sat(s/Phi) + tau_d, tau_d = -D^T eta'' (J_nom = J_total).  At
    the layer's edge s' points inward while |tau_d| < k (Eq 6.54 with delta = 0), so once inside
    the state stays in.  Tolerance: the rule of Eq 6.56 is checked on the run itself
    (max |tau_d| after entry < k), then s must stay within Phi up to 1e-6 Phi (integration and
    sampling); and the layer is entered within 0.5 s of the rigid 19.80 s."""
    t, d = flexible_run.t, flexible_run.data
    t_bl = mt.boundary_layer_entry(t, d["s"], PHI)
    assert abs(t_bl - 19.80) < 0.5
    after = t >= t_bl
    tau_d_hat = np.abs(d["tau_d"][after]).max()
    assert 0 < tau_d_hat < GAINS.k
    assert np.abs(d["s"][after]).max() <= PHI * (1 + 1e-6)
    # tau_d is the flexible reaction -D^T eta'' (J_nom = J_total), not zero
    assert np.abs(d["tau_d"]).max() > 1e-4
    assert np.all(d["delta"] == 0.0)                       # no inertia error on the hub-plate


def test_three_axis_delta_matches_sliding_dynamics():
    """Rigid body J w' + w x J w = tau with J != J_nom: along the run J s' = tau_bar - delta
    (Eq 6.53-6.55), checked by differentiating s numerically."""
    J = np.diag([2774.0, 7187.7, 5695.0])
    J_nom = np.array([[2774.0, 0.0, 0.0], [0.0, 7241.4, -53.7], [0.0, -53.7, 5641.4]])
    g = A.SmcGains(lam=0.05, k=50.0, phi=PHI)
    qd = kin.euler321_to_quat(*np.radians([60.0, 45.0, 30.0]))
    sd = kin.quat_to_mrp(qd)

    def f(t, x):
        sig, w = x[:3], x[3:]
        tau, _, _ = A.smc_torque(sig, w, J_nom, g, sigma_d=sd)
        return np.concatenate([mrp.mrp_rate(sig, w), np.linalg.solve(J, tau - np.cross(w, J @ w))])

    sol = solve_ivp(f, (0, 30), np.r_[0, 0, 0, np.radians([0.05, -0.2, 0.05])], rtol=1e-10, atol=1e-12,
                    dense_output=True, max_step=0.05)
    assert sol.status == 0
    h = 1e-4
    for tc in (1.0, 5.0, 15.0, 25.0):
        s = [A.sliding_vector(sol.sol(tt)[:3], sol.sol(tt)[3:], g, sigma_d=sd) for tt in (tc - h, tc + h)]
        x = sol.sol(tc)
        _, _, tb = A.smc_torque(x[:3], x[3:], J_nom, g, sigma_d=sd)
        delta = A.robustness_delta(x[:3], x[3:], J, J_nom, g, sigma_d=sd)
        np.testing.assert_allclose(J @ (s[1] - s[0]) / (2 * h), tb - delta, atol=1e-4)
    # and with J_nom = J the same run stays in the layer once inside (rigid, 3 axes)
    sol2 = solve_ivp(lambda t, x: np.concatenate([mrp.mrp_rate(x[:3], x[3:]), np.linalg.solve(
        J, A.smc_torque(x[:3], x[3:], J, g, sigma_d=sd)[0] - np.cross(x[3:], J @ x[3:]))]),
        (0, 25), np.r_[0, 0, 0, np.radians([0.05, -0.2, 0.05])], rtol=1e-10, atol=1e-12, max_step=0.05,
        t_eval=np.arange(0, 25, 0.01))
    S = np.array([A.sliding_vector(x[:3], x[3:], g, sigma_d=sd) for x in sol2.y.T])
    t_bl = mt.boundary_layer_entry(sol2.t, S, PHI)
    assert t_bl < 10.0
    assert np.abs(S[sol2.t >= t_bl]).max() <= PHI * (1 + 1e-8)


def test_single_axis_law_closed_form():
    # tau = -lambda J cos(theta/2) theta' - k sat(s/Phi), s = theta' + 2 lambda sin(theta/2)
    th, w = math.radians(50.0), math.radians(-2.0)
    tau, s, tb = A.smc_torque(math.tan(th / 4), w, 10.0, GAINS)
    assert s == pytest.approx(w + 2 * 0.2 * math.sin(th / 2))
    assert tau == pytest.approx(-0.2 * 10.0 * math.cos(th / 2) * w - 0.1 * np.clip(s / PHI, -1, 1))
    # composition and difference agree for a zero target
    gc = A.SmcGains(lam=0.2, k=0.1, phi=PHI, error="composition")
    assert A.smc_torque(math.tan(th / 4), w, 10.0, gc)[0] == pytest.approx(tau)


def test_adaptive_gain_grows_only_outside_the_layer():
    g = A.SmcGains(lam=0.2, k=0.1, phi=PHI, adaptive=True, gamma_k=0.05, k_max=0.3)
    run = A.simulate_hub_plate(synthetic_hub_plate(D=(0, 0, 0, 0)), g, theta0=math.radians(60.0), duration=25.0,
                               output_step=0.02)
    k, s, t = run.data["k_hat"], run.data["s"], run.t
    assert np.all(np.diff(k) >= -1e-12) and k[0] == pytest.approx(0.1) and k[-1] <= 0.3 + 1e-9
    t_bl = mt.boundary_layer_entry(t, s, PHI)
    after = t > t_bl + 0.05
    assert np.ptp(k[after]) < 1e-9                        # frozen inside the layer
    assert t_bl < 19.8                                     # the larger gain reaches sooner


@pytest.mark.parametrize("kw", [dict(lam=0.0, k=0.1, phi=PHI), dict(lam=0.2, k=0.0, phi=PHI),
                                dict(lam=0.2, k=0.1, phi=0.0), dict(lam=0.2, k=0.1, phi=PHI, torque_limit=0.0),
                                dict(lam=0.2, k=0.1, phi=PHI, error="product")])
def test_gains_refused(kw):
    with pytest.raises(ValueError):
        A.SmcGains(**kw)


@pytest.mark.parametrize("key,value", [("hub_plate.phi", 0.0), ("hub_plate.k", -1.0), ("spacecraft.lam", 0.0),
                                       ("spacecraft.torque_limit", 0.0), ("hub_plate.torque_limit", -0.1)])
def test_config_refused_naming_the_key(default_config, key, value):
    import copy
    cfg = copy.deepcopy(default_config["attitude_smc"])
    case, leaf = key.split(".")
    cfg[case][leaf] = value
    with pytest.raises(ConfigError, match=f"attitude_smc.{key}"):
        check_attitude_smc(cfg)
    check_attitude_smc(default_config["attitude_smc"])     # the default passes


def test_schema_refuses_nonpositive_phi(default_config, schema_path):
    import copy
    from flexsc.io.config import validate_config
    cfg = copy.deepcopy(default_config)
    cfg["attitude_smc"]["spacecraft"]["phi"] = 0.0
    with pytest.raises(ConfigError, match="attitude_smc.spacecraft.phi"):
        validate_config(cfg, schema_path)


@pytest.mark.parametrize("error", ["difference", "composition"])
def test_single_axis_scalar_path_equals_three_axis_law(error):
    g = A.SmcGains(lam=0.2, k=0.1, phi=PHI, error=error)
    rng = np.random.default_rng(11)
    for _ in range(10):
        th, thd, w = rng.uniform(-2.5, 2.5), rng.uniform(-1.0, 1.0), rng.normal() * 0.1
        sig, sd = math.tan(th / 4), math.tan(thd / 4)
        one = A.smc_torque(sig, w, 10.0, g, sigma_d=sd)
        three = A.smc_torque(np.array([sig, 0, 0]), np.array([w, 0, 0]), np.diag([10.0, 1, 1]), g,
                             sigma_d=np.array([sd, 0, 0]))
        np.testing.assert_allclose(one, [v[0] for v in three], rtol=1e-12, atol=1e-15)
