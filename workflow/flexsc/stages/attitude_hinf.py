"""Attitude H-infinity stage (book 6.2): ``attitude_hinf`` config -> designs, simulations,
frozen-gamma checks and metrics (the numerics are in :mod:`flexsc.control.hinf`).

Cases (the book's 6.2.2 and Figs 6.2-6.7 are lost; this scenario is invented, see
docs/attitude.md "H-infinity"):
- ``hinf_hub_plate``: hub-plate (4 bending modes, the plate's damping ``hub_plate.damping_ratio``
  0.01, carried by results/system/hub_plate.h5) 10 deg rest-to-rest slew in error
  coordinates theta - theta_target, DGKF output feedback on y = [theta; theta'], torque clipped
  at the wheel's 0.1 N m; plus a disturbance-torque pulse case at rest.
- ``hinf_spacecraft``: book spacecraft, wings held at the nominal angle, small three-axis slew,
  constant-parameter DGKF design at M_s(gamma_nom); plant the nonlinear first-order model.
- ``hinf_spacecraft_tv``: the same slew with the wings turning at 2 deg/s and the robust
  (small-gain, augmented plant) design; checked on the frozen-gamma grid.

The spacecraft cases' structural damping is their own key, ``attitude_hinf.spacecraft.damping_ratio``
(0.005), not ``spacecraft.damping_ratio`` (the book set's 0 of 3.3.1 and 6.3.2.2): the H-infinity
scenario of 6.2.2 is lost, and with zero damping the frozen-gamma check fails (docs/attitude.md,
H-infinity, Deviations).
"""
from __future__ import annotations

import time

import numpy as np

from ..control import hinf as H
from ..control import metrics as mt
from ..io.artefacts import Q
from ..io.config import ConfigError
from ..spacecraft.dynamics import rhs_factory
from ..spacecraft.kinematics import axis_quat, dcm_to_euler321, quat_conjugate, quat_multiply, quat_to_dcm
from ..structures.hub_plate import HubPlate, hub_plate_rhs

CASES = ("hinf_hub_plate", "hinf_spacecraft", "hinf_spacecraft_tv")
WEIGHT_KEYS = ("theta", "rate", "tip", "torque", "disturbance", "noise_theta", "noise_rate")


