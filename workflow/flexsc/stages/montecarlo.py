"""The Monte Carlo stage: config ``montecarlo`` -> typed dispersions and requirements, the samples
of one chunk of a campaign (the twin cases of chapter 7, ``subsystem: testbed``; the coupling
slews of 6.4, ``subsystem: coupling``), the gathered summary and the rank correlations
(numerics: :mod:`flexsc.control.montecarlo`, :mod:`flexsc.testbed.montecarlo`)."""
from __future__ import annotations

import math
import time

import numpy as np
import pandas as pd

from ..control import coupling_ppf as cp
from ..control import montecarlo as mc
from ..io.config import ConfigError
from ..testbed import montecarlo as tmc
from ..testbed import twin as tw
from . import coupling as stc
from . import testbed as stb

__all__ = ["check_montecarlo", "dispersions_of", "requirements_of", "nominal_metrics",
           "twin_controller", "run_chunk", "summary_table", "correlation_table", "METRIC_UNITS"]

METRIC_UNITS: dict[str, str] = dict(stc.METRICS)
SAMPLE_COLUMNS = ("index", "noise_seed")
#: subsystem -> the dispersions its campaigns may name (the 6.4 simulation has no instruments)
PARAMETERS = {"testbed": tuple(tmc.TWIN_PARAMETERS),
              "coupling": tmc.PLANT_PARAMETERS + ("initial_attitude_offset",)}


def _err(key, value, allowed):
    raise ConfigError(f"config key '{key}': {value!r}; allowed: {allowed}")


def check_montecarlo(config: dict) -> None:
    """Parse-time checks: the case exists and is a twin run, bounds ordered, requirements name metrics."""
    for name, c in config.get("montecarlo", {}).get("campaigns", {}).items():
        key = f"montecarlo.campaigns.{name}"
        cases = config[c["subsystem"]]["cases"]
        if c["case"] not in cases or cases[c["case"]].get("ideal", False):
            _err(f"{key}.case", c["case"], f"a case of {c['subsystem']}.cases" + (" (not ideal)" if c["subsystem"] == "testbed"
                                                                                 else ""))
        for p in c["dispersions"]:
            if p not in PARAMETERS[c["subsystem"]]:
                _err(f"{key}.dispersions.{p}", p, f"one of {list(PARAMETERS[c['subsystem']])} (what a {c['subsystem']} "
                     "campaign disperses)")
        if c["chunk"] > c["samples"]:
            _err(f"{key}.chunk", c["chunk"], f"<= samples = {c['samples']}")
        for p, d in c["dispersions"].items():
            try:
                mc.Dispersion(p, d["distribution"], d["min"], d["max"], d.get("mean", math.nan), d.get("std", math.nan))
            except ValueError as e:
                _err(f"{key}.dispersions.{p}", d, str(e))
        for i, r in enumerate(c.get("requirements", [])):
            if r["metric"] not in METRIC_UNITS:
                _err(f"{key}.requirements[{i}].metric", r["metric"], sorted(METRIC_UNITS))


def dispersions_of(campaign: dict) -> list[mc.Dispersion]:
    return [mc.Dispersion(p, d["distribution"], float(d["min"]), float(d["max"]), float(d.get("mean", math.nan)),
                          float(d.get("std", math.nan))) for p, d in campaign["dispersions"].items()]


def requirements_of(campaign: dict) -> list[mc.Requirement]:
    return [mc.Requirement(r["metric"], r["comparison"], float(r["threshold"]), bool(r.get("relative", False)))
            for r in campaign.get("requirements", [])]


def nominal_metrics(table: pd.DataFrame) -> dict[str, float]:
    """metric -> value of a case's metrics table (results/testbed/metrics/<case>.csv)."""
    return {str(m): float(v) for m, v in zip(table["metric"], table["value"])}


def twin_controller(cfg: dict, design, case: str, ppf: cp.PPF | None):
    """The nominal controller of twin case ``case`` designed on the plant ``design``."""
    c = cfg["cases"][case]
    if c["kind"] == "smc":
        law = cp.smc_law_single_axis(c["lam"], c["k"], c["phi"], design.J_total)
        return tw.SmcPpfController(law, ppf if c["ppf"] else None, 1.0 / cfg["sample_rate_hz"])
    return tw.OpenLoopTorque(stb.torque_profile(cfg, design, c["kind"], c.get("robust_order")))


