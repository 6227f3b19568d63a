"""Slews of the spacecraft with rotating wings (book 5.3-5.4): rigid reference, inverse
dynamics, shaped residuals, config checks."""
import copy

import numpy as np
import pytest
import yaml

from flexsc.shaping import shapers as sh
from flexsc.stages import shaping as st
from flexsc.shaping import slew
from flexsc.io.config import ConfigError
from flexsc.stages.spacecraft import book_model_from_config


@pytest.fixture(scope="module")
def setup(root):
    cfg = yaml.safe_load((root / "config" / "config.yaml").read_text())
    sc = copy.deepcopy(cfg["shaping"])
    sc["maneuver"].update(duration=10.0, settle=4.0)
    sc["design"].update(n_intervals=40)
    sc["solver"].update(rtol=1e-8, atol=1e-10, output_step=0.05)
    sc["tradeoff"]["durations"] = [10.0]
    return book_model_from_config(cfg["spacecraft"]), sc


def test_rigid_bang_bang_reaches_the_target_at_rest(setup):
    model, sc = setup
    man = st.maneuver_from_config(sc)
    chi = slew.bang_bang_chi(man.n_intervals)
    w, a = slew.rigid_rates(chi, man, np.array([0.0, man.duration / 2, man.duration]))
    assert np.allclose(w[0], 0) and np.allclose(w[2], 0, atol=1e-15)
    rates, _ = slew.rigid_rates(chi, man, (np.arange(man.n_intervals) + 0.5) * man.dt)
    q = sh.propagate_quaternion(rates, man.dt, np.array([1.0, 0, 0, 0]))
    # fixed eigen-axis: only the Cayley form's O(theta^3) per-step error remains (~1e-5 rad)
    angle = 2 * np.arccos(min(abs(q @ man.q_target), 1.0))
    assert angle < 5e-5


def test_flexible_inverse_dynamics_makes_the_platform_follow_the_design(setup):
    model, sc = setup
    man = st.maneuver_from_config(sc)
    chi = slew.bang_bang_chi(man.n_intervals)
    table = slew.flexible_torque_table(model, chi, man, 1e-9, 1e-11)
    sim = slew.simulate_slew(model, slew.chebyshev_torque(table, man), man, 2.0, 1e-9, 1e-11, 0.05)
    t = sim["t"][sim["t"] <= man.duration]
    w_rigid, _ = slew.rigid_rates(chi, man, t)
    np.testing.assert_allclose(sim["omega"][: t.size], w_rigid, atol=1e-6 * np.abs(w_rigid).max())
    # while the wings vibrate: the rigid torque alone does not achieve it
    rigid = slew.simulate_slew(model, slew.rigid_torque_law(model, chi, man), man, 2.0, 1e-9, 1e-11, 0.05)
    assert np.abs(rigid["omega"][: t.size] - w_rigid).max() > 1e-3 * np.abs(w_rigid).max()


def test_shaping_every_mode_leaves_the_spacecraft_at_rest(setup):
    model, sc = setup
    sc = copy.deepcopy(sc)
    sc["design"]["n_modes"] = model.N
    res = {}
    for shaper in ("unshaped", "zv"):
        chi, _, _ = st.design(model, sc, shaper)
        sims = st.simulate_perturbations(model, sc, st.torque_table(model, sc, chi), [(0.0, 0.0)])
        res[shaper] = slew.residuals(sims[(0.0, 0.0)], sc["maneuver"]["duration"],
                                     sc["maneuver"]["duration"] + sc["maneuver"]["settle"])
    for q in ("eta1", "eta2", "tip_z_m"):
        assert res["zv"][q][0] < 1e-4 * res["unshaped"][q][0]
    assert res["zv"]["attitude_error_deg"][0] < 1e-2 * res["unshaped"]["attitude_error_deg"][0]


def test_bad_shaping_config_names_the_key(setup):
    model, sc = setup
    bad = copy.deepcopy(sc)
    bad["design"]["n_modes"] = 9
    with pytest.raises(ConfigError, match="shaping.design.n_modes"):
        st.check_config(bad, model)
    bad = copy.deepcopy(sc)
    bad["maneuver"]["duration"] = 2.0
    with pytest.raises(ConfigError, match="shaping.maneuver.duration"):
        st.check_config(bad, model)


def test_a_design_that_misses_its_tolerances_fails(setup):
    model, sc = setup
    bad = copy.deepcopy(sc)
    bad["design"]["maxiter"] = 1
    with pytest.raises(RuntimeError, match="did not meet its tolerances"):
        st.design(model, bad, "zvd")
