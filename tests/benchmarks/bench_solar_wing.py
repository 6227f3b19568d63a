"""Benchmark: solar wing assembly and a 21-point spin sweep (10 modes), Omega* = 0..0.5.

Times the workflow's path (vectorised sparse assembly, one sparse LU of the quadratic
pencil per speed, shift-invert Arnoldi with warm starts: flexsc.spin_sweep) against a dense
eigen-decomposition of the full first-order system (flexsc.complex_modes.dense_complex_modes)
at every speed, in the same process, and prints both, the ratio and the largest frequency
difference.  Run:  python tests/benchmarks/bench_solar_wing.py [--speeds N] [--dense-speeds N]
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

from flexsc.structures import solar_wing as sw  # noqa: E402
from flexsc.modal.complex_modes import dense_complex_modes  # noqa: E402
from flexsc.modal.spin_sweep import spin_sweep  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=int, default=21)
    ap.add_argument("--modes", type=int, default=10)
    ap.add_argument("--dense-speeds", type=int, default=1,
                    help="speeds of the dense baseline (its time is scaled to --speeds; one dense "
                         "eig of the default mesh's first-order system takes minutes)")
    ap.add_argument("--mesh", type=int, default=None,
                    help="n_span = n_width_inner = N, n_arm = N + N//3 instead of the config's mesh")
    ap.add_argument("--repeat", type=int, default=3, help="best of N for the sparse path")
    args = ap.parse_args()
    with open(ROOT / "config" / "config.yaml") as f:
        wing = yaml.safe_load(f)["solar_wing"]
    if args.mesh:
        wing["mesh"] = {"n_span": args.mesh, "n_width_inner": args.mesh, "n_width_outer": 1,
                        "n_arm": args.mesh + args.mesh // 3}
    star = np.linspace(0.0, 0.5, args.speeds)

    best, best_asm = np.inf, np.inf
    for _ in range(args.repeat):
        t = time.perf_counter()
        mesh = sw.wing_from_config(wing)
        mats = sw.assemble(mesh)
        t_asm = time.perf_counter() - t
        f0, _ = sw.cantilever_modes(mats, 1)
        w10 = 2 * np.pi * f0[0]
        sweep = spin_sweep(mats, star * w10, args.modes, tol=wing["modal"].get("tol", 1e-8))
        best = min(best, time.perf_counter() - t)
        best_asm = min(best_asm, t_asm)

    print(f"solar wing: {mesh.n_nodes} nodes, {mats.M.shape[0]} free DOF, sparse sweep {best:.3f} s; "
          "dense baseline running ...", flush=True)
    if args.dense_speeds < 1:
        return
    idx = np.linspace(args.speeds - 1, 0, args.dense_speeds).round().astype(int)
    t = time.perf_counter()
    dense = np.empty((idx.size, args.modes))
    with threadpool_limits(limits=None):
        for j, k in enumerate(idx):
            dense[j] = np.sort(dense_complex_modes(*mats.at_spin(star[k] * w10), args.modes).frequency)
    t_dense = (time.perf_counter() - t) * args.speeds / idx.size

    diff = np.max(np.abs(np.sort(sweep.frequency[idx], axis=1) / dense - 1))
    print(f"solar wing: {mesh.n_nodes} nodes, {mats.M.shape[0]} free DOF (first-order size {2 * mats.M.shape[0]}), "
          f"{args.speeds} spin speeds, {args.modes} modes")
    print(f"assembly                   {best_asm * 1e3:9.1f} ms")
    print(f"assembly + sparse sweep    {best:9.3f} s   (best of {args.repeat}; target < 5 s)")
    print(f"dense eig baseline         {t_dense:9.3f} s   ({t_dense / args.speeds:.2f} s per speed, "
          f"measured on {idx.size} speeds)")
    print(f"speed-up                   {t_dense / best:9.1f} x")
    print(f"max |f_sparse/f_dense - 1| = {diff:.2e}")


if __name__ == "__main__":
    main()
