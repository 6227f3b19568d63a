"""The Monte Carlo stage: config ``montecarlo`` -> typed dispersions and requirements, the samples
of one chunk of a campaign (the twin cases of chapter 7, ``subsystem: testbed``; the coupling
slews of 6.4, ``coupling``; the hub-plate and spacecraft SMC runs of 6.3.2, ``attitude_smc``; the
hub-plate H-infinity run of 6.2, ``attitude_hinf``; the chapter-5 shaped slews, ``shaping``), the
gathered summary and the rank correlations (numerics: :mod:`flexsc.control.montecarlo`,
:mod:`flexsc.testbed.montecarlo`, :mod:`flexsc.spacecraft.montecarlo`)."""
from __future__ import annotations

import math
import time

import numpy as np
import pandas as pd

from ..control import coupling_ppf as cp
from ..control import montecarlo as mc
from ..io.config import ConfigError
from ..spacecraft import montecarlo as scmc
from ..testbed import montecarlo as tmc
from ..testbed import twin as tw
from . import attitude_hinf as sah
from . import attitude_smc as sas
from . import coupling as stc
from . import shaping as ssh
from . import testbed as stb

__all__ = ["check_montecarlo", "run_kind", "campaign_cases", "parameters_of", "metric_names_of", "dispersions_of",
           "requirements_of", "nominal_metrics", "metric_units", "twin_controller", "load_inputs", "run_chunk",
           "summary_table", "correlation_table", "PARAMETER_UNITS"]

SAMPLE_COLUMNS = ("index", "noise_seed")
#: the hub-plate runs of 6.2 / 6.3.2.1 (no patches, no instruments): the plate and the initial state
HUB_PLATE_PARAMETERS = tmc.PLANT_PARAMETERS + ("initial_attitude_offset", "initial_rate")
#: the attitude subsystems' runs a campaign may name (the others: their config's cases or shapers)
ATTITUDE_RUNS = {"attitude_smc": ("hub_plate", "spacecraft"), "attitude_hinf": ("hub_plate",)}
#: the unit of every dispersed parameter (SI)
PARAMETER_UNITS: dict[str, str] = {**{k: v[0] for k, v in tmc.TWIN_PARAMETERS.items()},
                                   **{k: v[0] for k, v in scmc.SPACECRAFT_PARAMETERS.items()}}
#: run kind -> the dispersions its campaigns may name, and the metrics of one sample
PARAMETERS = {"twin": tuple(tmc.TWIN_PARAMETERS),
              "coupling": tmc.PLANT_PARAMETERS + ("initial_attitude_offset",),   # the 6.4 simulation: no instruments
              "hub_plate_smc": HUB_PLATE_PARAMETERS, "hub_plate_hinf": HUB_PLATE_PARAMETERS,
              "spacecraft_smc": tuple(scmc.SPACECRAFT_PARAMETERS),
              "shaped_slew": scmc.MODEL_PARAMETERS}   # the open-loop slew starts at rest with its own wing drive
METRICS = {"twin": tuple(stc.METRICS), "coupling": tuple(stc.METRICS), "hub_plate_smc": sas.HUB_PLATE_METRICS,
           "hub_plate_hinf": sah.HUB_PLATE_METRICS, "spacecraft_smc": sas.SPACECRAFT_METRICS,
           "shaped_slew": tuple(ssh.SLEW_METRICS)}


def _err(key, value, allowed):
    raise ConfigError(f"config key '{key}': {value!r}; allowed: {allowed}")


def run_kind(subsystem: str, case: str) -> str:
    """The kind of run a campaign of (subsystem, case) samples: twin, coupling, hub_plate_smc,
    spacecraft_smc, hub_plate_hinf or shaped_slew (the keys of :data:`PARAMETERS`)."""
    if subsystem == "attitude_smc":
        return f"{case}_smc"
    if subsystem == "attitude_hinf":
        return f"{case}_hinf"
    return {"testbed": "twin", "coupling": "coupling", "shaping": "shaped_slew"}[subsystem]


def campaign_cases(config: dict, subsystem: str) -> list[str]:
    """The cases a campaign of ``subsystem`` may name (the twin's ideal runs are not twin runs)."""
    if subsystem == "shaping":
        return list(config["shaping"]["shapers"])        # the chapter-5 designs the workflow builds
    if subsystem in ATTITUDE_RUNS:
        return list(ATTITUDE_RUNS[subsystem])
    return [k for k, c in config[subsystem]["cases"].items() if not c.get("ideal", False)]


def parameters_of(subsystem: str, case: str) -> tuple[str, ...]:
    """The dispersions a campaign of (subsystem, case) may name."""
    return PARAMETERS[run_kind(subsystem, case)]


