"""The smart-beam stage: config -> model artefact, controller artefacts, simulations, tables.

Thin scripts call these functions; each returns (datasets, attrs) for write_h5 or DataFrames.
"""
from __future__ import annotations

import numpy as np
from threadpoolctl import threadpool_limits

from ..io.artefacts import Q
from ..io.config import ConfigError
from ..fe.errors import controlled_by
from ..control.lqr import block_swap, complex_lqr, energy_weight
from ..control.ppf import optimise_ppf_gains, ppf_closed_loop, ppf_maps
from ..structures.smart_beam import (DAMPING_MODELS, build_smart_beam, complex_modal_damping, modal_damping,
                                      reduced_model, spinning_modal_damping)
from ..structures.spin_ramp import DampingSchedule, PPFSchedule, interp_rows  # noqa: F401  (interp_rows: re-export)
from ..control.lti_sim import envelope_reduction, impulse_load, random_load, simulate_lti
from ..modal.spin_sweep import critical_spin_speed

__all__ = ["model_cfg", "model_data", "ppf_speed", "lqr_data", "ppf_data", "ppf_simulations", "ppf_tables",
           "saturated_data", "saturated_simulations", "settling_time", "ppf_schedule_data", "ramp_simulations",
           "smc_data", "smc_simulations", "SAT_CASES", "check_smart_beam", "check_smart_beam_speeds"]

MODEL_KEYS = ("beam", "n_elements", "patch", "patches", "voltage_limit")


def model_cfg(cfg: dict) -> dict:
    return {k: cfg[k] for k in MODEL_KEYS}


def _model_block(rm) -> dict:
    return {"lam": Q(rm.lam, "1/s", "eigenvalues; columns n..2n-1 the exact conjugates"),
            "A": Q(rm.A, "1/s", "diag(lam, lam*), Eq 2.87"),
            "B": Q(rm.B, "1/(V s)", "Psi_c^T [0; chi_a^T] (modal units), Eq 2.87"),
            "C": Q(rm.C, "V", "gamma^-1 chi_s Phi_c, Eq 2.87"),
            "Bd": Q(rm.Bd, "1/(N s)", "tip force y, z and torque inputs"),
            "Ctip": Q(rm.Ctip, "m, m, rad", "tip v, w, theta_x"),
            "frequency_hz": Q(rm.frequency / (2 * np.pi), "Hz", "rotating-frame frequencies"),
            "biorth_error": Q(rm.biorth_error, "1", "max |Psi_c^T A Phi_c - I|")}


def model_data(cfg: dict, modal_cfg: dict):
    """Smart-beam FE matrices, coupling, critical speed and reduced models at modal_cfg['Omega'].
    The config is checked at parse time (:func:`check_smart_beam`, :func:`check_smart_beam_speeds`)."""
    sb = build_smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        Om_c, Om_bare = critical_spin_speed(sb.mats), critical_spin_speed(sb.bare)
    speeds = {}
    for k, Om in enumerate(modal_cfg["Omega"]):
        if Om >= Om_c:
            speeds[f"speed_{k}"] = {"Omega": Q(Om, "rad/s"), "divergent": Q(True, "1")}
            continue
        rm = reduced_model(sb, Om, modal_cfg["n_pairs"])
        speeds[f"speed_{k}"] = {"Omega": Q(Om, "rad/s"), "divergent": Q(False, "1"), **_model_block(rm)}
    m = sb.mats
    data = {
        "matrices": {"M": Q(m.M, "kg (per DOF type)"), "G1": Q(m.G1, "kg (per DOF type)"),
                     "K0": Q(m.K0, "N/m (per DOF type)"), "K_Omega": Q(m.K_Omega, "kg (per DOF type)"),
                     "chi": Q(sb.chi, "C/m (per DOF type)", "rows: patches, Eq 2.78"),
                     "gamma": Q(sb.gamma, "F", "patch capacitances, Eq 2.78")},
        "patches": {"name": Q([p.name for p in sb.patches], "1"), "role": Q([p.role for p in sb.patches], "1"),
                    "face": Q([p.face for p in sb.patches], "1"), "side": Q([p.side for p in sb.patches], "1"),
                    "x_start": Q([p.x_start for p in sb.patches], "m")},
        "critical": {"Omega_smart": Q(Om_c, "rad/s", "first critical spin speed with the patches"),
                     "Omega_bare": Q(Om_bare, "rad/s", "same beam without patches")},
        "spin": speeds,
    }
    attrs = {"critical_Omega_rad_s": Om_c, "critical_Omega_bare_rad_s": Om_bare, "n_free": sb.mesh.n_free}
    return data, attrs


def ppf_speed(cfg: dict, Om_c: float) -> tuple[float, bool]:
    """(spin speed of the 4.3.2 runs, True if the book's speed was replaced).  That the
    replacement lies below the critical speed is checked at parse time (:func:`check_smart_beam_speeds`)."""
    p = cfg["ppf"]
    if p["Omega_book"] < Om_c:
        return float(p["Omega_book"]), False
    return float(p["Omega_if_divergent"]), True


@controlled_by("smart_beam.lqr.q_energy", "smart_beam.lqr.r", "smart_beam.lqr.n_pairs", "smart_beam.lqr.Omega",
               "smart_beam.lqr.actuators")
def lqr_data(cfg: dict):
    """Complex-mode LQR of 4.2.1 at lqr.Omega: gains, P, closed-loop eigenvalues, residual."""
    c = cfg["lqr"]
    sb = build_smart_beam(cfg)
    rm = reduced_model(sb, c["Omega"], c["n_pairs"], actuators=c["actuators"])
    Qw = c["q_energy"] * energy_weight(rm, sb.mats)
    R = c["r"] * np.eye(len(c["actuators"]))
    K, P, eig, res = complex_lqr(rm.A, rm.B, Qw, R)
    n = c["n_pairs"]
    T = block_swap(n)
    data = {"K": Q(K, "V", "u = -K x, K = R^-1 B^H P"), "P": Q(P, "1", "Hermitian Riccati solution"),
            "Q": Q(Qw, "1"), "R": Q(R, "1/V^2"), "A": Q(rm.A, "1/s"), "B": Q(rm.B, "1/(V s)"),
            "closed_loop_eig": Q(eig, "1/s"), "open_loop_eig": Q(rm.lam, "1/s"),
            "riccati_residual": Q(res, "1", "relative Frobenius residual"),
            "structure_error": Q(float(np.abs(T @ P.conj() @ T - P).max() / np.abs(P).max()), "1",
                                 "|T P* T - P| / |P| (Eq 4.7)")}
    return data, {"Omega_rad_s": c["Omega"], "riccati_residual": res, "max_real_eig": float(eig.real.max())}


