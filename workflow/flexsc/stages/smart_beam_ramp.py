"""The smart-beam spin-ramp stage (book 4.3.2.3, Fig 4.7): config -> typed arguments -> the PPF
designs on the spin grid (gain scheduling, 4.3.1), the ramp simulations with the invariable and
the scheduled PPF, the check of the compiled ramp backend, and the study over ramp durations,
filter damping and damping models (:func:`ramp_gap_study`; its table is
:func:`flexsc.reports.smart_beam.ramp_gap_table`).
"""
from __future__ import annotations

import numpy as np
from threadpoolctl import threadpool_limits

from ..io.artefacts import Q
from ..core.errors import controlled_by
from ..control.lqr import energy_weight
from ..control.metrics import settling_time
from ..control.ppf import optimise_ppf_gains, ppf_maps
from ..structures.smart_beam import modal_damping
from ..structures.spin_ramp import PPFSchedule, ramp_damping_schedule
from ..modal.spin_sweep import critical_spin_speed
from .smart_beam import SETTLING, TIP, _damped_model, filter_frequencies, smart_beam

__all__ = ["ppf_schedule_data", "ramp_simulations", "ramp_backend_check", "ramp_gap_study"]


@controlled_by("smart_beam.ramp.schedule_Omega", "smart_beam.ppf.log10_gain_bounds", "smart_beam.ppf.de.popsize",
               "smart_beam.ppf.de.maxiter", "smart_beam.ppf.de.tol", "smart_beam.ppf.de.seed")
def ppf_schedule_data(cfg: dict):
    """PPF designs (K_c, C_c and DE-optimised G) on the grid ramp.schedule_Omega."""
    p = cfg["ppf"]
    sb = smart_beam(cfg)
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
        models = [_damped_model(sb, Om, p["n_pairs"], p, D, acts, sens) for Om in grid]
    W, G, eig_max, at_bound = [], [], [], []
    for m in models:
        w = filter_frequencies(sb, m, p)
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
    """What both spin-ramp runs share (the book's case and :func:`ramp_gap_study`): the smart beam, its
    non-spinning modal damping D, the real reduced basis (structures.spin_ramp.project), the PPF
    pairs' actuator/sensor names, their modal influence Ba / Cs, the output times, the initial static
    tip shape and the tip DOFs."""
    from ..structures.spin_ramp import patch_influence, project, static_tip_shape

    p, rp = cfg["ppf"], cfg["ramp"]
    sb = smart_beam(cfg)
    with threadpool_limits(limits=1, user_api="blas"):
        D = modal_damping(sb.mats, p["zeta_structure"])
        rr = project(sb.mats, rp["n_basis"], D)
    Ta, Ts, acts, sens = ppf_maps(sb, p["pairs"])
    Ba, Cs = patch_influence(sb, rr, acts, sens, Ta, Ts)
    t = np.arange(int(round(rp["t_end"] / rp["dt_out"])) + 1) * rp["dt_out"]
    q0 = static_tip_shape(sb.mats, sb.tip["w"], rp["tip_w0"])
    tip = [sb.tip[k] for k in ("v", "w", "theta_x")]
    return sb, D, rr, acts, sens, Ba, Cs, t, q0, tip


def _ramp_damping(sb, rr, p: dict, grid):
    """structures.spin_ramp.ramp_damping_schedule of ``ppf.damping_model`` (absent: nonspinning,
    None: the fixed rr.D) and ``ppf.zeta_structure`` on the schedule grid, matched on
    ``ppf.spillover_pairs`` complex modes."""
    return ramp_damping_schedule(sb.mats, rr, p.get("damping_model", "nonspinning"), p["zeta_structure"],
                                 p["spillover_pairs"], grid)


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
                         "settling_time": Q(np.array([settling_time(t, y[:, k], rp["settle_fraction"], **SETTLING)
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
    from ..core.errors import NumericalFailure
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


def ramp_gap_study(cfg: dict, schedule: dict) -> list:
    """Invariable against scheduled PPF on spin ramps 0 -> Omega_end (4.3.2.3, Fig 4.7) for several
    ramp durations, compensator damping ratios and damping models (``studies.ramp``): settling
    times (:data:`~flexsc.stages.smart_beam.SETTLING`, ``ramp.settle_fraction``) of y, z and torsion.
    Also checks of the scheduled design: the filter frequencies against the damped model's own
    frequencies at the grid midpoints (tracking: the error of the linear interpolation; the frequencies
    of ``ppf.tune_to``, stages.smart_beam.filter_frequencies).
    ``schedule`` is the default design (ppf_schedule.h5), reused for the default case.
    The runs use the exponential-midpoint integrator (simulate_ramp method="magnus"; ``ramp.backend``
    as in :func:`ramp_simulations`: compiled by default, the exponential's action by its Taylor
    series instead of scipy's expm, the same to rounding).

    Returns a list of cases {damping_model, zeta_c, ``interp_freq_error_max`` (relative), ``G``
    (the scheduled gains on the grid, rest first), ``ramps``: [{t_ramp, ``laws``: {law: {``settling``
    (y, z, torsion) [s], NaN: never settles; ``peak_voltage`` or None}}}]} in the order of the
    config lists; the open loop is run with the first zeta_c only.  The table is
    :func:`flexsc.reports.smart_beam.ramp_gap_table`."""
    from ..structures.spin_ramp import ramp, simulate_ramp

    p, rp, st = cfg["ppf"], cfg["ramp"], cfg["studies"]["ramp"]
    sb, D0, rr, acts, sens, Ba, Cs, t, q0, tip = _ramp_setup(cfg)
    grid = np.asarray(rp["schedule_Omega"], dtype=float)
    backend = rp.get("backend", "fast")
    cases = []
    default = (p.get("damping_model", "nonspinning"), p["zeta_c"])
    for model in st["damping_models"]:
        pm = {**p, "damping_model": model}
        with threadpool_limits(limits=1, user_api="blas"):
            damping = _ramp_damping(sb, rr, pm, grid)
        # tracking: the tuning frequencies (ppf.tune_to) at the grid midpoints vs the interpolated tuning
        mid = 0.5 * (grid[1:] + grid[:-1])
        w_mid = np.array([filter_frequencies(sb, _damped_model(sb, Om, p["n_pairs"], pm, D0, acts, sens), pm)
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
            case = {"damping_model": model, "zeta_c": zc, "interp_freq_error_max": np.abs(w_int / w_mid - 1).max(),
                    "G": G, "ramps": []}
            fixed, scheduled = PPFSchedule.invariable(W, G, zc), PPFSchedule(grid, W, G, zc)
            for tr in st["t_ramp"]:
                Om, dOm = ramp(rp["Omega_end"], tr)
                laws = {}
                for name, law in (("open", None), ("invariable", fixed), ("variable", scheduled)):
                    if name == "open" and zc != st["zeta_c"][0]:
                        continue
                    with threadpool_limits(limits=1, user_api="blas"):
                        q, u = simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, ppf=law, damping=damping,
                                             method="magnus", substeps=st["substeps"], backend=backend)
                    y = q[:, tip]
                    laws[name] = {"settling": [settling_time(t, y[:, k], rp["settle_fraction"], **SETTLING)
                                               for k in range(len(TIP))],
                                  "peak_voltage": None if u is None else np.abs(u).max()}
                case["ramps"].append({"t_ramp": tr, "laws": laws})
            cases.append(case)
    return cases