def metric_names_of(subsystem: str, case: str) -> tuple[str, ...]:
    """The metrics of a sample of (subsystem, case): those of the case's nominal metrics table."""
    return METRICS[run_kind(subsystem, case)]


def check_montecarlo(config: dict) -> None:
    """Parse-time checks: the case exists (a twin run, not ideal), the dispersions are the case's,
    bounds ordered, requirements name the case's metrics."""
    for name, c in config.get("montecarlo", {}).get("campaigns", {}).items():
        key = f"montecarlo.campaigns.{name}"
        sub = c["subsystem"]
        cases = campaign_cases(config, sub)
        if c["case"] not in cases:
            _err(f"{key}.case", c["case"], f"a run of {sub}: {cases}")
        allowed = parameters_of(sub, c["case"])
        for p in c["dispersions"]:
            if p not in allowed:
                _err(f"{key}.dispersions.{p}", p, f"one of {list(allowed)} (what a campaign of {sub} {c['case']} disperses)")
        if c["chunk"] > c["samples"]:
            _err(f"{key}.chunk", c["chunk"], f"<= samples = {c['samples']}")
        for p, d in c["dispersions"].items():
            try:
                mc.Dispersion(p, d["distribution"], d["min"], d["max"], d.get("mean", math.nan), d.get("std", math.nan))
            except ValueError as e:
                _err(f"{key}.dispersions.{p}", d, str(e))
        metrics = metric_names_of(sub, c["case"])
        for i, r in enumerate(c.get("requirements", [])):
            if r["metric"] not in metrics:
                _err(f"{key}.requirements[{i}].metric", r["metric"], sorted(metrics))


def dispersions_of(campaign: dict) -> list[mc.Dispersion]:
    return [mc.Dispersion(p, d["distribution"], float(d["min"]), float(d["max"]), float(d.get("mean", math.nan)),
                          float(d.get("std", math.nan))) for p, d in campaign["dispersions"].items()]


def requirements_of(campaign: dict) -> list[mc.Requirement]:
    return [mc.Requirement(r["metric"], r["comparison"], float(r["threshold"]), bool(r.get("relative", False)))
            for r in campaign.get("requirements", [])]


def nominal_metrics(table: pd.DataFrame) -> dict[str, float]:
    """metric -> value of a case's metrics table (results/testbed/metrics/<case>.csv)."""
    return {str(m): float(v) for m, v in zip(table["metric"], table["value"])}


def metric_units(table: pd.DataFrame) -> dict[str, str]:
    """metric -> unit of a case's metrics table, in its row order (the summary's metrics)."""
    return {str(m): str(u) for m, u in zip(table["metric"], table["unit"])}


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
    return _values(vals)


def load_inputs(campaign: dict, plant_file: str, design_file: str | None = None) -> dict:
    """The loaded artefacts of a campaign's chunk: {plant, ppf, controller, design} (the arguments
    of :func:`run_chunk`); ``design_file``: the H-infinity design (its controller and summary) or
    the chapter-5 design (its torque table)."""
    from ..io.artefacts import load

    kind = run_kind(campaign["subsystem"], campaign["case"])
    art = load(plant_file)
    out: dict = {"ppf": None, "controller": None, "design": None}
    if kind in ("twin", "coupling"):
        out.update(plant=stc.plant_from_data(art["plant"]), ppf=stc.ppf_from_data(art["ppf"]))
    elif kind in ("spacecraft_smc", "shaped_slew"):
        from .spacecraft import model_from_artefact
        out["plant"] = model_from_artefact(art)
    else:
        from ..structures.hub_plate import hub_plate_from_artefact
        out["plant"] = hub_plate_from_artefact(art)
    if design_file is not None:
        d = load(design_file)
        if kind == "shaped_slew":
            out["design"] = np.asarray(d["torque_chebyshev"], float)
        else:
            out.update(controller=sah.controller_from_h5(d), design=sah.design_summary(d))
    return out


def _values(vals: dict) -> dict[str, float]:
    """{metric: value} of a {metric: (value, unit)} dict of a stage's metric function."""
    return {k: float(v) for k, (v, _) in vals.items()}