def _ppf_beam(cfg: dict):
    """(beam, its critical speed, the non-spinning modal damping D): what the PPF designs of one
    config share whatever ``ppf.damping_model`` (built once per job by the studies)."""
    sb = build_smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        Om_c = critical_spin_speed(sb.mats)
        D = modal_damping(sb.mats, cfg["ppf"]["zeta_structure"])
    return sb, Om_c, D


def _ppf_setup(cfg: dict, n_pairs=None, beam=None):
    """``beam``: :func:`_ppf_beam` of the same model config (and ppf.zeta_structure), if at hand."""
    p = cfg["ppf"]
    sb, Om_c, D = _ppf_beam(cfg) if beam is None else beam
    Om, replaced = ppf_speed(cfg, Om_c)
    nf = p["n_filters"]
    Ta, Ts, acts, sens = ppf_maps(sb, p["pairs"])   # len(pairs) == n_filters: checked at parse time
    rm = damped_model(sb, Om, n_pairs or p["n_pairs"], p, D, acts, sens)
    w = rm.frequency[:nf]
    return sb, rm, Om, Om_c, replaced, Ta, Ts, w ** 2, 2 * p["zeta_c"] * w, D, acts, sens


@controlled_by("smart_beam.ppf.log10_gain_bounds", "smart_beam.ppf.de.popsize", "smart_beam.ppf.de.maxiter",
               "smart_beam.ppf.de.tol", "smart_beam.ppf.de.seed", "smart_beam.ppf.q_energy", "smart_beam.ppf.r_rel")
def ppf_data(cfg: dict):
    """PPF compensator at the 4.3.2 speed and at Omega = 0, gains by differential evolution
    (``ppf.de.criterion``, default ``auto``: the DE evaluates the criterion on the balanced real
    form, control.ppf module docstring; ``complex``: on the complex closed loop, the former way)."""
    p = cfg["ppf"]
    out, attrs = {}, {}
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = _ppf_setup(cfg)
    r = p["r_rel"] / cfg["voltage_limit"] ** 2
    for label, Omega in (("design", Om), ("rest", 0.0)):
        m = rm if label == "design" else damped_model(sb, 0.0, p["n_pairs"], p, D, acts, sens)
        w = m.frequency[: p["n_filters"]]
        kc, cc = w ** 2, 2 * p["zeta_c"] * w
        Qw = p["q_energy"] * energy_weight(m, sb.mats)
        de = p["de"]
        with threadpool_limits(limits=1, user_api="blas"):
            res = optimise_ppf_gains(m, kc, cc, Ta, Ts, Qw, r, p["log10_gain_bounds"], seed=de["seed"],
                                     popsize=de["popsize"], maxiter=de["maxiter"], tol=de["tol"],
                                     criterion=de.get("criterion", "auto"))
        # spillover check: the same compensator on a model with more retained pairs
        big = damped_model(sb, Omega, p["spillover_pairs"], p, D, acts, sens)
        A_big, _, _ = ppf_closed_loop(big, kc, cc, res["G"], Ta, Ts)
        out[label] = {"Omega": Q(Omega, "rad/s"), "Kc": Q(kc, "1/s^2", "compensator stiffness diag"),
                      "Cc": Q(cc, "1/s", "compensator damping diag"), "G": Q(res["G"], "1/s^2", "PPF gains"),
                      "J": Q(res["J"], "1", "trace(P)/dim, Eq 4.60"), "P": Q(res["P"], "1"),
                      "closed_loop_eig": Q(res["eig"], "1/s"), "open_loop_eig": Q(m.lam, "1/s"),
                      "lyapunov_residual": Q(res["lyapunov_residual"], "1"),
                      "de_nit": Q(res["nit"], "1"), "de_nfev": Q(res["nfev"], "1"),
                      "gain_at_bound": Q(res["at_bound"], "1"),
                      "spillover_max_real_eig": Q(float(np.linalg.eigvals(A_big).real.max()), "1/s",
                                                  f"{p['spillover_pairs']} pairs retained")}
        attrs[f"{label}_max_real_eig"] = float(res["eig"].real.max())
    out["Ta"] = Q(Ta, "1", "filter j -> actuator j")
    out["Ts"] = Q(Ts, "1", "sensor j -> filter j, with the PPF polarity")
    out["pairs"] = Q([f"{a}:{s_}" for a, s_ in zip(acts, sens)], "1", "actuator:sensor of filter j")
    attrs.update(Omega_run_rad_s=Om, Omega_book_rad_s=p["Omega_book"], critical_Omega_rad_s=Om_c,
                 speed_replaced=replaced)
    return out, attrs


@controlled_by("smart_beam.sim.dt", "smart_beam.sim.t_end")
def ppf_simulations(cfg: dict, G: np.ndarray):
    """Impulse and random tip loads (z) at the 4.3.2 speed, open and closed loop."""
    s = cfg["sim"]
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = _ppf_setup(cfg)
    A, Bf, Cu = ppf_closed_loop(rm, Kc, Cc, G, Ta, Ts)
    dt = s["dt"]
    n = int(round(s["t_end"] / dt))
    t = np.arange(n + 1) * dt
    loads = {"impulse": impulse_load(n, dt, s["impulse"]["amplitude"], s["impulse"]["duration"], 1),
             "random": random_load(n, s["random"]["amplitude"], 1, s["random"]["seed"])}
    nz = A.shape[0] - rm.A.shape[0]
    Ct = np.hstack([rm.Ctip, np.zeros((3, nz))])
    out = {}
    with threadpool_limits(limits=1, user_api="blas"):
        for case, f in loads.items():
            Zo = simulate_lti(rm.A, rm.Bd, np.zeros(rm.A.shape[0], complex), f, dt)
            Zc = simulate_lti(A, Bf, np.zeros(A.shape[0], complex), f, dt)
            yo, yc, u = Zo @ rm.Ctip.T, Zc @ Ct.T, Zc @ Cu.T
            imag = max(np.abs(yo.imag).max(), np.abs(yc.imag).max(), np.abs(u.imag).max())
            out[case] = {"t": Q(t, "s"), "load_z": Q(np.append(f[:, 1], f[-1, 1]), "N"),
                         "open": Q(yo.real, "m, m, rad", "tip v, w, theta_x"),
                         "closed": Q(yc.real, "m, m, rad", "tip v, w, theta_x"),
                         "voltage": Q(u.real, "V", "actuator voltages (closed loop)"),
                         "max_imag": Q(float(imag), "1", "largest imaginary part of an output")}
    return out, {"Omega_run_rad_s": Om, "speed_replaced": replaced, "critical_Omega_rad_s": Om_c}