def _metrics(cfg: dict, case: str, run: dict, design, sim_plant) -> dict[str, float]:
    c = cfg["cases"][case]
    if c["kind"] == "smc":
        th0 = math.radians(c["theta0_deg"])
        angle, target, phi, s = th0 - run["theta_meas"], th0, c["phi"], run["s"]
    else:
        angle, target, phi, s = run["theta_meas"], stb.slew_angle(cfg, design), None, None
    vals = stc.slew_metrics(run["t"], angle=angle, target=target, s=s, phi=phi, tip=run["tip"], V=run["V"],
                            strain=run["strain_filt"], rate=run["rate_filt"], torque=run["tau_wheel"],
                            during=c["during"], after=c["after"], period=2 * math.pi / sim_plant.omega[0],
                            trend_window=cfg["trend_window"], reached_frac=cfg["reached_frac"],
                            has_ppf=bool(c.get("ppf", False)))
    return {k: float(v) for k, (v, _) in vals.items()}


def run_chunk(cfg: dict, plant, ppf: cp.PPF | None, campaign: dict, start: int, stop: int, log=None) -> pd.DataFrame:
    """Samples [start, stop) of a campaign: index, noise seed, the dispersed values (SI) and
    every metric of the case (the CPU seconds go to ``log``: the same config gives the same
    table).  ``cfg``: the config section of the campaign's subsystem (``testbed`` or
    ``coupling``); ``plant``: the coupling plant (results/coupling/plant.h5)."""
    case = campaign["case"]
    if campaign.get("subsystem", "testbed") == "coupling":
        # the 6.4 slews (continuous simulation, no instruments) on dispersed plates: the law on the
        # design inertia and the PPF designed on the nominal plate, as in the nominal run
        def sample(values, noise_seed):
            sim_plant = tmc.dispersed_plant(plant, values)
            sim = stc.run_case(cfg, plant, ppf, case, sim_plant=sim_plant,
                               theta0_offset=values.get("initial_attitude_offset", 0.0))
            return {r["metric"]: r["value"] for r in stc.case_metrics(cfg, case, sim, sim_plant, {})}
    else:
        design = stb.twin_plant(cfg, plant)          # the nominal twin plant (testbed.zeta or the plate's)
        ctl = twin_controller(cfg, design, case, ppf)
        inst = stb.instruments_from_config(cfg)
        setup = stb.setup_for(cfg, case)

        def sample(values, noise_seed):
            run, sim_plant = tmc.run_dispersed(design, ctl, inst, setup, values, noise_seed)
            return _metrics(cfg, case, run, design, sim_plant)

    disp = dispersions_of(campaign)
    rows = []
    t_start = time.process_time()
    for i in range(start, stop):
        values, noise_seed = mc.draw_sample(disp, int(campaign["seed"]), i)
        t0 = time.process_time()
        rows.append({"index": i, "noise_seed": noise_seed, **values, **sample(values, noise_seed)})
        if log is not None:
            log.debug("sample %d: %.3f s CPU %s", i, time.process_time() - t0, values)
    if log is not None and stop > start:
        log.info("%s samples %d-%d: %.3f s CPU per sample (run and metrics)", case, start, stop - 1,
                 (time.process_time() - t_start) / (stop - start))
    return pd.DataFrame(rows)


def summary_table(samples: pd.DataFrame, campaign: dict, nominal: dict[str, float], confidence: float = 0.95,
                  interval: str = "wilson") -> pd.DataFrame:
    """One row per metric (and per requirement on it): nominal, n, statistics, and for a
    requirement its limit, the share of samples meeting it and the binomial interval."""
    reqs = requirements_of(campaign)
    n = len(samples)
    rows = []
    for m, unit in METRIC_UNITS.items():
        if m not in samples or not np.isfinite(samples[m].to_numpy(float)).any():
            continue
        v = samples[m].to_numpy(float)
        base = {"metric": m, "unit": unit, "nominal": nominal.get(m, math.nan), "n": n, **mc.metric_statistics(v)}
        mine = [r for r in reqs if r.metric == m]
        if not mine:
            rows.append({**base, "requirement": "", "limit": math.nan, "met": math.nan, "share": math.nan,
                         "ci_low": math.nan, "ci_high": math.nan})
        for r in mine:
            nom = nominal.get(m, math.nan)
            k = int(mc.requirement_met(v, r, nom).sum())
            lo, hi = mc.binomial_interval(k, n, confidence, interval)
            rows.append({**base, "requirement": r.label(nom, unit), "limit": r.limit(nom), "met": k, "share": k / n,
                         "ci_low": lo, "ci_high": hi})
    return pd.DataFrame(rows)


def correlation_table(samples: pd.DataFrame, campaign: dict) -> pd.DataFrame:
    """Spearman rank correlation of every metric with every dispersed parameter."""
    params = list(campaign["dispersions"])
    x = samples[params].to_numpy(float)
    rows = []
    for m in METRIC_UNITS:
        if m not in samples:
            continue
        rho = mc.rank_correlations(x, samples[m].to_numpy(float))
        rows += [{"metric": m, "parameter": p, "unit": tmc.TWIN_PARAMETERS[p][0], "spearman": float(r)}
                 for p, r in zip(params, rho)]
    return pd.DataFrame(rows)
