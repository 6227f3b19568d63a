"""Benchmark: the exact zero-order-hold simulation (flexsc.control.lti_sim.simulate_lti), its
compiled step recursion against numpy's step-by-step recursion in the same run.

The sizes are those of the 7.4 first-swing study (rule testbed_ppf_first_swing: the hub-free
loop 6.65 with 4 plate modes and 4 PPF filters, 18 real states, driven by a 60 s torque record at
1 kHz, 60 000 steps) and of the chapter-4 smart-beam responses (6 complex modal states plus a
PPF, 2000 steps).  A random stable system of each size; per case the wall seconds of both (the
least of --repeat, after one call that compiles or loads the kernel), the ratio and the largest
difference of the states relative to their peak.

Run:  python tests/benchmarks/bench_lti_sim.py [--repeat 3]
"""
import argparse
import sys
import time
from functools import partial
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.control.lti_sim import simulate_lti, zoh  # noqa: E402
from timing import best_of  # noqa: E402


def numpy_recursion(A, B, z0, f, dt):
    """The baseline: the same exact step map, one numpy matrix-vector product per step."""
    Ad, Bd = zoh(A, B, dt)
    Z = np.empty((f.shape[0] + 1, A.shape[0]), dtype=np.result_type(Ad, Bd, z0, float))
    Z[0] = z0
    Bf = f @ Bd.T
    for k in range(f.shape[0]):
        Z[k + 1] = Ad @ Z[k] + Bf[k]
    return Z


def system(n, m, complex_state, rng):
    A = rng.standard_normal((n, n)) / np.sqrt(n)
    if complex_state:
        A = A + 1j * rng.standard_normal((n, n)) / np.sqrt(n)
    A -= (np.linalg.eigvals(A).real.max() + 0.5) * np.eye(n)
    return A, rng.standard_normal((n, m))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    t = time.perf_counter()
    simulate_lti(*system(2, 1, False, rng), np.zeros(2), np.zeros((2, 1)), 1e-3)
    simulate_lti(*system(2, 1, True, rng), np.zeros(2, complex), np.zeros((2, 1)), 1e-3)
    print(f"kernel compile or cache load: {time.perf_counter() - t:.2f} s")
    print(f"{'case':<34s} {'steps':>7s} {'numpy s':>9s} {'compiled s':>11s} {'ratio':>7s} {'max rel diff':>13s}")
    for name, n, m, cplx, steps, dt in (("first swing (18 real states)", 18, 1, False, 60_000, 1e-3),
                                         ("smart beam (6+2 complex states)", 8, 3, True, 2000, 0.05)):
        A, B = system(n, m, cplx, rng)
        z0 = np.zeros(n, complex if cplx else float)
        f = rng.standard_normal((steps, m))
        ref, t_ref = best_of(partial(numpy_recursion, A, B, z0, f, dt), args.repeat)
        out, t_fast = best_of(partial(simulate_lti, A, B, z0, f, dt), args.repeat)
        diff = np.abs(out - ref).max() / np.abs(ref).max()
        print(f"{name:<34s} {steps:>7d} {t_ref:>9.4f} {t_fast:>11.4f} {t_ref / t_fast:>7.1f} {diff:>13.2e}")


if __name__ == "__main__":
    main()
