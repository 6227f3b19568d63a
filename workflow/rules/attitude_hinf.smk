# Stage: robust H-infinity attitude control (book 6.2, Eq 6.1-6.22, Figs 6.2-6.7).
# Designs (results/control/hinf_<case>.h5) -> closed-loop simulations (results/sim/hinf_<case>.h5,
# results/attitude/metrics/hinf_<case>.csv) -> Figs 6.2-6.7.  The book's 6.2.2 (the simulations
# and their figures) is lost: the scenario and the captions below are this project's.
# config checks: check_attitude_hinf (flexsc.stages.attitude_hinf) at parse time in common.smk
AH = config["attitude_hinf"]
# params: the keys each job reads (a change reruns only the jobs that use it; the plate's damping
# reaches the hub-plate jobs through results/system/hub_plate.h5, hub_plate.damping_ratio)
AH_DESIGN = {k: AH[k] for k in ("epsilon", "level_factor", "gamma_bracket", "gamma_rtol", "agreement_rtol")}
AH_DESIGN_TV = {k: AH[k] for k in ("epsilon", "gamma_bracket")}   # the robust design's own level search
AH_SIM = {"tolerances": AH["tolerances"]}
AH_HP, AH_SC = AH["hub_plate"], AH["spacecraft"]
AH_HP_DESIGN = {k: AH_HP[k] for k in ("n_modes", "weights", "hinfsyn_initial_level")}
AH_HP_SIM = {k: AH_HP[k] for k in ("n_modes", "torque_limit", "slew_deg", "duration", "output_step", "disturbance", "backend")}
AH_SC_DESIGN = {k: AH_SC[k] for k in ("gamma_nominal_deg", "damping_ratio", "weights", "hinfsyn_initial_level")}
AH_SC_DESIGN_TV = {k: AH_SC[k] for k in ("gamma_nominal_deg", "damping_ratio", "weights", "uncertainty_radius",
                                         "frozen_grid_step_deg")}
AH_SC_SIM = {k: AH_SC[k] for k in ("gamma_nominal_deg", "damping_ratio", "torque_limit", "target_euler321_deg",
                                   "duration", "output_step")}
AH_SC_SIM_TV = {k: AH_SC[k] for k in ("wing_rate_dps", "gamma0_deg", "damping_ratio", "torque_limit",
                                      "target_euler321_deg", "duration", "output_step", "disturbance")}
# the spacecraft cases' plant: the system artefact of spacecraft.parameter_set (SC_SYSTEM, common.smk)
AH_SYSTEM = {"hub_plate": results("system/hub_plate.h5"), "spacecraft": SC_SYSTEM, "spacecraft_tv": SC_SYSTEM}
AH_SUB = {"hub_plate": "hub_plate", "spacecraft": "spacecraft", "spacecraft_tv": "spacecraft"}
# figure catalogue: number -> caption (the book's captions of Figs 6.2-6.7 do not survive)
HINF_FIGURES = {
    "fig_6_2": "Fig 6.2 Hub-plate, H∞ output feedback (DGKF), 10° rest-to-rest slew: hub angle, rate, torque",
    "fig_6_3": "Fig 6.3 Hub-plate, H∞ 10° slew: plate-tip flexural displacement and root strain",
    "fig_6_4": "Fig 6.4 Hub-plate, H∞ at rest: response to a disturbance-torque pulse",
    "fig_6_5": "Fig 6.5 Spacecraft, small three-axis slew: Euler angles (3-2-1), wings held at 45° "
    "(constant design) and turning at 2°/s (robust design)",
    "fig_6_6": "Fig 6.6 Spacecraft, wings turning at 2°/s with a disturbance pulse: torques and wing-tip "
    "displacement, robust vs constant design",
    "fig_6_7": "Fig 6.7 Frozen wing angle check: closed-loop H∞ norm and spectral abscissa vs γ",
}


