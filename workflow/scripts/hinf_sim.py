"""Rules hinf_sim_hub_plate, hinf_sim_spacecraft, hinf_sim_spacecraft_tv: closed-loop
simulations of the H-infinity designs ([plant; controller] integrated together, torque within
the actuator limit) -> results/sim/hinf_<case>.h5 and results/attitude/metrics/hinf_<case>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np
import pandas as pd

from flexsc.control.metrics import metric_rows
from flexsc.io.artefacts import load, write_h5, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import attitude_hinf as stage
from flexsc.stages.spacecraft import model_from_artefact
from flexsc.structures.hub_plate import hub_plate_from_artefact

SIM_KEYS = ("t", "torque", "error", "rate", "theta", "target", "tip", "strain", "eta", "disturbance", "euler", "q",
            "gamma", "target_euler")


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = dict(p.cfg)
        kind = p.kind
        design = load(snakemake.input.design)
        K = stage.controller_from_h5(design)
        dsum = stage.design_summary(design)
        tol = cfg["tolerances"]
        data = {}
        if kind == "hub_plate":
            c = cfg["hub_plate"]
            # the plate's modal damping is the artefact's (hub_plate.damping_ratio)
            hp = hub_plate_from_artefact(load(snakemake.input.system)).truncated(int(c["n_modes"]))
            s = stage.simulate_hub_plate(hp, K, c, slew_deg=float(c["slew_deg"]), tol=tol)
            dist = dict(c["disturbance"])
            cd = {**c, "duration": dist["duration"]}
            sd = stage.simulate_hub_plate(hp, K, cd, slew_deg=0.0, disturbance=dist, tol=tol)
            log.info("slew %.2f s, disturbance %.2f s of CPU", s["time_s"], sd["time_s"])
            vals = stage.hub_plate_metrics(s, sd, dsum, float(c["slew_deg"]))
            data["slew"] = stage.sim_h5(s, SIM_KEYS)
            data["disturbance"] = stage.sim_h5(sd, SIM_KEYS)
        else:
            c = cfg["spacecraft"]
            model = model_from_artefact(load(snakemake.input.system))
            model.zeta = np.full(model.N, float(c["damping_ratio"]))   # the H-infinity cases' damping
            slew = stage.principal_slew_deg(c)
            if kind == "spacecraft":
                s = stage.simulate_spacecraft(model, K, c, wing_rate_dps=0.0, gamma0_deg=float(c["gamma_nominal_deg"]),
                                              tol=tol)
                vals = stage.spacecraft_metrics(s, dsum, slew)
                data["main"] = stage.sim_h5(s, SIM_KEYS)
                tsim = s["time_s"]
            else:
                grid = {"norm": np.asarray(design["frozen/robust/norm"]),
                        "abscissa": np.asarray(design["frozen/robust/abscissa"])}
                kw = dict(wing_rate_dps=float(c["wing_rate_dps"]), gamma0_deg=float(c["gamma0_deg"]), tol=tol,
                          disturbance=c["disturbance"])
                s = stage.simulate_spacecraft(model, K, c, **kw)
                sn = stage.simulate_spacecraft(model, stage.controller_from_h5(load(snakemake.input.nominal)), c, **kw)
                t_d = float(c["disturbance"]["start"])
                vals = stage.spacecraft_metrics(s, dsum, slew, grid, disturbance_start=t_d)
                vn = stage.spacecraft_metrics(sn, dsum, slew, disturbance_start=t_d)
                for k in ("settling_time_s", "final_error_deg", "peak_torque_Nm", "max_tip_displacement_mm",
                          "disturbance_peak_error_deg"):
                    vals[f"nominal_design_{k}"] = vn[k]
                data["main"] = stage.sim_h5(s, SIM_KEYS)
                data["nominal_design"] = stage.sim_h5(sn, SIM_KEYS)
                tsim = s["time_s"] + sn["time_s"]
            log.info("simulation CPU %.2f s", tsim)       # logged, not stored: an artefact holds no timing
        for k, (v, u) in vals.items():
            log.info("%s = %.6g %s", k, v, u)
        write_h5(snakemake.output.sim, data, config=cfg, attrs={"case": f"hinf_{kind}"},
                 inputs=list(snakemake.input))
        write_table(snakemake.output.metrics, pd.DataFrame(metric_rows(f"hinf_{kind}", vals, {})), config=cfg,
                    inputs=list(snakemake.input))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
