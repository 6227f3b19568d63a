"""Benchmark: variable-amplitude shaper optimisations and slew-simulation throughput.

Prints the time of each VA design (ZV, ZVD, ZVDD; default config: 100 intervals, three
modes), beside the same problem with SLSQP's finite-difference Jacobians (the baseline),
and the sweep's throughput (40 s slews per second per core) with today's integration
(``backend="reference"``, the stage functions) and the compiled one (``backend="fast"`` of
flexsc.shaping.slew; first call compiles or loads numba's cache, excluded).
Run:  python tests/benchmarks/bench_shaping.py [--sims N]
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

from flexsc.shaping import shapers as sh  # noqa: E402
from flexsc.stages import shaping as st  # noqa: E402
from flexsc.shaping import slew  # noqa: E402
from flexsc.stages.spacecraft import book_model_from_config  # noqa: E402
from flexsc.spacecraft.kinematics import quat_conjugate, quat_multiply  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sims", type=int, default=2, help="slews for the throughput figure")
    args = ap.parse_args()
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    sc = cfg["shaping"]
    model = book_model_from_config(cfg["spacecraft"])
    man = st.maneuver_from_config(sc)
    design = st.design_from_config(sc)
    with threadpool_limits(limits=1, user_api="blas"):
        for shaper in ("zv", "zvd", "zvdd"):
            t = time.perf_counter()
            chi, res = slew.design_profile(model, man, shaper, design)
            dt = time.perf_counter() - t
            # baseline: same problem, Jacobians by finite differences inside SLSQP
            t = time.perf_counter()
            p = sh.VAProblem(duration=man.duration, n_intervals=man.n_intervals, a0=man.a0, q_target=man.q_target,
                             coupling=lambda tt: model.fast_coefficients(man.gamma(tt)[0])[1],
                             omegas=model.omega[:3], zetas=np.zeros(3), order=slew.ORDERS[shaper])
            base = _solve_fd(p)
            dtb = time.perf_counter() - t
            print(f"{shaper:5s} design {dt:7.3f} s ({res.iterations} SQP iterations, success {res.success});"
                  f"  finite-difference baseline {dtb:7.3f} s ({base.nit} it.);  ratio {dtb / dt:5.1f} x")
        chi, _ = slew.design_profile(model, man, "zv", design)
        t = time.perf_counter()
        table = st.torque_table(model, sc, chi)
        t_tab = time.perf_counter() - t
        t = time.perf_counter()
        for k in range(args.sims):
            st.simulate_perturbations(model, sc, table, [(5.0 * k, 0.0)])
        t_sim = (time.perf_counter() - t) / args.sims
        # compiled backend: same table and slews
        so = sc["solver"]
        slew.flexible_torque_table(model, chi, man, so["rtol"], so["atol"], backend="fast")   # warm-up
        t = time.perf_counter()
        table_f = slew.flexible_torque_table(model, chi, man, so["rtol"], so["atol"], backend="fast")
        t_tab_f = time.perf_counter() - t
        tau = slew.chebyshev_torque(table_f, man)
        t = time.perf_counter()
        for k in range(args.sims):
            slew.simulate_slew(slew.plant(model, 0.05 * k, 0.0), tau, man, sc["maneuver"]["settle"], so["rtol"],
                               so["atol"], so["output_step"], backend="fast")
        t_sim_f = (time.perf_counter() - t) / args.sims
    print(f"torque table (nominal inverse dynamics) {t_tab:.2f} s; compiled backend {t_tab_f:.3f} s "
          f"(ratio {t_tab / t_tab_f:.0f} x, max difference {np.abs(table_f - table).max():.2e} N m)")
    print(f"slew simulation {t_sim:.2f} s each: {1.0 / t_sim:.3f} simulations per second per core; compiled "
          f"backend {t_sim_f:.3f} s each: {1.0 / t_sim_f:.1f} per second per core (ratio {t_sim / t_sim_f:.0f} x)")


def _solve_fd(p):
    """The SQP of solve_va_shaper with numerical Jacobians for the nonlinear constraint."""
    from scipy.optimize import minimize
    n = p.n_intervals
    G, _, _ = sh._vibration_constraints(p)
    rate_rows = np.kron(np.diag(p.a0) * p.dt, np.ones((1, n)))
    A = np.vstack([G, rate_rows / np.linalg.norm(rate_rows, axis=1, keepdims=True)])
    _, sv, Vt = np.linalg.svd(A, full_matrices=False)
    A = Vt[: int(np.sum(sv > 1e-10 * sv[0]))]
    qt = quat_conjugate(p.q_target)
    Lq = np.array([quat_multiply(qt, e)[1:] for e in np.eye(4)]).T
    att = lambda x: Lq @ sh.propagate_quaternion(sh._rates(x.reshape(3, n), p), p.dt, p.q0)  # noqa: E731
    obj = lambda x: float(np.sum((x.reshape(3, n) - x.reshape(3, n).mean(axis=1, keepdims=True)) ** 2)) / n  # noqa: E731
    x0 = np.concatenate([np.r_[np.ones(n // 2), -np.ones(n - n // 2)]] * 3)
    return minimize(obj, x0, constraints=[{"type": "eq", "fun": lambda x: A @ x, "jac": lambda x: A},
                                          {"type": "eq", "fun": att}], method="SLSQP",
                    options={"ftol": 1e-10, "maxiter": 300})


if __name__ == "__main__":
    main()
