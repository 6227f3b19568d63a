"""Integration: the workflow on a reduced config (tests/config/config.yaml) in a temporary
directory: every table and figure is built, the tables agree with the book, a second call
has nothing to do, a beam change re-runs only that beam's rules, and reruns are identical
(the tests that run Snakemake do so in a private copy of the session's build)."""
import re
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from conftest import planned_jobs, run_snakemake, snakemake_output

from flexsc.io.artefacts import load

pytestmark = pytest.mark.integration


@pytest.fixture(scope="module")
def built(reduced_build):
    return reduced_build


@pytest.fixture
def tree(reduced_build_copy):
    """The build for a test that runs Snakemake in it: a private copy."""
    return reduced_build_copy


def test_every_table_and_figure_is_built(built):
    for t in ("table_3_2", "table_3_3", "table_3_3_saint_venant", "table_3_4", "table_3_5", "table_3_6"):
        assert (built / "results" / "tables" / f"{t}.csv").stat().st_size > 0
    for k in range(2, 8):
        assert (built / "results" / "figures" / f"fig_3_{k}.png").stat().st_size > 5000


def test_tables_agree_with_the_book(built):
    t32 = pd.read_csv(built / "results/tables/table_3_2.csv")
    assert set(t32.columns) >= {"omega_star", "mode", "value", "stable", "book", "rel_error"}
    assert t32["rel_error"].max() < 1e-3                          # 12 elements already
    t33 = pd.read_csv(built / "results/tables/table_3_3.csv")
    assert t33.loc[t33.warping, "rel_error"].max() < 1e-2
    t34 = pd.read_csv(built / "results/tables/table_3_4.csv")
    assert len(t34) == 30 and t34["rel_error"].max() < 1e-2
    t35 = pd.read_csv(built / "results/tables/table_3_5.csv")
    crit = t35[t35.critical]
    assert len(crit) == 6 and 2.0 < crit.omega_star.iloc[0] < 2.5 and crit.value.iloc[0] == 0.0
    past = t35[(t35.omega_star == 3.0) & (t35["mode"] == 1)]
    assert not past.stable.iloc[0] and np.isnan(past.value.iloc[0])   # diverged: reported, not garbage


def test_nothing_to_do_on_second_call(root, tree):
    out = snakemake_output(root, tree, "-n")
    assert "Nothing to be done" in out


def test_beam_change_reruns_only_that_beam(root, tree, tmp_path):
    cfg = (root / "tests" / "config" / "config.yaml").read_text()
    changed = tmp_path / "changed.yaml"
    changed.write_text(cfg.replace("example_3: {n_elements: 12}", "example_3: {n_elements: 12, EI_y: 190.0}"))
    jobs = planned_jobs(snakemake_output(root, tree, "-n", "--quiet", "rules", configfiles=[changed]))
    # the errata table reads every Table 3.1 beam, so it depends on this one too; the validation report
    # (rule validation_report) reads every results table, so also Table 3.4; Example III is the smart
    # beam's host (smart_beam.beam), so the chapter-4 chain reruns as well, and nothing else
    smart_beam_rules = set(re.findall(r"^rule (\w+):", (root / "workflow" / "rules" / "smart_beam.smk").read_text(), re.M))
    assert {"smart_beam_model", "control_ppf", "simulate_spin_ramp"} <= set(jobs)
    assert {k: v for k, v in jobs.items() if k not in smart_beam_rules} == {
        "mesh_beam": 1, "modal_sweep": 1, "table_3_4": 1, "fig_3_2": 1, "fig_3_3": 1, "mode_phases_example_3": 1,
        "errata_table_3_1": 1, "validation_report": 1, "all": 1}


def _tree_bytes(top):
    return {p.relative_to(top): p.read_bytes() for p in top.rglob("*") if p.is_file()}


