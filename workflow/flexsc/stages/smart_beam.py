"""The smart-beam stage (book 4.2-4.4): config -> typed arguments -> the model artefact, the
controller artefacts and simulations of the LQR, PPF, saturated and sliding-mode cases, and the
damping-model and random-load study of the PPF cases (4.3.2.1-4.3.2.2); the parse-time checks
:func:`check_smart_beam` and :func:`check_smart_beam_speeds`.

The spin ramp of 4.3.2.3 is :mod:`flexsc.stages.smart_beam_ramp`; the tables built from these
results are :mod:`flexsc.reports.smart_beam`.  Thin scripts call these functions; each returns
(datasets, attrs) for write_h5, or the results a report module turns into tables.
"""
from __future__ import annotations

import numpy as np
from threadpoolctl import threadpool_limits

from ..io.artefacts import Q
from ..io.config import ConfigError, config_subsection, dataclass_from_config
from ..core.errors import controlled_by
from ..control.lqr import block_swap, complex_lqr, energy_weight
from ..control.lti_sim import impulse_load, open_closed_responses, random_load, random_tip_load
from ..control.metrics import settling_time
from ..control.ppf import optimise_ppf_gains, ppf_closed_loop, ppf_maps
from ..fe.beam import BeamSection
from ..structures.smart_beam import (Patch, PatchMaterial, SmartBeamSpec, build_smart_beam, damped_model,
                                     host_frequencies, modal_damping, reduced_model)
from ..modal.spin_sweep import critical_spin_speed

#: the design speed 4.3.2 prints, 1.2 pi rad/s (past this beam's critical speed: docs/errata.md)
BOOK_DESIGN_SPEED = 1.2 * np.pi

__all__ = ["BOOK_DESIGN_SPEED", "SETTLING", "TIP", "smart_beam_spec", "smart_beam", "model_data", "ppf_speed",
           "filter_frequencies", "lqr_data",
           "ppf_data", "ppf_simulations", "SAT_CASES", "saturated_data", "saturated_simulations", "smc_data",
           "smc_simulations", "ppf_gap_study", "check_smart_beam", "check_smart_beam_speeds"]

#: the smart-beam settling time (the saturated cases of 4.2.3, the spin ramp of 4.3.2.3, SMC
#: against LQR of 4.4): control.metrics.settling_time with the band ``settle_fraction`` of the
#: response's own peak, read at the last sample outside it
SETTLING = {"relative": True, "sample": "last_outside"}

#: the tip outputs of the reduced models (rm.Ctip rows)
TIP = ("y", "z", "torsion")


def smart_beam_spec(cfg: dict) -> SmartBeamSpec:
    """The typed smart-beam model of the rules' model keys (``SB_MODEL`` of common.smk): the host
    beam's section properties (``beams.<smart_beam.beam>``, Table 3.1), the mesh, the patch material
    and the patch layout of ``smart_beam``."""
    beam = dict(config_subsection(cfg, "beam", "smart_beam"))
    L = beam.pop("L", None)
    if L is None:
        raise ConfigError("config key 'smart_beam.beam': the host beam has no length L")
    beam["EGamma"] = beam.get("EGamma") or 0.0          # a beam without warping rigidity
    section = dataclass_from_config(BeamSection, beam, "smart_beam.beam")
    patch = dataclass_from_config(PatchMaterial, config_subsection(cfg, "patch", "smart_beam"), "smart_beam.patch")
    patches = tuple(dataclass_from_config(Patch, {**p, "side": int(p.get("side", 1)), "x_start": float(p["x_start"])},
                                          f"smart_beam.patches[{i}]")
                    for i, p in enumerate(config_subsection(cfg, "patches", "smart_beam")))
    return SmartBeamSpec(section=section, L=float(L), n_elements=int(config_subsection(cfg, "n_elements", "smart_beam")),
                         patch=patch, patches=patches)


def smart_beam(cfg: dict):
    """The FE smart beam (:func:`flexsc.structures.smart_beam.build_smart_beam`) of the model keys."""
    return build_smart_beam(smart_beam_spec(cfg))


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
    sb = smart_beam(cfg)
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
    sb = smart_beam(cfg)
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
    sb = smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        Om_c = critical_spin_speed(sb.mats)
        D = modal_damping(sb.mats, cfg["ppf"]["zeta_structure"])
    return sb, Om_c, D