def ppf_tables(sims: dict, window: float, book: dict):
    """(ppf_impulse table, ppf_random table) from the simulation artefacts."""
    import pandas as pd

    imp = sims["impulse"]
    t = np.asarray(imp["t"])
    rows = []
    for loop in ("open", "closed"):
        y = np.asarray(imp[loop])
        for k, d in enumerate(("y", "z")):
            for qty, val in (("max_deflection_mm", 1e3 * np.abs(y[:, k]).max()),
                             ("reduction_50s_pct", 100 * envelope_reduction(t, y[:, k], window))):
                b = book.get(loop, {}).get(d, {}).get(qty)
                rows.append({"loop": loop, "direction": d, "quantity": qty, "value": val,
                             "book": np.nan if b is None else b,
                             "rel_error": np.nan if b is None else (val - b) / b})
    imp_df = pd.DataFrame(rows)
    wide = imp_df.pivot_table(index=["loop", "direction"], columns="quantity", values="value").reset_index()
    bk = imp_df.pivot_table(index=["loop", "direction"], columns="quantity", values="book", dropna=False).reset_index()
    wide = wide.merge(bk, on=["loop", "direction"], suffixes=("", "_book"))
    wide = wide.rename(columns={"max_deflection_mm_book": "book_max_deflection_mm",
                                "reduction_50s_pct_book": "book_reduction_50s_pct"})
    wide["book"] = [f"{a:g} mm" if np.isfinite(a) else (f"{b:g} %" if np.isfinite(b) else "")
                    for a, b in zip(wide["book_max_deflection_mm"], wide["book_reduction_50s_pct"])]
    wide = wide.sort_values(["loop", "direction"], key=lambda s: s.map({"open": 0, "closed": 1, "y": 0, "z": 1}))
    ran = sims["random"]
    scale = (1e3, 1e3, 180 / np.pi)
    rows = []
    for k, qname in enumerate(("y", "z", "torsion")):
        mo = scale[k] * np.abs(np.asarray(ran["open"])[:, k]).max()
        mc = scale[k] * np.abs(np.asarray(ran["closed"])[:, k]).max()
        rows.append({"quantity": qname, "units": "mm" if k < 2 else "deg", "max_open": mo, "max_closed": mc,
                     "reduction_pct": 100 * (1 - mc / mo), "book_reduction_pct": book.get("random_reduction_pct")})
    return wide[["loop", "direction", "max_deflection_mm", "reduction_50s_pct", "book",
                 "book_max_deflection_mm", "book_reduction_50s_pct"]], pd.DataFrame(rows)


# --- saturated state feedback (4.2.2-4.2.3) -------------------------------------------------
SAT_CASES = {"case_1": (0, False, "Case I: low gain"), "case_2": (None, False, "Case II: nested"),
             "case_3": (None, True, "Case III: nested + gain scheduling")}


@controlled_by("smart_beam.saturated.x0", "smart_beam.saturated.x0_scale", "smart_beam.voltage_limit",
               "smart_beam.saturated.N", "smart_beam.saturated.eps_ratio", "smart_beam.saturated.alpha_max")
def _sat_setup(cfg: dict):
    from ..control.saturated import nested_design

    c = cfg["saturated"]
    sb = build_smart_beam(cfg)
    rm = reduced_model(sb, c["Omega"], c["n_pairs"], actuators=c["actuators"])
    Q0 = energy_weight(rm, sb.mats)
    Q0 = Q0 / np.abs(Q0).max()
    z = c["x0_scale"] * np.array([complex(*v) for v in c["x0"]])   # n values: checked at parse time
    x0 = np.concatenate([z, z.conj()])
    levels = nested_design(rm.A, rm.B, Q0, cfg["voltage_limit"], x0, c["N"], c["eps_ratio"], c["alpha_max"])
    return rm, Q0, x0, levels


def saturated_data(cfg: dict):
    rm, Q0, x0, levels = _sat_setup(cfg)
    data = {"A": Q(rm.A, "1/s"), "B": Q(rm.B, "1/(V s)"), "Q0": Q(Q0, "1"), "x0": Q(x0, "1")}
    for i, L in enumerate(levels):
        data[f"level_{i}"] = {"eps": Q(L["eps"], "1"), "P": Q(L["P"], "1"), "K": Q(L["K"], "V"),
                              "c": Q(L["c"], "1", "ellipsoid level, Eq 4.29"),
                              "closed_loop_eig": Q(L["eig"], "1/s"), "riccati_residual": Q(L["residual"], "1"),
                              "alpha_cap": Q(L["alpha_cap"], "1")}
    nested = all(_ellipsoid_inside(levels[i + 1], levels[i]) for i in range(len(levels) - 1))
    attrs = {"max_real_eig": float(max(L["eig"].real.max() for L in levels)),
             "max_riccati_residual": float(max(L["residual"] for L in levels)), "ellipsoids_nested": bool(nested)}
    return data, attrs


def _ellipsoid_inside(inner, outer) -> bool:
    """E(P_in, c_in) within E(P_out, c_out) <=> lambda_max(P_out / c_out, P_in / c_in) <= 1."""
    import scipy.linalg as sla
    w = sla.eigh(outer["P"] / outer["c"], inner["P"] / inner["c"], eigvals_only=True)
    return bool(w.max() <= 1 + 1e-9)


def settling_time(t, y, fraction):
    """Last time |y| (max over columns) exceeds fraction * its peak.

    NaN (a metric that does not exist, never a substitute number) if the response never settles
    (still outside the band at the last sample: the end time is no settling time), is identically
    zero (no peak to settle from) or is not finite; ``np.isfinite`` of the result is the
    ``settled`` flag stored beside it."""
    a = np.abs(np.atleast_2d(np.asarray(y).T).T).max(axis=1)
    if a.size == 0 or not np.all(np.isfinite(a)) or not a.max() > 0:
        return float("nan")
    idx = np.where(a > fraction * a.max())[0]
    if idx[-1] == a.size - 1:
        return float("nan")
    return float(t[idx[-1]])


