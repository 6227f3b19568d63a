"""Benchmark: the testbed twin (book 7.3-7.4) and its Monte Carlo campaigns, the compiled sample
loop (``testbed.backend: fast``, flexsc.testbed.twin_fast) against the Python loop (``reference``)
in the same run, on the plant and PPF of a built tree (results/coupling/plant.h5 under --workdir:
``snakemake results/coupling/plant.h5`` builds it).

1. Every twin case of the config (instruments on, the default 1 kHz): CPU seconds of both loops
   (fast: the least of --repeat, after one call that compiles or loads the kernel), the ratio, the
   simulated time per CPU second, and the largest difference of the recorded histories relative
   to each history's peak (the two agree to rounding: checked below 1e-9).
2. A Monte Carlo campaign of --samples samples of the first campaign of ``montecarlo.campaigns``
   (flexsc.stages.montecarlo.run_chunk: dispersed plant, instruments and initial state, every
   metric), in --jobs processes of equal chunks: wall seconds, against the same campaign's
   samples on the reference loop (--baseline-samples of them, scaled to --samples).

Run:  python tests/benchmarks/bench_testbed.py [--workdir DIR] [--repeat 3] [--samples 1000] [--jobs 2]
"""
import argparse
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
from flexsc.stages import coupling as stc  # noqa: E402
from flexsc.stages import montecarlo as smc  # noqa: E402
from flexsc.stages import testbed as st  # noqa: E402
from flexsc.testbed import twin as tw  # noqa: E402


def _plant(workdir: Path):
    path = workdir / "results" / "coupling" / "plant.h5"
    if not path.exists():
        sys.exit(f"{path} missing: build it first (snakemake results/coupling/plant.h5)")
    art = load(path)
    return stc.plant_from_data(art["plant"]), stc.ppf_from_data(art["ppf"])


def _chunk(args):
    tb, campaign, start, stop, workdir = args
    from threadpoolctl import threadpool_limits

    plant, ppf = _plant(workdir)
    with threadpool_limits(limits=1, user_api="blas"):
        return smc.run_chunk(tb, plant, ppf, campaign, start, stop)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workdir", type=Path, default=ROOT)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--baseline-samples", type=int, default=4)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    cfg = yaml.safe_load(open(ROOT / "config" / "config.yaml"))
    tb = cfg["testbed"]
    plant, ppf = _plant(a.workdir)

    print("1. twin runs, instruments on (CPU s)")
    print(f"{'case':<16}{'rate Hz':>8}{'sim s':>7}{'reference':>11}{'fast':>9}{'ratio':>8}{'sim s/CPU s':>13}"
          f"{'max rel diff':>14}")
    worst = 0.0
    for case, c in tb["cases"].items():
        if c.get("ideal"):
            continue
        def run(backend, case=case):
            return st.run_case({**tb, "backend": backend}, plant, case, ppf_design=ppf)

        ref, t_ref = cpu(lambda: run("reference"))
        fast = run("fast")                                                   # compiles or loads the kernel
        t_fast = min(cpu(lambda: run("fast"))[1] for _ in range(a.repeat))
        diff = max(float(np.nanmax(np.abs(ref[k] - fast[k])) / max(np.nanmax(np.abs(ref[k])), 1e-300))
                   for k in tw.RECORDED + ("V", "eta") if np.isfinite(ref[k]).any())
        worst = max(worst, diff)
        print(f"{case:<16}{tb['sample_rate_hz']:>8g}{c['t_end']:>7.0f}{t_ref:>11.3f}{t_fast:>9.3f}"
              f"{t_ref / t_fast:>8.0f}{c['t_end'] / t_fast:>13.0f}{diff:>14.1e}")
    assert worst < 1e-9, f"fast and reference twin loops differ by {worst:.2e} of a peak"

    name, campaign = next(iter(cfg["montecarlo"]["campaigns"].items()))
    campaign = {**campaign, "samples": a.samples}
    edges = np.linspace(0, a.samples, a.jobs + 1).astype(int)
    jobs = [({**tb, "backend": "fast"}, campaign, int(lo), int(hi), a.workdir) for lo, hi in zip(edges, edges[1:])]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(a.jobs) as pool:
        parts = list(pool.map(_chunk, jobs))
    wall = time.perf_counter() - t0
    n = sum(len(p) for p in parts)
    base = ({**tb, "backend": "reference"}, campaign, 0, a.baseline_samples, a.workdir)
    _, t_base = cpu(lambda: _chunk(base))
    scaled = t_base * a.samples / a.baseline_samples / a.jobs
    print(f"\n2. Monte Carlo campaign {name} ({campaign['case']}), {n} samples in {a.jobs} processes")
    print(f"fast: {wall:.1f} s wall ({wall / n * a.jobs * 1e3:.0f} ms CPU per sample, spawn and kernel load included)")
    print(f"reference: {t_base / a.baseline_samples:.2f} s CPU per sample ({a.baseline_samples} samples), "
          f"{scaled:.0f} s wall for {a.samples} in {a.jobs} processes; ratio {scaled / wall:.0f}")
    print(f"target: {a.samples} samples in under 5 min on 2 cores: {'met' if wall < 300 else 'missed'}")


if __name__ == "__main__":
    main()
