"""The testbed twin (flexsc.testbed): instrument round trips, saturations, exactness of the ZOH
plant step, agreement with the ideal simulation, seeded noise."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from flexsc.control import coupling_ppf as cp
from flexsc.testbed import instruments as ins
from flexsc.testbed import twin as tw
from test_piezo_plate import synthetic_plant

DEG = math.pi / 180


@pytest.fixture(scope="module")
def plant():
    return synthetic_plant()


def noisy():
    return tw.Instruments(fog=ins.FOG(scale_factor_error=1e-3, bias_dps=0.01, noise_dps=0.05),
                          strain=ins.StrainChain(gauge_factor_error=0.01, noise_V=2e-3),
                          wheel=ins.Wheel(time_constant=0.05, delay_steps=5))


def test_gyro_scale_factor_round_trip():
    fog = ins.FOG()
    assert fog.volts(1 * DEG) == pytest.approx(46.9e-3)
    for w in (-0.05, 0.0, 0.07):
        assert fog.rate(fog.volts(w)) == pytest.approx(w, abs=1e-15)
    bad = ins.FOG(scale_factor_error=1e-3)
    assert bad.rate(bad.volts(0.07)) == pytest.approx(0.07 * 1.001, rel=1e-12)
    adc = ins.ADC(bits=16, full_scale_V=10.0)
    assert abs(fog.rate(adc(fog.volts(0.05))) - 0.05) <= 0.5 * adc.lsb / fog.sf + 1e-15


def test_strain_gauge_factor_round_trip():
    ch = ins.StrainChain(gauge_factor=2.15, excitation_V=5.0, amplifier_gain=1000.0)
    assert ch.volts(1e-6) == pytest.approx(5.0 * 2.15 / 4 * 1e-6 * 1000)
    for e in (-4e-6, 0.0, 6e-6):
        assert ch.strain(ch.volts(e)) == pytest.approx(e, abs=1e-18)
    bad = ins.StrainChain(gauge_factor_error=0.01)
    assert bad.strain(bad.volts(5e-6)) == pytest.approx(5e-6 * 1.01, rel=1e-12)


def test_lowpass_unit_gain_and_lag():
    lp = ins.LowPass(order=2, cutoff_hz=5.0)
    f = lp.make(500.0)
    y = [f.step(1.0) for _ in range(2000)]
    assert y[-1] == pytest.approx(1.0, abs=1e-9)
    assert lp.phase_lag_deg(5.0, 500.0) == pytest.approx(90.0, abs=2.0)     # Butterworth: 90 deg at cut-off (order 2)


def bang(t):
    return 0.08 if 0.5 <= t < 1.5 else (-0.08 if 1.5 <= t < 2.5 else 0.0)


def test_zoh_step_is_exact_for_a_held_torque(plant):
    """Instruments off, drag on: the twin under a torque that switches on sample instants equals a
    tight continuous integration (the ZOH step is the exact solution of the linear part)."""
    setup = tw.TwinSetup(dt=2e-3, t_end=4.0, drag_viscous=0.03, record_every=1)
    run = tw.run_twin(plant, tw.OpenLoopTorque(bang), tw.Instruments().ideal(), setup)
    A, B = plant.state_space(drag=0.03)
    X = []
    x = np.zeros(A.shape[0])
    edges = [0.0, 0.5, 1.5, 2.5, 4.0]
    for a, b in zip(edges[:-1], edges[1:]):
        u = bang(0.5 * (a + b))
        te = run["t"][(run["t"] >= a) & (run["t"] < b)]
        sol = solve_ivp(lambda t, y, u=u: A @ y + B[:, 0] * u, (a, b), x, t_eval=np.r_[te, b], method="DOP853",
                        rtol=1e-12, atol=1e-14)
        assert sol.success
        X.append(sol.y[:, :-1].T)
        x = sol.y[:, -1]
    X = np.vstack(X + [x[None]])
    np.testing.assert_allclose(run["theta"], X[:, 0], atol=1e-11)
    np.testing.assert_allclose(run["eta"], X[:, 1:plant.n + 1], atol=1e-11)
    np.testing.assert_allclose(run["omega"], X[:, plant.n + 1], atol=1e-11)


def test_twin_without_instruments_reproduces_the_ideal_closed_loop(plant):
    """SMC + PPF: the sampled controller (ZOH plant, exact discrete PPF) converges to the continuous
    ideal simulation as dt -> 0 (first order in dt)."""
    law = cp.smc_law_single_axis(0.2, 0.1, 0.05, plant.J_total)
    ppf = cp.design_ppf(plant, 0.4, 0.5)
    ideal = cp.simulate_coupled(plant, law, ppf, math.radians(60), 8.0, output_step=0.01, max_step=0.02)
    errs = []
    for dt in (2e-3, 1e-3):
        setup = tw.TwinSetup(dt=dt, t_end=8.0, theta0=math.radians(60), record_every=int(round(0.01 / dt)))
        run = tw.run_twin(plant, tw.SmcPpfController(law, ppf, dt), tw.Instruments().ideal(), setup)
        n = min(run["t"].size, ideal["t"].size)
        np.testing.assert_allclose(run["t"][:n], ideal["t"][:n], atol=1e-9)
        errs.append(max(np.abs(run["theta"][:n] - ideal["theta"][:n]).max() / math.radians(60),
                        np.abs(run["tip"][:n] - ideal["tip"][:n]).max() / np.abs(ideal["tip"]).max()))
    assert errs[1] < 5e-3
    assert errs[1] < 0.7 * errs[0]          # converging with dt


def test_saturations_never_exceeded(plant):
    """A huge attitude gain and PPF gain: the wheel torque stays within +-0.1 N m, the momentum
    within 4 N m s (up to one sample of torque), the patch voltage within [-500, 1500] V."""
    law = cp.smc_law_single_axis(2.0, 50.0, 0.001, plant.J_total)
    ppf = cp.design_ppf(plant, 0.4, 0.9)
    ppf = cp.PPF(ppf.omega_c, ppf.zeta_c, ppf.G * 1e3, ppf.B_s, ppf.kappa)
    setup = tw.TwinSetup(dt=2e-3, t_end=6.0, theta0=math.radians(60), record_every=1)
    inst = noisy()
    run = tw.run_twin(plant, tw.SmcPpfController(law, ppf, setup.dt), inst, setup)
    assert np.abs(run["tau_wheel"]).max() <= 0.1 + 1e-12
    assert np.abs(run["tau_cmd"]).max() > 0.1               # the command did ask for more
    assert run["V"].min() >= -500 and run["V"].max() <= 1500
    assert max(-run["V"].min() / 500, run["V"].max() / 1500) == pytest.approx(1.0, abs=1e-3)   # it saturates
    sym = tw.Instruments(amplifier=ins.Amplifier(v_limits=(-1000.0, 1000.0)))       # the Table 6.3 option
    run1 = tw.run_twin(plant, tw.SmcPpfController(law, ppf, setup.dt), sym, setup)
    assert np.abs(run1["V"]).max() <= 1000
    # momentum limit with a long push
    wheel = ins.Wheel(h_max=0.05, time_constant=0.0)
    run2 = tw.run_twin(plant, tw.OpenLoopTorque(lambda t: 0.1), tw.Instruments(wheel=wheel),
                       tw.TwinSetup(dt=2e-3, t_end=2.0, record_every=1))
    assert np.abs(run2["h_wheel"]).max() <= 0.05 + 0.1 * 2e-3 + 1e-12
    assert run2["tau_wheel"][-1] == 0.0


def test_same_seed_same_run_other_seed_other_run(plant):
    law = cp.smc_law_single_axis(0.2, 0.1, 0.05, plant.J_total)
    ppf = cp.design_ppf(plant, 0.4, 0.5)

    def go(seed):
        setup = tw.TwinSetup(dt=2e-3, t_end=2.0, theta0=math.radians(60), seed=seed)
        return tw.run_twin(plant, tw.SmcPpfController(law, ppf, setup.dt), noisy(), setup)

    a, b, c = go(7), go(7), go(8)
    for k in ("rate_raw", "strain_raw", "theta", "V", "tau_cmd"):
        np.testing.assert_array_equal(a[k], b[k])
    assert np.abs(a["rate_raw"] - c["rate_raw"]).max() > 0
    assert np.abs(a["theta"] - c["theta"]).max() > 0


def test_config_checks_name_the_key():
    import copy

    import yaml

    from flexsc.io.config import ConfigError
    from flexsc.stages import coupling as stc
    from flexsc.stages import testbed as stt
    from pathlib import Path
    cfg = yaml.safe_load(open(Path(__file__).resolve().parents[1] / "config" / "config.yaml"))
    stc.check_coupling(cfg["coupling"])
    stt.check_testbed(cfg["testbed"])
    for section, check, path, value, key in [
            ("coupling", stc.check_coupling, ("ppf", "kappa"), 1.2, "coupling.ppf.kappa"),
            ("coupling", stc.check_coupling, ("voltage_limits",), [100.0, 1500.0], "coupling.voltage_limits"),
            ("testbed", stt.check_testbed, ("instruments", "lpf_rate", "cutoff_hz"), 600.0,
             "testbed.instruments.lpf_rate.cutoff_hz"),
            ("testbed", stt.check_testbed, ("bang_bang", "level"), 0.2, "testbed.bang_bang.level"),
            ("testbed", stt.check_testbed, ("bang_bang", "t_switch"), 15.0, "testbed.bang_bang.t_switch"),
            # the H-infinity law has no sliding-mode gains; the SMC needs them; the PPF design slew is an SMC slew
            ("coupling", stc.check_coupling, ("cases", "slew_10deg_hinf", "lam"), 0.2, "coupling.cases.slew_10deg_hinf.lam"),
            ("coupling", stc.check_coupling, ("cases", "slew_10deg", "law"), "hinf", "coupling.cases.slew_10deg.lam"),
            ("coupling", stc.check_coupling, ("ppf", "design_case"), "slew_10deg_hinf_ppf", "coupling.ppf.design_case")]:
        c = copy.deepcopy(cfg[section])
        node = c
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value
        with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
            check(c)


def _residual_p2p(plant, tau, t_after, t_end):
    """Peak-to-peak root strain after t_after of the free hub-plate driven by tau(t) (linear model)."""
    import scipy.signal as ss
    A, B = plant.state_space()
    n = plant.n
    t = np.arange(0.0, t_end, 0.002)
    C = np.zeros((1, A.shape[0]))
    C[0, 1:n + 1] = plant.root_strain
    _, y, _ = ss.lsim(ss.StateSpace(A, B[:, :1], C, np.zeros((1, 1))), np.array([tau(x) for x in t]), t)
    return float(np.ptp(y[t >= t_after]))


def test_robust_torque_keeps_peak_and_angle_and_is_insensitive_to_frequency(plant):
    from flexsc.testbed import maneuvers as mv
    nu = mv.free_hub_modes(plant)
    T1 = 2 * math.pi / nu[0]
    levels = np.r_[np.full(8, 0.08), np.full(8, -0.08)]          # a bang-bang staircase, 0.3 T1 per step
    base = mv.VATorque(t0=0.5, duration=16 * 0.3 * T1, levels=levels, nu=nu[:1], result=None)
    rob = mv.robust_torque(base, plant, 2, 1)
    assert mv.robust_torque(base, plant, 0) is base
    assert rob.duration == pytest.approx(base.duration + T1 / math.sqrt(1 - plant.zeta**2), rel=1e-9)
    t = np.arange(0.0, rob.t0 + rob.duration + 1.0, 1e-3)
    tr, tb = np.array([rob(x) for x in t]), np.array([base(x) for x in t])
    assert np.abs(tr).max() <= np.abs(tb).max() + 1e-12
    # the same rigid angle (double integral of the torque) and zero net impulse
    ang = lambda u: np.sum(np.cumsum(u) * 1e-3) * 1e-3  # noqa: E731
    assert ang(tr) == pytest.approx(ang(tb), rel=1e-3)
    end = rob.t0 + rob.duration
    for scale in (0.95, 1.05):
        p = plant.with_frequency_scale(scale).truncated(1)
        r_base = _residual_p2p(p, base, end, end + 3 * T1)
        r_rob = _residual_p2p(p, rob, end, end + 3 * T1)
        assert r_rob < 0.05 * r_base, scale
    with pytest.raises(ValueError, match="order"):
        mv.robust_torque(base, plant, 4)


def test_frequency_scale_scales_only_frequencies(plant):
    p = plant.with_frequency_scale(1.03)
    np.testing.assert_allclose(p.omega, 1.03 * plant.omega, rtol=1e-15)
    np.testing.assert_array_equal(p.D, plant.D)
    np.testing.assert_array_equal(p.B_a, plant.B_a)
    with pytest.raises(ValueError):
        plant.with_frequency_scale(0.0)


def test_oscillation_windows_and_sensitivity_summary():
    import pandas as pd

    from flexsc.reports import testbed as rep
    P = 2.0
    t = np.arange(0.0, 20.0, 0.01)
    a = {"t": t, "strain_filt": 1e-6 * (3.0 * t + np.sin(2 * np.pi * t / P))}          # trend + 2 ue p2p
    b = {"t": t, "strain_filt": 1e-6 * np.where(t < 7.5, 1.0, 0.25) * np.sin(2 * np.pi * t / P)}
    w = rep.oscillation_windows({"a": a, "b": b}, P, 5.0, 20.0)
    va = w[(w["case"] == "a")]["value"].to_numpy()
    assert va[1:3] == pytest.approx(2.0, rel=0.02)          # the trend removed (end windows padded)
    ratio = w[w["case"] == "b/a"]["value"].to_numpy()
    assert ratio[2] == pytest.approx(0.25, rel=0.03) and ratio[1] > 0.9
    grid = pd.DataFrame([{"case": c, "frequency_scale": f, "zeta": z, "metric": rep.RESIDUAL, "value": v,
                          "unit": "1e-6"}
                         for c, vals in (("bang_bang", (9.0, 5.0)), ("shaped", (0.3, 0.9)))
                         for z in (0.002, 0.01) for f, v in zip((0.95, 1.05), vals if z == 0.01 else np.array(vals) / 2)])
    tab = rep.sensitivity_table(grid)
    summ = tab[tab["frequency_scale"].isna()]
    worst = summ[(summ["metric"] == f"worst_{rep.RESIDUAL}") & summ["zeta"].isna()].set_index("case")["value"]
    assert worst["bang_bang"] == 9.0 and worst["shaped"] == 0.9
    r = summ[(summ["metric"] == f"worst_{rep.RESIDUAL}_ratio_to_bang_bang") & (summ["zeta"] == 0.002)]
    assert r.set_index("case")["value"]["shaped"] == pytest.approx(0.45 / 4.5)


def test_sensitivity_config_checks_name_the_key():
    import copy

    import yaml
    from pathlib import Path

    from flexsc.io.config import ConfigError
    from flexsc.stages import testbed as stt
    cfg = yaml.safe_load(open(Path(__file__).resolve().parents[1] / "config" / "config.yaml"))["testbed"]
    for mutate, key in [(lambda c: c["sensitivity"].update(cases=["smc"]), "testbed.sensitivity.cases"),
                        (lambda c: c["sensitivity"]["frequency_scale"].update(min=1.0),
                         "testbed.sensitivity.frequency_scale"),
                        (lambda c: c["oscillation_windows"].update(cases=["bang_bang"]),
                         "testbed.oscillation_windows.cases"),
                        (lambda c: c["ppf_first_swing"].update(torque_case="smc_ppf"),
                         "testbed.ppf_first_swing.torque_case"),
                        (lambda c: c["ppf_first_swing"].update(torque_case="shaped"),
                         "testbed.ppf_first_swing.torque_case"),
                        (lambda c: c["ppf_first_swing"].update(first_window=45.0),
                         "testbed.ppf_first_swing.first_window"),
                        (lambda c: c["ppf_first_swing"]["optimised"].update(zeta_c=[1.0, 0.5]),
                         "testbed.ppf_first_swing.optimised.zeta_c"),
                        (lambda c: c["ppf_first_swing"]["optimised"].update(omega_c_scale=[2.0, 2.0]),
                         "testbed.ppf_first_swing.optimised.omega_c_scale"),
                        (lambda c: c["voltage_bound"].update(hold=[0.5, 0.015]),     # record step 0.01 s
                         "testbed.voltage_bound.hold")]:
        c = copy.deepcopy(cfg)
        mutate(c)
        with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
            stt.check_testbed(c)


def test_twin_damping_is_the_plates_unless_its_key_says_otherwise(plant):
    """testbed.zeta null (the default): the twin's plate keeps the coupling plant's damping, the
    plate's hub_plate.damping_ratio; a number is the twin's own (7.4.3: the experiment decays more
    slowly than the simulation)."""
    from flexsc.stages import testbed as stt
    assert stt.twin_plant({"zeta": None}, plant) is plant
    assert stt.twin_plant({"zeta": 0.002}, plant).zeta == 0.002
    assert stt.twin_plant({"zeta": 0.002}, plant).omega is plant.omega


@pytest.mark.parametrize("kind", ["smc_ppf", "smc", "open_loop"])
def test_compiled_loop_equals_the_python_loop(plant, kind):
    """testbed.backend fast (flexsc.testbed.twin_fast) runs the reference loop's arithmetic: every
    recorded history agrees to rounding, with every instrument on (noise, A/D, filters, delay,
    wheel lag, D/A), the PPF and the momentum limit."""
    from flexsc.testbed import maneuvers as mv

    law = cp.smc_law_single_axis(0.2, 0.1, 0.05, plant.J_total)
    ppf = cp.design_ppf(plant, 0.4, 0.5)
    ctl = {"smc_ppf": tw.SmcPpfController(law, ppf, 2e-3), "smc": tw.SmcPpfController(law, None, 2e-3),
           "open_loop": tw.OpenLoopTorque(mv.bang_bang(0.5, 2.0, 3.5, 0.08))}[kind]
    inst = tw.Instruments(fog=ins.FOG(scale_factor_error=1e-3, bias_dps=0.01, noise_dps=0.05),
                          strain=ins.StrainChain(gauge_factor_error=0.01, noise_V=2e-3),
                          wheel=ins.Wheel(h_max=0.3, time_constant=0.05, delay_steps=5))
    runs = {b: tw.run_twin(plant, ctl, inst, tw.TwinSetup(dt=2e-3, t_end=6.0, seed=5, record_every=3, backend=b,
                                                          theta0=math.radians(60) if kind != "open_loop" else 0.0))
            for b in ("reference", "fast")}
    ref, fast = runs["reference"], runs["fast"]
    np.testing.assert_array_equal(ref["t"], fast["t"])
    for k in tw.RECORDED + ("V", "eta"):
        assert ref[k].shape == fast[k].shape, k
        if np.isnan(ref[k]).all():                   # s of an open-loop run
            assert np.isnan(fast[k]).all(), k
            continue
        scale = max(float(np.nanmax(np.abs(ref[k]))), 1e-300)
        np.testing.assert_allclose(fast[k], ref[k], rtol=0, atol=1e-10 * scale, err_msg=k)
    assert np.abs(ref["V"]).max() > 0 if kind == "smc_ppf" else np.all(ref["V"] == 0)


def test_torque_profiles_sample_as_their_scalar_calls(plant):
    """The open-loop torque sequence of the compiled loop is the profiles' scalar calls, exactly."""
    from flexsc.testbed import maneuvers as mv
    from flexsc.shaping import shapers as sh

    t = np.arange(0, 8001) * 1e-3
    va = mv.VATorque(t0=0.5, duration=4.0, levels=np.linspace(-0.05, 0.08, 16), nu=np.array([3.0]), result=None)
    rob = mv.RobustTorque(base=va, shaper=sh.classic_shaper(2, 3.0, 0.01), mode=1)
    for prof in (mv.bang_bang(0.5, 2.0, 3.5, 0.08), va, rob):
        np.testing.assert_array_equal(prof.sample(t), [prof(x) for x in t])
        np.testing.assert_array_equal(tw.OpenLoopTorque(prof).sequence(t), [prof(x) for x in t])