@controlled_by("smart_beam.saturated.rtol", "smart_beam.saturated.atol", "smart_beam.saturated.dt")
def saturated_simulations(cfg: dict):
    from ..control.saturated import simulate_saturated

    c = cfg["saturated"]
    rm, Q0, x0, levels = _sat_setup(cfg)
    out = {}
    for case, (N, sched, title) in SAT_CASES.items():
        lv = levels[: (c["N"] if N is None else N) + 1]
        r = simulate_saturated(rm.A, rm.B, rm.Ctip, lv, x0, cfg["voltage_limit"], c["t_end"], c["dt"],
                               schedule=sched, rtol=c["rtol"], atol=c["atol"] * c["x0_scale"])
        out[case] = {"t": Q(r["t"], "s"), "x": Q(r["x"], "1", "modal state"), "level": Q(r["level"], "1"),
                     "alpha": Q(r["alpha"], "1", "scheduled coefficient, Eq 4.36"),
                     "u": Q(r["u"], "V", "actuator voltages (after saturation)"),
                     "u_unsat": Q(r["u_unsat"], "V", "commanded voltages before saturation"),
                     "tip": Q(r["tip"], "m, m, rad", "tip v, w, theta_x"),
                     "settling_time": Q(settling_time(r["t"], r["tip"][:, :2], c["settle_fraction"]), "s",
                                        "NaN if it never settles")}
        out[case]["settled"] = Q(bool(np.isfinite(out[case]["settling_time"].value)), "1")
    return out


# --- spin ramp with invariable and gain-scheduled PPF (4.3.2.3) --------------------------------
@controlled_by("smart_beam.ramp.schedule_Omega", "smart_beam.ppf.log10_gain_bounds", "smart_beam.ppf.de.popsize",
               "smart_beam.ppf.de.maxiter", "smart_beam.ppf.de.tol", "smart_beam.ppf.de.seed")
def ppf_schedule_data(cfg: dict):
    """PPF designs (K_c, C_c and DE-optimised G) on the grid ramp.schedule_Omega."""
    p = cfg["ppf"]
    sb = build_smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        D = modal_damping(sb.mats, p["zeta_structure"])
        Om_c = critical_spin_speed(sb.mats)
    data, _ = _schedule_designs(cfg, sb, D)
    return data, {"critical_Omega_rad_s": Om_c, "max_real_eig": float(max(data["max_real_eig"].value))}


@controlled_by("smart_beam.ramp.schedule_Omega", "smart_beam.ppf.log10_gain_bounds", "smart_beam.ppf.de.popsize",
               "smart_beam.ppf.de.maxiter", "smart_beam.ppf.de.tol", "smart_beam.ppf.de.seed")
def _schedule_designs(cfg: dict, sb, D, models=None):
    """(datasets of :func:`ppf_schedule_data`, the damped models on the grid) for the beam ``sb``
    with non-spinning damping D; ``models``: those grid models if at hand (they depend on
    ppf.damping_model, not on ppf.zeta_c)."""
    p, rp = cfg["ppf"], cfg["ramp"]
    Ta, Ts, acts, sens = ppf_maps(sb, p["pairs"])
    r = p["r_rel"] / cfg["voltage_limit"] ** 2
    grid = np.asarray(rp["schedule_Omega"], dtype=float)   # below the critical speed: checked at parse time
    if models is None:
        models = [damped_model(sb, Om, p["n_pairs"], p, D, acts, sens) for Om in grid]
    W, G, eig_max, at_bound = [], [], [], []
    for m in models:
        w = m.frequency[: p["n_filters"]]
        de = p["de"]
        with threadpool_limits(limits=1, user_api="blas"):
            res = optimise_ppf_gains(m, w**2, 2 * p["zeta_c"] * w, Ta, Ts, p["q_energy"] * energy_weight(m, sb.mats),
                                     r, p["log10_gain_bounds"], seed=de["seed"], popsize=de["popsize"],
                                     maxiter=de["maxiter"], tol=de["tol"], criterion=de.get("criterion", "auto"))
        W.append(w)
        G.append(res["G"])
        eig_max.append(res["max_real"])
        at_bound.append(res["at_bound"])
    data = {"Omega": Q(grid, "rad/s"), "frequency": Q(np.array(W), "rad/s", "filter tuning omega_i(Omega)"),
            "G": Q(np.array(G), "1", "optimised PPF gains"), "max_real_eig": Q(np.array(eig_max), "1/s"),
            "gain_at_bound": Q(np.array(at_bound), "1", "gain at its search bound (ppf.log10_gain_bounds)")}
    return data, models


def _ramp_setup(cfg: dict):
    """What both spin-ramp runs share (the book's case and the issue-12 study): the smart beam, its
    non-spinning modal damping D, the real reduced basis (structures.spin_ramp.project), the PPF
    pairs' actuator/sensor names, their modal influence Ba / Cs, the output times, the initial static
    tip shape and the tip DOFs."""
    from ..structures.spin_ramp import project, static_tip_shape

    p, rp = cfg["ppf"], cfg["ramp"]
    sb = build_smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        D = modal_damping(sb.mats, p["zeta_structure"])
        rr = project(sb.mats, rp["n_basis"], D)
    Ta, Ts, acts, sens = ppf_maps(sb, p["pairs"])
    ia, isn = sb.rows("actuator", acts), sb.rows("sensor", sens)
    Ba = rr.Phi0.T @ sb.chi[ia].T @ Ta
    Cs = Ts @ (sb.chi[isn] / sb.gamma[isn, None]) @ rr.Phi0
    t = np.arange(int(round(rp["t_end"] / rp["dt_out"])) + 1) * rp["dt_out"]
    q0 = static_tip_shape(sb.mats, sb.tip["w"], rp["tip_w0"])
    tip = [sb.tip[k] for k in ("v", "w", "theta_x")]
    return sb, D, rr, acts, sens, Ba, Cs, t, q0, tip


def ramp_simulations(cfg: dict, schedule: dict):
    """Open loop, invariable PPF (designed at Omega = 0) and scheduled PPF along the ramp (RK45 at
    ramp.rtol / ramp.atol; ``ramp.backend``, default ``fast``: the compiled right-hand side and
    integrator of structures.spin_ramp_fast, ``reference``: solve_ivp on the Python one)."""
    from ..structures.spin_ramp import ramp, simulate_ramp

    p, rp = cfg["ppf"], cfg["ramp"]
    sb, D, rr, acts, sens, Ba, Cs, t, q0, tip = _ramp_setup(cfg)
    grid, W, G = (np.asarray(schedule[k]) for k in ("Omega", "frequency", "G"))
    zc = p["zeta_c"]
    fixed = PPFSchedule.invariable(W, G, zc)             # the Omega = 0 design all along the ramp
    scheduled = PPFSchedule(grid, W, G, zc)              # interpolated in Omega on the design grid
    backend = rp.get("backend", "fast")

    Om, dOm = ramp(rp["Omega_end"], rp["t_ramp"])
    out = {"t": Q(t, "s"), "Omega": Q(np.array([Om(x) for x in t]), "rad/s")}
    with threadpool_limits(limits=1, user_api="blas"):
        damping = _ramp_damping(sb, rr, p, grid)   # None (rr.D) for the nonspinning damping model
        for name, law in (("open", None), ("invariable", fixed), ("variable", scheduled)):
            q, u = simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, ppf=law, rtol=rp["rtol"],
                                 atol=rp["atol"] * rp["tip_w0"], damping=damping, backend=backend)
            y = q[:, tip]
            out[name] = {"tip": Q(y, "m, m, rad", "tip v, w, theta_x"),
                         "settling_time": Q(np.array([settling_time(t, y[:, k], rp["settle_fraction"])
                                                      for k in range(3)]), "s", "y, z, torsion; NaN: never settles")}
            out[name]["settled"] = Q(np.isfinite(out[name]["settling_time"].value), "1", "y, z, torsion")
            if u is not None:
                out[name]["voltage"] = Q(u, "V")
    return out


