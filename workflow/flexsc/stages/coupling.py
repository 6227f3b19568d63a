"""The coupling-control stage (book 6.4): config ``coupling`` -> the hub-plate with MFC patches,
the PPF design with its stability check (Eq 6.62) and closed-loop eigenvalues (6.61, 6.65),
the slews of 6.4.3 / 6.4.4 and their metrics.  The metric helpers are shared with the testbed
stage (one function per metric, :mod:`flexsc.control.metrics`)."""
from __future__ import annotations

import math

import numpy as np

from ..control import coupling_ppf as cp
from ..control import metrics as mt
from ..io.artefacts import Q
from ..io.config import ConfigError
from ..structures import piezo_plate as pp

__all__ = ["check_coupling", "check_mfc_and_sites", "plate_modes_from_artefact", "mfc_from_config",
           "sites_from_config", "build_plant", "plant_data", "plant_from_data", "ppf_from_data", "design_ppf",
           "ppf_data", "ppf_tradeoff", "choose_ppf", "design_slew_voltage", "attitude_law", "needs_controller",
           "controller_eigenvalues", "run_case", "sim_data", "slew_metrics", "case_metrics", "METRICS", "SMC_KEYS"]

NDOF = 6
SMC_KEYS = ("lam", "k", "phi")   # the attitude law 6.67's gains: given for law smc, absent for law hinf
THICKNESS_KEYS = ("plate_thickness", "plate/thickness", "spec/thickness", "mesh/thickness", "thickness")
METRICS = {  # metric -> unit (every case gets every metric; NaN where it does not exist)
    "voltage_min_V": "V", "voltage_max_V": "V", "max_tip_displacement_mm": "mm",
    "tip_amplitude_at_10s_mm": "mm", "tip_amplitude_at_15s_mm": "mm", "attitude_reached_s": "s",
    "boundary_layer_entry_s": "s", "rate_jitter_after_dps": "deg/s", "final_attitude_deg": "deg",
    "root_strain_amplitude_during_microstrain": "1e-6", "root_strain_amplitude_after_microstrain": "1e-6",
    "peak_wheel_torque_Nm": "N m",
    # the book's "vibration amplitude" read as a peak-to-peak excursion (docs/coupling_testbed.md, Amplitude)
    "tip_vibration_amplitude_mm": "mm", "tip_p2p_at_10s_mm": "mm", "tip_p2p_at_15s_mm": "mm",
    "root_strain_oscillation_during_microstrain": "1e-6", "rate_jitter_p2p_after_dps": "deg/s",
    "root_strain_p2p_after_microstrain": "1e-6", "torque_jitter_p2p_during_Nm": "N m",
}


def _err(key, value, allowed):
    raise ConfigError(f"config key '{key}': {value!r}; allowed: {allowed}")


def check_mfc_and_sites(cfg: dict, prefix: str) -> None:
    m = cfg["mfc"]
    for k in ("length", "width", "thickness", "E", "rho", "d33", "pitch"):
        if not m[k] > 0:
            _err(f"{prefix}.mfc.{k}", m[k], "> 0")
    if not 0 <= m["nu"] < 0.5:
        _err(f"{prefix}.mfc.nu", m["nu"], "[0, 0.5)")
    if not cfg["sites"]:
        _err(f"{prefix}.sites", cfg["sites"], "at least one patch")
    for i, s in enumerate(cfg["sites"]):
        if s["x0"] < 0:
            _err(f"{prefix}.sites[{i}].x0", s["x0"], ">= 0 (m from the clamped root)")
        if s.get("face", 1) not in (1, -1):
            _err(f"{prefix}.sites[{i}].face", s.get("face"), "+1 (+z face) or -1 (-z face)")
        if s.get("channel", 0) != 0:
            _err(f"{prefix}.sites[{i}].channel", s.get("channel"), "0 (one voltage channel: the PPF gain rule)")