def _damped_model(sb, Omega: float, n_pairs: int, p: dict, D_nonspinning, acts, sens):
    """structures.smart_beam.damped_model with the structural damping ``ppf.zeta_structure`` entering
    as ``ppf.damping_model`` (absent: ``nonspinning``, the matrix ``D_nonspinning`` =
    modal_damping(M, K0, zeta)); the full-model equivalents are matched on
    max(n_pairs, ``ppf.spillover_pairs``) modes, so the spillover check sees the same D."""
    return damped_model(sb, Omega, n_pairs, p.get("damping_model", "nonspinning"), p["zeta_structure"],
                        D_nonspinning, acts, sens, n_match=max(n_pairs, p["spillover_pairs"]))


def filter_frequencies(sb, model, p: dict) -> np.ndarray:
    """The frequencies [rad/s] the PPF filters are tuned to (K_c = omega_i^2, C_c = 2 zeta_c omega_i)
    at the speed of ``model``: ``ppf.tune_to`` ``bare``, the bare host beam's rotating-frame modes
    (structures.smart_beam.host_frequencies: what the book's printed K_c at rest follow, the Table 3.4
    row of Example III); ``patched`` (also when the key is absent), the modes of the design model
    itself (beam with its patches)."""
    nf = p["n_filters"]
    if p.get("tune_to", "patched") == "bare":
        return host_frequencies(sb, model.Omega, nf)
    return model.frequency[:nf]


def _ppf_setup(cfg: dict, n_pairs=None, beam=None):
    """``beam``: :func:`_ppf_beam` of the same model config (and ppf.zeta_structure), if at hand."""
    p = cfg["ppf"]
    sb, Om_c, D = _ppf_beam(cfg) if beam is None else beam
    Om, replaced = ppf_speed(cfg, Om_c)
    Ta, Ts, acts, sens = ppf_maps(sb, p["pairs"])   # len(pairs) == n_filters: checked at parse time
    rm = _damped_model(sb, Om, n_pairs or p["n_pairs"], p, D, acts, sens)
    w = filter_frequencies(sb, rm, p)
    return sb, rm, Om, Om_c, replaced, Ta, Ts, w ** 2, 2 * p["zeta_c"] * w, D, acts, sens


@controlled_by("smart_beam.ppf.log10_gain_bounds", "smart_beam.ppf.de.popsize", "smart_beam.ppf.de.maxiter",
               "smart_beam.ppf.de.tol", "smart_beam.ppf.de.seed", "smart_beam.ppf.q_energy", "smart_beam.ppf.r_rel")
def ppf_data(cfg: dict):
    """PPF compensator at the 4.3.2 speed and at Omega = 0, gains by differential evolution
    (``ppf.de.criterion``, default ``auto``: the DE evaluates the criterion on the balanced real
    form, control.ppf module docstring; ``complex``: on the complex closed loop, the reference)."""
    p = cfg["ppf"]
    out, attrs = {}, {}
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = _ppf_setup(cfg)
    r = p["r_rel"] / cfg["voltage_limit"] ** 2
    for label, Omega in (("design", Om), ("rest", 0.0)):
        m = rm if label == "design" else _damped_model(sb, 0.0, p["n_pairs"], p, D, acts, sens)
        w = filter_frequencies(sb, m, p)
        kc, cc = w ** 2, 2 * p["zeta_c"] * w
        Qw = p["q_energy"] * energy_weight(m, sb.mats)
        de = p["de"]
        with threadpool_limits(limits=1, user_api="blas"):
            res = optimise_ppf_gains(m, kc, cc, Ta, Ts, Qw, r, p["log10_gain_bounds"], seed=de["seed"],
                                     popsize=de["popsize"], maxiter=de["maxiter"], tol=de["tol"],
                                     criterion=de.get("criterion", "auto"))
        # spillover check: the same compensator on a model with more retained pairs
        big = _damped_model(sb, Omega, p["spillover_pairs"], p, D, acts, sens)
        A_big, _, _ = ppf_closed_loop(big, kc, cc, res["G"], Ta, Ts)
        out[label] = {"Omega": Q(Omega, "rad/s"), "Kc": Q(kc, "1/s^2", "compensator stiffness diag"),
                      "Cc": Q(cc, "1/s", "compensator damping diag"), "G": Q(res["G"], "1/s^2", "PPF gains"),
                      "frequency_patched": Q(m.frequency[: p["n_filters"]], "rad/s",
                                             "rotating-frame frequencies of the beam with its patches"),
                      "frequency_bare": Q(host_frequencies(sb, Omega, p["n_filters"]), "rad/s",
                                          "rotating-frame frequencies of the bare host beam"),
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
                 speed_replaced=replaced, tune_to=p.get("tune_to", "patched"))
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
    out = {}
    for case, f in loads.items():
        yo, yc, u = open_closed_responses(rm, A, Bf, Cu, f, dt)
        imag = max(np.abs(yo.imag).max(), np.abs(yc.imag).max(), np.abs(u.imag).max())
        out[case] = {"t": Q(t, "s"), "load_z": Q(np.append(f[:, 1], f[-1, 1]), "N"),
                     "open": Q(yo.real, "m, m, rad", "tip v, w, theta_x"),
                     "closed": Q(yc.real, "m, m, rad", "tip v, w, theta_x"),
                     "voltage": Q(u.real, "V", "actuator voltages (closed loop)"),
                     "max_imag": Q(float(imag), "1", "largest imaginary part of an output")}
    return out, {"Omega_run_rad_s": Om, "speed_replaced": replaced, "critical_Omega_rad_s": Om_c}


