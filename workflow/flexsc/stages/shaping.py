"""The input-shaping stage of the workflow (book chapter 5): config -> shaper designs ->
slew simulations -> residual tables, sensitivity maps and the maneuver-time trade-off.

The stage is the only reader of the slew's config: :func:`maneuver_spec_from_config` and
:func:`design_from_config` map ``shaping.maneuver`` and ``shaping.design`` onto the typed
parameters of :mod:`flexsc.shaping.slew`, with the key names of the dataclass fields, so that a
missing or unknown key names its dotted config key (``shaping.maneuver.target.euler_deg``).
"""
from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from ..shaping import slew
from ..io.artefacts import Q
from ..io.config import ConfigError, config_subsection, dataclass_from_config
from ..spacecraft.model import SpacecraftModel
from .spacecraft import book_model_from_config

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["maneuver_spec_from_config", "design_from_config", "maneuver_from_config",
           "check_config", "check_shaping", "check_shaping_config", "check_shaping_section", "check_shaping_fe",
           "nominal_damping", "plant_cases", "design_damping", "design", "torque_table", "simulate_perturbations",
           "residual_table", "slew_metrics", "dispersed_slew", "nominal_slew_metrics", "SLEW_METRICS",
           "sweep_grid", "sweep_chunk", "tradeoff_table", "case_key"]

QUANTITIES = ("eta1", "eta2", "eta3", "tip_y_m", "tip_z_m", "attitude_error_deg")


def maneuver_spec_from_config(section: dict, key: str = "shaping") -> slew.ManeuverSpec:
    """The typed slew of (a subtree of) the ``shaping`` config section (its ``maneuver``).

    Parameters
    ----------
    section : dict
        Holds ``maneuver`` (the fields of :class:`~flexsc.shaping.slew.ManeuverSpec`, its
        ``target`` those of :class:`~flexsc.shaping.slew.SlewTarget`); other keys are not read.
    key : str, optional
        Dotted config key of ``section``, for the error messages.

    Returns
    -------
    flexsc.shaping.slew.ManeuverSpec

    Raises
    ------
    flexsc.io.config.ConfigError
        For a missing or unknown key, naming it (``shaping.maneuver.duration``).
    """
    m = config_subsection(section, "maneuver", key)
    mkey = f"{key}.maneuver"
    target = dataclass_from_config(slew.SlewTarget, config_subsection(m, "target", mkey), f"{mkey}.target")
    return dataclass_from_config(slew.ManeuverSpec, {**m, "target": target}, mkey)


def design_from_config(section: dict, key: str = "shaping") -> slew.ShaperDesign:
    """The typed shaper-design settings of (a subtree of) the ``shaping`` config section (its
    ``design``: :class:`~flexsc.shaping.slew.ShaperDesign`); raises
    :class:`~flexsc.io.config.ConfigError` naming a missing or unknown key."""
    return dataclass_from_config(slew.ShaperDesign, config_subsection(section, "design", key), f"{key}.design")


def maneuver_from_config(section: dict, duration: float | None = None, key: str = "shaping") -> slew.Maneuver:
    """The slew (:class:`~flexsc.shaping.slew.Maneuver`) of (a subtree of) the ``shaping``
    config section: ``maneuver`` on the ``design.n_intervals`` intervals, its duration replaced
    by ``duration`` when given (the trade-off over slew times)."""
    spec = maneuver_spec_from_config(section, key)
    if duration is not None:
        spec = replace(spec, duration=float(duration))
    n = config_subsection(config_subsection(section, "design", key), "n_intervals", f"{key}.design")
    return slew.maneuver(spec, n)


def _settle(section: dict, key: str = "shaping") -> float:
    """``maneuver.settle``, the free motion simulated after a slew (optional in the typed slew:
    a design does not read it)."""
    settle = maneuver_spec_from_config(section, key).settle
    if settle is None:
        raise ConfigError(f"config key '{key}.maneuver.settle': required key is missing")
    return settle


def check_config(cfg: dict, model) -> None:
    """Every check of the ``shaping`` section against ``model`` (:func:`check_shaping_config`
    and :func:`check_shaping`)."""
    check_shaping(cfg, model)
    check_shaping_config(cfg)