def test_torque_response_is_the_solution_of_the_loop(plant):
    """coupling_ppf.torque_response (exact ZOH of Eq 6.65, hub free) against solve_ivp on the
    same second-order system under the same held torque; a PPF of zero gain is no PPF."""
    ppf = cp.ppf_from_gains(plant, 0.4, [2.0e5, 1.0e5])
    dt, tau = 0.01, np.r_[np.full(150, 0.1), np.full(150, -0.05)]
    eta = cp.torque_response(plant, ppf, tau, dt, drag=0.03)
    M, C, K = cp.second_order_matrices(plant, ppf, 0.0, 0.03)
    N = M.shape[0]

    def rhs(t, x):
        f = np.zeros(N)
        f[0] = tau[min(int(t / dt + 1e-9), tau.size - 1)]
        return np.r_[x[N:], np.linalg.solve(M, f - C @ x[N:] - K @ x[:N])]
    t = dt * np.arange(tau.size + 1)
    ref = solve_ivp(rhs, (0, t[-1]), np.zeros(2 * N), t_eval=t, rtol=1e-11, atol=1e-14, max_step=dt / 4, method="DOP853")
    np.testing.assert_allclose(eta, ref.y[1:1 + plant.n].T, atol=1e-8 * np.abs(eta).max())
    zero = cp.ppf_from_gains(plant, 0.4, [0.0, 0.0])
    np.testing.assert_allclose(cp.torque_response(plant, zero, tau, dt), cp.torque_response(plant, None, tau, dt),
                               atol=1e-14 * np.abs(eta).max())