def check_coupling(cfg: dict) -> None:
    """Parse-time checks a schema cannot make, naming the dotted key, the value and the range."""
    check_mfc_and_sites(cfg["patches"], "coupling.patches")
    lo, hi = cfg["voltage_limits"]
    if not lo < 0 < hi:
        _err("coupling.voltage_limits", cfg["voltage_limits"], "[lo, hi] with lo < 0 < hi (V)")
    k = cfg["ppf"]["kappa"]
    if not 0 < k < 1:
        _err("coupling.ppf.kappa", k, "(0, 1): the fraction of the 6.62 stability limit (>= 1 is unstable)")
    d = cfg["ppf"]
    if d["rule"] == "designed":
        dc = cfg["cases"].get(d["design_case"])
        if dc is None or not dc["ppf"] or needs_controller(dc):
            _err("coupling.ppf.design_case", d["design_case"],
                 f"a case with ppf: true and law: smc of {list(cfg['cases'])}")
        if not d["kappa_max"] >= min(d["kappa_grid"]):
            _err("coupling.ppf.kappa_max", d["kappa_max"], f">= the smallest of coupling.ppf.kappa_grid {d['kappa_grid']}")
    for name, pair in cfg.get("attitude_law_study", {}).items():
        for c in pair:
            if c not in cfg["cases"]:
                _err(f"coupling.attitude_law_study.{name}", pair, f"case names of coupling.cases {list(cfg['cases'])}")
    if not 0 < cfg["ppf"]["zeta_c"] < 1:
        _err("coupling.ppf.zeta_c", cfg["ppf"]["zeta_c"], "(0, 1)")
    if cfg["patches"]["n_basis"] < cfg["n_modes"]:
        _err("coupling.patches.n_basis", cfg["patches"]["n_basis"], f">= coupling.n_modes = {cfg['n_modes']}")
    for name, c in cfg["cases"].items():
        for key in SMC_KEYS:
            if needs_controller(c) and key in c:
                _err(f"coupling.cases.{name}.{key}", c[key], "absent for law: hinf (the H-infinity controller of "
                     "results/control/hinf_hub_plate.h5, attitude_hinf.hub_plate, has no sliding-mode gains)")
            if not needs_controller(c) and key not in c:
                _err(f"coupling.cases.{name}.{key}", None, "a number > 0 for law: smc (Eq 6.67)")
        for key in ("t_end",) if needs_controller(c) else SMC_KEYS + ("t_end",):
            if not c[key] > 0:
                _err(f"coupling.cases.{name}.{key}", c[key], "> 0")
        for w in ("during", "after"):
            a, b = c[w]
            if not 0 <= a < b <= c["t_end"]:
                _err(f"coupling.cases.{name}.{w}", c[w], f"[t0, t1] with 0 <= t0 < t1 <= t_end = {c['t_end']}")