def check_shaping_section(cfg: dict, spacecraft_cfg: dict) -> None:
    """Parse-time checks of the ``shaping`` section (common.smk): the model-free checks, and
    the checks against the plant ``spacecraft.parameter_set``.  The ``book`` model is built
    here from the config (:func:`flexsc.stages.spacecraft.book_model_from_config`, as rule
    spacecraft_system_book does; ~1 ms).  The ``fe`` model's frequencies come from the wing FE artefact, so for it
    only ``design.n_modes`` against the 2 ``spacecraft.fe.n_modes`` coordinates is checked
    here; rules shaping_design and shaping_tradeoff run :func:`check_shaping` on the FE
    artefact (:func:`check_shaping_fe`)."""
    check_shaping_config(cfg)
    if spacecraft_cfg["parameter_set"] == "book":
        check_shaping(cfg, book_model_from_config(spacecraft_cfg))
        return
    n, N = cfg["design"]["n_modes"], 2 * spacecraft_cfg["fe"]["n_modes"]
    if n > N:
        raise ConfigError(f"config key 'shaping.design.n_modes': {n} not allowed; allowed: 1..{N} (the fe model "
                          f"has 2 spacecraft.fe.n_modes = {N} modal coordinates)")


def check_shaping_fe(cfg: dict, model: SpacecraftModel) -> None:
    """Job-time part of the checks for the ``fe`` parameter set (its frequencies exist only in
    the FE artefact); the ``book`` set was checked at parse time (:func:`check_shaping_section`)."""
    if model.name != "book":
        check_shaping(cfg, model)


def check_shaping_config(cfg: dict) -> None:
    """Checks of the ``shaping`` section that need no model (parts of it may be missing)."""
    if "maneuver" in cfg:
        maneuver_spec_from_config(cfg)
    if "design" in cfg:
        design_from_config(cfg)
    shapers = cfg.get("shapers")
    if shapers is not None:
        missing = [s for s in ("unshaped", "zv", "zvd", "zvdd") if s not in shapers]
        if missing:
            raise ConfigError(f"config key 'shaping.shapers': {shapers} not allowed; allowed: all of "
                              f"['unshaped', 'zv', 'zvd', 'zvdd'] (Figs 5.13-5.31 draw them; missing {missing})")
    rob = cfg.get("robustness")
    if rob is not None and 0.0 not in rob["freq_error_pct"]:
        raise ConfigError(f"config key 'shaping.robustness.freq_error_pct': {rob['freq_error_pct']} not allowed; allowed: "
                          "a list with 0 (the nominal plant, whose slews Figs 5.13-5.18 and 5.23-5.25 draw; its damping, "
                          "spacecraft.damping_ratio, is simulated with every frequency error)")
    if "sweep" not in cfg:
        return
    for axis in ("freq_error_pct", "damping"):
        ax = cfg["sweep"][axis]
        if ax["max"] < ax["min"]:
            raise ConfigError(f"config key 'shaping.sweep.{axis}.max': {ax['max']} < min {ax['min']}; allowed: >= min")
    if cfg["sweep"]["damping"]["min"] < 0 or cfg["sweep"]["damping"]["max"] >= 1:
        raise ConfigError("config key 'shaping.sweep.damping': damping ratios must lie in [0, 1)")


def nominal_damping(model: SpacecraftModel) -> float:
    """The nominal plant's modal damping ratio (``spacecraft.damping_ratio``, the same for every
    mode): the plant of the nominal slews (Figs 5.13-5.18, 5.23-5.25), of the frequency-error cases
    and of the trade-off."""
    z = np.unique(np.asarray(model.zeta, float))
    if z.size != 1:
        raise ConfigError(f"config key 'spacecraft.damping_ratio': the model's modes have the damping ratios {z.tolist()}; "
                          "allowed: one ratio for every mode (the nominal shaping plant)")
    return float(z[0])


def plant_cases(model: SpacecraftModel, robustness: dict) -> list[tuple[float, float]]:
    """The (frequency error %, damping ratio) plants of the slews of one design: every pair of
    ``shaping.robustness`` and, with each frequency error, the nominal plant's damping."""
    dampings = sorted({*map(float, robustness["damping"]), nominal_damping(model)})
    return [(float(e), z) for e in robustness["freq_error_pct"] for z in dampings]


def design_damping(model: SpacecraftModel, spec: slew.ShaperDesign) -> float:
    """The damping ratio the shaper design assumes: ``shaping.design.zeta``, or, when it is null,
    the plant's (the model's modal damping of the designed modes, ``spacecraft.damping_ratio``)."""
    if spec.zeta is not None:
        return spec.zeta
    z = np.unique(np.asarray(model.zeta, float)[:spec.n_modes])
    if z.size != 1:
        raise ConfigError(f"config key 'shaping.design.zeta': null (the plant's damping) needs one damping ratio of "
                          f"the designed modes, the model has {z.tolist()}; allowed: a number in [0, 1)")
    return float(z[0])


