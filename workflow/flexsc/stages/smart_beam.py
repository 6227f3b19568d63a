"""The smart-beam stage: config -> model artefact, controller artefacts, simulations, tables.

Thin scripts call these functions; each returns (datasets, attrs) for write_h5 or DataFrames.
"""
from __future__ import annotations

import numpy as np
import pandas as pd
from threadpoolctl import threadpool_limits

from ..io.artefacts import Q
from ..io.config import ConfigError
from ..control.lqr import block_swap, complex_lqr, energy_weight
from ..control.ppf import optimise_ppf_gains, ppf_closed_loop, ppf_maps
from ..structures.smart_beam import build_smart_beam, modal_damping, reduced_model
from ..control.lti_sim import envelope_reduction, impulse_load, random_load, simulate_lti
from ..modal.spin_sweep import critical_spin_speed

__all__ = ["model_cfg", "model_data", "ppf_speed", "lqr_data", "ppf_data", "ppf_simulations", "ppf_tables",
           "saturated_data", "saturated_simulations", "settling_time", "ppf_schedule_data", "ramp_simulations",
           "smc_data", "smc_simulations", "SAT_CASES"]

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
    """Smart-beam FE matrices, coupling, critical speed and reduced models at modal_cfg['Omega']."""
    check_smart_beam(cfg)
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
    """(spin speed of the 4.3.2 runs, True if the book's speed was replaced)."""
    p = cfg["ppf"]
    if p["Omega_book"] < Om_c:
        return float(p["Omega_book"]), False
    if p["Omega_if_divergent"] >= Om_c:
        from ..io.config import ConfigError
        raise ConfigError(f"config key 'smart_beam.ppf.Omega_if_divergent': {p['Omega_if_divergent']} rad/s is not "
                          f"below the smart beam's critical speed {Om_c:.6g} rad/s; allowed: < {Om_c:.6g}")
    return float(p["Omega_if_divergent"]), True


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


def _ppf_setup(cfg: dict, n_pairs=None):
    p = cfg["ppf"]
    sb = build_smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        Om_c = critical_spin_speed(sb.mats)
        D = modal_damping(sb.mats, p["zeta_structure"])
    Om, replaced = ppf_speed(cfg, Om_c)
    nf = p["n_filters"]
    Ta, Ts, acts, sens = ppf_maps(sb, p["pairs"])
    if len(p["pairs"]) != nf:
        from ..io.config import ConfigError
        raise ConfigError(f"config key 'smart_beam.ppf.pairs': {len(p['pairs'])} pairs for n_filters = {nf}")
    rm = reduced_model(sb, Om, n_pairs or p["n_pairs"], D=D, actuators=acts, sensors=sens)
    w = rm.frequency[:nf]
    return sb, rm, Om, Om_c, replaced, Ta, Ts, w ** 2, 2 * p["zeta_c"] * w, D, acts, sens


def ppf_data(cfg: dict):
    """PPF compensator at the 4.3.2 speed and at Omega = 0, gains by differential evolution."""
    p = cfg["ppf"]
    out, attrs = {}, {}
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = _ppf_setup(cfg)
    r = p["r_rel"] / cfg["voltage_limit"] ** 2
    for label, Omega in (("design", Om), ("rest", 0.0)):
        m = rm if label == "design" else reduced_model(sb, 0.0, p["n_pairs"], D=D, actuators=acts, sensors=sens)
        w = m.frequency[: p["n_filters"]]
        kc, cc = w ** 2, 2 * p["zeta_c"] * w
        Qw = p["q_energy"] * energy_weight(m, sb.mats)
        de = p["de"]
        with threadpool_limits(limits=1, user_api="blas"):
            res = optimise_ppf_gains(m, kc, cc, Ta, Ts, Qw, r, p["log10_gain_bounds"], seed=de["seed"],
                                     popsize=de["popsize"], maxiter=de["maxiter"], tol=de["tol"])
        # spillover check: the same compensator on a model with more retained pairs
        big = reduced_model(sb, Omega, p["spillover_pairs"], D=D, actuators=acts, sensors=sens)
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


def _sat_setup(cfg: dict):
    from ..control.saturated import nested_design

    c = cfg["saturated"]
    sb = build_smart_beam(cfg)
    rm = reduced_model(sb, c["Omega"], c["n_pairs"], actuators=c["actuators"])
    Q0 = energy_weight(rm, sb.mats)
    Q0 = Q0 / np.abs(Q0).max()
    n = c["n_pairs"]
    z = c["x0_scale"] * np.array([complex(*v) for v in c["x0"]])
    if z.size != n:
        from ..io.config import ConfigError
        raise ConfigError(f"config key 'smart_beam.saturated.x0': {z.size} values for n_pairs = {n}")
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
    """Last time |y| (max over columns) exceeds fraction * its peak."""
    a = np.abs(np.atleast_2d(np.asarray(y).T).T).max(axis=1)
    idx = np.where(a > fraction * a.max())[0]
    return float(t[idx[-1]]) if idx.size else 0.0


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
                     "settling_time": Q(settling_time(r["t"], r["tip"][:, :2], c["settle_fraction"]), "s")}
    return out


