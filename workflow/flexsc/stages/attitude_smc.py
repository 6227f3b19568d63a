"""Sliding-mode attitude stage (book 6.3): checks of the ``attitude_smc`` config section, the
two simulations (hub-plate single axis 6.3.2.1, spacecraft three axes 6.3.2.2) from their
config subtrees, their HDF5 datasets and per-case metrics."""
from __future__ import annotations

from typing import TYPE_CHECKING

import math

import numpy as np

from ..control import metrics as mt
from ..control.attitude_smc import SmcGains, simulate_hub_plate, simulate_spacecraft
from ..io.artefacts import Q
from ..io.config import ConfigError
from ..spacecraft import kinematics as kin

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["check_attitude_smc", "gains", "run_hub_plate", "run_spacecraft", "spacecraft_target",
           "hub_plate_h5", "spacecraft_h5", "hub_plate_metrics", "spacecraft_metrics", "table_6_2"]


def check_attitude_smc(cfg: dict) -> None:
    """Semantic checks (beyond the schema) of the ``attitude_smc`` section: gains, boundary
    layer and torque limits > 0, output step <= duration, the compiled hub-plate loop on DOP853
    only; ConfigError names the dotted key."""
    def fail(key, val, allowed):
        raise ConfigError(f"config key 'attitude_smc.{key}': value {val!r} not allowed; allowed: {allowed}")

    if "error" in cfg and cfg["error"] not in ("difference", "composition"):
        fail("error", cfg["error"], "one of ['difference', 'composition']")
    for case in ("hub_plate", "spacecraft"):
        c = cfg.get(case)
        if c is None:
            continue
        for key, what in (("lam", "> 0 (1/s)"), ("k", "> 0 (N m)"), ("phi", "> 0 (rad/s)")):
            if key in c and not (isinstance(c[key], (int, float)) and c[key] > 0):
                fail(f"{case}.{key}", c[key], what)
        if c.get("torque_limit") is not None and not c["torque_limit"] > 0:
            fail(f"{case}.torque_limit", c["torque_limit"], "> 0 (N m) or null")
        if c.get("J_nom") is not None and not c["J_nom"] > 0:
            fail(f"{case}.J_nom", c["J_nom"], "> 0 (kg m^2) or null")
        ad = c.get("adaptive", {})
        for key in ("gamma_k", "k_max"):
            if key in ad and not ad[key] > 0:
                fail(f"{case}.adaptive.{key}", ad[key], "> 0")
        if ad.get("enabled") and "k" in c and ad["k_max"] < c["k"]:
            fail(f"{case}.adaptive.k_max", ad["k_max"], f">= {case}.k = {c['k']}")
        if "solver" in c and "duration" in c and c["solver"]["output_step"] > c["duration"]:
            fail(f"{case}.solver.output_step", c["solver"]["output_step"], f"<= {case}.duration = {c['duration']}")
    if "hub_plate" in cfg and "n_modes" in cfg["hub_plate"] and cfg["hub_plate"]["n_modes"] < 0:
        fail("hub_plate.n_modes", cfg["hub_plate"]["n_modes"], ">= 0")
    for case in ("hub_plate", "spacecraft"):
        c = cfg.get(case, {})
        if c.get("backend") == "fast" and c.get("solver", {}).get("method", "DOP853") != "DOP853":
            fail(f"{case}.solver.method", c["solver"]["method"],
                 f"DOP853 with {case}.backend: fast (the compiled loop integrates with DOP853; "
                 "backend: reference runs the other solve_ivp methods)")
    if cfg.get("spacecraft", {}).get("backend") == "fast" and cfg.get("error", "difference") != "difference":
        fail("error", cfg["error"], "difference with spacecraft.backend: fast (the compiled three-axis law; "
             "attitude_smc.spacecraft.backend: reference runs the composition error)")