# ------------------------------------------------------------------ config checks
def check_attitude_hinf(cfg: dict) -> None:
    """Semantic checks of the ``attitude_hinf`` section; raises ConfigError naming the key."""
    def fail(key, msg):
        raise ConfigError(f"config key 'attitude_hinf.{key}': {msg}")

    def pos(key, v, unit=""):
        if not (isinstance(v, (int, float)) and v > 0):
            fail(key, f"{v!r} not allowed; allowed: > 0 {unit}".rstrip())

    if "epsilon" in cfg and not (0 < cfg["epsilon"] < 1e-2):
        fail("epsilon", f"{cfg['epsilon']!r} not allowed; allowed: 0 < epsilon < 1e-2")
    if "level_factor" in cfg and not (cfg["level_factor"] > 1.0):
        fail("level_factor", f"{cfg['level_factor']!r} not allowed; allowed: > 1 (a suboptimal level)")
    if "gamma_bracket" in cfg:
        lo, hi = cfg["gamma_bracket"]
        if not (0 < lo < hi):
            fail("gamma_bracket", f"{cfg['gamma_bracket']!r} not allowed; allowed: 0 < lo < hi")
    for sub in ("hub_plate", "spacecraft"):
        if sub not in cfg:
            continue
        c = cfg[sub]
        w = c.get("weights", {})
        for k in WEIGHT_KEYS:
            if k in w and not w[k] >= 0:
                fail(f"{sub}.weights.{k}", f"{w[k]!r} not allowed; allowed: >= 0")
        for k in ("torque", "disturbance", "noise_theta", "noise_rate"):
            if k in w and not w[k] > 0:
                fail(f"{sub}.weights.{k}", f"{w[k]!r} not allowed; allowed: > 0 (the plant must be regular)")
        if "theta" in w and not w["theta"] > 0:
            fail(f"{sub}.weights.theta", f"{w['theta']!r} not allowed; allowed: > 0 (attitude must be weighted)")
        for k in ("torque_limit", "duration", "output_step"):
            if k in c:
                pos(f"{sub}.{k}", c[k])
        if "output_step" in c and "duration" in c and c["output_step"] > c["duration"]:
            fail(f"{sub}.output_step", f"{c['output_step']} not allowed; allowed: <= {sub}.duration")
    if "hub_plate" in cfg:
        c = cfg["hub_plate"]
        if "slew_deg" in c and not (0 < abs(c["slew_deg"]) <= 20):
            fail("hub_plate.slew_deg", f"{c['slew_deg']!r} not allowed; allowed: 0 < |slew| <= 20 deg (small angles)")
        if "n_modes" in c and not (1 <= c["n_modes"] <= 8):
            fail("hub_plate.n_modes", f"{c['n_modes']!r} not allowed; allowed: 1..8")
    if "spacecraft" in cfg:
        c = cfg["spacecraft"]
        if "damping_ratio" in c and not (0 <= c["damping_ratio"] < 1):
            fail("spacecraft.damping_ratio", f"{c['damping_ratio']!r} not allowed; allowed: 0 <= zeta < 1")
        if "target_euler321_deg" in c:
            e = np.asarray(c["target_euler321_deg"], float)
            if e.shape != (3,) or np.abs(e).max() > 20:
                fail("spacecraft.target_euler321_deg", f"{e.tolist()} not allowed; allowed: 3 angles, |angle| <= 20 deg")
        if "uncertainty_radius" in c and not (0 < c["uncertainty_radius"] <= 1):
            fail("spacecraft.uncertainty_radius", f"{c['uncertainty_radius']!r} not allowed; allowed: 0 < r <= 1")
        if "frozen_grid_step_deg" in c and not (0 < c["frozen_grid_step_deg"] <= 90):
            fail("spacecraft.frozen_grid_step_deg", f"{c['frozen_grid_step_deg']!r} not allowed; allowed: (0, 90] deg")


# ------------------------------------------------------------------ designs
def _plant(J, D, omega, zeta, w, tip=None):
    return H.attitude_plant(J, D, omega, zeta, w_theta=w["theta"], w_rate=w["rate"], w_u=w["torque"],
                            w_d=w["disturbance"], n_theta=w["noise_theta"], n_rate=w["noise_rate"],
                            w_tip=w.get("tip", 0.0), tip=tip)


def design_constant(P0: H.GenPlant, cfg: dict, hinfsyn_gamma0: float | None = None) -> dict:
    """DGKF design on the regularised plant (6.11-6.17): bisected optimal level, design level
    level_factor * optimum, X, Y and residuals, the SB10FD controller at the same level and
    SLICOT's optimal level for comparison (``hinfsyn_gamma0`` None: python-control's hinfsyn;
    a number: the SB10FD level search below it), the state-feedback Riccati design, poles, norms."""
    eps = float(cfg["epsilon"])
    lo, hi = (float(v) for v in cfg["gamma_bracket"])
    P = H.regularise(P0, eps)
    t0 = time.perf_counter()
    try:
        g_opt = H.bisect_gamma(lambda g: H.dgkf(P, g) is not None, lo, hi, float(cfg["gamma_rtol"]))
    except ValueError as e:
        raise ConfigError(f"config key 'attitude_hinf.gamma_bracket': {list(cfg['gamma_bracket'])}: {e}; "
                          "allowed: an upper level the plant can reach (raise it or change the weights)") from e
    g_d = float(cfg["level_factor"]) * g_opt
    r = H.dgkf(P, g_d)
    t_dgkf = time.perf_counter() - t0
    cl = H.closed_loop_ss(P, r.K)
    norm_own = H.hinf_norm(*cl)
    norm_slicot = H.slicot_norm(*cl)
    t0 = time.perf_counter()
    Kf = H.sb10fd_controller(P, g_d)
    norm_sb10fd = H.slicot_norm(*H.closed_loop_ss(P, Kf))
    if hinfsyn_gamma0 is None:      # python-control's hinfsyn as shipped (SB10AD from 1e100)
        Kh, g_hinfsyn = H.hinfsyn_design(P)
    else:                           # SLICOT SB10FD level search up to hinfsyn_gamma0 (fast)
        Kh, g_hinfsyn = H.sb10fd_design(P, lo, float(hinfsyn_gamma0), rtol=float(cfg["gamma_rtol"]))
    t_slicot = time.perf_counter() - t0
    g_sf = H.bisect_gamma(lambda g: H.state_feedback(P, g) is not None, lo, hi, float(cfg["gamma_rtol"]))
    Ksf, Xsf, res_sf = H.state_feedback(P, float(cfg["level_factor"]) * g_sf)
    Acl_sf = P.A + P.B2 @ Ksf
    cl_sf = (Acl_sf, P.B1, P.C1 + P.D12 @ Ksf, P.D11)
    return {"P": P, "P0": P0, "gamma_opt": g_opt, "gamma": g_d, "dgkf": r, "K": r.K, "cl": cl,
            "norm_own": norm_own, "norm_slicot": norm_slicot, "norm_sb10fd": norm_sb10fd, "K_sb10fd": Kf,
            "gamma_hinfsyn": g_hinfsyn, "K_hinfsyn": Kh, "poles": np.linalg.eigvals(cl[0]),
            "sf_gamma_opt": g_sf, "sf_gamma": float(cfg["level_factor"]) * g_sf, "sf_K": Ksf, "sf_X": Xsf,
            "sf_residual": res_sf, "sf_norm": H.hinf_norm(*cl_sf), "sf_poles": np.linalg.eigvals(Acl_sf),
            "time_dgkf_s": t_dgkf, "time_slicot_s": t_slicot}


