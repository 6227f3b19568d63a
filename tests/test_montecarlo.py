"""Monte Carlo campaigns: samples from seed and index alone (chunking changes nothing), the
binomial interval on known cases, the summary statistics against numpy."""
import math

import numpy as np
import pandas as pd
import pytest

from flexsc.control import montecarlo as mc
from flexsc.stages import montecarlo as sm

DISP = [mc.Dispersion("plate_frequency_scale", "uniform", 0.95, 1.05),
        mc.Dispersion("fog_bias", "normal", -4.4e-5, 2.2e-4, mean=8.73e-5, std=4.4e-5)]


def test_sample_depends_on_seed_and_index_only():
    a = mc.draw_sample(DISP, 11, 5)
    # drawn alone, in a batch, after other samples: the same sample
    assert mc.draw_samples(DISP, 11, [0, 1, 2, 3, 4, 5])[5] == a
    assert mc.draw_samples(DISP, 11, [5, 9])[0] == a
    assert mc.draw_sample(DISP, 11, 6) != a
    assert mc.draw_sample(DISP, 12, 5) != a


def test_draws_stay_in_bounds_and_follow_the_distribution():
    vals = np.array([list(mc.draw_sample(DISP, 3, i)[0].values()) for i in range(4000)])
    assert vals[:, 0].min() >= 0.95 and vals[:, 0].max() <= 1.05
    assert vals[:, 1].min() >= -4.4e-5 and vals[:, 1].max() <= 2.2e-4
    assert abs(vals[:, 0].mean() - 1.0) < 0.003                      # uniform: mean 1, sd 0.029/sqrt(4000)
    assert abs(np.median(vals[:, 1]) - 8.73e-5) < 3e-6               # truncation symmetric about 8.73e-5 +- 3 sd


def test_chunk_size_does_not_change_the_samples():
    """Chunks of 1, 2 and 3 samples of a run_chunk-like loop give the same table."""
    def chunked(chunk):
        rows = []
        for a, b in mc.chunk_ranges(7, chunk):
            rows += [{"index": i, "seed": s, **v} for i, (v, s) in zip(range(a, b), mc.draw_samples(DISP, 5, range(a, b)))]
        return pd.DataFrame(rows).to_csv(index=False, float_format="%.17g")
    assert chunked(1) == chunked(2) == chunked(3) == chunked(7)
    assert mc.chunk_ranges(7, 3) == [(0, 3), (3, 6), (6, 7)]


def _wilson(k, n, z):
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return c - h, c + h


@pytest.mark.parametrize("k,n", [(0, 10), (10, 10), (7, 20), (95, 100)])
def test_wilson_interval_matches_the_formula(k, n):
    lo, hi = mc.binomial_interval(k, n, 0.95, "wilson")
    elo, ehi = _wilson(k, n, 1.959963984540054)
    assert lo == pytest.approx(max(elo, 0.0), abs=1e-12) and hi == pytest.approx(min(ehi, 1.0), abs=1e-12)


def test_clopper_pearson_on_known_cases():
    # k = 0: upper bound 1 - (alpha/2)^(1/n); k = n: lower bound (alpha/2)^(1/n)
    assert mc.binomial_interval(0, 10, 0.95, "exact") == pytest.approx((0.0, 1 - 0.025 ** 0.1))
    assert mc.binomial_interval(10, 10, 0.95, "exact") == pytest.approx((0.025 ** 0.1, 1.0))
    with pytest.raises(ValueError):
        mc.binomial_interval(3, 2)


