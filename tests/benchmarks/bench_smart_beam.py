"""Benchmark of the smart-beam stage with the default config: PPF gain optimisation and all
Chapter 4 simulations, each part timed (target: < 60 s in total on 2 cores).

    python tests/benchmarks/bench_smart_beam.py
"""
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.stages import smart_beam as st  # noqa: E402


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
    sched, _ = part("PPF schedule (DE on the grid)", st.ppf_schedule_data, cfg)
    part("spin ramp simulations (3 laws)", st.ramp_simulations, cfg, {k: v.value for k, v in sched.items()})
    smc, _ = part("SMC + LQR designs", st.smc_data, cfg)
    part("SMC vs LQR simulations", st.smc_simulations, cfg, smc["lqr"]["K"].value)
    total = sum(times.values())
    print(f"{'total':<34s} {total:8.2f} s  (target < 60 s)")
    return total


if __name__ == "__main__":
    main()