def design_robust(model, cfg: dict, sc_cfg: dict) -> dict:
    """Robust design for the time-varying mass matrix (6.18-6.22, guide 1.3): nominal
    M_s(gamma_nom), structured delta_i in {cos g, sin g, cos 2g, sin 2g} minus nominal,
    normalised; the Delta channel D-scaled (constant scaling of its feedthrough) and scaled by
    ``uncertainty_radius``; augmented plant solved by hinfsyn.  The certified radius (fraction
    of the normalised box) is radius / ||T_{z_Delta w_Delta}||, computed on the closed loop."""
    gn = np.radians(float(sc_cfg["gamma_nominal_deg"]))
    w = sc_cfg["weights"]
    zeta = float(sc_cfg["damping_ratio"])

    def Ms(g):
        c = model.coefficients(g, False)
        return H.mass_matrix(c["J"], c["D"])

    Mn, Es, delta, fit = H.uncertainty_basis(Ms, gn)
    c = model.coefficients(gn, False)
    P0 = _plant(c["J"], c["D"], model.omega, zeta, w)
    radius = float(sc_cfg["uncertainty_radius"])
    Pa, k = H.augment_uncertainty(P0, Mn, Es, 3, radius)
    sizes = [H._factor(E)[0].shape[1] for E in Es]
    s, scaled = H.d_scaling(Pa.D11[:k, :k], sizes)
    # apply S: z_Delta <- S z_Delta, w_Delta <- S^-1 w_Delta (leaves Delta unchanged)
    Si = 1.0 / s
    Pa = H.GenPlant(A=Pa.A, B1=np.hstack([Pa.B1[:, :k] * Si, Pa.B1[:, k:]]), B2=Pa.B2,
                    C1=np.vstack([s[:, None] * Pa.C1[:k], Pa.C1[k:]]), C2=Pa.C2,
                    D11=np.block([[s[:, None] * Pa.D11[:k, :k] * Si, s[:, None] * Pa.D11[:k, k:]],
                                  [Pa.D11[k:, :k] * Si, Pa.D11[k:, k:]]]),
                    D12=np.vstack([s[:, None] * Pa.D12[:k], Pa.D12[k:]]),
                    D21=np.hstack([Pa.D21[:, :k] * Si, Pa.D21[:, k:]]))
    P = H.regularise(Pa, float(cfg["epsilon"]))
    t0 = time.perf_counter()
    K, g_a = H.sb10fd_design(P, *(float(v) for v in cfg["gamma_bracket"]), rtol=1e-3)
    t_design = time.perf_counter() - t0
    cl = H.closed_loop_ss(P, K)
    norm = H.hinf_norm(*cl)
    # the Delta -> Delta channel alone
    A, B, C, D = cl
    t_dd = H.hinf_norm(A, B[:, :k], C[:k], D[:k, :k])
    rho = [float(np.abs(np.linalg.eigvals(np.linalg.solve(Mn, E))).max()) for E in Es]
    return {"P": P, "P0": P0, "K": K, "gamma": g_a, "cl": cl, "norm_own": norm, "norm_slicot": H.slicot_norm(*cl),
            "T_delta_norm": t_dd, "certified_radius": radius / t_dd, "radius": radius, "D_scaling": s,
            "D11_scaled_norm": scaled, "basis_fit": fit, "rho_MinvE": np.array(rho), "E": np.array(Es),
            "M_nom": Mn, "delta": delta, "poles": np.linalg.eigvals(cl[0]), "time_design_s": t_design,
            "n_delta": k}


