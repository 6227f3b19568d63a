"""Benchmark: the compiled closed loops of chapter 6 (backend ``fast``: the hub-plate loops of
flexsc.control.hub_plate_loop, one right-hand side with switches, and the spacecraft SMC loop of
flexsc.control.spacecraft_smc_loop, both on scipy's DOP853 compiled in flexsc.core.ode) against
the reference solve_ivp runs (backend ``reference``: the Python right-hand sides) in the same
run, on the artefacts of a built tree (--workdir: the coupling plant results/coupling/plant.h5,
the bare hub-plate results/system/hub_plate.h5, the H-infinity design
results/control/hinf_hub_plate.h5 and the spacecraft system results/system/spacecraft_<set>.h5;
``snakemake results/coupling/plant.h5 results/control/hinf_hub_plate.h5`` builds them).

1. Every run of the default config on these loops: the 6.4 coupling cases (``coupling.cases``),
   the 6.3.2.1 and 6.3.2.2 sliding-mode slews (``attitude_smc``) and the 6.2 H-infinity slew and
   disturbance pulse (``attitude_hinf.hub_plate``).  CPU seconds of both (fast: the least of
   --repeat, after one call that compiles or loads the kernel), the ratio, the evaluation counts,
   and for the histories the metrics read the largest difference fast - reference relative to
   the history's peak, beside the error of each (against the same run at rtol 1e-11, atol
   1e-14): the two backends are integrations of the same accuracy (checked: the fast error is
   below 10 x the reference's plus 1e-9); where the tolerance is loose (the H-infinity runs at
   the config's rtol 1e-5, atol 1e-8) their difference is of the size of that error.
2. The Monte Carlo campaigns of ``montecarlo.campaigns`` on these runs (subsystems coupling,
   attitude_smc and attitude_hinf): --samples samples each on the fast backend
   in --jobs processes of equal chunks (flexsc.stages.montecarlo.run_chunk: dispersed plant,
   every metric), wall seconds and CPU per sample, against --baseline-samples samples on the
   reference backend; the target of 1000 samples in under 5 minutes on 2 cores.

Run:  python tests/benchmarks/bench_hub_plate_loop.py [--workdir DIR] [--repeat 3] [--samples 200] [--jobs 2]
"""
import argparse
import copy
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.io.artefacts import load  # noqa: E402
from timing import cpu  # noqa: E402
from flexsc.stages import attitude_hinf as sah  # noqa: E402
from flexsc.stages import attitude_smc as sas  # noqa: E402
from flexsc.stages import coupling as stc  # noqa: E402
from flexsc.stages import montecarlo as smc  # noqa: E402
from flexsc.stages.spacecraft import model_from_artefact  # noqa: E402
from flexsc.structures.hub_plate import hub_plate_from_artefact  # noqa: E402

TIGHT = {"rtol": 1e-11, "atol": 1e-14}


def _artefacts(workdir: Path, cfg: dict) -> dict:
    sc = f"system/spacecraft_{cfg['spacecraft']['parameter_set']}.h5"
    paths = {k: workdir / "results" / p for k, p in (("coupling", "coupling/plant.h5"), ("hub_plate", "system/hub_plate.h5"),
                                                     ("hinf", "control/hinf_hub_plate.h5"), ("spacecraft", sc))}
    missing = [str(p) for p in paths.values() if not p.exists()]
    if missing:
        sys.exit(f"missing {missing}: build them first (snakemake results/coupling/plant.h5 "
                 "results/control/hinf_hub_plate.h5)")
    return paths


def _runs(cfg: dict, paths: dict) -> dict:
    """name -> run(backend, tol=None) -> {history: array} of every run of part 1."""
    art = load(paths["coupling"])
    plant, ppf = stc.plant_from_data(art["plant"]), stc.ppf_from_data(art["ppf"])
    hp = hub_plate_from_artefact(load(paths["hub_plate"]))
    K = sah.controller_from_h5(load(paths["hinf"]))
    runs = {}
    for case in cfg["coupling"]["cases"]:
        def coupling(backend, tol=None, case=case):
            c = copy.deepcopy(cfg["coupling"])
            c["solver"].update(backend=backend, **(tol or {}))
            s = stc.run_case(c, plant, ppf, case, controller=K)
            return {k: s[k] for k in ("theta", "omega", "tip", "root_strain", "tau", "V")}
        runs[f"6.4 {case}"] = coupling

    def smc_run(backend, tol=None):
        c = copy.deepcopy(cfg["attitude_smc"])
        c["hub_plate"].update(backend=backend)
        c["hub_plate"]["solver"].update(tol or {})
        _, r = sas.run_hub_plate(hp, c)
        return {k: r.data[k] for k in ("theta", "rate", "tip", "tau", "tau_d")}
    runs["6.3.2.1 smc"] = smc_run
    model = model_from_artefact(load(paths["spacecraft"]))

    def smc_spacecraft(backend, tol=None):
        c = copy.deepcopy(cfg["attitude_smc"])
        c["spacecraft"].update(backend=backend)
        c["spacecraft"]["solver"].update(tol or {})
        r = sas.run_spacecraft(model, c)[3]
        return {k: r.data[k] for k in ("principal_error", "omega", "tip", "tau", "tau_d", "delta")}
    runs["6.3.2.2 smc spacecraft"] = smc_spacecraft
    h = cfg["attitude_hinf"]
    hh = hp.truncated(int(h["hub_plate"]["n_modes"]))
    for what in ("slew", "pulse"):
        def hinf(backend, tol=None, what=what):
            c = {**h["hub_plate"], "backend": backend}
            dist = dict(c["disturbance"]) if what == "pulse" else None
            if dist:
                c["duration"] = dist["duration"]
            s = sah.simulate_hub_plate(hh, K, c, slew_deg=0.0 if dist else float(c["slew_deg"]), disturbance=dist,
                                       tol=tol or h["tolerances"])
            return {k: s[k] for k in ("error", "rate", "tip", "strain", "torque")}
        runs[f"6.2 hinf {what}"] = hinf
    return runs