def test_summary_statistics_match_numpy_and_count_nan_as_failed():
    rng = np.random.default_rng(0)
    v = rng.normal(40.0, 2.0, 50)
    v[3] = np.nan
    s = mc.metric_statistics(v)
    f = v[np.isfinite(v)]
    assert s["n_finite"] == 49 and s["mean"] == pytest.approx(f.mean()) and s["std"] == pytest.approx(f.std(ddof=1))
    for p in mc.PERCENTILES:
        assert s[f"p{p}"] == pytest.approx(np.percentile(f, p))
    req = mc.Requirement("attitude_reached_s", "<=", 1.05, relative=True)
    met = mc.requirement_met(v, req, nominal=40.0)
    assert met.sum() == np.sum(f <= 42.0) and not met[3]


def test_summary_table_shares_and_intervals():
    samples = pd.DataFrame({"index": range(10), "attitude_reached_s": [40.0] * 7 + [50.0, 60.0, np.nan]})
    camp = {"dispersions": {}, "requirements": [{"metric": "attitude_reached_s", "comparison": "<=",
                                                  "threshold": 1.2, "relative": True}]}
    t = sm.summary_table(samples, camp, {"attitude_reached_s": 40.0}, {"attitude_reached_s": "s"})
    row = t.iloc[0]
    assert (row["limit"], row["met"], row["share"]) == (48.0, 7, 0.7)
    assert (row["ci_low"], row["ci_high"]) == pytest.approx(_wilson(7, 10, 1.959963984540054))


def test_rank_correlation_sees_the_driver():
    x = np.column_stack([np.arange(20.0), np.r_[np.ones(10), -np.ones(10)][np.random.default_rng(1).permutation(20)],
                         np.zeros(20)])
    y = np.exp(x[:, 0] / 5)
    r = mc.rank_correlations(x, y)
    assert r[0] == pytest.approx(1.0) and abs(r[1]) < 0.6 and math.isnan(r[2])


def test_bad_dispersions_are_refused():
    with pytest.raises(ValueError):
        mc.Dispersion("x", "uniform", 1.0, 1.0)
    with pytest.raises(ValueError):
        mc.Dispersion("x", "normal", 0.0, 1.0, mean=2.0, std=0.1)
    with pytest.raises(ValueError):
        mc.Dispersion("x", "lognormal", 0.0, 1.0)


def test_twin_chunks_are_bit_identical_and_dispersions_reach_the_plant():
    """Samples 1-2 of a short SMC twin campaign run as one chunk or two, on the synthetic plant."""
    import yaml

    from test_piezo_plate import synthetic_plant

    cfg = yaml.safe_load(open("config/config.yaml"))["testbed"]
    cfg["cases"] = {"smc": {**cfg["cases"]["smc"], "t_end": 2.0, "during": [0.0, 1.0], "after": [1.0, 2.0]}}
    camp = {"case": "smc", "seed": 9, "dispersions": {
        "plate_frequency_scale": {"distribution": "uniform", "min": 0.9, "max": 1.1},
        "fog_bias": {"distribution": "normal", "mean": 0.0, "std": 1e-4, "min": -3e-4, "max": 3e-4},
        "initial_rate": {"distribution": "uniform", "min": -1e-3, "max": 1e-3}}}
    plant = synthetic_plant()
    one = sm.run_chunk(cfg, plant, None, camp, 1, 3)
    two = pd.concat([sm.run_chunk(cfg, plant, None, camp, i, i + 1) for i in (1, 2)],
                    ignore_index=True)
    assert one.to_csv(index=False, float_format="%.17g") == two.to_csv(index=False, float_format="%.17g")
    assert one["final_attitude_deg"].nunique() == 2       # different samples, different runs
    from flexsc.testbed import montecarlo as tmc
    from flexsc.testbed import twin as tw

    p, _, s = tmc.dispersed_twin(plant, tw.Instruments(), tw.TwinSetup(), {"plate_frequency_scale": 1.1,
                                                                           "rigid_inertia_offset": 0.5,
                                                                           "initial_rate": 1e-3}, 4)
    assert np.allclose(p.omega, 1.1 * plant.omega) and p.J_total == plant.J_total + 0.5
    assert (s.omega0, s.seed) == (1e-3, 4)
    with pytest.raises(ValueError):
        tmc.dispersed_twin(plant, tw.Instruments(), tw.TwinSetup(), {"hub_mass": 1.0}, 0)


