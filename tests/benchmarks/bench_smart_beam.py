"""Benchmark of the smart-beam stage with the default config: PPF gain optimisation and all
Chapter 4 simulations, each part timed (target: < 60 s in total on 2 cores).

Then, in the same run, the reference against the fast code paths (ratio = reference / fast):

- the spin ramp of 4.3.2.3 (simulate_spin_ramp: RK45, 3 laws) and one run of the ramp study
  (exponential midpoint, 50 s ramp, scheduled PPF): ``backend="reference"`` (Python right-hand
  side, solve_ivp / scipy expm per substep) against ``backend="fast"`` (numba,
  flexsc.structures.spin_ramp_fast), with the largest tip difference relative to its peak;
- one PPF gain optimisation at the design speed and one at Omega = 0: the DE on the complex
  criterion (``criterion="complex"``) against the balanced real one (``"auto"``), with whether
  the gains are equal and the criterion at both optima.

Timings exclude the one-off numba compilation (printed; cached on disk after the first run).

    python tests/benchmarks/bench_smart_beam.py [--no-compare]
"""
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.stages import smart_beam as st  # noqa: E402
from flexsc.stages import smart_beam_ramp as st_ramp  # noqa: E402


def main():
    cfg = yaml.safe_load(open(ROOT / "config" / "config.yaml"))["smart_beam"]
    times = {}

    def part(name, fn, *a):
        t0 = time.perf_counter()
        out = fn(*a)
        times[name] = time.perf_counter() - t0
        print(f"{name:<34s} {times[name]:8.2f} s", flush=True)
        return out

    part("smart-beam model + critical speed", st.model_data, cfg, cfg["modal"])
    part("complex LQR", st.lqr_data, cfg)
    ppf, _ = part("PPF gain optimisation (DE, 2 speeds)", st.ppf_data, cfg)
    part("PPF impulse + random simulations", st.ppf_simulations, cfg, ppf["design"]["G"].value)
    part("saturated designs", st.saturated_data, cfg)
    part("saturated Cases I-III simulations", st.saturated_simulations, cfg)
    sched, _ = part("PPF schedule (DE on the grid)", st_ramp.ppf_schedule_data, cfg)
    part("spin ramp simulations (3 laws)", st_ramp.ramp_simulations, cfg, {k: v.value for k, v in sched.items()})
    smc, _ = part("SMC + LQR designs", st.smc_data, cfg)
    part("SMC vs LQR simulations", st.smc_simulations, cfg, smc["lqr"]["K"].value)
    total = sum(times.values())
    print(f"{'total':<34s} {total:8.2f} s  (target < 60 s)")
    if "--no-compare" not in sys.argv:
        compare(cfg, {k: v.value for k, v in sched.items()})
    return total


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def compare(cfg, sched):
    """Reference vs fast code paths in the same run (module docstring)."""
    import numpy as np
    from threadpoolctl import threadpool_limits

    from flexsc.control.lqr import energy_weight
    from flexsc.control.ppf import optimise_ppf_gains
    from flexsc.structures.spin_ramp import PPFSchedule, ramp, simulate_ramp

    p, rp = cfg["ppf"], cfg["ramp"]
    sb, D, rr, acts, sens, Ba, Cs, t, q0, tip = st_ramp._ramp_setup(cfg)
    grid, W, G = (np.asarray(sched[k]) for k in ("Omega", "frequency", "G"))
    with threadpool_limits(limits=1, user_api="blas"):
        damping = st_ramp._ramp_damping(sb, rr, p, grid)
        laws = {"open": None, "invariable": PPFSchedule.invariable(W, G, p["zeta_c"]),
                "variable": PPFSchedule(grid, W, G, p["zeta_c"])}
        Om, dOm = ramp(rp["Omega_end"], rp["t_ramp"])
        _, tc = _timed(lambda: [simulate_ramp(rr, Om, dOm, q0, t[:3], Ba=Ba, Cs=Cs, ppf=laws["variable"],
                                              damping=damping, method=m, backend="fast") for m in ("RK45", "magnus")])
        print(f"\nnumba: compile or load from the cache {tc:.2f} s")
        print(f"{'case':44s} {'ref s':>8s} {'fast s':>8s} {'ratio':>7s} {'max diff / peak':>16s}")
        cases = [(f"spin ramp RK45 ({k})", dict(ppf=law, rtol=rp["rtol"], atol=rp["atol"] * rp["tip_w0"]))
                 for k, law in laws.items()]
        cases.append(("ramp study, magnus, 50 s ramp (variable)",
                      dict(ppf=laws["variable"], method="magnus", substeps=cfg["studies"]["ramp"]["substeps"])))
        for label, kw in cases:
            (qr, _), tr = _timed(lambda kw=kw: simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, damping=damping,
                                                             backend="reference", **kw))
            (qf, _), tf = _timed(lambda kw=kw: simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, damping=damping,
                                                             backend="fast", **kw))
            d = max(np.abs(qr[:, k] - qf[:, k]).max() / np.abs(qr[:, k]).max() for k in tip)
            print(f"{label:44s} {tr:8.2f} {tf:8.3f} {tr / tf:7.1f} {d:16.2e}")
        # the PPF gain optimisation: complex vs balanced real criterion
        sbp, rm, Om_run, Om_c, replaced, Ta, Ts, Kc, Cc, D0, acts, sens = st._ppf_setup(cfg)
        r = p["r_rel"] / cfg["voltage_limit"] ** 2
        de = p["de"]
        for label, Omega in (("PPF DE at the design speed", None), ("PPF DE at Omega = 0", 0.0)):
            m = rm if Omega is None else st._damped_model(sbp, Omega, p["n_pairs"], p, D0, acts, sens)
            w = m.frequency[: p["n_filters"]]
            args = (m, w**2, 2 * p["zeta_c"] * w, Ta, Ts, p["q_energy"] * energy_weight(m, sbp.mats), r,
                    p["log10_gain_bounds"])
            kw = dict(seed=de["seed"], popsize=de["popsize"], maxiter=de["maxiter"], tol=de["tol"])
            ra, tr = _timed(lambda args=args, kw=kw: optimise_ppf_gains(*args, criterion="complex", **kw))
            rb, tf = _timed(lambda args=args, kw=kw: optimise_ppf_gains(*args, **kw))
            dG = np.abs(rb["G"] / ra["G"] - 1).max()
            same = "same G" if np.array_equal(ra["G"], rb["G"]) else f"G differ {dG:.1e}"
            print(f"{label:44s} {tr:8.2f} {tf:8.3f} {tr / tf:7.1f} {same:>16s}  J {ra['J']:.10g} -> {rb['J']:.10g}")


if __name__ == "__main__":
    main()