def frozen_grid(model, K: H.Controller, sc_cfg: dict, P_of_gamma) -> dict:
    """Independent check for every frozen wing angle of the 0-360 deg grid: closed-loop
    spectral abscissa and the H-infinity norm (:func:`hinf_norm`, not the design's level) of the
    performance channel of the regularised plant built at that angle."""
    step = float(sc_cfg["frozen_grid_step_deg"])
    gs = np.arange(0.0, 360.0 + 1e-9, step)
    absc, norms = [], []
    for g in gs:
        P = P_of_gamma(np.radians(g))
        cl = H.closed_loop_ss(P, K)
        absc.append(float(np.linalg.eigvals(cl[0]).real.max()))
        norms.append(H.hinf_norm(*cl))
    return {"gamma_deg": gs, "abscissa": np.array(absc), "norm": np.array(norms)}


# ------------------------------------------------------------------ simulations
def simulate_hub_plate(hp: HubPlate, K: H.Controller, c: dict, *, slew_deg: float, disturbance=None,
                       tol: dict, theta0_offset: float = 0.0, rate0: float = 0.0) -> dict:
    """Closed loop of the hub-plate (hub_plate_rhs) and the controller in error coordinates
    e = theta - theta_target (exact within the linear model, theta not being in the stiffness);
    a Monte Carlo sample adds ``theta0_offset`` (rad) to the initial error and starts at ``rate0``
    (rad/s).  ``c["backend"]``: ``reference`` (flexsc.control.hinf.simulate_loop, solve_ivp) or
    ``fast`` (the compiled loop of flexsc.control.hub_plate_loop, the same DOP853 steps)."""
    n = hp.n
    x0 = np.zeros(2 * (n + 1))
    x0[0] = -np.radians(slew_deg) + theta0_offset
    x0[n + 1] = rate0
    t = np.arange(0.0, float(c["duration"]) + 1e-9, float(c["output_step"]))
    rtol, atol, max_step = float(tol["rtol"]), float(tol["atol"]), float(c["output_step"]) * 4

    def tau_d(tt):
        if disturbance is None:
            return 0.0
        return float(disturbance["torque"]) if disturbance["start"] <= tt < disturbance["stop"] else 0.0

    t0 = time.perf_counter()
    if c.get("backend", "reference") == "fast":
        from ..control import hub_plate_loop as hl
        M, C, Kq = hp.matrices()
        P = hl.loop_params(M, C, Kq, law=hl.LINEAR, controller=(K.A, K.B, K.C, K.D),
                           torque_limit=float(c["torque_limit"]),
                           pulse=None if disturbance is None else (float(disturbance["start"]), float(disturbance["stop"]),
                                                                   float(disturbance["torque"])))
        S, _ = hl.integrate_loop(P, np.concatenate([x0, np.zeros(K.A.shape[0])]), t, rtol=rtol, atol=atol,
                                 max_step=max_step)
        T, X, XK = t, S[:, :x0.size], S[:, x0.size:]
        sig = hl.loop_signals(P, T, S)
        U, dist = sig["tau"][:, None], sig["pulse"]
    else:
        T, X, XK, U = H.simulate_loop(lambda tt, x, u: hub_plate_rhs(hp, x, u[0] + tau_d(tt)),
                                      lambda tt, x: x[[0, n + 1]], K, x0, t, u_limit=float(c["torque_limit"]),
                                      rtol=rtol, atol=atol, max_step=max_step)
        dist = np.array([tau_d(tt) for tt in T])
    eta = X[:, 1:n + 1]
    return {"t": T, "x": X, "xk": XK, "torque": U[:, 0], "error": X[:, 0], "rate": X[:, n + 1],
            "theta": X[:, 0] + np.radians(slew_deg), "target": np.radians(slew_deg),
            "tip": eta @ hp.tip, "strain": eta @ hp.root_strain, "eta": eta,
            "disturbance": dist, "time_s": time.perf_counter() - t0}