# ------------------------------------------------------------------ plant
def plate_modes_from_artefact(art, n_basis: int, thickness: float | None = None) -> pp.PlateModes:
    """The bare plate's kept bending modes on the FE grid from results/system/hub_plate.h5:
    ``mesh/xyz`` (n_nodes, 3), ``modes/Phi`` (full 6-DOF nodal layout (u, v, w, tx, ty, tz), or
    free DOFs with ``mesh/dof_map``) whose first columns are the kept modes of ``omega``; the
    tangential field is u_t = -w (module docstring of flexsc.structures.hub_plate).  The modal
    damping is the artefact's ``zeta``: the plate's one key, ``hub_plate.damping_ratio`` (6.4.3)."""
    xyz = np.asarray(art["mesh/xyz"], float)
    Phi = np.asarray(art["modes/Phi"], float)
    nn = xyz.shape[0]
    if Phi.shape[0] != NDOF * nn:
        if "mesh/dof_map" not in art:
            raise ValueError(f"hub_plate artefact: modes/Phi has {Phi.shape[0]} rows, neither 6 x {nn} nodes "
                             f"nor free DOFs with mesh/dof_map")
        dm = np.asarray(art["mesh/dof_map"], int)
        full = np.zeros((NDOF * nn, Phi.shape[1]))
        full[(dm >= 0).ravel()] = Phi[dm[dm >= 0]]
        Phi = full
    omega = np.atleast_1d(np.asarray(art["omega"], float))
    n = min(n_basis, omega.size)
    if Phi.shape[1] != omega.size:
        raise ValueError(f"hub_plate artefact: modes/Phi has {Phi.shape[1]} columns for {omega.size} kept modes")
    w = -Phi[2::NDOF, :n]
    g = lambda k: np.atleast_1d(np.asarray(art[k], float))[:n]  # noqa: E731
    keys = [k for k in THICKNESS_KEYS if k in art]
    if thickness is None and not keys:
        raise ValueError(f"hub_plate artefact: no plate thickness (looked for {THICKNESS_KEYS}) and none given")
    h = float(thickness) if thickness is not None else float(np.asarray(art[keys[0]], float))
    return pp.plate_modes_from_fe(xyz[:, :2], w, omega[:n], g("D"), g("tip"), g("root_strain"), h,
                                  float(np.asarray(art["r0"], float)), float(np.asarray(art["J_total"], float)),
                                  float(np.asarray(art["zeta"], float)))


def mfc_from_config(m: dict) -> pp.MFC:
    return pp.MFC(**{k: float(m[k]) for k in ("length", "width", "thickness", "E", "nu", "rho", "d33", "d31", "pitch")})


def sites_from_config(sites) -> list[pp.PatchSite]:
    return [pp.PatchSite(x0=float(s["x0"]), y_c=float(s["y_c"]), face=int(s.get("face", 1)),
                         channel=int(s.get("channel", 0))) for s in sites]


def build_plant(cfg: dict, pm: pp.PlateModes) -> pp.PiezoHubPlate:
    """The plate ``pm`` with the MFC patches of ``coupling.patches``, ``coupling.n_modes`` modes
    (the modal damping is the bare plate's, :func:`plate_modes_from_artefact`)."""
    return pp.add_patches(pm, mfc_from_config(cfg["patches"]["mfc"]), sites_from_config(cfg["patches"]["sites"]),
                          cfg["n_modes"])


def plant_data(plant: pp.PiezoHubPlate) -> dict:
    return {"J_total": Q(plant.J_total, "kg m^2", "hub + yoke + plate + patches, about the hub axis"),
            "omega": Q(plant.omega, "rad/s", "clamped-root plate frequencies with the patches"),
            "omega_bare": Q(plant.omega_bare, "rad/s", "the same without the patches"),
            "D": Q(plant.D, "kg^0.5 m", "rigid-elastic coupling (Eq 6.58)"),
            "tip": Q(plant.tip, "m", "tangential tip displacement per unit modal coordinate"),
            "root_strain": Q(plant.root_strain, "1", "root gauge strain per unit modal coordinate (B_s)"),
            "B_a": Q(plant.B_a, "kg^0.5 m s^-2 V^-1", "modal force per volt, one channel (Eq 6.58)"),
            "zeta": Q(plant.zeta, "1", "modal damping ratio"),
            "patch_mass": Q(plant.patch_mass, "kg", "all MFC patches")}


def plant_from_data(d) -> pp.PiezoHubPlate:
    g = lambda k: np.asarray(d[k], float)  # noqa: E731
    return pp.PiezoHubPlate(J_total=float(g("J_total")), omega=g("omega"), D=g("D"), tip=g("tip"),
                            root_strain=g("root_strain"), B_a=np.atleast_2d(g("B_a").T).T, zeta=float(g("zeta")),
                            patch_mass=float(g("patch_mass")), omega_bare=g("omega_bare"))