def _diff(a: dict, b: dict) -> float:
    out = 0.0
    for k in a:
        pk = float(np.nanmax(np.abs(a[k]))) if np.size(a[k]) else 0.0
        if pk > 0:
            out = max(out, float(np.nanmax(np.abs(a[k] - b[k]))) / pk)
    return out


def _campaign_inputs(cfg: dict, paths: dict, campaign: dict) -> dict:
    sub, case = campaign["subsystem"], campaign["case"]
    plant = paths["coupling"] if sub == "coupling" else paths["spacecraft" if case == "spacecraft" else "hub_plate"]
    needs_design = sub == "attitude_hinf" or (sub == "coupling" and cfg["coupling"]["cases"][case].get("law") == "hinf")
    return smc.load_inputs(campaign, str(plant), str(paths["hinf"]) if needs_design else None)


def _with_backend(cfg: dict, campaign: dict, backend: str) -> dict:
    c = copy.deepcopy(cfg[campaign["subsystem"]])
    if campaign["subsystem"] == "coupling":
        c["solver"]["backend"] = backend
    else:
        c[campaign["case"]]["backend"] = backend
    return c


def _chunk(args):
    cfg, paths, campaign, backend, start, stop = args
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        t = time.process_time()
        table = smc.run_chunk(_with_backend(cfg, campaign, backend), campaign=campaign, start=start,
                              stop=stop, **_campaign_inputs(cfg, paths, campaign))
        return table, time.process_time() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workdir", type=Path, default=ROOT)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--baseline-samples", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    cfg = yaml.safe_load(open(ROOT / "config" / "config.yaml"))
    paths = _artefacts(a.workdir, cfg)

    print("1. runs (CPU s); differences relative to each history's peak")
    print(f"{'run':<26}{'reference':>10}{'fast':>8}{'ratio':>7}{'fast-ref':>10}{'ref error':>10}{'fast error':>11}")
    for name, run in _runs(cfg, paths).items():
        ref, t_ref = cpu(lambda run=run: run("reference"))
        run("fast")                                                        # compiles or loads the kernel
        fast, t_fast = min((cpu(lambda run=run: run("fast")) for _ in range(a.repeat)), key=lambda r: r[1])
        tight = run("reference", TIGHT)
        d, e, ef = _diff(ref, fast), _diff(tight, ref), _diff(tight, fast)
        print(f"{name:<26}{t_ref:>10.3f}{t_fast:>8.3f}{t_ref / t_fast:>7.0f}{d:>10.1e}{e:>10.1e}{ef:>11.1e}")
        assert ef <= 10 * e + 1e-9, f"{name}: the fast run's error {ef:.1e} against the reference's {e:.1e}"

    print(f"\n2. Monte Carlo campaigns, {a.samples} samples each in {a.jobs} processes (fast) against "
          f"{a.baseline_samples} (reference)")
    print(f"{'campaign':<28}{'wall s':>8}{'CPU/sample':>12}{'ref CPU/sample':>16}{'ratio':>7}{'1000 on 2 cores':>17}")
    for name, camp in cfg["montecarlo"]["campaigns"].items():
        sub = camp["subsystem"]
        if sub not in ("coupling", "attitude_smc", "attitude_hinf"):
            continue
        camp = {**camp, "samples": a.samples}
        edges = np.linspace(0, a.samples, a.jobs + 1).astype(int)
        jobs = [(cfg, paths, camp, "fast", int(lo), int(hi)) for lo, hi in zip(edges, edges[1:])]
        t0 = time.perf_counter()
        with ProcessPoolExecutor(a.jobs) as pool:
            parts = list(pool.map(_chunk, jobs))
        wall = time.perf_counter() - t0
        per_sample = sum(p[1] for p in parts) / a.samples
        _, t_base = _chunk((cfg, paths, camp, "reference", 0, a.baseline_samples))
        base = t_base / a.baseline_samples
        proj = wall * 1000 / a.samples
        print(f"{name:<28}{wall:>8.1f}{per_sample:>12.3f}{base:>16.2f}{base / per_sample:>7.0f}{proj:>13.0f} s "
              f"{'met' if proj < 300 else 'missed'}")


if __name__ == "__main__":
    main()