def design(model, cfg: dict, shaper: str, duration: float | None = None):
    """(chi, data, attrs) of one shaper; raises if the optimiser misses its tolerances.  The
    design's damping ratio is :func:`design_damping` (recorded as ``design_damping_ratio``)."""
    man = maneuver_from_config(cfg, duration)
    spec = design_from_config(cfg)
    zeta = design_damping(model, spec)
    chi, res = slew.design_profile(model, man, shaper, replace(spec, zeta=zeta))
    attrs = {"shaper": shaper, "order": slew.ORDERS[shaper], "formulation": spec.formulation,
             "duration_s": man.duration, "n_intervals": man.n_intervals, "design_damping_ratio": zeta}
    data = {"chi": Q(chi, "1", "acceleration ratio per axis and interval (Eq 5.18)"),
            "acceleration": Q(chi * man.a0[:, None], "rad/s^2", "body angular acceleration a = chi a0"),
            "a0": Q(man.a0, "rad/s^2", "eigen-axis bang-bang acceleration"),
            "q_target": Q(man.q_target, "1", "target quaternion, scalar first"),
            "interval_edges": Q(np.arange(man.n_intervals + 1) * man.dt, "s")}
    if res is not None:
        limit = spec.max_constraint_residual
        worst = max(res.residuals[k] for k in ("vibration", "final_rate", "attitude"))
        if not res.success or worst > limit:
            raise RuntimeError(f"shaper {shaper}: SQP did not meet its tolerances (success={res.success}, "
                               f"message={res.message!r}, iterations={res.iterations}, residuals={res.residuals}, "
                               f"allowed {limit} = config key 'shaping.design.max_constraint_residual'); the "
                               f"constraints may be infeasible for 'shaping.design.n_intervals' = "
                               f"{spec.n_intervals} with 'shaping.design.formulation' = "
                               f"{spec.formulation!r}, or need more 'shaping.design.maxiter' "
                               f"(= {spec.maxiter}); no artefact written")
        attrs.update(success=res.success, message=res.message, iterations=res.iterations, objective=res.objective)
        data["residuals"] = {k: Q(v, "1", "largest constraint residual") for k, v in res.residuals.items()}
        if res.intervals_per_period.size:
            data["intervals_per_period"] = Q(res.intervals_per_period, "1", "m_p with T_p ~ m_p dt (Eq 5.20)")
            data["period_rounding"] = Q(res.period_rounding, "1", "(m_p dt - T_p) / T_p")
    return chi, data, attrs


def torque_table(model, cfg: dict, chi, duration: float | None = None) -> np.ndarray:
    """Chebyshev table of the open-loop torque of a design (config ``shaping.torque``)."""
    man = maneuver_from_config(cfg, duration)
    if cfg["torque"] == "rigid":
        return slew.chebyshev_table(slew.rigid_torque_law(model, chi, man), man)
    return slew.flexible_torque_table(model, chi, man, cfg["solver"]["rtol"], cfg["solver"]["atol"],
                                      backend=cfg["solver"].get("backend", "reference"))


def case_key(freq_error_pct: float, damping: float) -> str:
    return f"e{freq_error_pct:+.3f}_z{damping:.4f}"


def simulate_perturbations(model, cfg: dict, table, cases, duration: float | None = None) -> dict:
    """Slew simulations of one design's torque (Chebyshev ``table``) on perturbed plants;
    cases = [(freq_error_pct, damping)]."""
    man = maneuver_from_config(cfg, duration)
    settle = _settle(cfg)
    tau = slew.chebyshev_torque(table, man)
    s = cfg["solver"]
    out = {}
    for e, z in cases:
        out[(e, z)] = slew.simulate_slew(slew.plant(model, e / 100.0, z), tau, man, settle,
                                         s["rtol"], s["atol"], s["output_step"],
                                         backend=s.get("backend", "reference"))
    return out