def ramp_backend_check(cfg: dict, schedule: dict, t_check: float = 1.0, tol: float = 1e-6) -> dict:
    """The compiled spin-ramp backend (structures.spin_ramp_fast) against the reference
    (solve_ivp RK45 on the Python right-hand side; scipy's expm for the exponential midpoint
    rule) on the first ``t_check`` s of the book's ramp with the scheduled PPF law of
    ``schedule`` and the configured damping model: the largest tip difference relative to its
    peak, per integrator.  Run by rule control_ppf_schedule, upstream of the three ramp jobs,
    which thus find both kernels compiled (numba's disk cache) instead of compiling them at the
    same time.  Raises :class:`NumericalFailure` above ``tol``."""
    from ..fe.errors import NumericalFailure
    from ..structures.spin_ramp import ramp, simulate_ramp

    p, rp = cfg["ppf"], cfg["ramp"]
    sb, D, rr, acts, sens, Ba, Cs, t, q0, tip = _ramp_setup(cfg)
    # the datasets of ppf_schedule_data (Q) or of its loaded artefact (arrays)
    grid, W, G = (np.asarray(getattr(schedule[k], "value", schedule[k])) for k in ("Omega", "frequency", "G"))
    law = PPFSchedule(grid, W, G, p["zeta_c"])
    t = t[t <= t_check]
    Om, dOm = ramp(rp["Omega_end"], rp["t_ramp"])
    out = {}
    with threadpool_limits(limits=1, user_api="blas"):
        damping = _ramp_damping(sb, rr, p, grid)
        for method in ("RK45", "magnus"):
            tips = {}
            for backend in ("reference", "fast"):
                q, _ = simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, ppf=law, rtol=rp["rtol"],
                                     atol=rp["atol"] * rp["tip_w0"], damping=damping, method=method,
                                     substeps=2, backend=backend)
                tips[backend] = q[:, tip]
            peak = np.abs(tips["reference"]).max(axis=0)
            out[method] = float((np.abs(tips["fast"] - tips["reference"]) / peak).max())
    worst = max(out, key=out.get)
    if not out[worst] <= tol:
        raise NumericalFailure(f"compiled spin-ramp backend differs from the reference ({worst}) by "
                               f"{out[worst]:.3g} of the peak tip motion (allowed {tol:g})", {"t_check": t_check},
                               keys=("smart_beam.ramp.backend",))
    return out


# --- sliding-mode control against LQR under saturation (4.4) ---------------------------------
def _smc_setup(cfg: dict):
    from ..control.smc import smc_design

    rm, Q0, x0, levels = _sat_setup(cfg)
    s = cfg["smc"]
    d = smc_design(rm.A, rm.B, s["sliding_poles"])
    return rm, Q0, x0, d


@controlled_by("smart_beam.smc.sliding_poles", "smart_beam.smc.lqr_q_energy", "smart_beam.smc.lqr_r")
def smc_data(cfg: dict):
    """SMC design (regular form, sliding surface) and the linear closed loop inside the
    boundary layer; the LQR it is compared with (same model, energy weight)."""
    s = cfg["smc"]
    rm, Q0, x0, d = _smc_setup(cfg)
    k1 = d["k1"]
    g = s["k"] / s["Phi"] + s["lam"]
    # inside the boundary layer: u = -B2^-1 [(A21 + F A11 + g F) z1 + (A22 + F A12 + g I) z2]
    Kz = np.linalg.solve(d["B2"], np.hstack([d["A21"] + d["F"] @ d["A11"] + g * d["F"],
                                             d["A22"] + d["F"] @ d["A12"] + g * np.eye(d["B2"].shape[0])]))
    At = np.block([[d["A11"], d["A12"]], [d["A21"], d["A22"]]])
    Bt = np.vstack([np.zeros((k1, d["B2"].shape[1])), d["B2"]])
    eig = np.linalg.eigvals(At - Bt @ Kz)
    K, P, eig_lqr, res = complex_lqr(rm.A, rm.B, s["lqr_q_energy"] * Q0, s["lqr_r"] * np.eye(rm.B.shape[1]))
    data = {"T": Q(d["T"], "1", "regular-form transformation of the real coordinates"),
            "F": Q(d["F"], "1", "sliding surface sigma = z2 + F z1"),
            "sliding_eig": Q(d["sliding_eig"], "1/s"), "closed_loop_eig": Q(eig, "1/s", "inside the boundary layer"),
            "lqr": {"K": Q(K, "V"), "P": Q(P, "1"), "closed_loop_eig": Q(eig_lqr, "1/s"),
                    "riccati_residual": Q(res, "1")}}
    attrs = {"max_real_eig": float(max(eig.real.max(), eig_lqr.real.max())), "lqr_riccati_residual": res}
    return data, attrs


@controlled_by("smart_beam.saturated.rtol", "smart_beam.saturated.atol", "smart_beam.saturated.dt",
               "smart_beam.smc.t_end")
def smc_simulations(cfg: dict, K_lqr):
    from ..control.smc import simulate_feedback, smc_control

    s, c = cfg["smc"], cfg["saturated"]
    rm, Q0, x0, d = _smc_setup(cfg)
    umax = cfg["voltage_limit"]
    t = np.arange(int(round(s["t_end"] / c["dt"])) + 1) * c["dt"]
    laws = {"smc": lambda x: smc_control(d, x, s["k"], s["Phi"], s["lam"], umax)[0],
            "lqr": lambda x: np.clip((-(K_lqr @ x)).real, -umax, umax)}
    out = {"t": Q(t, "s")}
    for name, law in laws.items():
        X, U, tip = simulate_feedback(rm.A, rm.B, rm.Ctip, law, x0, t, rtol=c["rtol"], atol=c["atol"] * c["x0_scale"])
        out[name] = {"u": Q(U, "V"), "tip": Q(tip, "m, m, rad"),
                     "settling_time": Q(settling_time(t, tip[:, :2], c["settle_fraction"]), "s",
                                        "NaN if it never settles"),
                     "control_energy": Q(float(np.sum(U**2) * c["dt"]), "V^2 s")}
        out[name]["settled"] = Q(bool(np.isfinite(out[name]["settling_time"].value)), "1")
    return out


