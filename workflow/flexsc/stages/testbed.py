"""The testbed stage (book chapter 7): config ``testbed`` -> instrument models, the twin runs of
7.3 (bang-bang vs VA-shaped torque) and 7.4 (SMC and SMC + PPF slews, the lambda study), the
ideal simulation of 7.4.3, and their metrics (the same metric functions as the coupling stage)."""
from __future__ import annotations

import copy
import math

import numpy as np

from ..control import coupling_ppf as cp
from ..control import metrics as mt
from ..io.artefacts import Q
from ..core.errors import NumericalFailure, controlled_by
from ..io.config import ConfigError
from ..testbed import instruments as ins
from ..testbed import maneuvers as mv
from ..testbed import twin as tw
from . import coupling as stc

__all__ = ["check_testbed", "instruments_from_config", "twin_plant", "setup_for", "shaped_torque", "torque_profile", "run_case",
           "run_data", "case_metrics", "sensitivity_grid", "sensitivity_rows", "SENSITIVITY_METRICS",
           "ppf_first_swing_rows", "optimise_first_swing_ppf", "wheel_lag_rows", "WHEEL_LAG_METRICS",
           "first_swing_loop", "voltage_bound_study"]

KINDS = ("bang_bang", "shaped", "smc")


def _err(key, value, allowed):
    raise ConfigError(f"config key '{key}': {value!r}; allowed: {allowed}")


def _is_twin_smc_case(cfg: dict, name: str, ppf: bool) -> bool:
    """``name`` is a twin case of testbed.cases of kind smc, with PPF or not as ``ppf``, not ideal."""
    c = cfg["cases"].get(name)
    return c is not None and c["kind"] == "smc" and bool(c.get("ppf", False)) == ppf and not c.get("ideal", False)