def test_coupling_campaign_samples_depend_on_seed_and_index_only():
    """A 6.4 coupling campaign (continuous simulation of the slew on dispersed plates, the law and
    the PPF of the nominal plate): the same samples whatever the chunks, different samples differ."""
    import pandas as pd
    import yaml

    from flexsc.control import coupling_ppf as cp
    from flexsc.stages import montecarlo as sm
    from test_piezo_plate import synthetic_plant

    cfg = yaml.safe_load(open("config/config.yaml"))["coupling"]
    cfg["cases"] = {"slew": {**cfg["cases"]["slew_10deg_ppf"], "t_end": 3.0, "during": [0.0, 2.0], "after": [2.0, 3.0]}}
    plant = synthetic_plant()
    ppf = cp.design_ppf(plant, 0.4, 0.5)
    camp = {"subsystem": "coupling", "case": "slew", "seed": 11, "dispersions": {
        "plate_frequency_scale": {"distribution": "uniform", "min": 0.9, "max": 1.1},
        "initial_attitude_offset": {"distribution": "normal", "mean": 0.0, "std": 0.01, "min": -0.03, "max": 0.03}}}
    one = sm.run_chunk(cfg, plant, ppf, camp, 0, 2)
    two = pd.concat([sm.run_chunk(cfg, plant, ppf, camp, i, i + 1) for i in (0, 1)], ignore_index=True)
    assert one.to_csv(index=False, float_format="%.17g") == two.to_csv(index=False, float_format="%.17g")
    assert one["tip_vibration_amplitude_mm"].nunique() == 2 and np.isfinite(one["voltage_max_V"]).all()


def test_a_coupling_campaign_refuses_an_instrument_dispersion(default_config):
    import copy

    from flexsc.io.config import ConfigError
    from flexsc.stages.montecarlo import check_montecarlo

    cfg = copy.deepcopy(default_config)
    camp = cfg["montecarlo"]["campaigns"]["coupling_slew_10deg_ppf"]
    camp["dispersions"] = {**camp["dispersions"], "fog_bias": {"distribution": "uniform", "min": 0.0, "max": 1e-4}}
    with pytest.raises(ConfigError, match=r"montecarlo\.campaigns\.coupling_slew_10deg_ppf\.dispersions\.fog_bias"):
        check_montecarlo(cfg)


def test_hub_plate_smc_campaign_nominal_sample_is_the_nominal_run():
    """A 6.3.2.1 campaign (attitude_smc hub_plate): a sample with no dispersed value is the
    nominal run to the bit; a dispersed plate and initial state reach the run (the law keeps J_nom);
    the chunks change nothing."""
    import copy

    import yaml

    from flexsc.stages import attitude_smc as sas
    from test_attitude_smc import synthetic_hub_plate

    cfg = copy.deepcopy(yaml.safe_load(open("config/config.yaml"))["attitude_smc"])
    cfg["hub_plate"] = {**cfg["hub_plate"], "duration": 6.0}
    hp = synthetic_hub_plate()
    camp = {"subsystem": "attitude_smc", "case": "hub_plate", "seed": 5, "dispersions": {
        "plate_frequency_scale": {"distribution": "uniform", "min": 0.9, "max": 1.1},
        "rigid_inertia_offset": {"distribution": "uniform", "min": -0.5, "max": 0.5},
        "initial_attitude_offset": {"distribution": "uniform", "min": -0.02, "max": 0.02}}}
    sample = sm._sampler(cfg, hp, None, camp, None, None)
    plant, run = sas.run_hub_plate(hp, cfg)
    nominal = sm.nominal_metrics(sas.hub_plate_metrics(run, cfg, {}, 2 * math.pi / plant.omega[0]))
    got = sample({}, 0)
    assert got.keys() == nominal.keys()
    assert all(got[k] == nominal[k] or (math.isnan(got[k]) and math.isnan(nominal[k])) for k in got)
    moved = sample({"rigid_inertia_offset": 0.5, "initial_attitude_offset": 0.02}, 0)
    assert moved["max_tip_displacement_mm"] != nominal["max_tip_displacement_mm"]
    one = sm.run_chunk(cfg, hp, None, camp, 0, 2)
    two = pd.concat([sm.run_chunk(cfg, hp, None, camp, i, i + 1) for i in (0, 1)], ignore_index=True)
    assert one.to_csv(index=False, float_format="%.17g") == two.to_csv(index=False, float_format="%.17g")
    assert one["max_tip_displacement_mm"].notna().all() and one["max_tip_displacement_mm"].nunique() == 2