def _target_quaternion(e):
    """Scalar-first quaternion of the 3-2-1 target e = (roll, pitch, yaw) rad: the rotation of
    ``kinematics.euler321_to_quat``, with the product associated as q_z (x) (q_y (x) q_x), the
    order the H-infinity runs were computed in (the other order differs in the last bit)."""
    r, p, y = e
    return quat_multiply(axis_quat(2, y), quat_multiply(axis_quat(1, p), axis_quat(0, r)))


def attitude_error(q, q_t):
    """Small-angle error vector 2 sign(q_e0) q_e,v of q_e = q_t^* (x) q (body axes)."""
    qe = quat_multiply(quat_conjugate(q_t), q)
    return 2.0 * np.sign(qe[0] if qe[0] != 0 else 1.0) * qe[1:]


def simulate_spacecraft(model, K: H.Controller, c: dict, *, wing_rate_dps: float, gamma0_deg: float,
                        tol: dict, disturbance=None) -> dict:
    """Closed loop of the nonlinear first-order time-varying model (``rhs_factory``, quaternion
    attitude) and the controller; y = [2 q_e,v; omega]."""
    q_t = _target_quaternion(np.radians(np.asarray(c["target_euler321_deg"], float)))
    N = model.N
    u_now = [np.zeros(3)]

    def tau_d(tt):
        if disturbance is None:
            return np.zeros(3)
        on = disturbance["start"] <= tt < disturbance["stop"]
        return np.asarray(disturbance["torque"], float) * on

    f = rhs_factory(model, np.radians(gamma0_deg), order=1, rate=np.radians(wing_rate_dps),
                    torque=lambda tt, x: u_now[0] + tau_d(tt))

    def plant(tt, x, u):
        u_now[0] = u
        return f(tt, x)

    x0 = np.zeros(7 + 2 * N)
    x0[0] = 1.0
    t = np.arange(0.0, float(c["duration"]) + 1e-9, float(c["output_step"]))
    t0 = time.perf_counter()
    T, X, XK, U = H.simulate_loop(plant, lambda tt, x: np.r_[attitude_error(x[:4] / np.linalg.norm(x[:4]), q_t),
                                                             x[4:7]],
                                  K, x0, t, u_limit=float(c["torque_limit"]), rtol=float(tol["rtol"]),
                                  atol=float(tol["atol"]), max_step=float(c["output_step"]) * 4)
    q = X[:, :4] / np.linalg.norm(X[:, :4], axis=1, keepdims=True)
    err = np.array([attitude_error(qq, q_t) for qq in q])
    eul = dcm_to_euler321(quat_to_dcm(q))
    eta = X[:, 7:7 + N]
    tip = np.concatenate([model.tip_displacement(eta, k) for k in range(len(model.parts))], axis=1)
    return {"t": T, "x": X, "torque": U, "q": q, "error": err, "euler": eul, "rate": X[:, 4:7],
            "eta": eta, "tip": tip, "target_euler": np.radians(np.asarray(c["target_euler321_deg"], float)),
            "gamma": np.radians(gamma0_deg) + np.radians(wing_rate_dps) * T, "time_s": time.perf_counter() - t0}