def test_named_run_leaves_the_book_tree_alone(root, tree, tmp_path):
    """`run: {name: ...}` in an overlay builds under results/<name>/ (logs/<name>/, benchmarks/<name>/)
    with the changed value, and the default run's results/ stays byte-identical."""
    cfg = (root / "tests" / "config" / "config.yaml").read_text()
    overlay = tmp_path / "stiffer.yaml"
    overlay.write_text(cfg.replace("symmetric: {n_elements: 12}", "symmetric: {n_elements: 12, EI_y: 600.0}")
                       + "\nrun: {name: stiffer_beam}\n")
    before = _tree_bytes(tree / "results")
    run_snakemake(root, tree, "--cores", "2", "results/stiffer_beam/tables/table_3_2.csv", configfiles=[overlay])
    after = {k: v for k, v in _tree_bytes(tree / "results").items() if k.parts[0] != "stiffer_beam"}
    assert after == before
    assert (tree / "logs" / "stiffer_beam" / "tables").is_dir() and (tree / "benchmarks" / "stiffer_beam").is_dir()
    book = pd.read_csv(tree / "results/tables/table_3_2.csv")
    mine = pd.read_csv(tree / "results/stiffer_beam/tables/table_3_2.csv")
    assert len(mine) == len(book) and not np.allclose(mine["value"], book["value"], equal_nan=True)
    assert "Nothing to be done" in snakemake_output(root, tree, "-n")          # the default run is still up to date


def test_rerun_gives_identical_datasets(root, tree):
    path = tree / "results/modal/beam_example_3.h5"
    before = load(path)
    run_snakemake(root, tree, "--cores", "1", "--forcerun", "modal_sweep", "--until", "modal_sweep",
                  "results/modal/beam_example_3.h5")
    after = load(path)
    for key in ("modes/lam", "modes/Phi", "modes/Psi", "modes/frequency", "modes/branch"):
        np.testing.assert_array_equal(before[key], after[key])
    assert before.attrs["config_sha256"] == after.attrs["config_sha256"]


def test_shaping_stage(built):
    for k in range(13, 32):
        assert (built / "results" / "figures" / f"fig_5_{k}.png").stat().st_size > 5000
    res = pd.read_csv(built / "results/tables/shaping_residuals.csv")
    assert set(res.columns) == {"shaper", "freq_error_pct", "damping_ratio", "quantity", "peak", "rms", "variant"}
    assert set(res.variant) == {"book_setting"}          # the shaping stage's own slews
    nominal = res[(res.freq_error_pct == 0) & (res.damping_ratio == 0) & (res.quantity == "eta1")].set_index("shaper")
    assert nominal.loc["unshaped", "peak"] > 5 * nominal.loc["zv", "peak"]
    sweep = pd.read_csv(built / "results/tables/shaping_sweep.csv")
    assert len(sweep) == 2 * 4 * 6                      # 2 grid points x 4 shapers x 6 quantities


def _datasets(path):
    import h5py

    out = {}
    with h5py.File(path) as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