def check_testbed(cfg: dict) -> None:
    """Parse-time checks a schema cannot make (dotted key, value, allowed range)."""
    fs = cfg["sample_rate_hz"]
    for f in ("lpf_rate", "lpf_strain"):
        fc = cfg["instruments"][f]["cutoff_hz"]
        if not 0 < fc < fs / 2:
            _err(f"testbed.instruments.{f}.cutoff_hz", fc, f"(0, sample_rate_hz / 2 = {fs / 2})")
    lo, hi = cfg["instruments"]["amplifier"]["v_limits"]
    if not lo < 0 < hi:
        _err("testbed.instruments.amplifier.v_limits", [lo, hi], "[lo, hi] with lo < 0 < hi (V)")
    bb = cfg["bang_bang"]
    if not bb["t0"] < bb["t_switch"] < bb["t_end"]:
        _err("testbed.bang_bang", bb, "t0 < t_switch < t_end")
    if abs((bb["t_switch"] - bb["t0"]) - (bb["t_end"] - bb["t_switch"])) > 1e-9:
        _err("testbed.bang_bang.t_switch", bb["t_switch"], "the midpoint of [t0, t_end] (rest to rest)")
    if abs(bb["level"]) > cfg["instruments"]["wheel"]["torque_limit"]:
        lim = cfg["instruments"]["wheel"]["torque_limit"]
        _err("testbed.bang_bang.level", bb["level"], f"|level| <= the wheel's {lim} N m")
    for name, c in cfg["cases"].items():
        if c["kind"] not in KINDS:
            _err(f"testbed.cases.{name}.kind", c["kind"], KINDS)
        for w in ("during", "after"):
            a, b = c[w]
            if not 0 <= a < b <= c["t_end"]:
                _err(f"testbed.cases.{name}.{w}", c[w], f"[t0, t1] with 0 <= t0 < t1 <= t_end = {c['t_end']}")
        if c["kind"] == "smc":
            for key in ("lam", "k", "phi"):
                if not c[key] > 0:
                    _err(f"testbed.cases.{name}.{key}", c[key], "> 0")
        if c["kind"] == "shaped" and cfg["shaped"]["t0"] + cfg["shaped"]["duration"] > c["t_end"]:
            _err("testbed.shaped.duration", cfg["shaped"]["duration"], f"<= t_end - t0 of case {name}")
        if "robust_order" in c and c["kind"] != "shaped":
            _err(f"testbed.cases.{name}.robust_order", c["robust_order"], "only on a case of kind shaped")
    sens = cfg["sensitivity"]
    for name in sens["cases"]:
        if name not in cfg["cases"] or cfg["cases"][name]["kind"] == "smc":
            _err("testbed.sensitivity.cases", name, "open-loop cases (kind bang_bang or shaped) of testbed.cases")
    for name in cfg["oscillation_windows"]["cases"]:
        if name not in cfg["cases"] or cfg["cases"][name]["kind"] != "smc":
            _err("testbed.oscillation_windows.cases", name, "closed-loop cases (kind smc) of testbed.cases")
    fsw = cfg["ppf_first_swing"]
    if not _is_twin_smc_case(cfg, fsw["torque_case"], ppf=False):
        _err("testbed.ppf_first_swing.torque_case", fsw["torque_case"],
             "a twin case of testbed.cases with kind smc, ppf false, not ideal")
    tc = cfg["cases"][fsw["torque_case"]]
    if 2 * fsw["first_window"] > tc["t_end"]:
        _err("testbed.ppf_first_swing.first_window", fsw["first_window"],
             f"<= half the t_end of case {fsw['torque_case']} ({tc['t_end'] / 2} s)")
    for key in ("omega_c_scale", "zeta_c"):
        lo, hi = fsw["optimised"][key]
        if not lo < hi:
            _err(f"testbed.ppf_first_swing.optimised.{key}", [lo, hi], "[min, max] with min < max")
    wl = cfg["wheel_lag_study"]["cases"]
    for name, ppf in zip(wl, (False, True)):
        if not _is_twin_smc_case(cfg, name, ppf):
            _err("testbed.wheel_lag_study.cases", wl, "[a twin case of kind smc without PPF, one with PPF] of testbed.cases, "
                 "neither ideal")
    rec = max(int(round(cfg["record_step"] * fs)), 1) / fs          # the step of the twin's stored torque
    for h in cfg["voltage_bound"]["hold"]:
        if abs(h / rec - round(h / rec)) > 1e-9 * (h / rec):
            _err("testbed.voltage_bound.hold", h, f"multiples of the twin's record step {rec} s (testbed.record_step)")
    fr = sens["frequency_scale"]
    if not fr["min"] < 1.0 < fr["max"]:
        _err("testbed.sensitivity.frequency_scale", fr, "min < 1 < max (the design plant inside the range)")


def instruments_from_config(c: dict) -> tw.Instruments:
    i = c["instruments"]
    return tw.Instruments(fog=ins.FOG(**i["fog"]), strain=ins.StrainChain(**i["strain"]), adc=ins.ADC(**i["adc"]),
                          lpf_rate=ins.LowPass(**i["lpf_rate"]), lpf_strain=ins.LowPass(**i["lpf_strain"]),
                          wheel=ins.Wheel(**i["wheel"]),
                          amplifier=ins.Amplifier(**{**i["amplifier"], "v_limits": tuple(i["amplifier"]["v_limits"])}))


def twin_plant(cfg: dict, plant):
    """The coupling plant (results/coupling/plant.h5) with the twin's plate damping: ``testbed.zeta``,
    or, when it is null (the default), the plant's own, the plate's ``hub_plate.damping_ratio``.
    The twin has its own key because the experiment of 7.4.3 decays more slowly than the
    simulation; the default keeps them equal, so that 7.4.3 isolates the instruments."""
    return plant if cfg["zeta"] is None else plant.with_damping(cfg["zeta"])


