"""Numerical failures fail their rule (docs/conventions.md, section 5): each check is provoked by
a tolerance that is too tight or a bound that binds, and the diagnostic names what failed and the config keys that
control it; a metric that does not exist is NaN, never a substitute number."""
import copy
import logging

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import flexsc.control.saturated as sat
from flexsc.control.lqr import complex_lqr
from flexsc.control.lti_sim import envelope_reduction, simulate_lti
from flexsc.control.smc import simulate_feedback
from flexsc.core.errors import NumericalFailure, check_solve_ivp, controlled_by
from flexsc.modal.spin_sweep import check_mac, spin_sweep
from flexsc.stages import smart_beam as stage


@pytest.fixture(scope="module")
def cfg(smart_beam_cfg):
    c = copy.deepcopy(smart_beam_cfg)
    c["saturated"]["t_end"] = 6.0
    return c


@pytest.fixture(scope="module")
def sat_setup(cfg):
    return stage._sat_setup(cfg)


# --- the exception and its diagnostics ----------------------------------------------------------
def test_numerical_failure_names_arguments_and_keys():
    err = NumericalFailure("solver X missed its tolerance", {"rtol": 1e-8})
    assert isinstance(err, RuntimeError)             # existing callers catching RuntimeError still do
    with pytest.raises(NumericalFailure) as info:
        with controlled_by("a.b.rtol", "a.b.atol"):
            raise err
    msg = str(info.value)
    assert "solver X missed its tolerance" in msg and "rtol = 1e-08" in msg and "a.b.rtol, a.b.atol" in msg
    assert info.value.keys == ("a.b.rtol", "a.b.atol")


def test_check_solve_ivp_on_a_real_blow_up():
    # y' = y^2, y(0) = 1 blows up at t = 1: RK45 stops with status -1
    sol = solve_ivp(lambda t, y: y**2, (0.0, 2.0), [1.0], rtol=1e-8, atol=1e-10)
    assert sol.status == -1
    with pytest.raises(NumericalFailure, match=r"blow-up \(solve_ivp\) failed: status -1.*rtol = 1e-08"):
        check_solve_ivp(sol, "blow-up", t_end=2.0, rtol=1e-8)
    ok = solve_ivp(lambda t, y: -y, (0.0, 1.0), [1.0])
    assert check_solve_ivp(ok, "decay", t_end=1.0) is ok