# --- saturated state feedback (4.2.2-4.2.3) -------------------------------------------------
SAT_CASES = {"case_1": (0, False, "Case I: low gain"), "case_2": (None, False, "Case II: nested"),
             "case_3": (None, True, "Case III: nested + gain scheduling")}


@controlled_by("smart_beam.saturated.x0", "smart_beam.saturated.x0_scale", "smart_beam.voltage_limit",
               "smart_beam.saturated.N", "smart_beam.saturated.eps_ratio", "smart_beam.saturated.alpha_max")
def _sat_setup(cfg: dict):
    from ..control.saturated import nested_design

    c = cfg["saturated"]
    sb = smart_beam(cfg)
    rm = reduced_model(sb, c["Omega"], c["n_pairs"], actuators=c["actuators"])
    Q0 = energy_weight(rm, sb.mats)
    Q0 = Q0 / np.abs(Q0).max()
    z = c["x0_scale"] * np.array([complex(*v) for v in c["x0"]])   # n values: checked at parse time
    x0 = np.concatenate([z, z.conj()])
    levels = nested_design(rm.A, rm.B, Q0, cfg["voltage_limit"], x0, c["N"], c["eps_ratio"], c["alpha_max"])
    return rm, Q0, x0, levels


def saturated_data(cfg: dict):
    """Nested low-gain designs of 4.2.2 (Eq 4.29-4.35): each level's eps, P, K, ellipsoid level c,
    closed-loop eigenvalues and alpha cap; whether the ellipsoids are nested (Eq 4.34)."""
    from ..control.saturated import ellipsoid_inside

    rm, Q0, x0, levels = _sat_setup(cfg)
    data = {"A": Q(rm.A, "1/s"), "B": Q(rm.B, "1/(V s)"), "Q0": Q(Q0, "1"), "x0": Q(x0, "1")}
    for i, L in enumerate(levels):
        data[f"level_{i}"] = {"eps": Q(L["eps"], "1"), "P": Q(L["P"], "1"), "K": Q(L["K"], "V"),
                              "c": Q(L["c"], "1", "ellipsoid level, Eq 4.29"),
                              "closed_loop_eig": Q(L["eig"], "1/s"), "riccati_residual": Q(L["residual"], "1"),
                              "alpha_cap": Q(L["alpha_cap"], "1")}
    nested = all(ellipsoid_inside(levels[i + 1], levels[i]) for i in range(len(levels) - 1))
    attrs = {"max_real_eig": float(max(L["eig"].real.max() for L in levels)),
             "max_riccati_residual": float(max(L["residual"] for L in levels)), "ellipsoids_nested": bool(nested)}
    return data, attrs