def setup_for(cfg: dict, case: str) -> tw.TwinSetup:
    c = cfg["cases"][case]
    dt = 1.0 / cfg["sample_rate_hz"]
    return tw.TwinSetup(dt=dt, t_end=float(c["t_end"]),
                        theta0=math.radians(c.get("theta0_deg", 0.0)) if c["kind"] == "smc" else 0.0,
                        drag_viscous=cfg["drag"]["viscous"], drag_quadratic=cfg["drag"]["quadratic"],
                        seed=int(cfg["seed"]) + int(c.get("seed_offset", 0)),
                        record_every=max(int(round(cfg["record_step"] * cfg["sample_rate_hz"])), 1),
                        backend=cfg.get("backend", "fast"))


def slew_angle(cfg: dict, plant) -> float:
    b = cfg["bang_bang"]
    return mv.bang_bang_angle(plant.J_total, b["t0"], b["t_switch"], b["t_end"], b["level"])


def shaped_torque(cfg: dict, plant, robust_order: int | None = None):
    """The VA torque (chapter 5 solver) designed on ``plant``, convolved with the classic shaper of
    ``robust_order`` (default ``shaped.robust_order``; 0: the VA torque alone) on free-hub mode
    ``shaped.robust_mode``."""
    s = cfg["shaped"]
    with controlled_by("testbed.shaped.duration", "testbed.shaped.n_intervals", "testbed.shaped.n_modes",
                       "testbed.shaped.max_residual", "testbed.instruments.wheel.torque_limit",
                       "testbed.bang_bang (the slew angle)"):
        va = mv.design_va_torque(plant, slew_angle(cfg, plant), s["t0"], s["duration"], s["n_intervals"], s["n_modes"],
                                 order=s["order"], tau_max=cfg["instruments"]["wheel"]["torque_limit"],
                                 formulation=s["formulation"], tol=s["tol"], maxiter=s["maxiter"],
                                 max_residual=s["max_residual"])
    order = int(s["robust_order"] if robust_order is None else robust_order)
    return mv.robust_torque(va, plant, order, int(s["robust_mode"]))


def torque_profile(cfg: dict, plant, kind: str, robust_order: int | None = None):
    if kind == "bang_bang":
        b = cfg["bang_bang"]
        return mv.bang_bang(b["t0"], b["t_switch"], b["t_end"], b["level"])
    return shaped_torque(cfg, plant, robust_order)


def run_case(cfg: dict, plant, case: str, ppf_design: cp.PPF | None = None, frequency_scale: float = 1.0,
             zeta: float | None = None) -> dict:
    """One case: the twin (instruments on) or, for ``ideal: true``, the continuous ideal simulation.
    ``ppf_design``: the PPF of the coupling stage (results/coupling/plant.h5), used by every case
    with ``ppf: true`` (the twin uses the simulation's design).  ``frequency_scale`` and ``zeta``
    make the simulated plate differ from the design plant (plate frequencies times the scale,
    modal damping ``zeta`` instead of the twin's, :func:`twin_plant`); the torques are designed on
    the design plant (the 7.3 sensitivity study)."""
    c = cfg["cases"][case]
    design = twin_plant(cfg, plant)
    plant = design.with_frequency_scale(frequency_scale).with_damping(design.zeta if zeta is None else zeta)
    setup = setup_for(cfg, case)
    if c["kind"] != "smc":
        torque = torque_profile(cfg, design, c["kind"], c.get("robust_order"))
        if c["kind"] == "shaped" and torque.t0 + torque.duration > c["after"][0]:
            raise ConfigError(f"config key 'testbed.cases.{case}.after': {c['after']} s not allowed; allowed: a window "
                              f"that starts after the shaped torque ends, at {torque.t0 + torque.duration:.2f} s "
                              "(testbed.shaped.t0 + duration + the robust shaper's length); move the case's `during`, "
                              "`after` and `t_end`, or shorten testbed.shaped.duration")
        ctl = tw.OpenLoopTorque(torque)
        ppf = None
    else:
        law = cp.smc_law_single_axis(c["lam"], c["k"], c["phi"], plant.J_total)
        if c["ppf"] and ppf_design is None:
            raise ValueError(f"testbed case {case} has ppf: true but no PPF design was given")
        ppf = ppf_design if c["ppf"] else None
        if c.get("ideal", False):
            s = cfg["ideal_solver"]
            sim = cp.simulate_coupled(plant, law, ppf, setup.theta0, setup.t_end,
                                      v_limits=tuple(cfg["instruments"]["amplifier"]["v_limits"]),
                                      drag=setup.drag_viscous, rtol=s["rtol"], atol=s["atol"],
                                      output_step=cfg["record_step"], max_step=s["max_step"], backend=cfg["backend"])
            return {"t": sim["t"], "theta": sim["theta"], "omega": sim["omega"], "theta_meas": sim["theta"],
                    "rate_raw": sim["omega"], "rate_filt": sim["omega"], "strain": sim["root_strain"],
                    "strain_raw": sim["root_strain"], "strain_filt": sim["root_strain"], "tau_cmd": sim["tau"],
                    "tau_wheel": sim["tau"], "h_wheel": np.nan * sim["t"], "s": sim["s"], "V": sim["V"],
                    "eta": sim["eta"], "tip": sim["tip"], "ideal": True, "wall_s": np.nan}
        ctl = tw.SmcPpfController(law, ppf, setup.dt)
    run = tw.run_twin(plant, ctl, instruments_from_config(cfg), setup)
    run["ideal"] = False
    if c["kind"] == "shaped":
        run["shaped_levels"] = ctl.torque.levels
    return run