# ------------------------------------------------------------------ metrics
#: the metrics of :func:`hub_plate_metrics` (a Monte Carlo campaign's requirements are checked against them)
HUB_PLATE_METRICS = ("settling_time_s", "final_error_deg", "peak_torque_Nm", "max_tip_displacement_mm",
                     "initial_tip_amplitude_mm", "max_root_strain_microstrain", "hinf_level", "hinf_optimal_level",
                     "closed_loop_norm", "disturbance_peak_error_deg", "disturbance_final_error_deg")


def hub_plate_metrics(sim: dict, sim_d: dict, design: dict, slew_deg: float) -> dict:
    t = sim["t"]
    tol = 0.01 * np.radians(abs(slew_deg))
    v = {"settling_time_s": (mt.settling_time(t, sim["error"], tol), "s"),
         "final_error_deg": (np.degrees(mt.final_value(t, sim["error"])), "deg"),
         "peak_torque_Nm": (mt.peak_abs(sim["torque"]), "N m"),
         "max_tip_displacement_mm": (1e3 * mt.peak_abs(sim["tip"]), "mm"),
         "initial_tip_amplitude_mm": (1e3 * mt.amplitude_in_window(t, sim["tip"], 0.0, 10.0), "mm"),
         "max_root_strain_microstrain": (1e6 * mt.peak_abs(sim["strain"]), "1e-6"),
         "hinf_level": (design["gamma"], "1"),
         "hinf_optimal_level": (design["gamma_opt"], "1"),
         "closed_loop_norm": (design["norm_own"], "1"),
         "disturbance_peak_error_deg": (np.degrees(mt.peak_abs(sim_d["error"])), "deg"),
         "disturbance_final_error_deg": (np.degrees(mt.final_value(sim_d["t"], sim_d["error"])), "deg")}
    assert tuple(v) == HUB_PLATE_METRICS
    return v


def spacecraft_metrics(sim: dict, design: dict, slew_deg: float, grid: dict | None = None,
                       disturbance_start: float | None = None) -> dict:
    """Metrics of a spacecraft run; with a disturbance pulse starting at ``disturbance_start`` the
    slew's settling time is taken on [0, start) and the pulse's peak error after it."""
    t = sim["t"]
    # principal-angle error (small angles: the norm of the error vector)
    pa = np.linalg.norm(sim["error"], axis=1)
    pre = t < disturbance_start if disturbance_start is not None else np.ones(t.size, bool)
    v = {"settling_time_s": (mt.settling_time(t[pre], pa[pre], 0.01 * np.radians(slew_deg)), "s"),
         "final_error_deg": (np.degrees(mt.final_value(t, pa)), "deg"),
         "peak_torque_Nm": (mt.peak_abs(sim["torque"]), "N m"),
         "max_tip_displacement_mm": (1e3 * mt.peak_abs(sim["tip"]), "mm"),
         "initial_tip_amplitude_mm": (1e3 * max(mt.amplitude_in_window(t, sim["tip"][:, k], 0.0, 10.0)
                                                for k in range(sim["tip"].shape[1])), "mm"),
         "hinf_level": (design["gamma"], "1"),
         "closed_loop_norm": (design["norm_own"], "1")}
    if disturbance_start is not None:
        v["disturbance_peak_error_deg"] = (np.degrees(mt.peak_abs(pa[~pre])), "deg")
    if grid is not None:
        v["worst_frozen_norm"] = (float(np.max(grid["norm"])), "1")
        v["worst_frozen_abscissa_1_s"] = (float(np.max(grid["abscissa"])), "1/s")
    if "certified_radius" in design:
        v["certified_uncertainty_radius"] = (design["certified_radius"], "1")
    return v


def principal_slew_deg(c: dict) -> float:
    """Principal angle of the spacecraft target attitude [deg]."""
    q = _target_quaternion(np.radians(np.asarray(c["target_euler321_deg"], float)))
    return float(np.degrees(2 * np.arccos(min(1.0, abs(q[0])))))


# ------------------------------------------------------------------ artefacts
def controller_h5(K: H.Controller) -> dict:
    return {"A": Q(K.A, "1", "controller A_K"), "B": Q(K.B, "1", "controller B_K (input y = [theta; theta'])"),
            "C": Q(K.C, "1", "controller C_K (output torque, N m)"), "D": Q(K.D, "1", "controller D_K")}