def gains(c: dict, error: str) -> SmcGains:
    ad = c["adaptive"]
    return SmcGains(lam=float(c["lam"]), k=float(c["k"]), phi=float(c["phi"]), adaptive=bool(ad["enabled"]),
                    gamma_k=float(ad["gamma_k"]), k_max=float(ad["k_max"]), error=error,
                    torque_limit=None if c["torque_limit"] is None else float(c["torque_limit"]))


def _solver(c):
    s = c["solver"]
    return dict(method=s["method"], rtol=float(s["rtol"]), atol=float(s["atol"]), max_step=float(s["max_step"]),
                output_step=float(s["output_step"]))


def run_hub_plate(hp, cfg: dict, disperse=None, theta0_offset: float = 0.0, rate0_offset: float = 0.0):
    """The 6.3.2.1 run on the hub-plate ``hp`` (HubPlate of results/system/hub_plate.h5, with the
    plate's modal damping ``hub_plate.damping_ratio``) for ``cfg`` = the attitude_smc section.
    A Monte Carlo sample: ``disperse(plant) -> plant`` gives the simulated plant (the law keeps
    the nominal J_nom) and the offsets (rad, rad/s) move the initial state.  Returns (the
    simulated plant, the run)."""
    c = cfg["hub_plate"]
    n = int(c["n_modes"])
    if n > hp.n:
        raise ConfigError(f"config key 'attitude_smc.hub_plate.n_modes': value {n} not allowed; allowed: "
                          f"0..{hp.n} (the modes of the hub-plate artefact)")
    plant = hp.truncated(n)
    J_nom = plant.J_total if c["J_nom"] is None else c["J_nom"]
    if disperse is not None:
        plant = disperse(plant)
    run = simulate_hub_plate(plant, gains(c, cfg["error"]), theta0=math.radians(c["theta0_deg"]) + theta0_offset,
                             theta_d=math.radians(c["theta_target_deg"]),
                             rate0=math.radians(c["rate0_dps"]) + rate0_offset,
                             J_nom=J_nom, duration=float(c["duration"]), backend=c["backend"], **_solver(c))
    return plant, run


def spacecraft_target(c: dict) -> np.ndarray:
    """Target quaternion (scalar first) of the spacecraft case."""
    if c.get("target_mrp") is not None:
        return kin.mrp_to_quat(np.asarray(c["target_mrp"], float))
    f = kin.euler321_to_quat if c["euler_convention"] == "321" else kin.euler123_to_quat
    return f(*np.radians(c["euler_target_deg"]))


def run_spacecraft(model, cfg: dict, sim_model=None, rate0_offset=(0.0, 0.0, 0.0), wing_rate_scale: float = 1.0):
    """The 6.3.2.2 run: J_nom = J(J_nom_gamma_deg) of the model (Eq 6.57), the model itself
    turning its wings (time-varying plant).  A Monte Carlo sample simulates ``sim_model`` (the
    law keeps the J_nom of ``model``), the initial rate plus ``rate0_offset`` (rad/s) and the
    wing rate times ``wing_rate_scale``."""
    c = cfg["spacecraft"]
    J_nom = model.coefficients(math.radians(c["J_nom_gamma_deg"]), derivatives=False)["J"]
    f = kin.euler321_to_quat if c["euler_convention"] == "321" else kin.euler123_to_quat
    q0 = f(*np.radians(c["euler0_deg"]))
    q_d = spacecraft_target(c)
    run = simulate_spacecraft(model if sim_model is None else sim_model, gains(c, cfg["error"]), J_nom=J_nom, q0=q0,
                              w0=np.radians(c["rate0_dps"]) + np.asarray(rate0_offset, float),
                              q_d=q_d, gamma0=math.radians(c["gamma0_deg"]),
                              wing_rate=math.radians(c["wing_rate_dps"]) * float(wing_rate_scale), order=int(c["order"]),
                              duration=float(c["duration"]), backend=c.get("backend", "reference"), **_solver(c))
    return J_nom, q0, q_d, run


