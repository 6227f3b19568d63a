"""Benchmark: do the compiled copies of scipy's integrators earn their keep?  Each of the two (the
DOP853 of flexsc.spacecraft.fast, the RK45 of flexsc.structures.spin_ramp_fast; their tableaus in
flexsc.core.tableaus) against the simplest alternative: the same compiled (numba) right-hand side
under plain ``scipy.integrate.solve_ivp``, on the same problems, in the same run.

1. the slews of the shaping stage (default config, book parameter set, book 5.3-5.4: 20 s slew
   + 20 s settle on the nominal plant, every shaper of ``shaping.shapers``), DOP853 interval by
   interval (the torque jumps at each interval edge, as ``shaping.slew._integrate``): the nominal
   torque table's motion under the prescribed platform acceleration (sampled at the Chebyshev
   nodes of every interval), and the slew under its Chebyshev torque (sampled every
   ``shaping.solver.output_step``);
2. the spin ramp of book 4.3.2.3 (``smart_beam.ramp``, 50 s, RK45), open loop, invariable and
   scheduled PPF.  The PPF schedule is read from results/control/ppf_schedule.h5 under
   --workdir, or designed first (``stages.smart_beam_ramp.ppf_schedule_data``, the DE on the grid).

For each case: seconds of both (best of --repeat), the ratio (solve_ivp + njit rhs / compiled),
the evaluation counts of both (the copies take scipy's steps; the counts may still part by a few
when rounding, loops in the copies against BLAS dot products in scipy, flips the acceptance of one
step) and the largest difference of the outputs relative to the tolerance, max over outputs of
|x_c - x_s| / (atol + rtol peak|x_s|), which must be below 1 (checked).  The outputs are the
states of the slews and the tip displacements v, w, theta_x of the spin ramp (what the
artefacts hold; the velocities of the highest modes of the ramp carry a larger share of the
global error of the two step sequences).  Compilation is excluded (each path runs once before
timing).

Run:  python tests/benchmarks/bench_compiled_integrators.py [--workdir DIR] [--repeat 3]
"""
import argparse
import sys
import time
from pathlib import Path

import numpy as np
import yaml
from numba import njit
from scipy.integrate import solve_ivp
from threadpoolctl import threadpool_limits

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.core.errors import check_solve_ivp  # noqa: E402
from flexsc.shaping import slew  # noqa: E402
from flexsc.spacecraft import fast  # noqa: E402
from flexsc.spacecraft.dynamics import integrate_compiled  # noqa: E402
from flexsc.stages.shaping import design_from_config, maneuver_from_config  # noqa: E402
from flexsc.stages.spacecraft import book_model_from_config  # noqa: E402
from flexsc.structures import spin_ramp  # noqa: E402
from flexsc.structures import spin_ramp_fast as ramp_fast  # noqa: E402
from timing import best_of  # noqa: E402  (tests/benchmarks/timing.py, beside this script)


@njit
def _spacecraft_rhs(t, x, fo, g0, rate, mode, coef, tdt, tend, F, Gm, KW, fc, g10, lam2, cd, ws):
    """fast._f as a solve_ivp right-hand side (a new array per call)."""
    out = np.empty_like(x)
    fast._f(t, x, out, fo, g0, rate, mode, coef, tdt, tend, F, Gm, KW, fc, g10, lam2, cd, ws)
    return out


@njit
def _ramp_rhs(t, y, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs, Ct, Kt, kc, cc, g, f):
    """spin_ramp_fast._rhs as a solve_ivp right-hand side (a new array per call)."""
    out = np.empty_like(y)
    ramp_fast._rhs(t, y, out, Om_end, t_ramp, Minv, Gm, K0, KO, Dg, Ds, Pg, W, Gt, zc, Ba, Cs, Ct, Kt, kc, cc, g, f)
    return out


def _tol_ratio(Xc, Xs, rtol, atol):
    """max over states of max_t |Xc - Xs| / (atol + rtol max_t |Xs|)."""
    Xc, Xs = np.asarray(Xc), np.asarray(Xs)
    return float((np.abs(Xc - Xs).max(axis=0) / (atol + rtol * np.abs(Xs).max(axis=0))).max())