def test_dispersed_spacecraft_model():
    """The spacecraft dispersions scale the platform inertia and the wing frequencies, set the
    damping, leave the nominal model alone, and unknown names are refused."""
    from flexsc.spacecraft import montecarlo as scmc
    from flexsc.stages.spacecraft import book_model_from_config
    import yaml

    model = book_model_from_config(yaml.safe_load(open("config/config.yaml"))["spacecraft"])
    J0, om0 = model.J_fixed.copy(), model.omega.copy()
    m = scmc.dispersed_model(model, {"platform_inertia_scale": 1.05, "wing_frequency_scale": 0.9,
                                     "wing_damping": 0.005, "initial_rate_x": 1e-4})
    np.testing.assert_allclose(m.J_fixed, 1.05 * J0)
    np.testing.assert_allclose(m.omega, 0.9 * om0)
    np.testing.assert_allclose(np.diag(m.Lam2), (0.9 * om0) ** 2)
    assert np.all(m.zeta == 0.005) and np.all(model.J_fixed == J0) and np.all(model.omega == om0)
    np.testing.assert_array_equal(scmc.initial_rate_offset({"initial_rate_x": 1e-4}), [1e-4, 0.0, 0.0])
    with pytest.raises(ValueError, match="unknown spacecraft dispersions"):
        scmc.dispersed_model(model, {"hub_mass": 1.0})


@pytest.mark.parametrize("campaign, edit, key", [
    ("smc_hub_plate", {"dispersions": {"wing_rate_scale": {"distribution": "uniform", "min": 0.9, "max": 1.1}}},
     r"smc_hub_plate\.dispersions\.wing_rate_scale"),
    ("smc_spacecraft", {"dispersions": {"plate_damping": {"distribution": "uniform", "min": 0.0, "max": 0.01}}},
     r"smc_spacecraft\.dispersions\.plate_damping"),
    ("hinf_hub_plate", {"requirements": [{"metric": "attitude_reached_s", "comparison": "<=", "threshold": 40.0}]},
     r"hinf_hub_plate\.requirements\[0\]\.metric"),
    ("hinf_hub_plate", {"case": "spacecraft"}, r"hinf_hub_plate\.case"),
    # the chapter-5 slew starts at rest (no initial-rate dispersion) and names a built design
    ("shaping_zv", {"dispersions": {"initial_rate_x": {"distribution": "uniform", "min": 0.0, "max": 1e-4}}},
     r"shaping_zv\.dispersions\.initial_rate_x"),
    ("shaping_zv", {"case": "zvddd"}, r"shaping_zv\.case"),
])
def test_attitude_campaigns_refuse_what_their_run_does_not_have(default_config, campaign, edit, key):
    import copy

    from flexsc.io.config import ConfigError
    from flexsc.stages.montecarlo import check_montecarlo

    cfg = copy.deepcopy(default_config)
    cfg["montecarlo"]["campaigns"][campaign].update(edit)
    with pytest.raises(ConfigError, match=key):
        check_montecarlo(cfg)