@controlled_by("smart_beam.saturated.rtol", "smart_beam.saturated.atol", "smart_beam.saturated.dt")
def saturated_simulations(cfg: dict):
    """Cases I-III of 4.2.3 (low gain, nested, nested with gain scheduling) from saturated.x0;
    settling time of the tip deflections (:data:`SETTLING`, ``saturated.settle_fraction``)."""
    from ..control.saturated import simulate_saturated

    c = cfg["saturated"]
    rm, Q0, x0, levels = _sat_setup(cfg)
    out = {}
    for case, (N, sched, _title) in SAT_CASES.items():
        lv = levels[: (c["N"] if N is None else N) + 1]
        r = simulate_saturated(rm.A, rm.B, rm.Ctip, lv, x0, cfg["voltage_limit"], c["t_end"], c["dt"],
                               schedule=sched, rtol=c["rtol"], atol=c["atol"] * c["x0_scale"])
        out[case] = {"t": Q(r["t"], "s"), "x": Q(r["x"], "1", "modal state"), "level": Q(r["level"], "1"),
                     "alpha": Q(r["alpha"], "1", "scheduled coefficient, Eq 4.36"),
                     "u": Q(r["u"], "V", "actuator voltages (after saturation)"),
                     "u_unsat": Q(r["u_unsat"], "V", "commanded voltages before saturation"),
                     "tip": Q(r["tip"], "m, m, rad", "tip v, w, theta_x"),
                     "settling_time": Q(settling_time(r["t"], r["tip"][:, :2], c["settle_fraction"], **SETTLING), "s",
                                        "NaN if it never settles")}
        out[case]["settled"] = Q(bool(np.isfinite(out[case]["settling_time"].value)), "1")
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
    from ..control.smc import boundary_layer_loop

    s = cfg["smc"]
    rm, Q0, x0, d = _smc_setup(cfg)
    _, eig = boundary_layer_loop(d, s["k"], s["Phi"], s["lam"])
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
    """SMC and the saturated LQR ``K_lqr`` from saturated.x0 (4.4): voltages, tip, settling time
    (:data:`SETTLING`, ``saturated.settle_fraction``), control energy."""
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
                     "settling_time": Q(settling_time(t, tip[:, :2], c["settle_fraction"], **SETTLING), "s",
                                        "NaN if it never settles"),
                     "control_energy": Q(float(np.sum(U**2) * c["dt"]), "V^2 s")}
        out[name]["settled"] = Q(bool(np.isfinite(out[name]["settling_time"].value)), "1")
    return out


# --- the damping models and random-load readings of the PPF cases (4.3.2.1-4.3.2.2) --------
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


def ppf_gap_study(cfg: dict) -> dict:
    """The PPF impulse case of 4.3.2.1 under each damping model of ``studies.damping_models`` (open
    and closed loop, gains re-optimised by the criterion of :func:`ppf_data`), and the random-load
    readings of 4.3.2.2 (``studies.random``: white and band-limited loads, each direction, each seed)
    for the damping models of ``studies.random.damping_models``.

    Returns a dict: ``t`` the output times; ``damping`` {model: open-loop eigenvalues ``lam`` of
    the retained modes, PPF gains ``G``, ``max_real_eig`` of the closed loop, the impulse
    responses ``open``, ``closed`` (tip y, z, torsion) and the closed-loop ``voltage``}; ``random``
    a list of cases {damping_model, bandwidth, band_hz (None: white), direction, ``measures``
    {(measure, output): [(open, closed) per seed]}} with the measures peak, rms and both after
    ``studies.random.transient`` in SI units.  The tables are
    :func:`flexsc.reports.smart_beam.ppf_gap_tables`."""
    st, s = cfg["studies"], cfg["sim"]
    dt = s["dt"]
    n = int(round(s["t_end"] / dt))
    t = np.arange(n + 1) * dt
    f_imp = impulse_load(n, dt, s["impulse"]["amplitude"], s["impulse"]["duration"], 1)
    damping, designs = {}, {}
    models = list(dict.fromkeys(st["damping_models"] + st["random"]["damping_models"]))
    beam = _ppf_beam(cfg)                # the same beam, critical speed and D for every damping model
    for model in models:
        rm, Om, res, A, Bf, Cu = _design_and_loop(_with_damping(cfg, model), beam)
        designs[model] = (rm, A, Bf, Cu, res)
        if model not in st["damping_models"]:
            continue
        yo, yc, u = (y.real for y in open_closed_responses(rm, A, Bf, Cu, f_imp, dt))
        damping[model] = {"lam": rm.lam[: rm.n], "G": res["G"], "max_real_eig": float(res["eig"].real.max()),
                          "open": yo, "closed": yc, "voltage": u}

    rs = st["random"]
    late = t >= rs["transient"]
    measures = (("peak", lambda y: np.abs(y).max()),
                ("rms", lambda y: np.sqrt(np.mean(y**2))),
                ("peak_after_transient", lambda y: np.abs(y[late]).max()),
                ("rms_after_transient", lambda y: np.sqrt(np.mean(y[late] ** 2))))
    random = []
    for model in rs["damping_models"]:
        rm, A, Bf, Cu, res = designs[model]
        band = rs["band_limit_factor"] * rm.frequency[: cfg["ppf"]["n_filters"]].max() / (2 * np.pi)
        for bw, fc in (("white", None), ("band_limited", band)):
            for direction in rs["directions"]:
                acc = {}
                for seed in rs["seeds"]:
                    f = random_tip_load(n, dt, s["random"]["amplitude"], direction, seed, fc)
                    yo, yc, _ = (y.real for y in open_closed_responses(rm, A, Bf, Cu, f, dt))
                    for k, qn in enumerate(TIP):
                        for meas, fn in measures:
                            acc.setdefault((meas, qn), []).append((fn(yo[:, k]), fn(yc[:, k])))
                random.append({"damping_model": model, "bandwidth": bw, "band_hz": fc, "direction": direction,
                               "measures": acc})
    return {"t": t, "damping": damping, "random": random}