HEAD = (f"{'case':50s} {'compiled s':>10s} {'ivp+njit s':>10s} {'ratio':>7s} {'nfev comp':>9s} "
        f"{'nfev ivp':>9s} {'diff/tol':>9s}")
RATIOS = []


def _row(label, tc, ts, nc, ns, d):
    RATIOS.append((label, ts / tc, d))
    print(f"{label:50s} {tc:10.4f} {ts:10.3f} {ts / tc:7.1f} {nc:9d} {ns:9d} {d:9.1e}", flush=True)


def slews(cfg, repeat):
    """Section 1 (module docstring)."""
    model = book_model_from_config(cfg["spacecraft"])
    sh = cfg["shaping"]
    so = sh["solver"]
    rtol, atol = so["rtol"], so["atol"]
    man = maneuver_from_config(sh)
    settle = sh["maneuver"]["settle"]
    arrs = model.fast_arrays()
    ws = np.empty(fast.work_size(arrs[0], arrs[5]))           # as fast._segment's
    x0 = np.concatenate([[1.0, 0.0, 0.0, 0.0], np.zeros(3 + 2 * model.N)])
    nodes = np.cos(np.pi * (np.arange(slew.N_CHEB) + 0.5) / slew.N_CHEB)
    ts_nodes = np.sort(np.array([(k + (nodes + 1) / 2) * man.dt for k in range(man.n_intervals)]).ravel())
    edges_table = np.r_[np.arange(man.n_intervals + 1) * man.dt]
    t_end = man.duration + settle
    t_out = np.arange(0.0, t_end + 0.5 * so["output_step"], so["output_step"])
    t_out = t_out[t_out <= t_end + 1e-12]
    edges_slew = np.r_[edges_table, t_end]
    print(f"\n1. slews (book parameter set): {man.duration:g} s maneuver + {settle:g} s settle, "
          f"{man.n_intervals} intervals, DOP853, rtol {rtol}, atol {atol}")
    print(HEAD)

    def via_solve_ivp(mode, coef, tend, edges, t_out):
        def f(t, x):
            return _spacecraft_rhs(t, x, 1.0, man.gamma0, man.wing_rate, mode, coef, man.dt, tend, *arrs, ws)
        return slew._integrate(f, x0, edges, t_out, rtol, atol)

    for shaper in sh["shapers"]:
        chi, _ = slew.design_profile(model, man, shaper, design_from_config(sh))
        a_tab, _ = slew._accel_table(chi, man)
        table = slew.flexible_torque_table(model, chi, man, rtol, atol, backend="fast")
        cases = (("prescribed", a_tab, fast.PRESCRIBED, np.ascontiguousarray(a_tab[:, None, :]), np.inf,
                  edges_table, ts_nodes, f"{shaper}: torque table motion (prescribed a)"),
                 ("chebyshev", table, fast.CHEBYSHEV, np.ascontiguousarray(table), man.duration,
                  edges_slew, t_out, f"{shaper}: slew + settle (Chebyshev torque)"))
        for torque, tab, mode, coef, tend, edges, tt, label in cases:
            kw = dict(order=1, gamma0=man.gamma0, rate=man.wing_rate, x0=x0, edges=edges, t_out=tt, rtol=rtol,
                      atol=atol, torque=torque, table=tab, interval=man.dt)
            if torque == "chebyshev":
                kw["torque_end"] = man.duration
            via_solve_ivp(mode, coef, tend, edges, tt[:2])          # compile the wrapper
            (Xc, _, nc), tc = best_of(lambda kw=kw: integrate_compiled(model, **kw), repeat)
            (Xs, _, ns), tsv = best_of(lambda mode=mode, coef=coef, tend=tend, edges=edges, tt=tt:
                                      via_solve_ivp(mode, coef, tend, edges, tt), repeat)
            _row(label, tc, tsv, nc, ns, _tol_ratio(Xc, Xs, rtol, atol))


def _schedule(cfg, workdir):
    art = Path(workdir) / "results" / "control" / "ppf_schedule.h5"
    if art.exists():
        from flexsc.io.artefacts import load
        s = load(art)
        return {k: np.asarray(s[k]) for k in ("Omega", "frequency", "G")}, str(art)
    from flexsc.stages import smart_beam_ramp as st
    t = time.perf_counter()
    data, _ = st.ppf_schedule_data(cfg)
    return {k: data[k].value for k in ("Omega", "frequency", "G")}, f"designed in {time.perf_counter() - t:.0f} s"