def run_data(run: dict, case_cfg: dict) -> dict:
    th0 = math.radians(case_cfg.get("theta0_deg", 0.0)) if case_cfg["kind"] == "smc" else 0.0
    sign = -1.0 if case_cfg["kind"] == "smc" else 1.0
    d = {"t": Q(run["t"], "s"),
         "theta": Q(run["theta"], "rad", "hub angle (attitude error for the SMC cases)"),
         "angle": Q(sign * (run["theta"] - th0), "rad", "slewed angle (true)"),
         "angle_meas": Q(sign * (run["theta_meas"] - th0), "rad", "slewed angle measured (gyro integral)"),
         "omega": Q(run["omega"], "rad/s", "true hub rate"),
         "rate_raw": Q(run["rate_raw"], "rad/s", "FOG rate before the low-pass filter"),
         "rate_filt": Q(run["rate_filt"], "rad/s", "FOG rate after the low-pass filter"),
         "strain": Q(run["strain"], "1", "true root strain"),
         "strain_raw": Q(run["strain_raw"], "1", "measured root strain before filtering"),
         "strain_filt": Q(run["strain_filt"], "1", "measured root strain after filtering"),
         "tau_cmd": Q(run["tau_cmd"], "N m", "commanded hub torque"),
         "tau_wheel": Q(run["tau_wheel"], "N m", "actual wheel torque on the hub"),
         "h_wheel": Q(run["h_wheel"], "N m s", "wheel momentum"),
         "s": Q(run["s"], "rad/s", "sliding variable (NaN for open loop)"),
         "V": Q(run["V"], "V", "patch voltage"), "eta": Q(run["eta"], "kg^0.5 m", "modal coordinates"),
         "tip": Q(run["tip"], "m", "tangential tip displacement")}
    if "shaped_levels" in run:
        d["shaped_levels"] = Q(run["shaped_levels"], "N m", "VA-shaped torque per interval")
    return d


def case_metrics(cfg: dict, case: str, run: dict, plant, book: dict) -> list[dict]:
    """Metrics of the recorded (measured) signals: filtered FOG rate, gyro-integrated angle,
    filtered strain, actual wheel torque; the ideal case uses the true signals."""
    c = cfg["cases"][case]
    if c["kind"] == "smc":
        th0 = math.radians(c["theta0_deg"])
        angle, target, phi, s = th0 - run["theta_meas"], th0, c["phi"], run["s"]
    else:
        angle, target, phi, s = run["theta_meas"], slew_angle(cfg, plant), None, None
    vals = stc.slew_metrics(run["t"], angle=angle, target=target, s=s, phi=phi, tip=run["tip"], V=run["V"],
                            strain=run["strain_filt"], rate=run["rate_filt"], torque=run["tau_wheel"],
                            during=c["during"], after=c["after"], period=2 * math.pi / plant.omega[0],
                            trend_window=cfg["trend_window"], reached_frac=cfg["reached_frac"],
                            has_ppf=bool(c.get("ppf", False)))
    return mt.metric_rows(case, vals, book.get(case, {}))