def controller_from_h5(art) -> H.Controller:
    """The controller a design artefact stores (:func:`controller_h5`, group ``controller``)."""
    return H.Controller(*(np.asarray(art[f"controller/{k}"], float) for k in "ABCD"))


def design_summary(art) -> dict:
    """The design's levels and norms a metrics table reports (from a design artefact)."""
    return {"gamma": float(art["gamma"]), "gamma_opt": float(art["gamma_opt"]) if "gamma_opt" in art else np.nan,
            "norm_own": float(art["closed_loop_norm"]),
            **({"certified_radius": float(art["certified_radius"])} if "certified_radius" in art else {})}


def design_h5(d: dict, kind: str) -> dict:
    out = {"kind": Q(kind, "1", "design kind"), "gamma": Q(d["gamma"], "1", "design H-infinity level"),
           "controller": controller_h5(d["K"]),
           "closed_loop_norm": Q(d["norm_own"], "1", "closed-loop H-infinity norm (own Hamiltonian iteration)"),
           "closed_loop_norm_slicot": Q(d["norm_slicot"], "1", "closed-loop norm by SLICOT AB13DD"),
           "poles_real": Q(d["poles"].real, "1/s", "closed-loop poles, real part"),
           "poles_imag": Q(d["poles"].imag, "rad/s", "closed-loop poles, imaginary part")}
    if kind == "dgkf":
        r = d["dgkf"]
        out.update({"gamma_opt": Q(d["gamma_opt"], "1", "bisected optimal level (own DGKF)"),
                    "gamma_hinfsyn": Q(d["gamma_hinfsyn"], "1", "SLICOT optimal level (hinfsyn, or the SB10FD level search)"),
                    "closed_loop_norm_sb10fd": Q(d["norm_sb10fd"], "1", "closed-loop norm with SB10FD's controller"),
                    "X": Q(r.X, "1", "X_inf = Ric(H_inf) (6.15, 6.17)"), "Y": Q(r.Y, "1", "Y_inf = Ric(J_inf)"),
                    "residual_X": Q(r.residual_X, "1", "relative Riccati residual of X"),
                    "residual_Y": Q(r.residual_Y, "1", "relative Riccati residual of Y"),
                    "rho_XY": Q(r.rho, "1", "spectral radius of X Y (< gamma^2)"),
                    "state_feedback": {"gamma_opt": Q(d["sf_gamma_opt"], "1", "optimal state-feedback level"),
                                       "gamma": Q(d["sf_gamma"], "1", "design level"),
                                       "K": Q(d["sf_K"], "1", "u = K x"), "X": Q(d["sf_X"], "1", "Riccati X"),
                                       "residual": Q(d["sf_residual"], "1", "relative residual"),
                                       "closed_loop_norm": Q(d["sf_norm"], "1", "closed-loop norm")}})
    else:
        out.update({"T_delta_norm": Q(d["T_delta_norm"], "1", "||T_{z_Delta w_Delta}||_inf (closed loop)"),
                    "certified_radius": Q(d["certified_radius"], "1",
                                          "|delta_i| bound certified by the small-gain theorem"),
                    "uncertainty_radius": Q(d["radius"], "1", "radius used in the design"),
                    "D_scaling": Q(d["D_scaling"], "1", "constant scaling of the Delta channel"),
                    "rho_MinvE": Q(d["rho_MinvE"], "1", "spectral radius of M_nom^-1 E_i"),
                    "E": Q(d["E"], "kg m^2 | kg^0.5 m", "uncertainty directions E_i (6.22)"),
                    "M_nom": Q(d["M_nom"], "kg m^2 | kg^0.5 m | 1", "nominal mass matrix M_s(gamma_nom)")})
    return out


def sim_h5(sim: dict, keys) -> dict:
    units = {"t": "s", "torque": "N m", "error": "rad", "rate": "rad/s", "theta": "rad", "tip": "m",
             "strain": "1", "eta": "kg^0.5 m", "euler": "rad", "q": "1", "gamma": "rad", "disturbance": "N m",
             "x": "mixed (state vector)"}
    return {k: Q(np.asarray(sim[k]), units.get(k, "1"), k) for k in keys if k in sim}
