"""Benchmark: the spacecraft simulations of chapters 3 and 5 with today's code (``backend=
"reference"``: numpy right-hand side, coefficients from the fitted gamma harmonics, scipy's
solve_ivp DOP853) against the compiled backend (``backend="fast"``: numba right-hand side and
DOP853, flexsc.spacecraft.fast) in the same run.

Sections (default config, book parameter set, and the fe set when results/modal/solar_wing.h5
exists under --workdir):

1. the 30 s zero-input simulations of book 3.3.4 (both models, each wing rate; one momentum
   drift table entry is such a run);
2. one 40 s slew of the shaping stage (``shaping.maneuver``: slew + settle) with the bang-bang
   (``unshaped``) and the VA-ZV torque: the nominal torque table and the slew on the nominal
   plant, with the middle option "solve_ivp + compiled right-hand side" to show what the
   compiled integrator adds;
3. one sweep point: every shaper's slew on a perturbed plant (10 % frequency error, 1 %
   damping), the unit of work of the sweep chunks and robustness tables.

For each: seconds of both, the ratio, real-time factors (simulated / wall seconds) and the
largest state difference (scaled by each state's peak; the integration tolerance is rtol).
Timings exclude the one-off numba compilation, printed separately (cached on disk after the
first run).
Run:  python tests/benchmarks/bench_spacecraft.py [--workdir DIR] [--repeat 3]
"""
import argparse
import sys
import time
from pathlib import Path

import numpy as np
import yaml
from threadpoolctl import threadpool_limits

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc import spacecraft as sc  # noqa: E402
from flexsc.io.artefacts import load  # noqa: E402
from flexsc.shaping import slew  # noqa: E402
from flexsc.stages import spacecraft as stage  # noqa: E402
from flexsc.stages.shaping import design_from_config, maneuver_from_config  # noqa: E402
from timing import best_of  # noqa: E402  (tests/benchmarks/timing.py, beside this script)


def _sdiff(A, B):
    """max |A - B| / peak |A| per column, over all columns."""
    A, B = np.asarray(A), np.asarray(B)
    return float((np.abs(A - B) / (np.abs(A).max(axis=0) + 1e-300)).max())


def _row(label, t_sim, t_ref, t_new, diff, nfev, extra=""):
    print(f"{label:40s} {t_ref:8.3f} {t_new:8.4f} {t_ref / t_new:7.1f} {t_sim / t_ref:8.1f} {t_sim / t_new:9.0f} "
          f"{diff:10.2e} {nfev if nfev else '-':>7} {extra}")


HEAD = (f"{'case':40s} {'ref s':>8s} {'fast s':>8s} {'ratio':>7s} {'ref RTF':>8s} {'fast RTF':>9s} "
        f"{'max diff':>10s} {'nfev':>7s}")


def zero_input(models, sim, repeat):
    print("\n1. zero-input simulations (book 3.3.4), rtol", sim["rtol"])
    print(HEAD + "  momentum drift ref / fast (N m s)")
    for name, model in models.items():
        eta0 = stage.initial_state(model, sim)
        for rate in sim["wing_rates_dps"]:
            for order in (1, 0):
                kw = dict(rate=np.radians(rate), duration=sim["duration"], order=order, eta0=eta0,
                          output_step=sim["output_step"], method=sim["method"], rtol=sim["rtol"], atol=sim["atol"])
                r, tr = best_of(lambda model=model, kw=kw: sc.simulate(model, **kw), 1)
                f, tf = best_of(lambda model=model, kw=kw: sc.simulate(model, backend="fast", **kw), repeat)
                dr = np.linalg.norm(r.H_inertial - r.H_inertial[0], axis=1).max()
                df = np.linalg.norm(f.H_inertial - f.H_inertial[0], axis=1).max()
                _row(f"{name} {rate:g} deg/s {'first' if order else 'zero'}-order {sim['duration']:g} s",
                     sim["duration"], tr, tf, _sdiff(r.X, f.X), f.nfev, f"{dr:.3g} / {df:.3g}")


def _state(s):
    return np.hstack([s["q"], s["omega"], s["eta"], s["eta_dot"]])