SENSITIVITY_METRICS = ("root_strain_p2p_after_microstrain", "root_strain_amplitude_after_microstrain",
                       "root_strain_oscillation_during_microstrain", "rate_jitter_p2p_after_dps",
                       "final_attitude_deg", "peak_wheel_torque_Nm")


def sensitivity_grid(sens: dict) -> tuple[np.ndarray, np.ndarray]:
    """(frequency scales, damping ratios) of config ``testbed.sensitivity``."""
    f = sens["frequency_scale"]
    return np.linspace(f["min"], f["max"], int(f["n"])), np.asarray(sens["damping"], float)


def sensitivity_rows(cfg: dict, plant, case: str) -> list[dict]:
    """The 7.3 metrics of one open-loop case on every off-design plant of ``testbed.sensitivity``
    (torque designed on the design plant, twin with its instruments and noise)."""
    scales, zetas = sensitivity_grid(cfg["sensitivity"])
    rows = []
    for z in zetas:
        for f in scales:
            run = run_case(cfg, plant, case, frequency_scale=float(f), zeta=float(z))
            sim_plant = plant.with_frequency_scale(float(f))
            vals = {r["metric"]: r for r in case_metrics(cfg, case, run, sim_plant, {})}
            for m in SENSITIVITY_METRICS:
                rows.append({"case": case, "frequency_scale": float(f), "zeta": float(z), "metric": m,
                             "value": vals[m]["value"], "unit": vals[m]["unit"]})
    return rows


WHEEL_LAG_METRICS = ("root_strain_oscillation_during_microstrain", "root_strain_amplitude_during_microstrain",
                     "attitude_reached_s")


def wheel_lag_rows(cfg: dict, plant, ppf_design: cp.PPF, study: dict) -> list[dict]:
    """Does the 7.4 first swing, which no PPF halves, hang on the wheel's invented torque lag?  Config
    ``testbed.wheel_lag_study``: the twin cases ``study["cases"]`` (SMC alone, then SMC + PPF, the
    design ``ppf_design``) run with every wheel time constant of ``study["time_constant"]`` (s),
    every other value of ``cfg`` as configured (the nominal lag gives the cases' own runs).  A slower
    torque rise excites a smaller first swing.  Rows: time_constant_s, case, metric
    (:data:`WHEEL_LAG_METRICS`, :func:`case_metrics`), value, unit and ratio, the value over the
    first case's at the same lag."""
    ref, with_ppf = study["cases"]
    rows = []
    for tc in study["time_constant"]:
        c = copy.deepcopy(cfg)
        c["instruments"]["wheel"]["time_constant"] = float(tc)
        vals = {case: {r["metric"]: r for r in case_metrics(c, case, run_case(c, plant, case, ppf_design), plant, {})}
                for case in (ref, with_ppf)}
        for case in (ref, with_ppf):
            for m in WHEEL_LAG_METRICS:
                v = vals[case][m]
                rows.append({"time_constant_s": float(tc), "case": case, "metric": m, "value": v["value"],
                             "unit": v["unit"], "ratio": v["value"] / vals[ref][m]["value"]})
    return rows


