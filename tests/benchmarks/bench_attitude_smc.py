"""Benchmark: the sliding-mode attitude runs of book 6.3.2 (hub-plate single axis, 50 s;
spacecraft three axes with turning wings, 120 s), each timed with its right-hand-side
evaluations, for the reference and the compiled ("fast") spacecraft plant.  The hub-plate is
built from the config's plate (flexsc.structures.hub_plate) unless results/system/hub_plate.h5
exists.  Run:  python tests/benchmarks/bench_attitude_smc.py
"""
import sys
import time
from pathlib import Path

import yaml
from threadpoolctl import threadpool_limits

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.stages.spacecraft import book_model_from_config  # noqa: E402
from flexsc.stages import attitude_smc as stage  # noqa: E402
from flexsc.structures import hub_plate as H  # noqa: E402


def hub_plate(cfg):
    art = ROOT / "results" / "system" / "hub_plate.h5"
    if art.exists():
        from flexsc.io.artefacts import load
        return H.hub_plate_from_artefact(load(art)), "artefact"
    c = cfg["hub_plate"]
    p = c["plate"]
    spec = H.PlateSpec(length=p["length"], width=p["width"], thickness=p["thickness"], E=p["E"], nu=p["nu"],
                       rho=p["rho"])
    hp, _ = H.build_hub_plate(spec, c["mesh"]["n_length"], c["mesh"]["n_width"], J_hub=c["hub_inertia"],
                              J_yoke=c["yoke_inertia"], J_target=c["target_total_inertia"],
                              r0_bracket=tuple(c["r0_bracket"]), n_modes=c["n_modes"], n_eig=c["n_eig"],
                              zeta=c["damping_ratio"], x_gauge=c["gauge_x"])
    return hp, "built from config"


def main() -> None:
    cfg = yaml.safe_load(open(ROOT / "config" / "config.yaml"))
    smc = cfg["attitude_smc"]
    with threadpool_limits(1):
        hp, src = hub_plate(cfg)
        t0 = time.perf_counter()
        _, run = stage.run_hub_plate(hp, smc)
        print(f"smc_hub_plate ({src}): {time.perf_counter() - t0:6.2f} s total, {run.seconds:6.2f} s integration, "
              f"{run.nfev} evaluations ({run.method})")
        model = book_model_from_config(cfg["spacecraft"])
        for backend in ("reference", "fast"):
            c = dict(smc, spacecraft=dict(smc["spacecraft"], backend=backend))
            t0 = time.perf_counter()
            *_, run = stage.run_spacecraft(model, c)
            print(f"smc_spacecraft [{backend:9s}]: {time.perf_counter() - t0:6.2f} s total, {run.seconds:6.2f} s "
                  f"integration, {run.nfev} evaluations ({run.method})")


if __name__ == "__main__":
    main()