def slews(model, cfg, repeat):
    man = maneuver_from_config(cfg)
    so = cfg["solver"]
    settle = cfg["maneuver"]["settle"]
    T = man.duration + settle
    print(f"\n2. one slew: {man.duration:g} s maneuver + {settle:g} s settle = {T:g} s, {man.n_intervals} "
          f"intervals, rtol {so['rtol']}, atol {so['atol']}")
    print(HEAD)
    tables = {}
    for shaper in cfg["shapers"]:
        chi, _ = slew.design_profile(model, man, shaper, design_from_config(cfg))
        tables[shaper] = (chi, slew.flexible_torque_table(model, chi, man, so["rtol"], so["atol"]))
    for shaper in ("unshaped", "zv"):
        if shaper not in tables:
            continue
        chi, ref_tab = tables[shaper]
        _, tr = best_of(lambda chi=chi: slew.flexible_torque_table(model, chi, man, so["rtol"], so["atol"]), 1)
        new_tab, tf = best_of(lambda chi=chi: slew.flexible_torque_table(model, chi, man, so["rtol"], so["atol"],
                                                                       backend="fast"), repeat)
        _row(f"{shaper}: nominal torque table", man.duration, tr, tf,
             float(np.abs(new_tab - ref_tab).max() / np.abs(ref_tab).max()), 0)
        tau = slew.chebyshev_torque(ref_tab, man)
        args = (model, tau, man, settle, so["rtol"], so["atol"], so["output_step"])
        r, tr = best_of(lambda args=args: slew.simulate_slew(*args), 1)
        f, tf = best_of(lambda args=args: slew.simulate_slew(*args, backend="fast"), repeat)

        # middle option: solve_ivp interval by interval with the compiled right-hand side
        def plain(t, x=None, tau=tau):  # no Chebyshev table attached -> solve_ivp path
            return tau(t)
        m, tm = best_of(lambda plain=plain: slew.simulate_slew(model, plain, man, settle, so["rtol"], so["atol"],
                                                             so["output_step"], backend="fast"), 1)
        _row(f"{shaper}: slew, compiled DOP853", T, tr, tf, _sdiff(_state(r), _state(f)), f["nfev"])
        _row(f"{shaper}: slew, solve_ivp + compiled rhs", T, tr, tm, _sdiff(_state(r), _state(m)), m["nfev"])
        print(f"{'':40s} attitude error at the end: ref {r['attitude_error_deg'][-1]:.6e} deg, "
              f"fast {f['attitude_error_deg'][-1]:.6e} deg")
    return man, tables


def sweep_point(model, cfg, man, tables, repeat, e=10.0, z=0.01):
    so = cfg["solver"]
    settle = cfg["maneuver"]["settle"]
    plant = slew.plant(model, e / 100.0, z)
    print(f"\n3. one sweep point (frequency error {e:g} %, damping {z:g}): {len(tables)} slews")
    print(HEAD)
    taus = {s: slew.chebyshev_torque(tab, man) for s, (_, tab) in tables.items()}

    def run(backend):
        return {s: slew.simulate_slew(plant, tau, man, settle, so["rtol"], so["atol"], so["output_step"],
                                      backend=backend) for s, tau in taus.items()}
    r, tr = best_of(lambda: run("reference"), 1)
    f, tf = best_of(lambda: run("fast"), repeat)
    diff = max(_sdiff(_state(r[s]), _state(f[s])) for s in taus)
    res_r = {s: slew.residuals(r[s], man.duration, man.duration + settle) for s in taus}
    res_f = {s: slew.residuals(f[s], man.duration, man.duration + settle) for s in taus}
    rdiff = max(abs(res_r[s][k][0] - res_f[s][k][0]) / max(abs(res_r[s][k][0]), 1e-300)
                for s in taus for k in res_r[s])
    _row("all shapers, one perturbed plant", len(taus) * (man.duration + settle), tr, tf, diff,
         sum(v["nfev"] for v in f.values()), f"residual peaks: max rel diff {rdiff:.2e}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workdir", default=".", help="where results/modal/solar_wing.h5 may be")
    ap.add_argument("--repeat", type=int, default=3, help="best of N for the fast backend")
    ap.add_argument("--skip-zero-input", action="store_true")
    args = ap.parse_args()
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    scfg = cfg["spacecraft"]
    sim = scfg["simulation"]
    models = {"book": stage.book_model_from_config(scfg)}
    wing = Path(args.workdir) / "results" / "modal" / "solar_wing.h5"
    if wing.exists():
        bl, om, desc = sc.wing_from_artefact(load(wing), scfg["fe"]["n_modes"])
        models["fe"] = stage.fe_model_from_config(scfg, bl, om, desc)
    with threadpool_limits(limits=1, user_api="blas"):
        t = time.perf_counter()
        import flexsc.spacecraft.fast  # noqa: F401
        t_imp = time.perf_counter() - t
        t = time.perf_counter()
        sc.simulate(models["book"], rate=0.1, duration=0.1, order=1, eta0=np.zeros(models["book"].N),
                    backend="fast")
        sc.rhs_factory(models["book"], 0.0, order=1, backend="fast")(0.0, np.r_[1.0, np.zeros(6 + 2 * models["book"].N)])
        print(f"numba import {t_imp:.2f} s, first calls (compilation or cache load) {time.perf_counter() - t:.2f} s")
        print("ratio = ref s / fast s; RTF = simulated seconds per wall second; max diff = largest state "
              "difference / the state's peak")
        if not args.skip_zero_input:
            zero_input(models, sim, args.repeat)
        man, tables = slews(models["book"], cfg["shaping"], args.repeat)
        sweep_point(models["book"], cfg["shaping"], man, tables, args.repeat)


if __name__ == "__main__":
    main()