def _sampler(cfg: dict, plant, ppf, campaign: dict, controller, design):
    """sample(values, noise_seed) -> {metric: value} of one dispersed run of the campaign's case."""
    case = campaign["case"]
    kind = run_kind(campaign.get("subsystem", "testbed"), case)
    if kind == "coupling":
        # the 6.4 slews (continuous simulation, no instruments) on dispersed plates: the law on the
        # design inertia and the PPF designed on the nominal plate, as in the nominal run
        def sample(values, noise_seed):
            sim_plant = tmc.dispersed_plant(plant, values)
            sim = stc.run_case(cfg, plant, ppf, case, sim_plant=sim_plant,
                               theta0_offset=values.get("initial_attitude_offset", 0.0), controller=controller)
            return nominal_metrics(pd.DataFrame(stc.case_metrics(cfg, case, sim, sim_plant, {})))
    elif kind == "hub_plate_smc":
        def sample(values, noise_seed):
            sim_plant, run = sas.run_hub_plate(plant, cfg, disperse=lambda p: tmc.dispersed_plant(p, values),
                                               theta0_offset=values.get("initial_attitude_offset", 0.0),
                                               rate0_offset=values.get("initial_rate", 0.0))
            return nominal_metrics(sas.hub_plate_metrics(run, cfg, {}, 2 * math.pi / float(sim_plant.omega[0])))
    elif kind == "spacecraft_smc":
        def sample(values, noise_seed):
            _, q0, q_d, run = sas.run_spacecraft(plant, cfg, sim_model=scmc.dispersed_model(plant, values),
                                                 rate0_offset=scmc.initial_rate_offset(values),
                                                 wing_rate_scale=values.get("wing_rate_scale", 1.0))
            return nominal_metrics(sas.spacecraft_metrics(run, q0, q_d, cfg, {}))
    elif kind == "hub_plate_hinf":
        c = cfg["hub_plate"]
        hp = plant.truncated(int(c["n_modes"]))
        dist = dict(c["disturbance"])

        def sample(values, noise_seed):
            sim_plant = tmc.dispersed_plant(hp, values)
            s = sah.simulate_hub_plate(sim_plant, controller, c, slew_deg=float(c["slew_deg"]), tol=cfg["tolerances"],
                                       theta0_offset=values.get("initial_attitude_offset", 0.0),
                                       rate0=values.get("initial_rate", 0.0))
            sd = sah.simulate_hub_plate(sim_plant, controller, {**c, "duration": dist["duration"]}, slew_deg=0.0,
                                        disturbance=dist, tol=cfg["tolerances"])
            return _values(sah.hub_plate_metrics(s, sd, design, float(c["slew_deg"])))
    elif kind == "shaped_slew":
        # the chapter-5 slew: the torque designed on the nominal model (``design``: its Chebyshev
        # table), flown open loop on the dispersed model
        def sample(values, noise_seed):
            return _values(ssh.dispersed_slew(plant, cfg, design, scmc.dispersed_model(plant, values)))
    else:
        twin_design = stb.twin_plant(cfg, plant)          # the nominal twin plant (testbed.zeta or the plate's)
        ctl = twin_controller(cfg, twin_design, case, ppf)
        inst = stb.instruments_from_config(cfg)
        setup = stb.setup_for(cfg, case)

        def sample(values, noise_seed):
            run, sim_plant = tmc.run_dispersed(twin_design, ctl, inst, setup, values, noise_seed)
            return _metrics(cfg, case, run, twin_design, sim_plant)
    return sample


def run_chunk(cfg: dict, plant, ppf: cp.PPF | None, campaign: dict, start: int, stop: int, log=None,
              controller=None, design: dict | None = None) -> pd.DataFrame:
    """Samples [start, stop) of a campaign: index, noise seed, the dispersed values (SI) and
    every metric of the case (the CPU seconds go to ``log``: the same config gives the same
    table).  ``cfg``: the config section of the campaign's subsystem; ``plant``: the coupling
    plant (results/coupling/plant.h5) for the testbed and coupling campaigns, the HubPlate of
    results/system/hub_plate.h5 or the spacecraft model for the attitude ones; ``controller``
    and ``design`` (its summary): the H-infinity design of an H-infinity run."""
    case = campaign["case"]
    sample = _sampler(cfg, plant, ppf, campaign, controller, design)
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


def summary_table(samples: pd.DataFrame, campaign: dict, nominal: dict[str, float], units: dict[str, str],
                  confidence: float = 0.95, interval: str = "wilson") -> pd.DataFrame:
    """One row per metric of ``units`` (metric -> unit, the nominal table's; and per requirement on
    it): nominal, n, statistics, and for a requirement its limit, the share of samples meeting
    it and the binomial interval."""
    reqs = requirements_of(campaign)
    n = len(samples)
    rows = []
    for m, unit in units.items():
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


def correlation_table(samples: pd.DataFrame, campaign: dict, metrics) -> pd.DataFrame:
    """Spearman rank correlation of every metric of ``metrics`` with every dispersed parameter."""
    params = list(campaign["dispersions"])
    x = samples[params].to_numpy(float)
    rows = []
    for m in metrics:
        if m not in samples:
            continue
        rho = mc.rank_correlations(x, samples[m].to_numpy(float))
        rows += [{"metric": m, "parameter": p, "unit": PARAMETER_UNITS[p], "spearman": float(r)}
                 for p, r in zip(params, rho)]
    return pd.DataFrame(rows)