def spin_ramps(cfg, workdir, repeat):
    """Section 2 (module docstring)."""
    from flexsc.stages import smart_beam_ramp as st

    sb = cfg["smart_beam"]
    p, rp = sb["ppf"], sb["ramp"]
    sched, where = _schedule(sb, workdir)
    beam, D, rr, acts, sens, Ba, Cs, t, q0, tip = st._ramp_setup(sb)
    grid, W, G = sched["Omega"], sched["frequency"], sched["G"]
    damping = st._ramp_damping(beam, rr, p, grid)
    Om, _ = spin_ramp.ramp(rp["Omega_end"], rp["t_ramp"])
    rtol, atol = rp["rtol"], rp["atol"] * rp["tip_w0"]
    print(f"\n2. spin ramp (book 4.3.2.3): {rp['t_end']:g} s, {t.size} output times, {rr.n} real modes, RK45, "
          f"rtol {rtol}, atol {atol:g}; PPF schedule: {where}")
    print(HEAD)
    eta0 = np.linalg.lstsq(rr.Phi0, q0, rcond=None)[0]
    laws = {"open": None, "invariable": spin_ramp.PPFSchedule.invariable(W, G, p["zeta_c"]),
            "variable": spin_ramp.PPFSchedule(grid, W, G, p["zeta_c"])}
    for name, law in laws.items():
        nf = 0 if law is None else len(law(0.0)[0])
        y0 = np.concatenate([eta0, np.zeros(rr.n), np.zeros(2 * nf)])
        args = spin_ramp._fast_args(rr, Om, Ba, Cs, law, nf, damping)
        n = rr.n
        work = (np.empty((n, n)), np.empty((n, n)), np.empty(nf), np.empty(nf), np.empty(nf), np.empty(n))

        # the loop's values are bound as defaults (each case's closures see their own law)
        def f(tt, y, args=args, work=work):
            return _ramp_rhs(tt, y, *args, *work)

        def via_solve_ivp(te, f=f, y0=y0):
            sol = solve_ivp(f, (te[0], te[-1]), y0, t_eval=te, rtol=rtol, atol=atol, method="RK45")
            check_solve_ivp(sol, "spin ramp (RK45, njit rhs)", t_end=te[-1])
            return sol.y.T, sol.nfev

        def compiled(te, y0=y0, args=args):
            Y, nfev, status = ramp_fast.rk45(te, y0, float(rtol), float(atol), *args)
            assert status == 0
            return Y, nfev

        via_solve_ivp(t[:3])
        compiled(t[:3])
        (Yc, nc), tc = best_of(lambda: compiled(t), repeat)
        (Ys, ns), tsv = best_of(lambda: via_solve_ivp(t), repeat)
        tip_c, tip_s = (Y[:, :n] @ rr.Phi0[tip].T for Y in (Yc, Ys))
        _row(f"spin ramp RK45 ({name}), tip v, w, theta_x", tc, tsv, nc, ns, _tol_ratio(tip_c, tip_s, rtol, atol))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workdir", default=".", help="where results/control/ppf_schedule.h5 may be")
    ap.add_argument("--repeat", type=int, default=3, help="best of N for both paths")
    args = ap.parse_args()
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    with threadpool_limits(limits=1, user_api="blas"):
        print("ratio = (solve_ivp + njit right-hand side) s / compiled integrator s; diff/tol = max over the "
              "outputs of |x_compiled - x_solve_ivp| / (atol + rtol peak), must be < 1")
        slews(cfg, args.repeat)
        spin_ramps(cfg, args.workdir, args.repeat)
    worst = min(RATIOS, key=lambda r: r[1])
    print(f"\nsmallest ratio {worst[1]:.1f} ({worst[0]}); largest diff/tol {max(r[2] for r in RATIOS):.1e}")
    bad = [r for r in RATIOS if not r[2] < 1.0]
    assert not bad, f"solutions differ by more than the tolerance: {bad}"
    if worst[1] <= 1.0:
        print("the compiled copies do NOT beat solve_ivp with an njit right-hand side on every case")


if __name__ == "__main__":
    main()