# --- saturated control (4.2.2) --------------------------------------------------------------------
def _failing_solve_ivp(*args, **kwargs):
    """solve_ivp that stops a third of the way with status -1, as RK45 does when its step size
    underflows (a too-tight tolerance on a fast mode)."""
    sol = solve_ivp(*args, **kwargs)
    keep = max(sol.t.size // 3, 1)
    sol.t, sol.y = sol.t[:keep], sol.y[:, :keep]
    sol.status, sol.success = -1, False
    sol.message = "Required step size is less than spacing between numbers."
    return sol


def test_case_3_integrator_failure_fails_with_keys(cfg, monkeypatch):
    import scipy.integrate

    # flexsc.control.saturated imports solve_ivp where it integrates (not at module import)
    monkeypatch.setattr(scipy.integrate, "solve_ivp", _failing_solve_ivp)
    with pytest.raises(NumericalFailure) as info:
        stage.saturated_simulations(cfg)
    msg = str(info.value)
    assert "gain-scheduled closed loop" in msg and "status -1" in msg
    assert "smart_beam.saturated.rtol" in msg and "smart_beam.saturated.atol" in msg


def test_largest_eps_cap_is_not_a_result(sat_setup, cfg):
    rm, Q0, x0, levels = sat_setup
    with pytest.raises(NumericalFailure, match="upper bracket"):
        sat.largest_eps(rm.A, rm.B, Q0, cfg["voltage_limit"], x0, hi=1e-3 * levels[0]["eps"])
    # through the stage: an initial state so small that x(0) is inside every ellipsoid up to the cap
    tiny = copy.deepcopy(cfg)
    tiny["saturated"]["x0_scale"] = 1e-12
    with pytest.raises(NumericalFailure) as info:
        stage.saturated_data(tiny)
    assert "bracket binds" in str(info.value) and "smart_beam.saturated.x0_scale" in str(info.value)
    huge = copy.deepcopy(cfg)
    huge["saturated"]["x0_scale"] = 1e12
    with pytest.raises(NumericalFailure, match="lower bracket.*smart_beam.voltage_limit"):
        stage.saturated_data(huge)


def test_alpha_cap_at_its_bound_fails(sat_setup):
    rm, Q0, x0, levels = sat_setup
    K = levels[0]["K"]
    assert sat.alpha_cap(rm.A, rm.B, K, 100.0) < 100.0            # the default is an interior optimum
    with pytest.raises(NumericalFailure, match="search bound alpha = 0.01.*alpha_max"):
        sat.alpha_cap(rm.A, rm.B, K, 1e-2)


def test_lqr_residual_and_stability_enforced(sat_setup):
    rm, Q0, x0, levels = sat_setup
    R = np.eye(rm.B.shape[1])
    K, P, eig, res = complex_lqr(rm.A, rm.B, Q0, R)
    assert res < 1e-10 and eig.real.max() < 0
    with pytest.raises(NumericalFailure, match="Riccati residual .* exceeds the tolerance 1e-30"):
        complex_lqr(rm.A, rm.B, Q0, R, residual_tol=1e-30)
    with pytest.raises(NumericalFailure, match="closed loop not stable"):
        complex_lqr(rm.A, rm.B, Q0, R, stability_margin=1e3)
    # no stabilising solution: an unstable mode the input cannot reach
    with pytest.raises(NumericalFailure, match="Riccati solver failed"):
        complex_lqr(np.array([[1.0]]), np.array([[0.0]]), np.array([[1.0]]), np.array([[1.0]]))


def test_lqr_stage_names_its_keys(cfg, monkeypatch):
    # the stage's LQR under a residual tolerance no solver can meet
    monkeypatch.setattr(stage, "complex_lqr", lambda *a, **k: complex_lqr(*a, **k, residual_tol=1e-30))
    with pytest.raises(NumericalFailure) as info:
        stage.lqr_data(cfg)
    msg = str(info.value)
    assert "Riccati residual" in msg and "smart_beam.lqr.q_energy" in msg and "smart_beam.lqr.r" in msg


# --- other integrators and LTI runs --------------------------------------------------------------
def test_feedback_integration_failure(sat_setup):
    rm, Q0, x0, levels = sat_setup
    law = lambda x: 1e6 * np.full(rm.B.shape[1], float(np.vdot(x, x).real))  # noqa: E731  quadratic blow-up
    t = np.linspace(0.0, 5.0, 51)
    with pytest.raises(NumericalFailure, match="feedback closed loop.*status -1"):
        simulate_feedback(rm.A, rm.B, rm.Ctip, law, 1e3 * x0, t)


def test_lti_overflow_raises():
    with np.errstate(over="ignore", invalid="ignore"):
        with pytest.raises(NumericalFailure, match="non-finite state"):
            simulate_lti(np.array([[100.0]]), np.array([[1.0]]), np.array([1.0]), np.zeros((10, 1)), 1.0)


# --- metrics that do not exist are NaN -----------------------------------------------------------
def _old_settling_time(t, y, fraction):
    a = np.abs(np.atleast_2d(np.asarray(y).T).T).max(axis=1)
    idx = np.where(a > fraction * a.max())[0]
    return float(t[idx[-1]]) if idx.size else 0.0


def test_settling_time_nan_when_it_never_settles():
    from flexsc.control.metrics import settling_time

    def stage_settling(t, y, fraction):          # the smart-beam reading (stages.smart_beam.SETTLING)
        return settling_time(t, y, fraction, **stage.SETTLING)

    t = np.linspace(0.0, 10.0, 1001)
    decaying = np.exp(-t) * np.cos(5 * t)
    assert stage_settling(t, decaying, 0.02) == _old_settling_time(t, decaying, 0.02) < 10.0
    two = np.column_stack([decaying, 0.5 * decaying])
    assert stage_settling(t, two, 0.02) == _old_settling_time(t, two, 0.02)
    growing = np.exp(0.1 * t) * np.cos(5 * t)
    assert _old_settling_time(t, growing, 0.02) == 10.0            # the end time, as if it were a result
    assert np.isnan(stage_settling(t, growing, 0.02))
    assert _old_settling_time(t, np.zeros_like(t), 0.02) == 0.0
    assert np.isnan(stage_settling(t, np.zeros_like(t), 0.02))
    assert np.isnan(stage_settling(t, np.full_like(t, np.nan), 0.02))


def test_settled_flag_in_the_stage_outputs(cfg):
    out = stage.saturated_simulations(cfg)
    for case, d in out.items():
        ts = d["settling_time"].value
        assert d["settled"].value == bool(np.isfinite(ts)), case
    # Case I (low gain) is far from settled after 6 s: NaN and flagged, not t_end
    assert np.isnan(out["case_1"]["settling_time"].value) and not out["case_1"]["settled"].value


def test_envelope_reduction_of_zero_response_is_nan():
    t = np.linspace(0, 1, 11)
    assert np.isnan(envelope_reduction(t, np.zeros(11), 0.5))
    assert envelope_reduction(t, np.r_[1.0, np.zeros(10)], 0.5) == 1.0


# --- mode tracking ---------------------------------------------------------------------------------
def test_low_mac_warns_or_raises(caplog):
    Om = np.array([0.0, 1.0, 2.0])
    mac = np.array([1.0, 0.95, 0.42])
    with caplog.at_level(logging.WARNING, logger="flexsc.modal.spin_sweep"):
        assert check_mac(mac, Om, 0.9, label="example_1") == [2]
    assert "example_1" in caplog.text and "0.42" in caplog.text and "2 rad/s" in caplog.text
    with pytest.raises(NumericalFailure, match="mode tracking of example_1: smallest MAC 0.42"):
        check_mac(mac, Om, 0.9, on_low_mac="raise", label="example_1")
    assert check_mac(mac, Om, 0.4) == []


def test_spin_sweep_mac_threshold_binds():
    from conftest import SYMMETRIC
    from flexsc.fe.beam import assemble, build_mesh, omega0

    section, L = SYMMETRIC
    mats = assemble(build_mesh(section, L, 8))
    Om = np.linspace(0.0, 0.5, 3) * omega0(section, L)
    res = spin_sweep(mats, Om, 3)                     # no threshold: as before
    assert res.mac[0] == 1.0
    with pytest.raises(NumericalFailure, match="mode tracking of sym: smallest MAC"):
        spin_sweep(mats, Om, 3, min_mac=1.0 + 1e-9, on_low_mac="raise", label="sym")
    again = spin_sweep(mats, Om, 3, min_mac=0.0, on_low_mac="raise", label="sym")
    np.testing.assert_array_equal(again.lam, res.lam)


def test_spin_sweep_eigensolver_failure():
    from conftest import SYMMETRIC
    from flexsc.fe.beam import assemble, build_mesh, omega0

    section, L = SYMMETRIC
    mats = assemble(build_mesh(section, L, 8))
    import flexsc.modal.spin_sweep as ss

    def no_convergence(*a, **k):
        import scipy.sparse.linalg as spla
        raise spla.ArpackNoConvergence("ARPACK error -1: No convergence", np.array([]), np.array([]))

    mp = pytest.MonkeyPatch()
    mp.setattr(ss, "complex_modes", no_convergence)
    try:
        with pytest.raises(NumericalFailure, match="did not converge.*tol = 1e-08"):
            ss.spin_sweep(mats, [0.0, 0.1 * omega0(section, L)], 2)
    finally:
        mp.undo()


# --- PPF optimiser --------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def ppf_setup(smart_beam_cfg):
    c = copy.deepcopy(smart_beam_cfg)
    return stage._ppf_setup(c)


def test_ppf_gain_at_bound_flagged_or_raised(ppf_setup):
    from flexsc.control.lqr import energy_weight
    from flexsc.control.ppf import optimise_ppf_gains

    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = ppf_setup
    Qw = energy_weight(rm, sb.mats)
    bounds = (1.5, 4.0)                            # the optimum lies below 1.5 for some gains: binds
    kw = dict(seed=1, popsize=5, maxiter=300, tol=1e-2)
    r = 1e-2 / 30.0**2
    res = optimise_ppf_gains(rm, Kc, Cc, Ta, Ts, Qw, r, bounds, **kw)
    assert res["at_bound"].any()
    with pytest.raises(NumericalFailure, match="at the search bound.*bounds_log10"):
        optimise_ppf_gains(rm, Kc, Cc, Ta, Ts, Qw, r, bounds, on_bound="raise", **kw)
    with pytest.raises(NumericalFailure, match="Lyapunov solve: relative residual"):
        optimise_ppf_gains(rm, Kc, Cc, Ta, Ts, Qw, r, (-2.0, 4.0), seed=1, popsize=5, maxiter=300, tol=0.5,
                           lyapunov_tol=1e-300)