def test_free_hub_loop_stability_follows_the_static_softening(plant):
    """Eq 6.65 with the hub free: a PPF of static softening kappa_s < 1 is stable, > 1 diverges
    statically (a real eigenvalue crosses zero), as in the hub-clamped 6.61 (sensor collocated)."""
    B_s = plant.B_a[:, 0] * 30.0
    for kappa, stable in ((0.5, True), (0.95, True), (1.05, False)):
        lam = cp.free_hub_closed_loop(plant, cp.design_ppf(plant, 0.4, kappa, B_s=B_s), drag=0.03)
        assert (lam.real.max() <= 1e-9 * np.abs(lam).max()) == stable


def test_ppf_first_swing_rows_compare_every_ppf_with_none(plant):
    """The 7.4 first-swing table: every row's ratios are to the loop without PPF under the same
    torque; a vanishing gain gives ratios of 1, the design row has the design's static softening;
    under a torque step a strong PPF softens the plate (strain during > 1.5x at kappa_s 0.9) and
    damps the swings after the first one more than the first."""
    from flexsc.stages import testbed as stt
    fs = {"first_window": 5.0, "kappa": [1e-6, 0.5, 0.9], "mode1_share": 3, "omega_c_scale": [1.0], "zeta_c": [0.4],
          "optimised": {"families": []}}
    design = cp.design_ppf(plant, 0.4, 0.5)
    tau = np.full(2000, -0.1)
    rows = stt.ppf_first_swing_rows(fs, plant, design, tau, 0.01, 0.03, [0.0, 20.0], 2 * math.pi / plant.omega[0])
    assert len(rows) == 1 + 3 * (3 + 1)
    assert rows[0]["family"] == "design" and rows[0]["kappa_s"] == pytest.approx(0.5)
    tiny = [r for r in rows if r["kappa_s"] == 1e-6]
    for r in tiny:
        for m in ("osc_first_window_ratio", "osc_second_window_ratio", "osc_during_ratio", "strain_during_ratio"):
            assert r[m] == pytest.approx(1.0, abs=1e-4)
    big = [r for r in rows if r["kappa_s"] == 0.9 and r["family"] == "single"][0]
    assert big["stable"] == 1 and big["strain_during_ratio"] > 1.5        # the static softening 1/(1 - 0.9)
    assert big["osc_second_window_ratio"] < big["osc_first_window_ratio"]  # the PPF acts after the first swing