def design_ppf(plant, ppf_cfg: dict) -> cp.PPF:
    """The equal-share rule at ``ppf.kappa`` (kept for comparison; the default is :func:`choose_ppf`)."""
    return cp.design_ppf(plant, zeta_c=ppf_cfg["zeta_c"], kappa=ppf_cfg["kappa"])


def needs_controller(case: dict) -> bool:
    """True for a case closed by the H-infinity controller (``law: hinf``), whose simulation
    reads results/control/hinf_hub_plate.h5; False for the SMC of Eq 6.67 (``law: smc``)."""
    return case.get("law", "smc") == "hinf"


def attitude_law(case: dict, J_nom: float, controller=None):
    """The attitude law of a coupling case: the SMC of Eq 6.67 on the design inertia ``J_nom``
    (``law: smc``), or the linear H-infinity controller of 6.2 (``law: hinf``: 6.4.3's "robust
    control"), y = [theta; theta'] as in the 6.2 hub-plate runs."""
    if needs_controller(case):
        if controller is None:
            raise ValueError("a law: hinf case needs the H-infinity controller (results/control/hinf_hub_plate.h5)")
        return cp.LinearAttitudeLaw(controller)
    return cp.smc_law_single_axis(case["lam"], case["k"], case["phi"], J_nom)


def controller_eigenvalues(plant, ppf: cp.PPF | None, controller) -> dict:
    """The closed-loop eigenvalues of 6.65 with the H-infinity controller (torque unsaturated);
    raises if the loop is unstable on this plant."""
    ev = cp.coupled_closed_loop_linear(plant, ppf, cp.LinearAttitudeLaw(controller))
    if ev.real.max() >= 0:
        raise RuntimeError(f"the H-infinity controller does not stabilise the coupling plant: max Re(eig) "
                           f"{ev.real.max():.3g} 1/s")
    return {"eig_6_65": Q(np.column_stack([ev.real, ev.imag]), "1/s",
                          "closed-loop eigenvalues of 6.65 with the H-infinity controller, torque unsaturated")}


def design_slew_voltage(cfg: dict, plant, ppf: cp.PPF) -> tuple[float, float]:
    """(min V, max V) of the design slew (``ppf.design_case``, first ``ppf.design_t_end`` s)."""
    d = cfg["ppf"]
    c = cfg["cases"][d["design_case"]]
    s = cfg["solver"]
    law = attitude_law(c, plant.J_total)
    sim = cp.simulate_coupled(plant, law, ppf, math.radians(c["theta0_deg"]), d["design_t_end"],
                              v_limits=tuple(cfg["voltage_limits"]), torque_limit=c.get("torque_limit"),
                              rtol=s["rtol"], atol=s["atol"], output_step=s["output_step"], max_step=s["max_step"],
                              backend=s["backend"])
    return float(sim["V"].min()), float(sim["V"].max())