def sim_data(sims: dict) -> dict:
    data = {}
    for (e, z), sim in sims.items():
        data[case_key(e, z)] = {
            "freq_error_pct": Q(e, "%"), "damping": Q(z, "1"),
            "t": Q(sim["t"], "s"), "torque": Q(sim["torque"], "N m", "torque on the platform, body axes"),
            "omega": Q(sim["omega"], "rad/s", "body angular velocity"),
            "q": Q(sim["q"], "1", "attitude quaternion, scalar first, body -> inertial"),
            "euler_deg": Q(sim["euler_deg"], "deg", "Euler angles, scipy 'xyz' (extrinsic) = 3-2-1"),
            "attitude_error_deg": Q(sim["attitude_error_deg"], "deg", "rotation angle from the target"),
            "eta": Q(sim["eta"], "kg^0.5 m", "modal coordinates"),
            "tip": Q(sim["tip"], "m", "tip displacement of wing 1, wing axes"),
        }
    return data


#: the metrics of one slew (:func:`slew_metrics`): the residual vibration after it (peak and RMS
#: over the settle window, the quantities of :func:`flexsc.shaping.slew.residuals`) -> unit
SLEW_METRICS = {
    **{f"residual_eta{k}_{w}": "kg^0.5 m" for k in (1, 2, 3) for w in ("peak", "rms")},
    **{f"residual_tip_{a}_{w}_mm": "mm" for a in ("y", "z") for w in ("peak", "rms")},
    "residual_attitude_error_peak_deg": "deg", "residual_attitude_error_rms_deg": "deg",
    "final_attitude_error_deg": "deg",
}


def slew_metrics(sim: dict, t_from: float, t_to: float) -> dict[str, tuple[float, str]]:
    """{metric: (value, unit)} of one slew: the residuals over [t_from, t_to] (mm for the tip) and
    the attitude error at the end of the record."""
    r = slew.residuals(sim, t_from, t_to)
    v = {}
    for k in (1, 2, 3):
        v[f"residual_eta{k}_peak"], v[f"residual_eta{k}_rms"] = r[f"eta{k}"]
    for a in ("y", "z"):
        peak, rms = r[f"tip_{a}_m"]
        v[f"residual_tip_{a}_peak_mm"], v[f"residual_tip_{a}_rms_mm"] = 1e3 * peak, 1e3 * rms
    v["residual_attitude_error_peak_deg"], v["residual_attitude_error_rms_deg"] = r["attitude_error_deg"]
    v["final_attitude_error_deg"] = float(sim["attitude_error_deg"][-1])
    return {k: (float(v[k]), u) for k, u in SLEW_METRICS.items()}


def dispersed_slew(model: SpacecraftModel, cfg: dict, table, sim_model: SpacecraftModel | None = None) -> dict:
    """{metric: (value, unit)} of one slew of a design's torque (Chebyshev ``table``, designed on
    ``model``) on the plant ``sim_model`` (a Monte Carlo sample's; default: ``model``)."""
    man = maneuver_from_config(cfg)
    settle = _settle(cfg)
    s = cfg["solver"]
    sim = slew.simulate_slew(model if sim_model is None else sim_model, slew.chebyshev_torque(table, man), man,
                             settle, s["rtol"], s["atol"], s["output_step"], backend=s.get("backend", "reference"))
    return slew_metrics(sim, man.duration, man.duration + settle)


def nominal_slew_metrics(model: SpacecraftModel, cfg: dict, table, sims: dict) -> dict:
    """:func:`slew_metrics` of the nominal slew of a design (results/shaping/metrics/<shaper>.csv,
    a Monte Carlo campaign's reference): the plant without frequency error and with the nominal
    damping, taken from the slews of :func:`simulate_perturbations` when they hold it (a 0 %
    frequency error in ``shaping.robustness``), else simulated here."""
    sim = sims.get((0.0, nominal_damping(model)))
    if sim is None:
        return dispersed_slew(model, cfg, table)
    T = maneuver_from_config(cfg).duration
    return slew_metrics(sim, T, T + _settle(cfg))


def residual_rows(sims: dict, shaper: str, t_from: float, t_to: float) -> list[dict]:
    rows = []
    for (e, z), sim in sims.items():
        for q, (peak, rms) in slew.residuals(sim, t_from, t_to).items():
            rows.append({"shaper": shaper, "freq_error_pct": e, "damping_ratio": z, "quantity": q,
                         "peak": peak, "rms": rms})
    return rows


def residual_table(sim_arts: dict, t_from: float, t_to: float) -> pd.DataFrame:
    """Long-form residual table from loaded simulation artefacts {shaper: artefact}."""
    import pandas as pd

    rows = []
    for shaper, art in sim_arts.items():
        sims = {}
        for g in art.data.values():
            if not isinstance(g, dict) or "t" not in g:
                continue
            sims[(float(g["freq_error_pct"]), float(g["damping"]))] = {
                "t": g["t"], "eta": g["eta"], "tip": g["tip"], "attitude_error_deg": g["attitude_error_deg"]}
        rows += residual_rows(sims, shaper, t_from, t_to)
    return pd.DataFrame(rows)