def check_smart_beam(cfg: dict) -> None:
    """Semantic checks of the ``smart_beam`` config section (raise ConfigError naming the key)."""
    L = cfg["beam"]["L"]
    lp = cfg["patch"]["length"]
    if cfg["voltage_limit"] <= 0:
        raise ConfigError(f"config key 'smart_beam.voltage_limit': {cfg['voltage_limit']} not allowed; allowed: > 0 V")
    names = set()
    spans = {}
    for i, p in enumerate(cfg["patches"]):
        key = f"smart_beam.patches[{i}]"
        if p["name"] in names:
            raise ConfigError(f"config key '{key}.name': duplicate patch name {p['name']!r}")
        names.add(p["name"])
        if p["x_start"] < 0 or p["x_start"] + lp > L * (1 + 1e-12):
            raise ConfigError(f"config key '{key}.x_start': patch [{p['x_start']}, {p['x_start'] + lp}] m lies "
                              f"off the beam; allowed: 0 <= x_start <= L - length = {L - lp:.6g} m")
        k = (p["face"], p.get("side", 1))
        for j, (a, b) in spans.get(k, []):
            if p["x_start"] < b - 1e-12 and a < p["x_start"] + lp - 1e-12:
                raise ConfigError(f"config key '{key}.x_start': patch {p['name']!r} overlaps patch "
                                  f"smart_beam.patches[{j}] on face {p['face']}{'+' if k[1] > 0 else '-'}")
        spans.setdefault(k, []).append((i, (p["x_start"], p["x_start"] + lp)))
    for role in ("actuator", "sensor"):
        if not any(p["role"] == role for p in cfg["patches"]):
            raise ConfigError(f"config key 'smart_beam.patches': at least one {role} patch is needed")
    roles = {p["name"]: p["role"] for p in cfg["patches"]}

    def named(key, name, role):
        if roles.get(name) != role:
            allowed = sorted(n for n, r in roles.items() if r == role)
            raise ConfigError(f"config key '{key}': {name!r} is not {'an' if role == 'actuator' else 'a'} {role} "
                              f"patch; allowed: one of {allowed}")

    for sec in ("lqr", "saturated"):
        acts = cfg[sec]["actuators"]
        for j, a in enumerate(acts):
            named(f"smart_beam.{sec}.actuators[{j}]", a, "actuator")
        if len(set(acts)) != len(acts):
            raise ConfigError(f"config key 'smart_beam.{sec}.actuators': {acts} names a patch twice")
    p = cfg["ppf"]
    if len(p["pairs"]) != p["n_filters"]:
        raise ConfigError(f"config key 'smart_beam.ppf.pairs': {len(p['pairs'])} pairs not allowed; allowed: "
                          f"n_filters = {p['n_filters']} pairs (one [actuator, sensor] per filter)")
    for k, (a, s_) in enumerate(p["pairs"]):      # control.ppf.ppf_maps relies on this
        named(f"smart_beam.ppf.pairs[{k}][0]", a, "actuator")
        named(f"smart_beam.ppf.pairs[{k}][1]", s_, "sensor")
    if p["n_pairs"] < p["n_filters"]:
        raise ConfigError(f"config key 'smart_beam.ppf.n_pairs': {p['n_pairs']} not allowed; allowed: >= "
                          f"n_filters = {p['n_filters']} (one retained mode per filter)")
    sat = cfg["saturated"]
    if len(sat["x0"]) != sat["n_pairs"]:
        raise ConfigError(f"config key 'smart_beam.saturated.x0': {len(sat['x0'])} values not allowed; allowed: "
                          f"n_pairs = {sat['n_pairs']} values [re, im]")
    k1 = 2 * sat["n_pairs"] - len(sat["actuators"])     # sliding dynamics of the regular form (4.4)
    poles = cfg["smc"]["sliding_poles"]
    if len(poles) != k1:
        raise ConfigError(f"config key 'smart_beam.smc.sliding_poles': {len(poles)} poles not allowed; allowed: "
                          f"2 saturated.n_pairs - len(saturated.actuators) = {k1} poles")
    grid = cfg["ramp"]["schedule_Omega"]
    if any(b <= a for a, b in zip(grid, grid[1:])):
        raise ConfigError(f"config key 'smart_beam.ramp.schedule_Omega': {grid} not allowed; allowed: strictly "
                          "increasing (the scheduled gains are interpolated on it)")


def check_smart_beam_speeds(cfg: dict) -> float:
    """Parse-time checks of the ``smart_beam`` section against the first critical spin speed of
    its FE model (built here: ~0.2 s on 50 elements; the same code and BLAS threads as the
    jobs).  Run after :func:`check_smart_beam`.  Returns the critical speed (rad/s)."""
    sb = build_smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        Om_c = critical_spin_speed(sb.mats)
    p = cfg["ppf"]
    if p["Omega_book"] >= Om_c and p["Omega_if_divergent"] >= Om_c:
        raise ConfigError(f"config key 'smart_beam.ppf.Omega_if_divergent': {p['Omega_if_divergent']} rad/s not "
                          f"allowed (ppf.Omega_book {p['Omega_book']} is past the critical speed); allowed: < the "
                          f"smart beam's critical speed {Om_c:.6g} rad/s")
    top = max(cfg["ramp"]["schedule_Omega"])
    if top >= Om_c:
        raise ConfigError(f"config key 'smart_beam.ramp.schedule_Omega': {top} rad/s not allowed; allowed: all < "
                          f"the smart beam's critical speed {Om_c:.6g} rad/s")
    return Om_c


# --- issue 12: damping model of the PPF cases (4.3.2) ------------------------------------------
def damped_model(sb, Omega: float, n_pairs: int, p: dict, D_nonspinning, acts, sens):
    """Reduced complex-mode model at Omega with the structural damping ``p['zeta_structure']``
    entering as ``p['damping_model']`` (see structures.smart_beam.DAMPING_MODELS; default
    ``nonspinning``, the matrix ``D_nonspinning`` = modal_damping(M, K0, zeta))."""
    model = p.get("damping_model", "nonspinning")
    if model == "nonspinning":
        return reduced_model(sb, Omega, n_pairs, D=D_nonspinning, actuators=acts, sensors=sens)
    if model in ("complex_reduced", "complex_rate"):
        return complex_modal_damping(reduced_model(sb, Omega, n_pairs, actuators=acts, sensors=sens),
                                     p["zeta_structure"], "ratio" if model == "complex_reduced" else "rate")
    if model not in ("complex_full", "complex_rate_full"):
        raise ValueError(f"damping model {model!r}: allowed {DAMPING_MODELS}")
    D, _, _ = spinning_modal_damping(sb.mats, Omega, p["zeta_structure"], max(n_pairs, p["spillover_pairs"]),
                                     rate=model == "complex_rate_full")
    return reduced_model(sb, Omega, n_pairs, D=D, actuators=acts, sensors=sens)


