"""Benchmark: the H-infinity attitude stage of book 6.2 on one core: the hub-plate model, each
design (hub-plate DGKF + SLICOT checks, spacecraft DGKF, robust small-gain design, the frozen
grid) and each closed-loop simulation, timed separately.  Run:
    python tests/benchmarks/bench_attitude_hinf.py
"""
import sys
import time
from pathlib import Path

import numpy as np
import yaml
from threadpoolctl import threadpool_limits

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.control import hinf as H  # noqa: E402
from flexsc.stages.spacecraft import book_model_from_config  # noqa: E402
from flexsc.stages import attitude_hinf as st  # noqa: E402
from flexsc.stages import hub_plate as hstage  # noqa: E402


def timed(label, f, rows):
    t0 = time.perf_counter()
    out = f()
    dt = time.perf_counter() - t0
    rows.append((label, dt))
    print(f"{label:48s} {dt:8.3f} s", flush=True)
    return out


def main() -> None:
    cfg_all = yaml.safe_load(open(ROOT / "config" / "config.yaml"))
    cfg = cfg_all["attitude_hinf"]
    rows = []
    with threadpool_limits(limits=1, user_api="blas"):
        hp, _ = timed("hub-plate FE model (mesh, modes, r0)", lambda: hstage.build(cfg_all["hub_plate"]), rows)
        c = cfg["hub_plate"]
        hp = hp.truncated(c["n_modes"])   # the plate's damping: hub_plate.damping_ratio
        P0 = st._plant(hp.J_total, hp.D, hp.omega, hp.zeta, c["weights"], tip=hp.tip[None])
        dh = timed("design hinf_hub_plate (DGKF + SLICOT checks + SF)",
                   lambda: st.design_constant(P0, cfg, c["hinfsyn_initial_level"]), rows)
        timed("sim hinf_hub_plate (slew)",
              lambda: st.simulate_hub_plate(hp, dh["K"], c, slew_deg=c["slew_deg"], tol=cfg["tolerances"]), rows)
        cd = {**c, "duration": c["disturbance"]["duration"]}
        timed("sim hinf_hub_plate (disturbance)",
              lambda: st.simulate_hub_plate(hp, dh["K"], cd, slew_deg=0.0, disturbance=c["disturbance"],
                                            tol=cfg["tolerances"]), rows)
        s = cfg["spacecraft"]
        model = book_model_from_config(cfg_all["spacecraft"])
        model.zeta = np.full(model.N, s["damping_ratio"])
        co = model.coefficients(np.radians(s["gamma_nominal_deg"]), False)
        P0s = st._plant(co["J"], co["D"], model.omega, s["damping_ratio"], s["weights"])
        ds = timed("design hinf_spacecraft (DGKF + SLICOT checks + SF)",
                   lambda: st.design_constant(P0s, cfg, s["hinfsyn_initial_level"]), rows)
        dr = timed("design hinf_spacecraft_tv (robust, small gain)", lambda: st.design_robust(model, cfg, s), rows)

        def P_of(g):
            cc = model.coefficients(g, False)
            return H.regularise(st._plant(cc["J"], cc["D"], model.omega, s["damping_ratio"], s["weights"]),
                                cfg["epsilon"])

        timed("frozen grid, both designs", lambda: [st.frozen_grid(model, K, s, P_of) for K in (dr["K"], ds["K"])],
              rows)
        timed("sim hinf_spacecraft (wings held)",
              lambda: st.simulate_spacecraft(model, ds["K"], s, wing_rate_dps=0.0, gamma0_deg=s["gamma_nominal_deg"],
                                             tol=cfg["tolerances"]), rows)
        kw = dict(wing_rate_dps=s["wing_rate_dps"], gamma0_deg=s["gamma0_deg"], tol=cfg["tolerances"],
                  disturbance=s["disturbance"])
        timed("sim hinf_spacecraft_tv (robust design)", lambda: st.simulate_spacecraft(model, dr["K"], s, **kw), rows)
        timed("sim hinf_spacecraft_tv (nominal design)", lambda: st.simulate_spacecraft(model, ds["K"], s, **kw), rows)
    print(f"{'total':48s} {sum(t for _, t in rows):8.3f} s")


if __name__ == "__main__":
    main()