def sweep_grid(cfg: dict) -> list[tuple[float, float]]:
    s = cfg["sweep"]
    E = np.linspace(s["freq_error_pct"]["min"], s["freq_error_pct"]["max"], s["freq_error_pct"]["n"])
    Z = np.linspace(s["damping"]["min"], s["damping"]["max"], s["damping"]["n"])
    return [(float(e), float(z)) for e in E for z in Z]


def sweep_chunk(model, cfg: dict, table_by_shaper: dict, chunk: int) -> pd.DataFrame:
    """Residuals of every shaper on the chunk-th slice of the (freq error, damping) grid."""
    import pandas as pd

    grid = sweep_grid(cfg)
    mine = grid[chunk::cfg["sweep"]["chunks"]]
    T, settle = maneuver_spec_from_config(cfg).duration, _settle(cfg)
    rows = []
    for shaper, table in table_by_shaper.items():
        rows += residual_rows(simulate_perturbations(model, cfg, table, mine), shaper, T, T + settle)
    return pd.DataFrame(rows)


def tradeoff_table(model, cfg: dict) -> pd.DataFrame:
    """Residual vibration and peak torque against slew duration (unshaped and the chosen shaper)."""
    import pandas as pd

    settle = _settle(cfg)
    rows = []
    for T in cfg["tradeoff"]["durations"]:
        for shaper in dict.fromkeys(["unshaped", cfg["tradeoff"]["shaper"]]):
            chi, _, _ = design(model, cfg, shaper, duration=T)
            table = torque_table(model, cfg, chi, duration=T)
            z0 = nominal_damping(model)
            sim = simulate_perturbations(model, cfg, table, [(0.0, z0)], duration=T)[(0.0, z0)]
            res = slew.residuals(sim, T, T + settle)
            rows.append({"duration_s": T, "shaper": shaper, "peak_torque_Nm": float(np.abs(sim["torque"]).max()),
                         "eta1_peak": res["eta1"][0], "tip_z_peak_m": res["tip_z_m"][0],
                         "attitude_error_peak_deg": res["attitude_error_deg"][0]})
    return pd.DataFrame(rows)


def check_shaping(cfg: dict, model: SpacecraftModel) -> None:
    """Checks a schema cannot make: the slew must be longer than the longest shaped period,
    the designed modes must exist in the model."""
    n_modes = cfg["design"]["n_modes"]
    if n_modes > model.N:
        raise ConfigError(f"config key 'shaping.design.n_modes': {n_modes} > {model.N} modes in the model; "
                          f"allowed: 1..{model.N}")
    longest = 2 * np.pi / model.omega[:n_modes].min()
    for key, T in [("shaping.maneuver.duration", cfg["maneuver"]["duration"])] + \
                  [("shaping.tradeoff.durations", d) for d in cfg.get("tradeoff", {}).get("durations", [])]:
        if T <= longest:
            raise ConfigError(f"config key '{key}': slew time {T} s is not longer than the longest shaped "
                              f"period {longest:.3f} s; allowed: > {longest:.3f} s")


# ---------------------------------- robustness variants (a study beyond the book, docs/shaping.md)
ROBUSTNESS_VARIANTS = ("book_setting", "three_modes", "all_modes_shaped", "tracking_torque", "three_modes_tracking")


def restrict_modes(model: SpacecraftModel, n: int) -> SpacecraftModel:
    """The spacecraft with only the modal coordinates of the ``n`` shaped modes: the first ``n``
    of a one-part model (the book set: its six attitude-coupled modes), the first ``n`` of each
    part of a model of several parts (the fe set: the two wings have the same cantilever
    frequencies, so a shaper of the first ``n`` coordinates, wing 1's, shapes both wings' first
    ``n`` modes).  The parts' rigid-body properties are kept."""
    from dataclasses import replace

    def cut(p, m):
        return replace(p, C=p.C[:, :m], Dh=p.Dh[:, :m], E=p.E[:, :m], G=p.G[:m, :m], K_W=p.K_W[:m, :m],
                       f_c=p.f_c[:m], g10=p.g10[:m], tip=p.tip[:, :m])

    if len(model.parts) == 1:
        return replace(model, parts=[cut(model.parts[0], n)], omega=model.omega[:n],
                       mode_types=list(model.mode_types[:n]), labels=list(model.labels[:n]), zeta=model.zeta[:n])
    parts, keep, start = [], [], 0
    for p in model.parts:
        m = min(n, p.n)
        parts.append(cut(p, m))
        keep += range(start, start + m)
        start += p.n
    return replace(model, parts=parts, omega=model.omega[keep], mode_types=[model.mode_types[i] for i in keep],
                   labels=[model.labels[i] for i in keep], zeta=model.zeta[keep])