def ppf_tradeoff(cfg: dict, plant) -> dict:
    """The gain scan behind the design: for every kappa of ``ppf.kappa_grid`` the per-mode split of
    ``design_ppf_split`` by ``ppf.criterion``, its plate vibration energy under a hub torque on the
    free hub relative to no PPF (``free_hub_energy_norm``), its slowest decay rate (6.61), the
    damping of each plate mode, the static softening, the 6.62 margin and the voltage range of the
    design slew.  The chosen kappa is the best by the criterion (smallest energy ratio, or largest
    decay rate) among those with kappa_s <= ``ppf.kappa_max`` and the design slew's voltage inside
    ``ppf.voltage_margin`` x each limit (never touching the limits)."""
    d = cfg["ppf"]
    lo, hi = cfg["voltage_limits"]
    e0 = cp.free_hub_energy_norm(plant, None)
    rows = []
    for kap in d["kappa_grid"]:
        p = cp.design_ppf_split(plant, d["zeta_c"], float(kap), n_c=d.get("n_c"), n_steps=d["n_steps"],
                                criterion=d["criterion"])
        vmin, vmax = design_slew_voltage(cfg, plant, p)
        ok = (cp.static_softening(plant, p) <= d["kappa_max"] + 1e-12
              and vmin >= d["voltage_margin"] * lo and vmax <= d["voltage_margin"] * hi)
        rows.append({"kappa": float(kap), "gains": (p.G * p.omega_c**2).ravel(),
                     "energy": cp.free_hub_energy_norm(plant, p) / e0,
                     "decay": cp.slowest_decay_rate(plant, p), "zeta": cp.modal_damping_6_61(plant, p),
                     "softening": cp.static_softening(plant, p), "margin": cp.stability_margin_662(plant, p),
                     "vmin": vmin, "vmax": vmax, "feasible": ok, "ppf": p})
    feas = [r for r in rows if r["feasible"]]
    if not feas:
        raise RuntimeError(f"no PPF gain in coupling.ppf.kappa_grid {d['kappa_grid']} meets kappa_s <= "
                           f"{d['kappa_max']} and the voltage {d['voltage_margin']} x {cfg['voltage_limits']} V")
    best = (min(feas, key=lambda r: r["energy"]) if d["criterion"] == "free_hub_energy"
            else max(feas, key=lambda r: r["decay"]))
    return {"rows": rows, "chosen": rows.index(best), "ppf": best["ppf"]}


def choose_ppf(cfg: dict, plant) -> tuple[cp.PPF, dict]:
    """The designed PPF (:func:`ppf_tradeoff`) and the scan as datasets."""
    tr = ppf_tradeoff(cfg, plant)
    R = tr["rows"]
    data = {"kappa": Q(np.array([r["kappa"] for r in R]), "1", "total static softening kappa_s of the scan"),
            "gains": Q(np.array([r["gains"] for r in R]), "V", "per-filter gain g_j = G_j Omega_cj^2 per unit strain"),
            "free_hub_energy_ratio": Q(np.array([r["energy"] for r in R]), "1",
                                       "H2 norm hub torque -> plate energy coordinates, hub free (6.65), over no PPF"),
            "decay_rate": Q(np.array([r["decay"] for r in R]), "1/s", "slowest decay rate min(-Re) of 6.61"),
            "zeta_modes": Q(np.array([r["zeta"] for r in R]), "1", "closed-loop damping of each plate mode (6.61)"),
            "margin_6_62": Q(np.array([r["margin"] for r in R]), "1", "Eq 6.62 margin"),
            "voltage_min": Q(np.array([r["vmin"] for r in R]), "V", "design slew: lowest voltage"),
            "voltage_max": Q(np.array([r["vmax"] for r in R]), "V", "design slew: highest voltage"),
            "feasible": Q(np.array([r["feasible"] for r in R], dtype=np.int8), "1",
                          "1: kappa_s <= kappa_max and voltage inside the margin"),
            "chosen": Q(np.int64(tr["chosen"]), "1", "index of the chosen design")}
    return tr["ppf"], data


def ppf_from_data(d) -> cp.PPF:
    g = lambda k: np.asarray(d[k], float)  # noqa: E731
    return cp.PPF(omega_c=g("omega_c"), zeta_c=float(g("zeta_c")), G=np.atleast_2d(g("G")), B_s=g("B_s"),
                  kappa=float(g("kappa")))