def _with_damping(cfg: dict, model: str, **ppf_over) -> dict:
    return {**cfg, "ppf": {**cfg["ppf"], "damping_model": model, **ppf_over}}


def _design_and_loop(cfg: dict, beam=None):
    """Design-speed PPF (same DE criterion as :func:`ppf_data`) and its closed loop."""
    p = cfg["ppf"]
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = _ppf_setup(cfg, beam=beam)
    r = p["r_rel"] / cfg["voltage_limit"] ** 2
    de = p["de"]
    with threadpool_limits(limits=1, user_api="blas"):
        res = optimise_ppf_gains(rm, Kc, Cc, Ta, Ts, p["q_energy"] * energy_weight(rm, sb.mats), r,
                                 p["log10_gain_bounds"], seed=de["seed"], popsize=de["popsize"],
                                 maxiter=de["maxiter"], tol=de["tol"], criterion=de.get("criterion", "auto"))
    A, Bf, Cu = ppf_closed_loop(rm, Kc, Cc, res["G"], Ta, Ts)
    return rm, Om, res, A, Bf, Cu


def _sim_pair(rm, A, Bf, Cu, f, dt):
    nz = A.shape[0] - rm.A.shape[0]
    Ct = np.hstack([rm.Ctip, np.zeros((3, nz))])
    with threadpool_limits(limits=1, user_api="blas"):
        Zo = simulate_lti(rm.A, rm.Bd, np.zeros(rm.A.shape[0], complex), f, dt)
        Zc = simulate_lti(A, Bf, np.zeros(A.shape[0], complex), f, dt)
    return (Zo @ rm.Ctip.T).real, (Zc @ Ct.T).real, (Zc @ Cu.T).real


def _random_force(n, dt, amplitude, direction, seed, band_hz=None):
    """Tip load history (n, 3): Gaussian, std ``amplitude`` held over dt, in y, z or both
    (independent streams); band-limited by a 4th-order Butterworth low-pass at band_hz and
    rescaled to the same standard deviation."""
    from scipy.signal import butter, sosfilt

    cols = {"y": [0], "z": [1], "yz": [0, 1]}[direction]
    f = np.zeros((n, 3))
    for j, c in enumerate(cols):
        x = np.random.default_rng(seed + 1000 * j).standard_normal(n)
        if band_hz is not None:
            x = sosfilt(butter(4, band_hz, fs=1.0 / dt, output="sos"), x)
            x = x / x.std()
        f[:, c] = amplitude * x
    return f


def ppf_gap_studies(cfg: dict, book: dict):
    """Issue 12, items 1-2 (4.3.2.1-4.3.2.2): the PPF impulse case under each damping model
    (open and closed loop, gains re-optimised by the same criterion), and the random-load
    reductions for each reading of the load (bandwidth, direction) and of the measure.

    Returns (damping table, random table), long form with ``book`` and ``rel_error``."""
    import pandas as pd

    st, s = cfg["studies"], cfg["sim"]
    dt = s["dt"]
    n = int(round(s["t_end"] / dt))
    t = np.arange(n + 1) * dt
    f_imp = impulse_load(n, dt, s["impulse"]["amplitude"], s["impulse"]["duration"], 1)
    bi = book["impulse"]
    rows, designs = [], {}
    models = list(dict.fromkeys(st["damping_models"] + st["random"]["damping_models"]))
    beam = _ppf_beam(cfg)                # the same beam, critical speed and D for every damping model
    for model in models:
        rm, Om, res, A, Bf, Cu = _design_and_loop(_with_damping(cfg, model), beam)
        designs[model] = (rm, A, Bf, Cu, res)
        if model not in st["damping_models"]:
            continue

        def add(quantity, value, loop="", direction="", bk=None, units=""):
            rows.append({"damping_model": model, "loop": loop, "direction": direction, "quantity": quantity,
                         "units": units, "value": float(value), "book": np.nan if bk is None else bk,
                         "rel_error": np.nan if bk is None else (float(value) - bk) / bk})

        zeta = -rm.lam[: rm.n].real / np.abs(rm.lam[: rm.n])
        for k in range(rm.n):
            add(f"zeta_mode_{k + 1}", zeta[k], "open", units="1")
            add(f"decay_rate_mode_{k + 1}", -rm.lam[k].real, "open", units="1/s")
        for k, g in enumerate(res["G"]):
            add(f"G_{k + 1}", g, "closed", units="V/V")
        add("max_real_eig", float(res["eig"].real.max()), "closed", units="1/s")
        yo, yc, u = _sim_pair(rm, A, Bf, Cu, f_imp, dt)
        for loop, y in (("open", yo), ("closed", yc)):
            for k, d in enumerate(("y", "z")):
                b = bi.get(loop, {}).get(d, {})
                add("max_deflection_mm", 1e3 * np.abs(y[:, k]).max(), loop, d, b.get("max_deflection_mm"), "mm")
                add("reduction_50s_pct", 100 * envelope_reduction(t, y[:, k], s["envelope_window"]), loop, d,
                    b.get("reduction_50s_pct"), "%")
        add("peak_voltage", np.abs(u).max(), "closed", units="V")
    damping_df = pd.DataFrame(rows)

    rs = st["random"]
    bk = book.get("random_reduction_pct")
    late = t >= rs["transient"]
    scale = (1e3, 1e3, 180 / np.pi)
    rows = []
    for model in rs["damping_models"]:
        rm, A, Bf, Cu, res = designs[model]
        band = rs["band_limit_factor"] * rm.frequency[: cfg["ppf"]["n_filters"]].max() / (2 * np.pi)
        for bw, fc in (("white", None), ("band_limited", band)):
            for direction in rs["directions"]:
                acc = {}
                for seed in rs["seeds"]:
                    f = _random_force(n, dt, s["random"]["amplitude"], direction, seed, fc)
                    yo, yc, _ = _sim_pair(rm, A, Bf, Cu, f, dt)
                    for k, qn in enumerate(("y", "z", "torsion")):
                        for meas, fn in (("peak", lambda y: np.abs(y).max()),
                                         ("rms", lambda y: np.sqrt(np.mean(y**2))),
                                         ("peak_after_transient", lambda y: np.abs(y[late]).max()),
                                         ("rms_after_transient", lambda y: np.sqrt(np.mean(y[late] ** 2)))):
                            o, c = scale[k] * fn(yo[:, k]), scale[k] * fn(yc[:, k])
                            acc.setdefault((meas, qn), []).append((o, c, 100 * (1 - c / o)))
                for (meas, qn), v in acc.items():
                    v = np.array(v)
                    red = v[:, 2].mean()
                    rows.append({"damping_model": model, "bandwidth": bw, "band_hz": np.nan if fc is None else fc,
                                 "direction": direction, "measure": meas, "quantity": qn,
                                 "units": "deg" if qn == "torsion" else "mm", "open": v[:, 0].mean(),
                                 "closed": v[:, 1].mean(), "reduction_pct": red, "reduction_min_pct": v[:, 2].min(),
                                 "reduction_max_pct": v[:, 2].max(), "n_seeds": len(v),
                                 "book": np.nan if bk is None else bk,
                                 "rel_error": np.nan if bk is None else (red - bk) / bk})
    return damping_df, pd.DataFrame(rows)