def test_rule_script_runs_standalone(root, built, tmp_path):
    """`python workflow/scripts/<rule>.py --target X` (flexsc.io.debug) runs the job of X
    in-process, from the Snakefile's DAG, and writes what Snakemake wrote."""
    script = root / "workflow" / "scripts" / "mesh_beam.py"
    help_ = subprocess.run([sys.executable, str(script), "--help"], capture_output=True, text=True, timeout=60)
    assert help_.returncode == 0 and "--target" in help_.stdout
    target = "results/mesh/beam_symmetric.h5"
    run = subprocess.run([sys.executable, str(script), "--target", target, "--directory", str(tmp_path),
                          "--configfile", str(root / "tests" / "config" / "config.yaml")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    assert (tmp_path / "logs" / "mesh" / "beam_symmetric.log").exists()
    ours, theirs = _datasets(tmp_path / target), _datasets(built / target)
    assert ours.keys() == theirs.keys()
    for key in ours:
        np.testing.assert_array_equal(ours[key], theirs[key], err_msg=key)
    assert load(tmp_path / target).attrs["config_sha256"] == load(built / target).attrs["config_sha256"]
    # a target of another rule's script is refused
    wrong = subprocess.run([sys.executable, str(script), "--target", "results/tables/table_3_2.csv", "--directory",
                            str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert wrong.returncode != 0 and "beam_table.py" in wrong.stderr


# --- value checks of every stage's tables ---------------------------------------------------------
def _merged(base, over):
    out = dict(base)
    for k, v in over.items():
        out[k] = _merged(base[k], v) if isinstance(v, dict) and isinstance(base.get(k), dict) else v
    return out


@pytest.fixture(scope="module")
def cfg(root, default_config):
    """The config the reduced workflow ran with (tests/config/config.yaml merged over the default)."""
    import yaml

    with open(root / "tests" / "config" / "config.yaml") as f:
        return _merged(default_config, yaml.safe_load(f))


def _table(built, name):
    return pd.read_csv(built / "results" / "tables" / f"{name}.csv")


def _metrics(built, name):
    """case -> metric -> value of a long `case, metric, value, unit, book` table."""
    t = _table(built, name)
    assert list(t.columns) == ["case", "metric", "value", "unit", "book"]
    assert not t.duplicated(["case", "metric"]).any()
    return {c: dict(zip(g.metric, g.value)) for c, g in t.groupby("case", sort=False)}, t


def test_every_results_table_is_checked(built):
    """A new table must get a value check here (names listed in the tests below)."""
    checked = {"table_3_2", "table_3_3", "table_3_3_saint_venant", "table_3_4", "table_3_5", "table_3_6",
               "errata_table_3_1", "mode_phases_example_3", "table_3_8", "table_3_8_extended", "wing_mode_sensitivity",
               "wing_spin_sweep",
               "table_3_9", "table_3_9_fem", "spacecraft_parameters", "first_vs_zero_order", "momentum_drift",
               "zero_input_deflection",
               "ppf_gains", "ppf_impulse", "ppf_random", "ppf_random_readings", "ppf_damping_models",
               "saturated_cases", "smc_vs_lqr", "spin_ramp_settling", "spin_ramp_study",
               "shaping_residuals", "shaping_sweep", "shaping_tradeoff", "shaping_robustness_variants",
               "shaping_robustness_ordering", "hub_plate_parameters", "hub_plate_calibration",
               "hub_plate_convergence", "attitude_metrics", "table_6_2", "coupling_metrics", "testbed_metrics",
               "sec_4_3_2_readings", "sec_4_3_2_book_rule", "sec_4_3_2_speed_cases", "sec_4_3_2_book_gains",
               "coupling_attitude_law_study", "testbed_7_3_sensitivity", "testbed_7_4_oscillation_windows",
               "testbed_7_4_ppf_first_swing", "testbed_7_4_wheel_lag", "testbed_7_4_voltage_bound"}
    tables = {p.stem for p in (built / "results" / "tables").glob("*.csv")}
    assert tables == checked, (tables - checked, checked - tables)


def test_spinning_beam_tables(built):
    # undamped gyroscopic system: each complex mode has its y bending in quadrature with its z
    # bending and its torsion in phase (or in opposition) with it (3.2.1.3)
    ph = _table(built, "mode_phases_example_3")
    assert len(ph) >= 2 and np.allclose(ph.abs_phase_v_w_deg, 90.0, atol=1e-6)
    assert np.allclose(np.abs(np.sin(np.radians(ph.phase_phi_w_deg))), 0.0, atol=1e-8)
    sv = _table(built, "table_3_3_saint_venant")
    assert len(sv) == 14 and not sv.warping.any() and sv.rel_error.abs().max() < 1e-2
    t36 = _table(built, "table_3_6")
    crit = t36[t36.critical]
    assert len(t36) == 60 and len(crit) == 6 and crit.value.iloc[0] == 0.0
    assert crit["mode"].tolist() == list(range(1, 7))
    ordered = t36[~t36.critical].dropna(subset=["value"]).groupby("omega_star").value
    assert ordered.apply(lambda v: v.is_monotonic_increasing).all()      # modes in frequency order
    err = _table(built, "errata_table_3_1")
    assert set(err.erratum) == {"Example I EI_z", "Example III m", "e is e_y", "I_s about the shear centre"}
    worst = err.groupby("erratum")[["rel_error_used", "rel_error_alternative"]].agg(lambda x: x.abs().max())
    assert (worst.rel_error_used < 5e-3).all() and (worst.rel_error_alternative > 0.1).all()   # the correction fits


def test_solar_wing_tables(built, cfg):
    t38 = _table(built, "table_3_8")
    assert t38["mode"].tolist() == list(range(1, 11))              # the book's ten modes
    six = t38[t38["mode"] <= 6]
    assert six.rel_error.abs().max() < 0.03                       # calibration tolerance, coarse mesh
    assert (six.description == six.book_description.str.replace("in plane", "in-plane")).all()
    ext = _table(built, "table_3_8_extended")
    assert {"pinned_6", "refit_10"} <= set(ext.fit)
    pinned = ext[(ext.fit == "pinned_6") & ext.target.isin([f"mode_{k}" for k in range(1, 7)])]
    assert len(pinned) == 6 and pinned.rel_error.abs().max() < 0.03
    sens = _table(built, "wing_mode_sensitivity")
    assert set(sens.parameter) == set(cfg["solar_wing"]["calibration"]["free"])
    assert np.isfinite(sens.d_residual_d_ln_p).all() and sens.d_residual_d_ln_p.abs().max() > 0.1
    sweep = _table(built, "wing_spin_sweep")
    rest = sweep[sweep.omega_star == 0].set_index("mode")
    np.testing.assert_allclose(rest.loc[1, "value_hz"], t38.set_index("mode").loc[1, "value_hz"], rtol=1e-6)
    assert rest.loc[1, "omega_star_frequency"] == pytest.approx(1.0, abs=1e-6)


def test_spacecraft_tables(built, cfg):
    t39 = _table(built, "table_3_9")
    g = cfg["spacecraft"]["gamma_grid_deg"]
    assert set(t39.parameter_set) == {"book", "fe"}
    assert (t39.value_hz > 0).all() and t39.gamma_deg.between(g["start"], g["stop"]).all()
    fem = _table(built, "table_3_9_fem")
    base = fem[fem.variant == fem.base_set]
    assert len(base) and (base.change_vs_base_pct.abs() < 1e-9).all()
    par = _table(built, "spacecraft_parameters").set_index(["quantity", "gamma_deg"])
    # J_xx of the FE wing set is the book's; J_yy +7 %, J_zz +19 % (docs/spacecraft.md: the book's J_zz is too small)
    assert par.xs("J_xx", level="quantity").rel_difference.abs().max() < 1e-3
    assert par.xs("J_yy", level="quantity").rel_difference.abs().between(0.05, 0.09).all()
    assert par.xs("J_zz", level="quantity").rel_difference.abs().between(0.17, 0.22).all()
    fz = _table(built, "first_vs_zero_order").set_index(["wing_rate_dps", "axis"])
    assert fz.loc[(20, "yaw"), "max_euler_deviation_deg"] > fz.loc[(5, "yaw"), "max_euler_deviation_deg"] > 0
    # the zero-input runs start from the configured static tip deflection; the largest deflection
    # recomputed from the simulation artefacts
    import h5py

    dfl = _table(built, "zero_input_deflection")
    ini = cfg["spacecraft"]["simulation"]["initial"]["tip_deflection"]
    assert np.allclose(dfl.initial_tip_deflection_m, ini, rtol=1e-9)
    for r in dfl.itertuples():
        with h5py.File(built / "results" / "sim" / f"zero_input_{r.wing_rate_dps:g}.h5") as f:
            tip = np.linalg.norm(f[f"{r.model}/tip"][()], axis=1)
        assert r.max_tip_deflection_m == pytest.approx(tip.max(), rel=1e-9)     # CSV: 10 digits
    drift = _table(built, "momentum_drift")
    first, zero = drift[drift.model == "first_order"], drift[drift.model == "zero_order"]
    for rtol, grp in first.groupby("rtol"):
        assert grp.relative_drift.max() < 100 * rtol              # first-order model conserves momentum
    assert zero.relative_drift.min() > 0.1                        # the zero-order model does not


def test_smart_beam_tables(built, cfg):
    sb = cfg["smart_beam"]
    gains = _table(built, "ppf_gains")
    assert {"rest", "design"} <= set(gains.speed) and {"Kc", "Cc", "G"} <= set(gains.quantity)
    rest_kc = gains[(gains.speed == "rest") & (gains.quantity == "Kc")]
    assert len(rest_kc) == sb["ppf"]["n_filters"] and rest_kc.rel_error.abs().max() < 0.1   # filter tuned to the mode
    imp = _table(built, "ppf_impulse").set_index(["loop", "direction"])
    for d in ("y", "z"):
        assert imp.loc[("closed", d), "reduction_50s_pct"] > imp.loc[("open", d), "reduction_50s_pct"] + 30
    rnd = _table(built, "ppf_random")
    assert set(rnd.quantity) >= {"y", "z"} and (rnd.max_closed < rnd.max_open).all()
    readings = _table(built, "ppf_random_readings")
    st = sb["studies"]
    assert set(readings.damping_model) == set(st["random"]["damping_models"])
    assert (readings.n_seeds == len(st["random"]["seeds"])).all()
    assert (readings.reduction_min_pct <= readings.reduction_pct + 1e-9).all()
    assert (readings.reduction_pct <= readings.reduction_max_pct + 1e-9).all()
    dm = _table(built, "ppf_damping_models")
    assert set(dm.damping_model) == set(st["damping_models"]) and set(dm["loop"]) == {"open", "closed"}
    sat = _table(built, "saturated_cases").set_index("case")
    assert list(sat.index) == ["case_1", "case_2", "case_3"]
    assert (sat.max_commanded_voltage_V <= sat.voltage_limit_V + 1e-9).all()
    assert sat.settling_time_s["case_3"] < sat.settling_time_s["case_2"] < sat.settling_time_s["case_1"]
    smc = _table(built, "smc_vs_lqr").set_index("controller")
    assert set(smc.index) == {"SMC", "LQR"} and (smc.max_voltage_V <= sb["voltage_limit"] + 1e-9).all()
    assert (smc.final_tip_mm < 0.05 * smc[["max_tip_y_mm", "max_tip_z_mm"]].max(axis=1)).all()
    ramp = _table(built, "spin_ramp_settling")
    assert set(ramp.controller) == {"open", "invariable", "variable"} and (ramp.max_abs > 0).all()
    study = _table(built, "spin_ramp_study")
    assert set(study.damping_model) == set(st["ramp"]["damping_models"])
    assert set(study.zeta_c) == set(st["ramp"]["zeta_c"]) and np.isfinite(study.value).any()


def test_shaping_study_tables(built, cfg):
    sh, study = cfg["shaping"], cfg["shaping_study"]
    trade = _table(built, "shaping_tradeoff")
    assert set(trade.duration_s) == set(sh["tradeoff"]["durations"])
    assert set(trade.shaper) == {"unshaped", sh["tradeoff"]["shaper"]}
    t = trade.set_index("shaper")
    assert t.eta1_peak[sh["tradeoff"]["shaper"]] < 0.5 * t.eta1_peak["unshaped"]
    var = _table(built, "shaping_robustness_variants")
    assert set(var.variant) == {"book_setting", *study["variants"]} and set(var.shaper) == set(study["shapers"])
    assert (var.peak >= var.rms - 1e-12).all()
    order = _table(built, "shaping_robustness_ordering")
    assert set(order.variant) == {"book_setting", *study["variants"]}
    ranked = order.apply(lambda r: sorted(["zv", "zvd", "zvdd"], key=lambda s: r[f"peak_{s}"]), axis=1)
    assert (ranked.str.join(" < ") == order.ranking).all()        # the ranking column matches its peaks


def test_hub_plate_tables(built, cfg):
    hp = cfg["hub_plate"]
    par = _table(built, "hub_plate_parameters").set_index("quantity")
    assert par.value["J_total"] == pytest.approx(10.00, abs=1e-6) and par.book["J_total"] == 10.0
    assert par.value["J_hub"] == hp["hub_inertia"]
    f = [par.value[f"f{k}"] for k in range(1, hp["n_modes"] + 1)]
    assert f == sorted(f) and 0.4 < f[0] < 0.7                     # 1.5 m x 1.4 mm aluminium cantilever
    cal = _table(built, "hub_plate_calibration").set_index("quantity")
    assert 0 < cal.value["r0"] < hp["r0_bracket"][1]
    conv = _table(built, "hub_plate_convergence")
    assert {tuple(m) for m in hp["convergence_meshes"]} == set(zip(conv.n_length, conv.n_width))
    first = conv[conv["mode"] == 1]
    assert first.rel_to_finest.abs().max() < 0.02
    assert first.frequency_hz.iloc[-1] == pytest.approx(first.euler_bernoulli_hz.iloc[-1], rel=0.05)


def test_attitude_metrics(built, cfg):
    m, t = _metrics(built, "attitude_metrics")
    assert set(m) == {"hinf_hub_plate", "hinf_spacecraft", "hinf_spacecraft_tv", "smc_hub_plate", "smc_spacecraft"}
    for case, metrics in m.items():
        assert {"settling_time_s", "final_error_deg", "peak_torque_Nm", "max_tip_displacement_mm",
                "initial_tip_amplitude_mm"} <= metrics.keys(), case
        kind = case.split("_")[0]
        assert ({"hinf_level"} if kind == "hinf" else {"boundary_layer_entry_s"}) <= metrics.keys(), case
    assert "worst_frozen_norm" in m["hinf_spacecraft_tv"]
    # H-infinity: the closed loop meets its level; the hub-plate torque within the wheel's limit
    for case in ("hinf_hub_plate", "hinf_spacecraft"):
        assert m[case]["closed_loop_norm"] < m[case]["hinf_level"]
    assert m["hinf_hub_plate"]["peak_torque_Nm"] <= cfg["attitude_hinf"]["hub_plate"]["torque_limit"] + 1e-9
    # SMC hub plate: boundary-layer entry at J (s0 - Phi) / k with s0 = lambda 2 sin(theta0 / 2) (guide 2.3: 19.8 s)
    s = cfg["attitude_smc"]["hub_plate"]
    s0 = s["lam"] * 2 * np.sin(np.radians(s["theta0_deg"]) / 2)
    t_bl = cfg["hub_plate"]["target_total_inertia"] * (s0 - s["phi"]) / s["k"]
    assert t_bl == pytest.approx(19.8, abs=1e-9)
    assert m["smc_hub_plate"]["boundary_layer_entry_s"] == pytest.approx(t_bl, abs=0.3)
    assert m["smc_hub_plate"]["peak_torque_Nm"] == pytest.approx(s["k"], rel=0.05)
    assert abs(m["smc_hub_plate"]["final_error_deg"]) < 0.5
    book = t.dropna(subset=["book"])
    assert {("smc_hub_plate", "boundary_layer_entry_s")} <= set(zip(book.case, book.metric))
    t62 = _table(built, "table_6_2")
    init = t62[t62.quantity.str.startswith("initial")].dropna(subset=["book"])
    assert len(init) and np.allclose(init.value, init.book, atol=1e-9)


def _check_twin_metrics(m, cases, cfg_cases, v_limits, torque_limit):
    assert set(m) == set(cases)
    must = {"voltage_min_V", "voltage_max_V", "max_tip_displacement_mm", "tip_amplitude_at_10s_mm",
            "tip_amplitude_at_15s_mm", "attitude_reached_s", "boundary_layer_entry_s", "rate_jitter_after_dps",
            "final_attitude_deg", "root_strain_amplitude_during_microstrain",
            "root_strain_amplitude_after_microstrain", "peak_wheel_torque_Nm"}
    for case, metrics in m.items():
        assert must <= metrics.keys(), case
        ppf = cfg_cases[case].get("ppf", False)
        if ppf:
            assert v_limits[0] - 1e-9 <= metrics["voltage_min_V"] <= metrics["voltage_max_V"] <= v_limits[1] + 1e-9
        else:
            assert np.isnan(metrics["voltage_min_V"]) and np.isnan(metrics["voltage_max_V"]), case
        limit = torque_limit(case)
        assert 0 < metrics["peak_wheel_torque_Nm"] <= limit + 1e-9, case
        assert metrics["max_tip_displacement_mm"] > 0


def test_coupling_metrics(built, cfg):
    c = cfg["coupling"]
    m, _ = _metrics(built, "coupling_metrics")
    # |tau| <= k of the SMC law; the H-infinity cases' torque limit
    _check_twin_metrics(m, ["slew_10deg", "slew_10deg_ppf", "slew_10deg_printed", "slew_10deg_printed_ppf",
                            "slew_10deg_hinf", "slew_10deg_hinf_ppf", "slew_60deg", "slew_60deg_ppf"], c["cases"],
                        c["voltage_limits"], lambda case: c["cases"][case].get("k", c["cases"][case].get("torque_limit")))
    # the 6.2 H-infinity law closes a stable loop on the patched plate and its PPF damps the plate after the slew
    assert m["slew_10deg_hinf_ppf"]["root_strain_amplitude_after_microstrain"] < \
        0.1 * m["slew_10deg_hinf"]["root_strain_amplitude_after_microstrain"]
    assert np.isnan(m["slew_10deg_hinf"]["boundary_layer_entry_s"])
    # the PPF damps the plate after the fast 10 deg slew (by orders of magnitude; after the slow 60 deg slew
    # the residual strain is tiny either way, 0.02-0.1 microstrain, and not compared)
    assert m["slew_10deg_ppf"]["root_strain_amplitude_after_microstrain"] < \
        0.1 * m["slew_10deg"]["root_strain_amplitude_after_microstrain"]


def test_testbed_metrics(built, cfg):
    tb = cfg["testbed"]
    m, _ = _metrics(built, "testbed_metrics")
    _check_twin_metrics(m, ["bang_bang", "shaped", "shaped_nominal", "smc", "smc_ppf", "lambda_0.2", "lambda_0.1",
                            "lambda_0.05", "ideal_smc_ppf"], tb["cases"], tb["instruments"]["amplifier"]["v_limits"],
                        lambda case: tb["instruments"]["wheel"]["torque_limit"])   # the wheel: 0.1 N m
    assert m["bang_bang"]["peak_wheel_torque_Nm"] == pytest.approx(tb["bang_bang"]["level"], rel=1e-6)
    # the shaped torque leaves far less vibration than bang-bang
    assert m["shaped"]["root_strain_amplitude_after_microstrain"] < \
        0.2 * m["bang_bang"]["root_strain_amplitude_after_microstrain"]
    assert m["ideal_smc_ppf"]["rate_jitter_after_dps"] < m["smc_ppf"]["rate_jitter_after_dps"]   # no sensor noise


def test_validation_report(built):
    """Statuses from the allowed set, `ok` means within tolerance, and a config that is not the book's
    setting (the reduced config: fewer modes and elements, shorter runs) makes exactly the numbers
    that depend on the changed book keys `not_comparable`, naming them; the project's own numerical
    choices (meshes, tolerances: sources `invented`) leave a number comparable."""
    from flexsc.reports.validation import STATUSES

    val = pd.read_csv(built / "results" / "validation" / "validation.csv")
    assert len(val) > 50 and set(val.status) <= set(STATUSES)
    ok = val[val.status == "ok"]
    assert len(ok) > 0 and (ok.rel_error.abs() <= ok.tolerance + 1e-12).all()     # "ok" means within tolerance
    nc = val[val.status == "not_comparable"]
    assert len(nc) > 0 and nc.evidence.str.startswith("config differs from the book's setting").all()
    assert not nc.evidence.str.contains("hub_plate.mesh|solver|output_step").any()   # invented keys: comparable
    chapter = val.section.str.split(".").str[0]
    assert "7" not in set(chapter[val.status == "not_comparable"])     # the testbed: only invented keys reduced
    assert (built / "results" / "validation" / "book_vs_computed.png").stat().st_size > 5000


def test_chapter_4_and_7_studies(built):
    """The study tables behind the chapter-4 errata and the 7.3 / 7.4 readings (docs/smart_beam.md,
    docs/coupling_testbed.md): the book's rule reproduces its own printed K_c, C_c to the print's
    rounding; some reading of the beam diverges before the book's 1.2 pi; the robust shaped torque
    leaves far less residual strain than bang-bang on every plate within +-5 %."""
    t = built / "results" / "tables"
    rule = pd.read_csv(t / "sec_4_3_2_book_rule.csv")
    assert len(rule) == 10 and (rule.rel_error.abs() <= rule.rounding + 0.01).all()
    rd = pd.read_csv(t / "sec_4_3_2_readings.csv")
    crit = rd[rd.quantity == "Omega_critical_over_book_speed"].value
    assert len(crit) >= 2 and (crit < 1).any() and (crit > 0).all()     # the reduced config tries 3 readings
    sens = pd.read_csv(t / "testbed_7_3_sensitivity.csv")
    worst = sens[sens.metric == "root_strain_p2p_after_microstrain"].groupby("case").value.max()
    assert worst["shaped"] < 0.2 * worst["bang_bang"]
    win = pd.read_csv(t / "testbed_7_4_oscillation_windows.csv")
    assert {"smc", "smc_ppf"} <= set(win.case) and (win.value > 0).all()     # and their ratio per window
    # the idealised loop of the first-swing table (linear, unsaturated, no instruments) closed by the
    # designed PPF reproduces the twin's own ratios of the in-slew oscillation and strain
    fsw = pd.read_csv(t / "testbed_7_4_ppf_first_swing.csv")
    assert len(fsw) == 1 + 2 * (3 + 2) + 1 and (fsw.stable == 1).all()
    best = fsw[fsw.family == "single_optimised"].iloc[0]          # the reduced config's one optimisation
    grid = fsw[(fsw.family == "single") & (fsw.strain_during_ratio <= 1.5)]
    assert best.strain_during_ratio <= 1.5 * (1 + 1e-9) and best.osc_during_ratio <= grid.osc_during_ratio.min() + 1e-3
    tm = pd.read_csv(t / "testbed_metrics.csv").pivot(index="case", columns="metric", values="value")
    row = fsw[fsw.family == "design"].iloc[0]
    for ideal, metric in (("osc_during_ratio", "root_strain_oscillation_during_microstrain"),
                          ("strain_during_ratio", "root_strain_amplitude_during_microstrain")):
        assert row[ideal] == pytest.approx(tm.loc["smc_ppf", metric] / tm.loc["smc", metric], rel=0.1)
    # the wheel-lag study at the nominal lag is the twin cases' own runs; its ratios are to SMC alone
    wl = pd.read_csv(t / "testbed_7_4_wheel_lag.csv")
    assert len(wl) == 5 * 2 * 3 and set(wl.case) == {"smc", "smc_ppf"}
    nominal = wl[wl.time_constant_s == 0.05].pivot(index="case", columns="metric", values="value")
    for case in ("smc", "smc_ppf"):
        for metric in nominal.columns:
            assert nominal.loc[case, metric] == pytest.approx(tm.loc[case, metric], rel=1e-9)
    ref = wl[wl.case == "smc"].set_index(["time_constant_s", "metric"]).value
    mine = wl[wl.case == "smc_ppf"].set_index(["time_constant_s", "metric"])
    np.testing.assert_allclose(mine.ratio, mine.value / ref.loc[mine.index], rtol=1e-9)
    # the patch-voltage bound under the same torque: within the amplifier's limits and the strain
    # bound, and no worse than no voltage (a feasible point of its programme)
    vb = pd.read_csv(t / "testbed_7_4_voltage_bound.csv").iloc[0]
    assert vb.hold_s == 0.5 and vb.voltage_min_V >= -500 and vb.voltage_max_V <= 1500
    assert vb.strain_during_ratio <= 1.5 * (1 + 1e-6) and vb.osc_during_ratio <= 1.0 + 1e-9
    assert vb.osc_during_microstrain == pytest.approx(vb.osc_during_ratio * vb.osc_during_without_microstrain, rel=1e-9)
    assert (built / "results" / "figures" / "testbed_7_4_voltage_bound.png").stat().st_size > 5000
    # the PPF design (coupling.ppf.criterion free_hub_energy): the chosen kappa_s has the least plate
    # energy under a hub torque among the feasible ones, below the loop without PPF
    tr = load(built / "results" / "coupling" / "plant.h5")["ppf_tradeoff"]
    feas, energy = np.asarray(tr["feasible"]).astype(bool), np.asarray(tr["free_hub_energy_ratio"])
    chosen = int(np.asarray(tr["chosen"]))
    assert feas[chosen] and energy[chosen] == energy[feas].min() and (energy < 1).all()
    law = pd.read_csv(t / "coupling_attitude_law_study.csv")
    assert len(law) >= 2 and (law.attitude_reached_s > 0).all()
    hinf = law.set_index("reading").loc["hinf_robust"]          # the "robust control" reading (6.2 H-infinity law)
    assert hinf.voltage_inside_limits and hinf.time_unchanged_5pc and np.isnan(hinf.voltage_min_V)


