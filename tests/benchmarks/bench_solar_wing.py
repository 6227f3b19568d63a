"""Benchmark: solar wing assembly, cantilever modes, calibration evaluations and a 21-point spin
sweep (10 modes), Omega* = 0..0.5.

Times, in the same process, each fast path of the workflow against its baseline and prints
both, the ratio and the largest difference:

- cantilever modes: the banded symmetric shift-invert (``structures.solar_wing.cantilever_modes``)
  against ARPACK's generalized shift-invert mode with SuperLU (what it replaced);
- one calibration evaluation (``structures.wing_calibration.evaluate``: assembly, 14 modes,
  classification, mass properties) on the study's 6 x 6 mesh, a new geometry each time;
- the spin sweep with the wing's pencil LU options (``PENCIL_LU_OPTIONS``) against SuperLU's
  defaults, and against a dense eigen-decomposition of the full first-order system
  (``flexsc.modal.complex_modes.dense_complex_modes``) at ``--dense-speeds`` speeds.

Run:  python tests/benchmarks/bench_solar_wing.py [--speeds N] [--dense-speeds N] [--mesh N]
"""
import argparse
import copy
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import scipy.sparse.linalg as spla
import yaml
from threadpoolctl import threadpool_limits

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.structures import solar_wing as sw  # noqa: E402
from flexsc.structures import wing_calibration as wc  # noqa: E402
from flexsc.stages.solar_wing import targets_from_config, wing_params_from_config  # noqa: E402
from flexsc.modal.complex_modes import dense_complex_modes  # noqa: E402
from flexsc.modal.spin_sweep import spin_sweep  # noqa: E402


def best_of(n, fn, *a, **k):
    best, out = np.inf, None
    for _ in range(n):
        t = time.perf_counter()
        out = fn(*a, **k)
        best = min(best, time.perf_counter() - t)
    return best, out


def reference_cantilever_modes(mats, n):
    """The baseline: eigsh's generalized shift-invert mode (SuperLU of K0 - sigma M)."""
    lam, _ = spla.eigsh(mats.K0, k=n, M=mats.M, sigma=-1e-2, which="LM", v0=np.ones(mats.M.shape[0]))
    return np.sqrt(np.sort(lam)) / (2 * np.pi)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=int, default=21)
    ap.add_argument("--modes", type=int, default=10)
    ap.add_argument("--dense-speeds", type=int, default=0,
                    help="speeds of the dense baseline (its time is scaled to --speeds; one dense "
                         "eig of the default mesh's first-order system takes ~1 h, of the N = 6 mesh "
                         "~15 s; default 0: not run)")
    ap.add_argument("--mesh", type=int, default=None,
                    help="n_span = n_width_inner = N, n_arm = N + N//3 instead of the config's mesh")
    ap.add_argument("--repeat", type=int, default=3, help="best of N")
    args = ap.parse_args()
    with open(ROOT / "config" / "config.yaml") as f:
        cfg = yaml.safe_load(f)
    wing = cfg["solar_wing"]
    if args.mesh:
        wing["mesh"] = {"n_span": args.mesh, "n_width_inner": args.mesh, "n_width_outer": 1,
                        "n_arm": args.mesh + args.mesh // 3}
    star = np.linspace(0.0, 0.5, args.speeds)
    r = args.repeat

    with threadpool_limits(limits=1, user_api="blas"):        # as in a rule job
        params = wing_params_from_config(wing)
        mesh = sw.build_mesh(params)
        t_asm, mats = best_of(r, lambda: sw.assemble(sw.build_mesh(params)))
        print(f"solar wing: {mesh.n_nodes} nodes, {mats.M.shape[0]} free DOF (first-order size "
              f"{2 * mats.M.shape[0]}), {args.speeds} spin speeds, {args.modes} modes")
        print(f"assembly                        {t_asm * 1e3:9.1f} ms")

        t_new, (f_new, _) = best_of(r, sw.cantilever_modes, mats, 16)
        t_ref, f_ref = best_of(r, reference_cantilever_modes, mats, 16)
        print(f"cantilever modes (16), banded   {t_new * 1e3:9.1f} ms   eigsh/SuperLU {t_ref * 1e3:7.1f} ms   "
              f"x{t_ref / t_new:4.1f}   max |df/f| {np.max(np.abs(f_new / f_ref - 1)):.1e}")

        study = copy.deepcopy(wing)
        study["mesh"].update(cfg["solar_wing_study"]["mesh"])
        sp, targets = wing_params_from_config(study), targets_from_config(study)
        g0 = sp.geometry
        geos = [replace(g0, panel_thickness=g0.panel_thickness * (1 + 1e-4 * k),
                        yoke_length=g0.yoke_length * (1 + 1e-4 * k)) for k in range(20)]
        t = time.perf_counter()
        for g in geos:
            wc.evaluate(replace(sp, geometry=g), targets)
        t_eval = (time.perf_counter() - t) / len(geos)
        print(f"calibration evaluation, 6 x 6   {t_eval * 1e3:9.1f} ms   (218 of them in the study's re-fit)")

        f0 = sw.cantilever_modes(mats, 1)[0]
        w10 = 2 * np.pi * f0[0]
        tol = wing["modal"].get("tol", 1e-8)
        t_fast, fast = best_of(r, spin_sweep, mats, star * w10, args.modes, tol=tol,
                               lu_options=sw.PENCIL_LU_OPTIONS, omega_lowest=w10)
        t_def, default = best_of(1, spin_sweep, mats, star * w10, args.modes, tol=tol)
        diff = np.nanmax(np.abs(fast.frequency / default.frequency - 1))
        print(f"spin sweep, wing LU options     {t_fast:9.3f} s    SuperLU defaults {t_def:6.3f} s   "
              f"x{t_def / t_fast:4.1f}   max |df/f| {diff:.1e}")
        print(f"assembly + modes + sweep        {t_asm + t_new + t_fast:9.3f} s    (target < 5 s)")

    if args.dense_speeds < 1:
        return
    idx = np.linspace(args.speeds - 1, 0, args.dense_speeds).round().astype(int)
    t = time.perf_counter()
    dense = np.empty((idx.size, args.modes))
    with threadpool_limits(limits=None):
        for j, k in enumerate(idx):
            dense[j] = np.sort(dense_complex_modes(*mats.at_spin(star[k] * w10), args.modes).frequency)
    t_dense = (time.perf_counter() - t) * args.speeds / idx.size
    diff = np.max(np.abs(np.sort(fast.frequency[idx], axis=1) / dense - 1))
    print(f"dense eig baseline              {t_dense:9.3f} s    ({t_dense / args.speeds:.2f} s per speed, "
          f"measured on {idx.size} speeds)   x{t_dense / t_fast:.1f}   max |f_sparse/f_dense - 1| = {diff:.2e}")


if __name__ == "__main__":
    main()