rule hinf_design_hub_plate:
    input:
        system=AH_SYSTEM["hub_plate"],
    output:
        results("control/hinf_hub_plate.h5"),
    params:
        kind="hub_plate",
        cfg={**AH_DESIGN, "hub_plate": AH_HP_DESIGN},
    log:
        logs("control/hinf_hub_plate.log"),
    benchmark:
        benchmarks("control/hinf_hub_plate.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/hinf_design.py"


rule hinf_design_spacecraft:
    input:
        system=AH_SYSTEM["spacecraft"],
    output:
        results("control/hinf_spacecraft.h5"),
    params:
        kind="spacecraft",
        cfg={**AH_DESIGN, "spacecraft": AH_SC_DESIGN},
    log:
        logs("control/hinf_spacecraft.log"),
    benchmark:
        benchmarks("control/hinf_spacecraft.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/hinf_design.py"


rule hinf_design_spacecraft_tv:
    input:
        system=AH_SYSTEM["spacecraft_tv"],
        nominal=results("control/hinf_spacecraft.h5"),
    output:
        results("control/hinf_spacecraft_tv.h5"),
    params:
        kind="spacecraft_tv",
        cfg={**AH_DESIGN_TV, "spacecraft": AH_SC_DESIGN_TV},
    log:
        logs("control/hinf_spacecraft_tv.log"),
    benchmark:
        benchmarks("control/hinf_spacecraft_tv.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/hinf_design.py"


rule hinf_sim_hub_plate:
    input:
        system=AH_SYSTEM["hub_plate"],
        design=results("control/hinf_hub_plate.h5"),
    output:
        sim=results("sim/hinf_hub_plate.h5"),
        metrics=results("attitude/metrics/hinf_hub_plate.csv"),
    params:
        kind="hub_plate",
        cfg={**AH_SIM, "hub_plate": AH_HP_SIM},
    log:
        logs("sim/hinf_hub_plate.log"),
    benchmark:
        benchmarks("sim/hinf_hub_plate.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/hinf_sim.py"


rule hinf_sim_spacecraft:
    input:
        system=AH_SYSTEM["spacecraft"],
        design=results("control/hinf_spacecraft.h5"),
    output:
        sim=results("sim/hinf_spacecraft.h5"),
        metrics=results("attitude/metrics/hinf_spacecraft.csv"),
    params:
        kind="spacecraft",
        cfg={**AH_SIM, "spacecraft": AH_SC_SIM},
    log:
        logs("sim/hinf_spacecraft.log"),
    benchmark:
        benchmarks("sim/hinf_spacecraft.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/hinf_sim.py"


rule hinf_sim_spacecraft_tv:
    input:
        system=AH_SYSTEM["spacecraft_tv"],
        design=results("control/hinf_spacecraft_tv.h5"),
        nominal=results("control/hinf_spacecraft.h5"),
    output:
        sim=results("sim/hinf_spacecraft_tv.h5"),
        metrics=results("attitude/metrics/hinf_spacecraft_tv.csv"),
    params:
        kind="spacecraft_tv",
        cfg={**AH_SIM, "spacecraft": AH_SC_SIM_TV},
    log:
        logs("sim/hinf_spacecraft_tv.log"),
    benchmark:
        benchmarks("sim/hinf_spacecraft_tv.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/hinf_sim.py"


rule hinf_figures:
    input:
        hub=results("sim/hinf_hub_plate.h5"),
        sc=results("sim/hinf_spacecraft.h5"),
        sc_tv=results("sim/hinf_spacecraft_tv.h5"),
        design_tv=results("control/hinf_spacecraft_tv.h5"),
    output:
        [report_file(results(f"figures/{f}.png")) for f in HINF_FIGURES],
    params:
        caption=report_caption([results(f"figures/{f}.png") for f in HINF_FIGURES]),
        captions=HINF_FIGURES,
    log:
        logs("figures/hinf_figures.log"),
    benchmark:
        benchmarks("figures/hinf_figures.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/hinf_figures.py"


TARGETS["attitude_hinf"] = (
    [results(f"control/hinf_{c}.h5") for c in AH_SYSTEM]
    + [results(f"sim/hinf_{c}.h5") for c in AH_SYSTEM]
    + [results(f"attitude/metrics/hinf_{c}.csv") for c in AH_SYSTEM]
    + [results(f"figures/{f}.png") for f in HINF_FIGURES]
)