def first_swing_loop(art: dict, sim: dict, zeta, during) -> dict:
    """The inputs of the idealised 7.4 studies (:func:`ppf_first_swing_rows`,
    :func:`voltage_bound_study`) from the coupling artefact ``art`` (plant.h5) and the SMC-only
    twin run ``sim``: the ``plant`` with the twin's damping ``zeta`` (:func:`twin_plant`), the
    designed PPF ``design``, the run's wheel torque ``tau`` (N m) up to the end of the ``during``
    window, its record step ``dt`` (s) and the ``period`` of mode 1 (s)."""
    plant = twin_plant({"zeta": zeta}, stc.plant_from_data(art["plant"]))
    t, tau = np.asarray(sim["t"]), np.asarray(sim["tau_wheel"]).ravel()
    dt = float(np.median(np.diff(t)))
    n = int(np.searchsorted(t, during[1] + 0.5 * dt))          # the torque up to the end of the window
    return {"plant": plant, "design": stc.ppf_from_data(art["ppf"]), "tau": tau[:n], "dt": dt,
            "period": 2 * math.pi / float(plant.omega[0])}


def ppf_first_swing_rows(fs: dict, plant, design: cp.PPF, tau, dt: float, drag: float, during, period: float) -> list[dict]:
    """Can a PPF halve the twin's in-slew strain oscillation (7.4)?  Config ``testbed.ppf_first_swing``.

    Every PPF of two families, and the designed one (``design``, plant.h5), closes the linear
    loop 6.65 with the hub free (:func:`flexsc.control.coupling_ppf.torque_response`) under the
    same hub torque ``tau`` (the actual wheel torque of the SMC-only twin run, held over ``dt``):
    the voltage unsaturated, no sensor filter, no sampling, so every PPF is at its most
    effective.  Families: ``book``, Omega_c = Omega and the design's zeta_c, the static softening
    kappa_s split between the mode-1 and mode-2 filters (share ``mode1_share`` on mode 1);
    ``single``, one filter of free frequency Omega_c = scale Omega_1 and damping zeta_c.  Each
    row: the root-strain oscillation (``oscillation_p2p_in_window``, one-``period`` trend) over
    the first window [0, first_window], the second one and the ``during`` window, and the strain
    during (half peak-to-peak, trend included), each as a ratio to the loop without PPF.
    Unstable loops are kept with NaN ratios (``stable`` 0).  Then, for each family of
    ``optimised.families`` and each bound of ``optimised.strain_bounds``, the family's PPF with
    the least oscillation during the slew (:func:`optimise_first_swing_ppf`, families
    ``book_optimised`` and ``single_optimised``, the bound in ``strain_bound``)."""
    t = dt * np.arange(len(tau) + 1)
    w = float(fs["first_window"])

    def readings(ppf):
        e = cp.torque_response(plant, ppf, tau, dt, drag) @ plant.root_strain
        return {"osc_first_window": mt.oscillation_p2p_in_window(t, e, 0.0, w, period),
                "osc_second_window": mt.oscillation_p2p_in_window(t, e, w, 2 * w, period),
                "osc_during": mt.oscillation_p2p_in_window(t, e, during[0], during[1], period),
                "strain_during": mt.amplitude_in_window(t, e, during[0], during[1])}

    ref = readings(None)
    b = cp.collocation_gain(plant, plant.root_strain)
    candidates = [("design", cp.static_softening(plant, design), math.nan, 1.0, design.zeta_c, design)]
    for k in fs["kappa"]:
        for share in np.linspace(0.0, 1.0, int(fs["mode1_share"])):
            candidates.append(("book", k, share, 1.0, design.zeta_c,
                               cp.ppf_from_gains(plant, design.zeta_c, np.array([share, 1.0 - share]) * k / b)))
        for scale in fs["omega_c_scale"]:
            for z in fs["zeta_c"]:
                candidates.append(("single", k, 1.0, scale, z,
                                   cp.ppf_from_gains(plant, z, [k / b], omega_c=[scale * plant.omega[0]])))
    def row(family, k, share, scale, z, stable, r, strain_bound=math.nan, at_bound=""):
        return {"family": family, "kappa_s": float(k), "mode1_share": float(share), "omega_c_scale": float(scale),
                "zeta_c": float(z), "stable": int(stable), "strain_bound": strain_bound, "at_search_bound": at_bound,
                **{f"{m}_ratio": r[m] / ref[m] for m in ref}}

    rows = []
    for family, k, share, scale, z, ppf in candidates:
        stable = cp.free_hub_stable(plant, ppf, drag)
        rows.append(row(family, k, share, scale, z, stable, readings(ppf) if stable else dict.fromkeys(ref, math.nan)))
    opt = fs["optimised"]
    for family in opt["families"]:
        for bound in opt["strain_bounds"]:
            bound = math.inf if bound is None else float(bound)
            best = optimise_first_swing_ppf(opt, family, bound, plant, design.zeta_c, readings, ref, drag)
            ppf = best["ppf"]
            share = (ppf.G * ppf.omega_c**2).ravel()[0] * b / ppf.kappa      # kappa_1 / kappa_s
            rows.append(row(f"{family}_optimised", ppf.kappa, share, ppf.omega_c[0] / plant.omega[0], ppf.zeta_c, True,
                            best["readings"], bound, " ".join(best["at_bound"])))
    return rows