_FULL_EQUIVALENT = {"complex_reduced": "complex_full", "complex_rate": "complex_rate_full"}


def _ramp_damping(sb, rr, p: dict, grid):
    """damping(Omega) for the spin ramp in the real basis: None for ``nonspinning`` (the fixed
    rr.D); otherwise the full-model equivalent D(Omega) of the complex-mode damping on the
    schedule grid, projected (Phi0^T D Phi0) and interpolated linearly in Omega (a
    structures.spin_ramp.DampingSchedule)."""
    model = _FULL_EQUIVALENT.get(p.get("damping_model", "nonspinning"), p.get("damping_model", "nonspinning"))
    if model == "nonspinning":
        return None
    Ds = np.array([rr.Phi0.T @ spinning_modal_damping(sb.mats, Om, p["zeta_structure"], p["spillover_pairs"],
                                                      rate=model == "complex_rate_full")[0] @ rr.Phi0
                   for Om in grid])
    return DampingSchedule(grid, Ds)


def ramp_gap_study(cfg: dict, schedule: dict):
    """Issue 12, item 3 (4.3.2.3, Fig 4.7): invariable vs scheduled PPF on spin ramps 0 -> Omega_end
    for several ramp durations, compensator damping ratios and damping models; settling times
    (``ramp.settle_fraction`` of the peak) of y, z and torsion.  Also checks of the scheduled
    design: the filter frequencies against the real-basis model's own frequencies on the grid
    (tracking) and the linear interpolation against the exact frequencies at the grid midpoints.
    ``schedule`` is the default design (ppf_schedule.h5), reused for the default case.
    The runs use the exponential-midpoint integrator (simulate_ramp method="magnus"; ``ramp.backend``
    as in :func:`ramp_simulations`: compiled by default, the exponential's action by its Taylor
    series instead of scipy's expm, the same to rounding)."""
    import pandas as pd
    from ..structures.spin_ramp import ramp, simulate_ramp

    p, rp, st = cfg["ppf"], cfg["ramp"], cfg["studies"]["ramp"]
    sb, D0, rr, acts, sens, Ba, Cs, t, q0, tip = _ramp_setup(cfg)
    grid = np.asarray(rp["schedule_Omega"], dtype=float)
    backend = rp.get("backend", "fast")
    rows = []

    def add(model, zc, tr, ctrl, qty, val, units):
        rows.append({"damping_model": model, "zeta_c": zc, "t_ramp_s": tr, "controller": ctrl, "quantity": qty,
                     "value": float(val), "units": units})

    default = (p.get("damping_model", "nonspinning"), p["zeta_c"])
    for model in st["damping_models"]:
        pm = {**p, "damping_model": model}
        with threadpool_limits(limits=1, user_api="blas"):
            damping = _ramp_damping(sb, rr, pm, grid)
        # tracking: the real-basis model's frequencies at the grid speeds vs the filter tuning
        mid = 0.5 * (grid[1:] + grid[:-1])
        w_mid = np.array([damped_model(sb, Om, p["n_pairs"], pm, D0, acts, sens).frequency[: p["n_filters"]]
                          for Om in mid])
        grid_models = None                   # the damped models on the grid, shared by the zeta_c designs
        for zc in st["zeta_c"]:
            if (model, zc) == default:
                W, G = np.asarray(schedule["frequency"]), np.asarray(schedule["G"])
            else:
                # = ppf_schedule_data({**cfg, "ppf": {**pm, "zeta_c": zc}}) on this job's beam and D
                sd, grid_models = _schedule_designs({**cfg, "ppf": {**pm, "zeta_c": zc}}, sb, D0, grid_models)
                W, G = sd["frequency"].value, sd["G"].value
            w_int = np.array([[np.interp(Om, grid, W[:, j]) for j in range(W.shape[1])] for Om in mid])
            add(model, zc, np.nan, "variable", "interp_freq_error_max_pct", 100 * np.abs(w_int / w_mid - 1).max(), "%")
            for j in range(G.shape[1]):
                add(model, zc, np.nan, "variable", f"G_{j + 1}_ratio_end_to_rest", G[-1, j] / G[0, j], "1")

            fixed, scheduled = PPFSchedule.invariable(W, G, zc), PPFSchedule(grid, W, G, zc)
            for tr in st["t_ramp"]:
                Om, dOm = ramp(rp["Omega_end"], tr)
                laws = (("open", None), ("invariable", fixed), ("variable", scheduled))
                ts = {}
                for name, law in laws:
                    if name == "open" and zc != st["zeta_c"][0]:
                        continue
                    with threadpool_limits(limits=1, user_api="blas"):
                        q, u = simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, ppf=law, damping=damping,
                                             method="magnus", substeps=st["substeps"], backend=backend)
                    y = q[:, tip]
                    for k, qn in enumerate(("y", "z", "torsion")):
                        ts[name, qn] = settling_time(t, y[:, k], rp["settle_fraction"])
                        add(model, zc, tr, name, f"settling_{qn}_s", ts[name, qn], "s")
                    if u is not None:
                        add(model, zc, tr, name, "peak_voltage", np.abs(u).max(), "V")
                for qn in ("y", "z", "torsion"):
                    v, i = ts["variable", qn], ts["invariable", qn]
                    add(model, zc, tr, "variable", f"settling_{qn}_variable_minus_invariable_s", v - i, "s")
                    # 1: the scheduled PPF settles first (or is the only one to settle within
                    # ramp.t_end), 0: the invariable one does, NaN: neither settles
                    first = np.nan if np.isnan(v) and np.isnan(i) else float(np.isnan(i) or (not np.isnan(v) and v < i))
                    add(model, zc, tr, "variable", f"variable_settles_first_{qn}", first, "1")
    return pd.DataFrame(rows)