# ------------------------------------------------------------------ artefacts
_HP_UNITS = {"theta": ("rad", "hub angle"), "rate": ("rad/s", "hub angular rate"),
             "sigma": ("1", "single-axis MRP tan(theta/4)"), "s": ("rad/s", "sliding variable"),
             "tau": ("N m", "control torque (Eq 6.53)"), "tau_bar": ("N m", "switching term -k sat(s/Phi)"),
             "tau_d": ("N m", "flexible disturbance J_nom theta'' - tau (= -D^T eta'')"),
             "delta": ("N m", "inertia-error term delta (Eq 6.55)"), "theta_ddot": ("rad/s^2", "hub acceleration"),
             "eta": ("kg^0.5 m", "modal coordinates"), "eta_dot": ("kg^0.5 m/s", "modal rates"),
             "tip": ("m", "plate-tip flexural displacement (tip row x eta)"),
             "root_strain": ("1", "root surface strain"), "k_hat": ("N m", "switching gain (adapted if adaptive)")}
_SC_UNITS = {"q": ("1", "attitude quaternion, scalar first, body -> inertial"),
             "sigma": ("1", "MRP (short set)"), "omega": ("rad/s", "body rate, body axes"),
             "euler": ("rad", "3-2-1 Euler angles (roll, pitch, yaw) of R = Rz Ry Rx"),
             "s": ("rad/s", "sliding vector"), "tau": ("N m", "control torque (Eq 6.53), body axes"),
             "tau_bar": ("N m", "switching term"), "tau_d": ("N m", "disturbance J(gamma) w' + w x J w - tau"),
             "delta": ("N m", "inertia-error term delta (Eq 6.55), dJ = J(gamma(t)) - J_nom"),
             "eta": ("kg^0.5 m", "modal coordinates"), "eta_dot": ("kg^0.5 m/s", "modal rates"),
             "tip": ("m", "wing-1 tip displacement, wing axes (x, y, z)"), "gamma": ("rad", "wing angle"),
             "k_hat": ("N m", "switching gains"), "principal_error": ("rad", "principal angle to the target")}


def _bound(run, phi, t_entry):
    """Eq 6.54/6.56 along the run: max |tau_d,i| and |delta_i| after the layer entry and the
    margin k_i - (tau_d_hat + delta_hat)."""
    t = run.t
    m = t >= (t_entry if np.isfinite(t_entry) else t[-1])
    td = np.abs(np.atleast_2d(run.data["tau_d"].T).T[m]).max(axis=0)
    dl = np.abs(np.atleast_2d(run.data["delta"].T).T[m]).max(axis=0)
    k = np.atleast_2d(run.data["k_hat"].T).T[m].min(axis=0)
    return td, dl, k - td - dl


def hub_plate_h5(plant, run, cfg: dict) -> dict:
    c = cfg["hub_plate"]
    d = {k: Q(v, *_HP_UNITS[k]) for k, v in run.data.items()}
    t_bl = mt.boundary_layer_entry(run.t, run.data["s"], c["phi"])
    td, dl, margin = _bound(run, c["phi"], t_bl)
    return {"t": Q(run.t, "s", "time"), "histories": d,
            "robustness": {"tau_d_hat": Q(td, "N m", "max |tau_d| after the layer entry (Eq 6.56)"),
                           "delta_hat": Q(dl, "N m", "max |delta| after the layer entry (Eq 6.56)"),
                           "margin": Q(margin, "N m", "k - tau_d_hat - delta_hat (>= 0: Eq 6.56 holds)")},
            "plant": {"J_total": Q(plant.J_total, "kg m^2", "total inertia"),
                      "omega": Q(plant.omega, "rad/s", "cantilever frequencies kept"),
                      "D": Q(plant.D, "kg^0.5 m", "coupling"), "zeta": Q(plant.zeta, "1", "modal damping")},
            "solver": {"nfev": Q(run.nfev, "1", "right-hand-side evaluations"),
                       "method": Q(run.method, "1", "solve_ivp method")}}