# --- spin ramp with invariable and gain-scheduled PPF (4.3.2.3) --------------------------------
def ppf_schedule_data(cfg: dict):
    """PPF designs (K_c, C_c and DE-optimised G) on the grid ramp.schedule_Omega."""
    p, rp = cfg["ppf"], cfg["ramp"]
    sb = build_smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        D = modal_damping(sb.mats, p["zeta_structure"])
        Om_c = critical_spin_speed(sb.mats)
    Ta, Ts, acts, sens = ppf_maps(sb, p["pairs"])
    r = p["r_rel"] / cfg["voltage_limit"] ** 2
    grid = np.asarray(rp["schedule_Omega"], dtype=float)
    if grid.max() >= Om_c:
        from ..io.config import ConfigError
        raise ConfigError(f"config key 'smart_beam.ramp.schedule_Omega': {grid.max()} rad/s is past the critical "
                          f"speed {Om_c:.6g} rad/s")
    W, G, eig_max = [], [], []
    for Om in grid:
        m = reduced_model(sb, Om, p["n_pairs"], D=D, actuators=acts, sensors=sens)
        w = m.frequency[: p["n_filters"]]
        de = p["de"]
        with threadpool_limits(limits=1, user_api="blas"):
            res = optimise_ppf_gains(m, w**2, 2 * p["zeta_c"] * w, Ta, Ts, p["q_energy"] * energy_weight(m, sb.mats),
                                     r, p["log10_gain_bounds"], seed=de["seed"], popsize=de["popsize"],
                                     maxiter=de["maxiter"], tol=de["tol"])
        W.append(w)
        G.append(res["G"])
        eig_max.append(res["max_real"])
    data = {"Omega": Q(grid, "rad/s"), "frequency": Q(np.array(W), "rad/s", "filter tuning omega_i(Omega)"),
            "G": Q(np.array(G), "1", "optimised PPF gains"), "max_real_eig": Q(np.array(eig_max), "1/s")}
    return data, {"critical_Omega_rad_s": Om_c, "max_real_eig": float(max(eig_max))}


def ramp_simulations(cfg: dict, schedule: dict):
    """Open loop, invariable PPF (designed at Omega = 0) and scheduled PPF along the ramp."""
    from ..structures.spin_ramp import project, ramp, simulate_ramp, static_tip_shape

    p, rp = cfg["ppf"], cfg["ramp"]
    sb = build_smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        D = modal_damping(sb.mats, p["zeta_structure"])
        rr = project(sb.mats, rp["n_basis"], D)
    Ta, Ts, acts, sens = ppf_maps(sb, p["pairs"])
    ia, isn = sb.rows("actuator", acts), sb.rows("sensor", sens)
    Ba = rr.Phi0.T @ sb.chi[ia].T @ Ta
    Cs = Ts @ (sb.chi[isn] / sb.gamma[isn, None]) @ rr.Phi0
    grid, W, G = (np.asarray(schedule[k]) for k in ("Omega", "frequency", "G"))
    zc = p["zeta_c"]

    def fixed(Om):
        return W[0] ** 2, 2 * zc * W[0], G[0]

    def scheduled(Om):
        w = np.array([np.interp(Om, grid, W[:, j]) for j in range(W.shape[1])])
        g = np.array([np.interp(Om, grid, G[:, j]) for j in range(G.shape[1])])
        return w**2, 2 * zc * w, g

    Om, dOm = ramp(rp["Omega_end"], rp["t_ramp"])
    t = np.arange(int(round(rp["t_end"] / rp["dt_out"])) + 1) * rp["dt_out"]
    q0 = static_tip_shape(sb.mats, sb.tip["w"], rp["tip_w0"])
    tip = [sb.tip[k] for k in ("v", "w", "theta_x")]
    out = {"t": Q(t, "s"), "Omega": Q(np.array([Om(x) for x in t]), "rad/s")}
    with threadpool_limits(limits=1, user_api="blas"):
        for name, law in (("open", None), ("invariable", fixed), ("variable", scheduled)):
            q, u = simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, ppf=law, rtol=rp["rtol"],
                                 atol=rp["atol"] * rp["tip_w0"])
            y = q[:, tip]
            out[name] = {"tip": Q(y, "m, m, rad", "tip v, w, theta_x"),
                         "settling_time": Q(np.array([settling_time(t, y[:, k], rp["settle_fraction"])
                                                      for k in range(3)]), "s", "y, z, torsion")}
            if u is not None:
                out[name]["voltage"] = Q(u, "V")
    return out


# --- sliding-mode control against LQR under saturation (4.4) ---------------------------------
def _smc_setup(cfg: dict):
    from ..control.smc import smc_design

    rm, Q0, x0, levels = _sat_setup(cfg)
    s = cfg["smc"]
    d = smc_design(rm.A, rm.B, s["sliding_poles"])
    return rm, Q0, x0, d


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
                     "settling_time": Q(settling_time(t, tip[:, :2], c["settle_fraction"]), "s"),
                     "control_energy": Q(float(np.sum(U**2) * c["dt"]), "V^2 s")}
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