def test_optimised_first_swing_ppf_beats_every_feasible_grid_ppf_of_its_family(plant):
    """The optimised rows of the 7.4 first-swing table: the single filter found by differential
    evolution keeps the strain bound and has no more in-slew oscillation than any single-filter
    grid PPF that keeps it; the book family (Omega_c = Omega, a gain per filter) no more than any
    of its grid splits; and an optimiser stopped before its tolerance fails instead of reporting."""
    from flexsc.core.errors import NumericalFailure
    from flexsc.stages import testbed as stt
    opt = {"families": ["single", "book"], "strain_bounds": [1.5], "kappa_max": 0.95, "omega_c_scale": [0.5, 2.0],
           "zeta_c": [0.05, 1.0], "de": {"seed": 3, "popsize": 8, "maxiter": 200, "tol": 1e-3}}
    fs = {"first_window": 2.5, "kappa": [0.1, 0.2, 0.3, 0.4], "mode1_share": 5, "omega_c_scale": [0.8, 1.0, 1.3],
          "zeta_c": [0.2, 0.4, 0.7], "optimised": opt}
    tau = np.full(500, -0.1)
    period = 2 * math.pi / plant.omega[0]
    rows = stt.ppf_first_swing_rows(fs, plant, cp.design_ppf(plant, 0.4, 0.3), tau, 0.02, 0.03, [0.0, 10.0], period)
    assert [r["family"] for r in rows[-2:]] == ["single_optimised", "book_optimised"]
    for family in ("single", "book"):
        best = next(r for r in rows if r["family"] == f"{family}_optimised")
        feasible = [r["osc_during_ratio"] for r in rows
                    if r["family"] == family and r["stable"] and r["strain_during_ratio"] <= 1.5]
        assert best["strain_bound"] == 1.5 and best["strain_during_ratio"] <= 1.5 * (1 + 1e-9)
        assert feasible and best["osc_during_ratio"] <= min(feasible) + 1e-3
        assert best["kappa_s"] <= 0.95
    with pytest.raises(NumericalFailure, match="first-swing PPF optimisation"):
        stt.ppf_first_swing_rows({**fs, "kappa": [], "optimised": {**opt, "de": {**opt["de"], "maxiter": 1}}},
                                 plant, cp.design_ppf(plant, 0.4, 0.3), tau, 0.02, 0.03, [0.0, 10.0], period)