def check_smart_beam(cfg: dict, host: str = "example_3") -> None:
    """Semantic checks of the ``smart_beam`` config section with its host beam resolved
    (:func:`flexsc.io.config.smart_beam_section`; ``host`` its name in ``beams``); raise ConfigError
    naming the key."""
    missing = [k for k in ("GJ", "I_s", "L") if cfg["beam"].get(k) is None]
    if missing:
        raise ConfigError(f"config key 'smart_beam.beam': {host!r} not allowed (beams.{host} has no "
                          f"{', '.join(missing)}); allowed: a beam with torsion modelled (GJ and I_s given), "
                          "the patches' tip outputs include the twist")
    if cfg["beam"].get("EA") is not None:
        raise ConfigError(f"config key 'beams.{host}.EA': {cfg['beam']['EA']} not allowed for the smart beam's host; "
                          "allowed: null (the smart beam has no axial DOF: the patches act in bending, Eq 2.72-2.78)")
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
    sb = smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        Om_c = critical_spin_speed(sb.mats)
    p = cfg["ppf"]
    # only the book's printed 1.2 pi rad/s, past this beam's critical speed (an erratum: docs/errata.md),
    # is replaced by ppf.Omega_if_divergent; any other speed past it is refused, never substituted
    if p["Omega_book"] >= Om_c and abs(p["Omega_book"] - BOOK_DESIGN_SPEED) > 1e-6:
        raise ConfigError(f"config key 'smart_beam.ppf.Omega_book': {p['Omega_book']} rad/s not allowed; allowed: < the "
                          f"smart beam's critical speed {Om_c:.6g} rad/s (only the book's printed 1.2 pi = "
                          f"{BOOK_DESIGN_SPEED:.7g} rad/s, an erratum, is replaced by ppf.Omega_if_divergent)")
    if p["Omega_book"] >= Om_c and p["Omega_if_divergent"] >= Om_c:
        raise ConfigError(f"config key 'smart_beam.ppf.Omega_if_divergent': {p['Omega_if_divergent']} rad/s not "
                          f"allowed (ppf.Omega_book {p['Omega_book']} is past the critical speed); allowed: < the "
                          f"smart beam's critical speed {Om_c:.6g} rad/s")
    # the fixed-speed designs: a speed past the critical one has no stable model to design on
    for key in ("lqr", "saturated"):
        if key in cfg and cfg[key]["Omega"] >= Om_c:
            raise ConfigError(f"config key 'smart_beam.{key}.Omega': {cfg[key]['Omega']} rad/s not allowed; allowed: "
                              f"0 <= Omega < the smart beam's critical speed {Om_c:.6g} rad/s (past it the beam "
                              "diverges: 3.2.1, Table 3.5)")
    if "ramp" in cfg and cfg["ramp"].get("Omega_end", 0.0) >= Om_c:
        raise ConfigError(f"config key 'smart_beam.ramp.Omega_end': {cfg['ramp']['Omega_end']} rad/s not allowed; "
                          f"allowed: < the smart beam's critical speed {Om_c:.6g} rad/s")
    top = max(cfg["ramp"]["schedule_Omega"])
    if p.get("tune_to", "patched") == "bare":        # the filters follow the bare beam's modes
        with threadpool_limits(limits=1, user_api="blas"):
            Om_b = critical_spin_speed(sb.bare)
        run = p["Omega_book"] if p["Omega_book"] < Om_c else p["Omega_if_divergent"]
        for key, val in (("ppf.Omega_if_divergent" if p["Omega_book"] >= Om_c else "ppf.Omega_book", run),
                         ("ramp.schedule_Omega", top)):
            if val >= Om_b:
                raise ConfigError(f"config key 'smart_beam.{key}': {val} rad/s not allowed with ppf.tune_to: bare; "
                                  f"allowed: < the bare host beam's critical speed {Om_b:.6g} rad/s")
    if top >= Om_c:
        raise ConfigError(f"config key 'smart_beam.ramp.schedule_Omega': {top} rad/s not allowed; allowed: all < "
                          f"the smart beam's critical speed {Om_c:.6g} rad/s")
    return Om_c