def voltage_bound_study(vb: dict, plant, design: cp.PPF, tau, dt: float, drag: float, during, period: float,
                        v_limits, first_window: float) -> tuple[list[dict], dict]:
    """Could any patch voltage halve the twin's in-slew strain oscillation (7.4)?  Config
    ``testbed.voltage_bound``.  For each hold of ``vb["hold"]``: the voltage history within
    ``v_limits`` with the least root-strain oscillation over ``during`` under the hub torque
    ``tau`` (the SMC-only twin run's, the torque of :func:`ppf_first_swing_rows`), its strain
    during the slew (half peak-to-peak, trend included) at most ``vb["strain_bound"]`` times the
    value without voltage, and of those voltages the one of least peak |V|
    (:func:`flexsc.control.patch_bound.least_oscillation_voltage`; the whole torque known in
    advance, so a bound on every controller of the patch).

    Returns the rows (per hold: the oscillation over the slew and the first window [0,
    first_window] and the strain during, as values and as ratios to the loop without voltage,
    and the voltage range) and the histories of the figure: ``t`` (s), the root-strain
    oscillation (strain minus its one-``period`` moving average) without voltage (``without``),
    with the designed PPF in the same idealised loop (``ppf``) and with each hold's best voltage
    (``best``, hold -> array), and those voltages (``voltage``, hold -> array, V)."""
    from ..control.patch_bound import least_oscillation_voltage

    bound = vb["strain_bound"]
    t = dt * np.arange(len(tau) + 1)
    e_ppf = cp.torque_response(plant, design, tau, dt, drag) @ plant.root_strain
    rows, hist = [], {"t": t, "ppf": mt.detrend(t, e_ppf, period), "best": {}, "voltage": {}}
    for hold in vb["hold"]:
        r = least_oscillation_voltage(plant, tau, dt, float(hold), v_limits, period, during,
                                      None if bound is None else float(bound), drag)
        first = [mt.oscillation_p2p_in_window(t, y, 0.0, first_window, period) for y in (r["signal"], r["signal_ref"])]
        rows.append({"hold_s": float(hold), "strain_bound": math.nan if bound is None else float(bound),
                     "osc_during_microstrain": r["osc"] * 1e6, "osc_during_ratio": r["osc"] / r["osc_ref"],
                     "osc_first_window_ratio": first[0] / first[1],
                     "strain_during_microstrain": 0.5e6 * r["p2p"], "strain_during_ratio": r["p2p"] / r["p2p_ref"],
                     "osc_during_without_microstrain": r["osc_ref"] * 1e6,
                     "voltage_min_V": float(r["voltage"].min()), "voltage_max_V": float(r["voltage"].max())})
        hist["best"][float(hold)], hist["voltage"][float(hold)] = mt.detrend(t, r["signal"], period), r["voltage"]
    hist["without"] = mt.detrend(t, r["signal_ref"], period)          # the same loop without voltage for every hold
    return rows, hist