def robustness_variant(model: SpacecraftModel, cfg: dict, variant: str, shapers, errors_pct, chi_by_shaper=None):
    """Book 5.3 robustness (ZV vs ZVD vs ZVDD) with one cause of the unreproduced ordering removed:

    - ``three_modes``: the plant restricted to the ``design.n_modes`` shaped modes (designs,
      torques and perturbed plants of the restricted model): no unshaped modes;
    - ``all_modes_shaped``: every mode of the model shaped (``design.n_modes`` = model.N);
    - ``tracking_torque``: the designs of the book setting (``chi_by_shaper``), but on each
      perturbed plant the torque is its own inverse dynamics along the designed acceleration,
      so the platform follows the design exactly (the wings' reaction no longer changes it);
    - ``three_modes_tracking``: both causes removed (restricted plant and tracking torque);
    - ``book_setting``: the default workflow's setting (three of six modes shaped, the nominal
      torque on every plant), recomputed.

    Plant frequencies (1 + e) times the design's, the nominal plant's damping (:func:`nominal_damping`).
    Returns residual rows (as
    shaping_residuals.csv, with ``variant``)."""
    import pandas as pd

    if variant not in ROBUSTNESS_VARIANTS:
        raise ValueError(f"robustness variant {variant!r}; allowed: {ROBUSTNESS_VARIANTS}")
    c = cfg
    m = model
    if variant in ("three_modes", "three_modes_tracking"):
        m = restrict_modes(model, cfg["design"]["n_modes"])
    elif variant == "all_modes_shaped":
        c = {**cfg, "design": {**cfg["design"], "n_modes": model.N}}
    T, settle = maneuver_spec_from_config(c).duration, _settle(c)
    z0 = nominal_damping(model)
    rows = []
    for shaper in shapers:
        if variant in ("tracking_torque", "book_setting") and chi_by_shaper is not None:
            chi = np.asarray(chi_by_shaper[shaper])
        else:
            chi, _, _ = design(m, c, shaper)
        tracking = variant in ("tracking_torque", "three_modes_tracking")
        nominal = None if tracking else torque_table(m, c, chi)
        for e in errors_pct:
            table = torque_table(slew.plant(m, e / 100.0, z0), c, chi) if nominal is None else nominal
            sims = simulate_perturbations(m, c, table, [(float(e), z0)])
            for r in residual_rows(sims, shaper, T, T + settle):
                rows.append({"variant": variant, **r})
    return pd.DataFrame(rows)


def robustness_ordering(df: pd.DataFrame, quantity: str = "eta1", damping: float = 0.0) -> pd.DataFrame:
    """Per variant and frequency error: the shapers ranked by the peak residual of
    ``quantity`` (most robust first) on the plants of damping ratio ``damping`` (the nominal
    plant's), and whether the book's ZVDD < ZVD < ZV holds."""
    import pandas as pd

    rows = []
    sel = df[(df.quantity == quantity) & np.isclose(df.damping_ratio, damping)]
    for (v, e), g in sel.groupby(["variant", "freq_error_pct"], sort=False):
        peak = dict(zip(g.shaper, g.peak))
        order = sorted(peak, key=peak.get)
        holds = all(s in peak for s in ("zv", "zvd", "zvdd")) and peak["zvdd"] < peak["zvd"] < peak["zv"]
        rows.append({"variant": v, "freq_error_pct": e, "quantity": quantity, "ranking": " < ".join(order),
                     **{f"peak_{s}": peak.get(s, np.nan) for s in ("zv", "zvd", "zvdd")},
                     "zv_gt_zvd": bool(peak.get("zvd", np.inf) < peak.get("zv", -np.inf)),
                     "zvd_gt_zvdd": bool(peak.get("zvdd", np.inf) < peak.get("zvd", -np.inf)),
                     "book_order_holds": bool(holds)})
    return pd.DataFrame(rows)
