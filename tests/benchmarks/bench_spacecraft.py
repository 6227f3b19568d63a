"""Benchmark: the 30 s zero-input simulations of book 3.3.4 (first- and zero-order models,
wing rates 5 and 20 deg/s; target < 5 s each on 2 cores).

Times the workflow's right-hand side (coefficients from their fitted gamma harmonics)
against the reference right-hand side that rebuilds J, D, B, h and their derivatives from
the wing blocks at every call, in the same process, for the book set and (when
results/modal/solar_wing.h5 exists under --workdir) the fe set, and prints the times, the
ratio, the evaluations and the momentum drift.
Run:  python tests/benchmarks/bench_spacecraft.py [--workdir DIR] [--duration 30]
"""
import argparse
import sys
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc import spacecraft as sc  # noqa: E402
from flexsc.stages import spacecraft as stage
from flexsc.io.artefacts import load  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workdir", default=".", help="where results/modal/solar_wing.h5 may be")
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--baseline", action="store_true", default=True)
    args = ap.parse_args()
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["spacecraft"]
    sim = cfg["simulation"]
    models = {"book": sc.book_model(cfg)}
    wing = Path(args.workdir) / "results" / "modal" / "solar_wing.h5"
    if wing.exists():
        bl, om, desc = sc.wing_from_artefact(load(wing), cfg["fe"]["n_modes"])
        models["fe"] = sc.fe_model(cfg, bl, om, desc)
    print(f"{'set':5s} {'rate':>5s} {'model':>6s} {'fast s':>7s} {'ref s':>7s} {'ratio':>6s} {'nfev':>7s} "
          f"{'drift N m s':>12s}  target < 5 s")
    for name, model in models.items():
        eta0 = stage.initial_state(model, sim)
        for rate in sim["wing_rates_dps"]:
            for order in (1, 0):
                kw = dict(rate=np.radians(rate), duration=args.duration, order=order, eta0=eta0,
                          output_step=sim["output_step"], method=sim["method"], rtol=sim["rtol"], atol=sim["atol"])
                t = time.perf_counter()
                r = sc.simulate(model, **kw)
                fast = time.perf_counter() - t
                t = time.perf_counter()
                sc.simulate(model, fast=False, **kw)
                ref = time.perf_counter() - t
                H = r.H_inertial
                drift = np.linalg.norm(H - H[0], axis=1).max()
                print(f"{name:5s} {rate:5g} {('first' if order else 'zero'):>6s} {fast:7.2f} {ref:7.2f} "
                      f"{ref / fast:6.1f} {r.nfev:7d} {drift:12.3g}  {'ok' if fast < 5 else 'SLOW'}")


if __name__ == "__main__":
    main()