def spacecraft_h5(J_nom, q0, q_d, run, cfg: dict) -> dict:
    c = cfg["spacecraft"]
    d = {k: Q(v, *_SC_UNITS[k]) for k, v in run.data.items()}
    t_bl = mt.boundary_layer_entry(run.t, run.data["s"], c["phi"])
    td, dl, margin = _bound(run, c["phi"], t_bl)
    return {"t": Q(run.t, "s", "time"), "histories": d,
            "robustness": {"tau_d_hat": Q(td, "N m", "max |tau_d,i| after the layer entry (Eq 6.56)"),
                           "delta_hat": Q(dl, "N m", "max |delta_i| after the layer entry (Eq 6.56)"),
                           "margin": Q(margin, "N m", "k_i - tau_d_hat_i - delta_hat_i")},
            "J_nom": Q(J_nom, "kg m^2", "nominal inertia of the law, J(J_nom_gamma_deg) (Eq 6.57)"),
            "q0": Q(q0, "1", "initial quaternion, scalar first"),
            "q_target": Q(q_d, "1", "target quaternion, scalar first"),
            "sigma_target": Q(kin.quat_to_mrp(q_d), "1", "target MRP"),
            "solver": {"nfev": Q(run.nfev, "1", "right-hand-side evaluations"),
                       "method": Q(run.method, "1", "solve_ivp method")}}


# ------------------------------------------------------------------ metrics
#: the metrics of :func:`hub_plate_metrics` and :func:`spacecraft_metrics` (a Monte Carlo campaign's
#: requirements are checked against them at parse time)
HUB_PLATE_METRICS = ("boundary_layer_entry_s", "settling_time_s", "final_error_deg", "final_rate_dps", "min_rate_dps",
                     "peak_torque_Nm", "max_tip_displacement_mm", "initial_tip_amplitude_mm",
                     "tip_vibration_amplitude_mm", "tau_d_hat_Nm", "robustness_margin_Nm")
SPACECRAFT_METRICS = ("boundary_layer_entry_s", "settling_time_s", "final_error_deg", "slew_angle_deg",
                      "peak_torque_Nm", "max_tip_displacement_mm", "initial_tip_amplitude_mm", "tau_d_hat_Nm",
                      "delta_hat_Nm", "robustness_margin_Nm")


def hub_plate_metrics(run, cfg: dict, book: dict, period: float) -> pd.DataFrame:
    """The 6.3.2.1 metrics; ``period`` (s) the plate's first period, the window of the vibration
    amplitude reading shared with 6.4 and 7 (``tip_vibration_amplitude_mm``: the largest
    peak-to-peak of the tip minus its one-period moving average)."""
    import pandas as pd

    c = cfg["hub_plate"]
    t, d = run.t, run.data
    err = np.degrees(np.abs(d["theta"] - math.radians(c["theta_target_deg"])))
    slew = abs(c["theta0_deg"] - c["theta_target_deg"])
    td, dl, margin = _bound(run, c["phi"], mt.boundary_layer_entry(t, d["s"], c["phi"]))
    vals = {"boundary_layer_entry_s": (mt.boundary_layer_entry(t, d["s"], c["phi"]), "s"),
            "settling_time_s": (mt.settling_time(t, err, cfg["settle_fraction"] * slew), "s"),
            "final_error_deg": (mt.final_value(t, err), "deg"),
            "final_rate_dps": (mt.final_value(t, np.degrees(d["rate"])), "deg/s"),
            "min_rate_dps": (float(np.degrees(d["rate"]).min()), "deg/s"),
            "peak_torque_Nm": (mt.peak_abs(d["tau"]), "N m"),
            "max_tip_displacement_mm": (1e3 * mt.peak_abs(d["tip"]), "mm"),
            "initial_tip_amplitude_mm": (1e3 * mt.amplitude_in_window(t, d["tip"], 0.0, cfg["tip_window_s"]), "mm"),
            "tip_vibration_amplitude_mm": (mt.vibration_amplitude(t, 1e3 * np.asarray(d["tip"]), float(period)), "mm"),
            "tau_d_hat_Nm": (float(td.max()), "N m"),
            "robustness_margin_Nm": (float(margin.min()), "N m")}
    assert tuple(vals) == HUB_PLATE_METRICS
    return pd.DataFrame(mt.metric_rows("smc_hub_plate", vals, book.get("smc_hub_plate", {})))