def ppf_data(plant, ppf: cp.PPF, cases: dict) -> dict:
    margin = cp.stability_margin_662(plant, ppf)
    ev_c = cp.clamped_closed_loop(plant, ppf)
    if margin <= 0 or ev_c.real.max() >= 0:
        raise RuntimeError(f"PPF design unstable: 6.62 margin {margin:.3g}, max Re(eig 6.61) {ev_c.real.max():.3g}; "
                           f"lower 'ppf.kappa_max' (kappa_s = {ppf.kappa})")
    d = {"omega_c": Q(ppf.omega_c, "rad/s", "compensator frequencies (Omega_c = Omega)"),
         "zeta_c": Q(ppf.zeta_c, "1", "compensator damping ratio (Eq 6.59)"),
         "kappa": Q(ppf.kappa, "1", "static softening kappa_s (fraction of the 6.62 limit)"),
         "G": Q(ppf.G, "V", "PPF gain per unit sensor strain (Eq 6.60)"),
         "B_s": Q(ppf.B_s, "1", "sensor row: root strain per unit modal coordinate"),
         "static_softening": Q(cp.static_softening(plant, ppf), "1",
                               "kappa_s = (sum_j G_j Omega_cj^2) B_s^T Omega^-2 B_a: static stiffness lost along B_a"),
         "decay_rate": Q(cp.slowest_decay_rate(plant, ppf), "1/s", "slowest decay rate of 6.61"),
         "free_hub_energy_ratio": Q(cp.free_hub_energy_norm(plant, ppf) / cp.free_hub_energy_norm(plant, None), "1",
                                    "H2 norm hub torque -> plate energy coordinates, hub free (6.65), over no PPF"),
         "zeta_modes": Q(cp.modal_damping_6_61(plant, ppf), "1", "closed-loop damping of each plate mode (6.61)"),
         "margin_6_62": Q(margin, "1", "min eig sym(Omega^-1 (Omega^2 - B_a G Omega_c^2 1 B_s^T) Omega^-1)"),
         "eig_6_61": Q(np.column_stack([ev_c.real, ev_c.imag]), "1/s", "closed-loop eigenvalues, hub clamped (re, im)")}
    for name, c in cases.items():
        if needs_controller(c):
            continue   # its eigenvalues go with its simulation (controller_eigenvalues)
        ev = cp.coupled_closed_loop(plant, ppf if c["ppf"] else None, c["lam"], c["k"], c["phi"], plant.J_total)
        d[f"eig_6_65_{name}"] = Q(np.column_stack([ev.real, ev.imag]), "1/s",
                                  "closed-loop eigenvalues of 6.65, SMC linearised in the boundary layer")
    return d


def run_case(cfg: dict, plant, ppf, case: str, sim_plant=None, theta0_offset: float = 0.0,
             controller=None) -> dict:
    """The 6.4 slew of ``case``: its attitude law (:func:`attitude_law`; the SMC on the design
    inertia of ``plant``, or ``controller``) and its PPF, simulated on ``sim_plant`` (default:
    ``plant``; a Monte Carlo sample's dispersed plant) from theta0 + ``theta0_offset`` rad."""
    c = cfg["cases"][case]
    s = cfg["solver"]
    law = attitude_law(c, plant.J_total, controller)
    return cp.simulate_coupled(plant if sim_plant is None else sim_plant, law, ppf if c["ppf"] else None,
                               math.radians(c["theta0_deg"]) + theta0_offset, c["t_end"],
                               v_limits=tuple(cfg["voltage_limits"]), torque_limit=c.get("torque_limit"),
                               rtol=s["rtol"], atol=s["atol"], output_step=s["output_step"], max_step=s["max_step"],
                               backend=s["backend"])


def sim_data(sim: dict, theta0: float) -> dict:
    return {"t": Q(sim["t"], "s"), "theta": Q(sim["theta"], "rad", "attitude error (target 0)"),
            "angle": Q(theta0 - sim["theta"], "rad", "slewed angle theta0 - theta"),
            "omega": Q(sim["omega"], "rad/s", "hub rate"), "sigma": Q(sim["sigma"], "1", "MRP tan(theta/4)"),
            "s": Q(sim["s"], "rad/s", "sliding variable (NaN: law hinf)"), "tau": Q(sim["tau"], "N m", "hub torque"),
            "V": Q(sim["V"], "V", "patch voltage"), "eta": Q(sim["eta"], "kg^0.5 m", "modal coordinates"),
            "eps": Q(sim["eps"], "1", "PPF compensator states"),
            "tip": Q(sim["tip"], "m", "tangential tip displacement"),
            "root_strain": Q(sim["root_strain"], "1", "root gauge strain")}


