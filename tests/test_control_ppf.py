"""Gain-scheduled PPF (book 4.3): compensator follows the structure, PPF polarity adds
damping, differential evolution converges (seeded) to a stable design or fails loudly."""

import numpy as np
import pytest
import yaml

from flexsc.control.ppf import optimise_ppf_gains, ppf_closed_loop
from flexsc.stages.smart_beam import _ppf_setup, ppf_data, ppf_simulations, ppf_tables
from flexsc.control.lqr import energy_weight


@pytest.fixture(scope="module")
def cfg(root):
    c = yaml.safe_load(open(root / "config" / "config.yaml"))["smart_beam"]
    c["n_elements"] = 16
    c["ppf"]["de"] = {"seed": 1, "popsize": 6, "maxiter": 200, "tol": 1e-4}
    c["sim"]["t_end"] = 20.0
    c["sim"]["dt"] = 0.02
    return c


@pytest.fixture(scope="module")
def setup(cfg):
    return _ppf_setup(cfg)


def test_compensator_follows_structure_and_speed_below_critical(setup, cfg):
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = setup
    assert Om < Om_c and replaced == (cfg["ppf"]["Omega_book"] >= Om_c)
    np.testing.assert_allclose(np.sqrt(Kc), rm.frequency[:5])
    np.testing.assert_allclose(Cc, 2 * cfg["ppf"]["zeta_c"] * rm.frequency[:5])


def test_ppf_polarity_adds_damping_to_mode_1(setup):
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = setup

    def mode1_decay(g):
        A, _, _ = ppf_closed_loop(rm, Kc, Cc, np.array([g, 0, 0, 0, 0.0]), Ta, Ts)
        ev = np.linalg.eigvals(A)
        near = ev[np.argsort(np.abs(ev - rm.lam[0]))[:1]]
        return -near.real.max()

    assert mode1_decay(20.0) > 3 * mode1_decay(0.0)


def test_optimised_design_is_stable(cfg):
    data, attrs = ppf_data(cfg)
    for label in ("design", "rest"):
        d = data[label]
        assert np.all(d["closed_loop_eig"].value.real < 0)
        assert d["lyapunov_residual"].value < 1e-8
        assert np.all(d["G"].value > 0)


def test_non_converged_optimiser_raises(setup):
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = setup
    Q = energy_weight(rm, sb.mats)
    with pytest.raises(RuntimeError, match="did not converge"):
        optimise_ppf_gains(rm, Kc, Cc, Ta, Ts, Q, 1e-8, (-2, 4), seed=0, popsize=5, maxiter=2, tol=1e-12)


def test_impulse_closed_loop_reduces_and_respects_voltage(cfg):
    data, _ = ppf_data(cfg)
    sims, _ = ppf_simulations(cfg, data["design"]["G"].value)
    raw = {c: {k: v.value for k, v in s.items()} for c, s in sims.items()}
    assert raw["impulse"]["max_imag"] < 1e-9
    imp, ran = ppf_tables(raw, cfg["sim"]["envelope_window"], {})
    red = imp.set_index(["loop", "direction"])["reduction_50s_pct"]
    assert red["closed", "z"] > red["open", "z"] + 10
    assert np.abs(raw["impulse"]["voltage"]).max() <= cfg["voltage_limit"]


def test_ppf_cost_is_the_lyapunov_trace_of_scipy(rng=None):
    """ppf_cost's inlined Bartels-Stewart solve equals scipy's solve_continuous_lyapunov (the
    speed-up must not change the design: bit for bit here, on a complex closed loop)."""
    import scipy.linalg as sla

    from flexsc.control.ppf import ppf_cost

    r = np.random.default_rng(3)
    n = 8
    A = r.standard_normal((n, n)) + 1j * r.standard_normal((n, n)) - 6.0 * np.eye(n)
    M = r.standard_normal((n, n))
    Q = M @ M.T
    Cu = r.standard_normal((2, n))
    J, mre = ppf_cost(A, Q, Cu, 0.3)
    W = Q + 0.3 * (Cu.conj().T @ Cu)
    P = sla.solve_continuous_lyapunov(A.conj().T, -W)
    assert J == float(np.real(np.trace(P)) / n)
    assert mre == float(np.linalg.eigvals(A).real.max()) < 0
    assert ppf_cost(A + 7.0 * np.eye(n), Q, Cu, 0.3)[0] == np.inf      # unstable: infinite cost