def spacecraft_metrics(run, q0, q_d, cfg: dict, book: dict) -> pd.DataFrame:
    import pandas as pd

    c = cfg["spacecraft"]
    t, d = run.t, run.data
    err = np.degrees(d["principal_error"])
    slew = math.degrees(float(kin.principal_angle(q0, q_d)))
    td, dl, margin = _bound(run, c["phi"], mt.boundary_layer_entry(t, d["s"], c["phi"]))
    tip = d["tip"][:, 1:]
    vals = {"boundary_layer_entry_s": (mt.boundary_layer_entry(t, d["s"], c["phi"]), "s"),
            "settling_time_s": (mt.settling_time(t, err, cfg["settle_fraction"] * slew), "s"),
            "final_error_deg": (mt.final_value(t, err), "deg"),
            "slew_angle_deg": (slew, "deg"),
            "peak_torque_Nm": (mt.peak_abs(d["tau"]), "N m"),
            "max_tip_displacement_mm": (1e3 * mt.peak_abs(tip), "mm"),
            "initial_tip_amplitude_mm": (1e3 * max(mt.amplitude_in_window(t, tip[:, j], 0.0, cfg["tip_window_s"])
                                                   for j in range(2)), "mm"),
            "tau_d_hat_Nm": (float(td.max()), "N m"),
            "delta_hat_Nm": (float(dl.max()), "N m"),
            "robustness_margin_Nm": (float(margin.min()), "N m")}
    assert tuple(vals) == SPACECRAFT_METRICS
    return pd.DataFrame(mt.metric_rows("smc_spacecraft", vals, book.get("smc_spacecraft", {})))


def table_6_2(c: dict, book: dict) -> pd.DataFrame:
    """Table 6.2 recomputed in the configured Euler convention (used) and in the other one,
    beside the printed values (quaternion printed vector first, q4 scalar)."""
    import pandas as pd

    b = book["table_6_2"]
    rows = []
    names = {"321": "3-2-1: R = Rz(yaw) Ry(pitch) Rx(roll), body -> inertial",
             "123": "1-2-3: R = Rx(a1) Ry(a2) Rz(a3), body -> inertial"}
    used = c["euler_convention"]
    for conv in (used, "123" if used == "321" else "321"):
        f = kin.euler321_to_quat if conv == "321" else kin.euler123_to_quat
        label = names[conv] + ("" if conv == used else " (alternative, not simulated)")
        for when, eul, rate in (("initial", c["euler0_deg"], c["rate0_dps"]),
                                ("target", c["euler_target_deg"], [0.0, 0.0, 0.0])):
            q = f(*np.radians(eul))
            if q[0] < 0:
                q = -q
            qv_last = np.r_[q[1:], q[0]]
            s = kin.quat_to_mrp(q)
            for qty, vals, comps in ((f"{when}_euler_deg", eul, "xyz"),
                                     (f"{when}_quaternion", qv_last, ["q1", "q2", "q3", "q4"]),
                                     (f"{when}_mrp", s, "xyz"), (f"{when}_rate_dps", rate, "xyz")):
                for j, comp in enumerate(comps):
                    rows.append({"quantity": qty, "component": comp, "value": float(vals[j]),
                                 "book": float(b[qty][j]), "convention": label})
    return pd.DataFrame(rows)