# ------------------------------------------------------------------ metrics (shared with the testbed)
def slew_metrics(t, *, angle, target, s, phi, tip, V, strain, rate, torque, during, after, period,
                 trend_window, reached_frac=0.01, has_ppf=True) -> dict:
    """{metric: (value, unit)} of one run; SI inputs (rad, m, V, rad/s, N m); NaN where absent."""
    nan = math.nan
    tip_mm = np.asarray(tip) * 1e3
    ue = np.asarray(strain) * 1e6
    v = {
        "voltage_min_V": float(np.min(V)) if has_ppf else nan,
        "voltage_max_V": float(np.max(V)) if has_ppf else nan,
        "max_tip_displacement_mm": mt.peak_abs(tip_mm),
        "tip_amplitude_at_10s_mm": mt.amplitude_at(t, tip_mm, 10.0, period),
        "tip_amplitude_at_15s_mm": mt.amplitude_at(t, tip_mm, 15.0, period),
        "attitude_reached_s": mt.reached_time(t, np.degrees(angle), np.degrees(target), reached_frac),
        "boundary_layer_entry_s": mt.boundary_layer_entry(t, s, phi) if s is not None else nan,
        "rate_jitter_after_dps": mt.rate_jitter(t, np.degrees(rate), after[0], after[1], trend_window),
        "final_attitude_deg": mt.final_value(t, np.degrees(angle)),
        "root_strain_amplitude_during_microstrain": mt.amplitude_in_window(t, ue, during[0], during[1]),
        "root_strain_amplitude_after_microstrain": mt.amplitude_in_window(t, ue, after[0], after[1]),
        "peak_wheel_torque_Nm": mt.peak_abs(torque),
        "tip_vibration_amplitude_mm": mt.vibration_amplitude(t, tip_mm, period),
        "tip_p2p_at_10s_mm": mt.peak_to_peak_in_window(t, tip_mm, 10.0 - 0.5 * period, 10.0 + 0.5 * period),
        "tip_p2p_at_15s_mm": mt.peak_to_peak_in_window(t, tip_mm, 15.0 - 0.5 * period, 15.0 + 0.5 * period),
        "root_strain_oscillation_during_microstrain": mt.oscillation_p2p_in_window(t, ue, during[0], during[1], period),
        "rate_jitter_p2p_after_dps": mt.rate_jitter_p2p(t, np.degrees(rate), after[0], after[1], trend_window),
        "root_strain_p2p_after_microstrain": mt.peak_to_peak_in_window(t, ue, after[0], after[1]),
        "torque_jitter_p2p_during_Nm": mt.oscillation_p2p_in_window(t, torque, during[0], during[1], period),
    }
    return {k: (v[k], METRICS[k]) for k in METRICS}


def case_metrics(cfg: dict, case: str, sim: dict, plant, book: dict) -> list[dict]:
    c = cfg["cases"][case]
    th0 = math.radians(c["theta0_deg"])
    s = None if needs_controller(c) else sim["s"]
    vals = slew_metrics(sim["t"], angle=th0 - sim["theta"], target=th0, s=s, phi=c.get("phi"), tip=sim["tip"],
                        V=sim["V"], strain=sim["root_strain"], rate=sim["omega"], torque=sim["tau"],
                        during=c["during"], after=c["after"], period=2 * math.pi / plant.omega[0],
                        trend_window=cfg["metrics"]["trend_window"], reached_frac=cfg["metrics"]["reached_frac"],
                        has_ppf=bool(c["ppf"]))
    return mt.metric_rows(case, vals, book.get(case, {}))