def optimise_first_swing_ppf(opt: dict, family: str, strain_bound: float, plant, zeta_c: float, readings, ref: dict,
                             drag: float) -> dict:
    """The PPF of ``family`` with the least in-slew oscillation (``readings(ppf)["osc_during"]``
    over ``ref``'s) whose strain during the slew is at most ``strain_bound`` times ``ref``'s, by
    differential evolution (scipy, seeded, no polish).  Config ``testbed.ppf_first_swing.optimised``.

    Families: ``book``, Omega_c = Omega (a filter per retained mode, 6.59) and ``zeta_c``, one
    static softening kappa_j >= 0 per filter, sum kappa_j <= ``kappa_max``; ``single``, one filter
    with kappa_s in [0, ``kappa_max``], Omega_c / Omega_1 in ``omega_c_scale`` (searched in log)
    and zeta_c in ``zeta_c``.  Constraints by exact penalty: an unstable loop (Eq 6.65, hub free)
    or kappa_s > kappa_max scores 1e3, an excess strain ratio costs 20 per unit (the oscillation
    ratio falls by less than that per unit of strain ratio, so the optimum is feasible).
    Returns the PPF, its ``readings`` and ``at_bound``.  Raises
    :class:`~flexsc.core.errors.NumericalFailure` if DE does not converge to ``tol`` or its best
    PPF breaks the strain bound.  ``at_bound``: the parameters within 1e-3 of the
    search range's width of a bound (the optimum may lie beyond the range)."""
    from scipy.optimize import differential_evolution

    b = cp.collocation_gain(plant, plant.root_strain)
    kmax = float(opt["kappa_max"])
    if family == "book":
        names = [f"kappa_{j + 1}" for j in range(plant.n)]
        bounds = [(0.0, kmax)] * plant.n

        def make(x):
            return cp.ppf_from_gains(plant, zeta_c, np.asarray(x) / b)
    elif family == "single":
        names = ["kappa_s", "omega_c_scale", "zeta_c"]
        bounds = [(0.0, kmax), tuple(np.log(opt["omega_c_scale"])), tuple(opt["zeta_c"])]

        def make(x):
            return cp.ppf_from_gains(plant, x[2], [x[0] / b], omega_c=[math.exp(x[1]) * plant.omega[0]])
    else:
        raise ValueError(f"PPF family {family!r}: allowed book, single")

    def cost(x):
        if (np.sum(x) if family == "book" else x[0]) > kmax:
            return 1e3
        ppf = make(x)
        if not cp.free_hub_stable(plant, ppf, drag):
            return 1e3
        r = readings(ppf)
        return r["osc_during"] / ref["osc_during"] + 20.0 * max(0.0, r["strain_during"] / ref["strain_during"]
                                                                 - strain_bound)

    de = opt["de"]
    res = differential_evolution(cost, bounds, seed=int(de["seed"]), popsize=int(de["popsize"]),
                                 tol=float(de["tol"]), maxiter=int(de["maxiter"]), polish=False)
    ppf = make(res.x)
    r = readings(ppf)
    ratio = r["strain_during"] / ref["strain_during"]
    if not res.success or res.fun >= 1e3 or not ratio <= strain_bound * (1 + 1e-9):
        raise NumericalFailure(f"7.4 first-swing PPF optimisation ({family}, strain bound {strain_bound}): "
                               f"{res.message}; nit={res.nit}, nfev={res.nfev}, best {res.fun:.6g}, "
                               f"strain ratio {ratio:.6g}, x={res.x}", {"testbed.ppf_first_swing.optimised": opt})
    lo, hi = np.array(bounds, float).T
    at = np.abs(res.x - lo) <= 1e-3 * (hi - lo)
    at |= np.abs(res.x - hi) <= 1e-3 * (hi - lo)
    return {"ppf": ppf, "readings": r, "at_bound": [n for n, a in zip(names, at) if a]}
