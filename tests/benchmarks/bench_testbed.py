"""Benchmark: every run of the testbed twin (book 7.3-7.4) timed against its simulated duration,
at the configured controller rate and, for one SMC + PPF run, at 1 kHz.  The plant is the
hub-plate of the config (flexsc.structures.hub_plate) with the MFC patches of coupling.patches.
Run:  python tests/benchmarks/bench_testbed.py
"""
import sys
import time
from pathlib import Path

import yaml
from threadpoolctl import threadpool_limits

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.stages import coupling as stc  # noqa: E402
from flexsc.stages import testbed as st  # noqa: E402
from flexsc.structures import hub_plate as H  # noqa: E402
from flexsc.structures import piezo_plate as pp  # noqa: E402


def plant(cfg):
    c = cfg["hub_plate"]
    p = c["plate"]
    spec = H.PlateSpec(length=p["length"], width=p["width"], thickness=p["thickness"], E=p["E"], nu=p["nu"],
                       rho=p["rho"])
    hp, d = H.build_hub_plate(spec, c["mesh"]["n_length"], c["mesh"]["n_width"], J_hub=c["hub_inertia"],
                              J_yoke=c["yoke_inertia"], J_target=c["target_total_inertia"],
                              r0_bracket=tuple(c["r0_bracket"]), n_modes=c["n_modes"], n_eig=c["n_eig"],
                              zeta=c["damping_ratio"], x_gauge=c["gauge_x"])
    Phi = d["Phi_all"][:, d["keep"]]
    pm = pp.plate_modes_from_fe(d["mesh"].xyz[:, :2], -Phi[2::6], hp.omega, hp.D, hp.tip, hp.root_strain,
                                p["thickness"], d["r0"], hp.J_total, hp.zeta)
    return stc.build_plant(cfg["coupling"], pm)


def main() -> None:
    cfg = yaml.safe_load(open(ROOT / "config" / "config.yaml"))
    tb = cfg["testbed"]
    pl = plant(cfg)
    print(f"{'case':<22}{'rate Hz':>9}{'simulated s':>13}{'wall s':>9}{'wall/sim':>10}")
    runs = [(c, tb) for c in tb["cases"]]
    fast = {**tb, "sample_rate_hz": 1000.0}
    runs.append(("smc_ppf", fast))
    with threadpool_limits(limits=1, user_api="blas"):
        for case, c in runs:
            t0 = time.perf_counter()
            st.run_case(c, pl, case)
            wall = time.perf_counter() - t0
            T = c["cases"][case]["t_end"]
            label = case + (" (ideal)" if c["cases"][case].get("ideal") else "")
            print(f"{label:<22}{c['sample_rate_hz']:>9g}{T:>13.1f}{wall:>9.2f}{wall / T:>10.3f}")


if __name__ == "__main__":
    main()
