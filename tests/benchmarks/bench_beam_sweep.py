"""Benchmark: spin sweep of Example III (50 elements, 101 spin speeds, 10 lowest modes).

Times the workflow's sparse sweep (one sparse LU of the quadratic pencil per speed,
shift-invert Arnoldi, warm starts, vectorised assembly) against a dense
scipy.linalg.eig of the full first-order pencil (Eq 2.50-2.51, left and right vectors) at
every speed, in the same process, and prints both times, the ratio and the largest
frequency difference.  Run:  python tests/benchmarks/bench_beam_sweep.py [--speeds N]
"""
import argparse
import sys
import time
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "workflow"))

from flexsc.fe.beam import BeamSection, assemble, build_mesh, omega0  # noqa: E402
from flexsc.modal.complex_modes import dense_complex_modes  # noqa: E402
from flexsc.modal.spin_sweep import spin_sweep  # noqa: E402

EXAMPLE_III = BeamSection(EI_y=185.5, EI_z=1670.0, GJ=0.022, EGamma=0.057, I_s=6.739e-5, m=0.1134, e_y=0.0218)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=int, default=101)
    ap.add_argument("--modes", type=int, default=10)
    ap.add_argument("--elements", type=int, default=50)
    ap.add_argument("--repeat", type=int, default=3, help="best of N for the sparse sweep")
    args = ap.parse_args()
    L = 5.91
    w0 = omega0(EXAMPLE_III, L)
    star = np.linspace(0.0, 1.0, args.speeds)

    t = time.perf_counter()
    mats = assemble(build_mesh(EXAMPLE_III, L, args.elements))
    t_asm = time.perf_counter() - t

    best = np.inf
    for _ in range(args.repeat):
        t = time.perf_counter()
        sweep = spin_sweep(mats, star * w0, args.modes)
        best = min(best, time.perf_counter() - t)

    t = time.perf_counter()
    dense = np.empty((star.size, args.modes))
    with threadpool_limits(limits=None):
        for j, s in enumerate(star):
            dense[j] = np.sort(dense_complex_modes(*mats.at_spin(s * w0), args.modes).frequency)
    t_dense = time.perf_counter() - t

    diff = np.max(np.abs(np.sort(sweep.frequency, axis=1) / dense - 1))
    print(f"Example III, {args.elements} elements ({mats.M.shape[0]} DOF, first-order size {2 * mats.M.shape[0]}), "
          f"{args.speeds} spin speeds, {args.modes} modes")
    print(f"assembly            {t_asm * 1e3:9.2f} ms")
    print(f"sparse sweep        {best:9.3f} s   ({best / args.speeds * 1e3:.2f} ms per speed, best of {args.repeat})")
    print(f"dense eig baseline  {t_dense:9.3f} s   ({t_dense / args.speeds * 1e3:.2f} ms per speed)")
    print(f"speed-up            {t_dense / best:9.1f} x")
    print(f"max |f_sparse/f_dense - 1| = {diff:.2e}")


if __name__ == "__main__":
    main()
