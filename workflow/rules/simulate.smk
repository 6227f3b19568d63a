# Stage: closed- and open-loop simulations.

# --- spacecraft with rotating wings (issue 4) ---
# Zero-input responses of the first- and zero-order models (book 3.3.4) on the parameter set
# spacecraft.parameter_set, and the momentum-drift study over solver tolerances.
SC_SIM_SYSTEM = f"results/system/spacecraft_{config['spacecraft']['parameter_set']}.h5"
SC_RATES = [f"{r:g}" for r in config["spacecraft"]["simulation"]["wing_rates_dps"]]


rule spacecraft_zero_input:
    input:
        system=SC_SIM_SYSTEM,
    output:
        "results/sim/zero_input_{rate}.h5",
    wildcard_constraints:
        rate="[0-9.]+",
    params:
        kind="zero_input",
        rate_dps=lambda w: float(w.rate),
        simulation={k: v for k, v in config["spacecraft"]["simulation"].items()
                    if k not in ("wing_rates_dps", "momentum_rtols")},
    log:
        "logs/sim/zero_input_{rate}.log",
    benchmark:
        "benchmarks/sim/zero_input_{rate}.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_sim.py"


rule spacecraft_momentum_drift:
    input:
        system=SC_SIM_SYSTEM,
    output:
        "results/tables/momentum_drift.csv",
    params:
        kind="momentum_drift",
        simulation={k: v for k, v in config["spacecraft"]["simulation"].items() if k not in ("rtol", "atol")},
    log:
        "logs/tables/momentum_drift.log",
    benchmark:
        "benchmarks/tables/momentum_drift.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_sim.py"


# --- smart beam and vibration control (issue 3) ---

rule simulate_ppf:
    input:
        ppf="results/control/ppf.h5",
    output:
        impulse="results/sim/ppf_impulse.h5",
        random="results/sim/ppf_random.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        ppf=config["smart_beam"]["ppf"],
        sim=config["smart_beam"]["sim"],
    log:
        "logs/sim/ppf.log",
    benchmark:
        "benchmarks/sim/ppf.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_ppf_sim.py"


rule simulate_saturated:
    input:
        design="results/control/saturated.h5",
    output:
        case_1="results/sim/saturated_case_1.h5",
        case_2="results/sim/saturated_case_2.h5",
        case_3="results/sim/saturated_case_3.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        saturated=config["smart_beam"]["saturated"],
    log:
        "logs/sim/saturated.log",
    benchmark:
        "benchmarks/sim/saturated.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_saturated_sim.py"


rule simulate_spin_ramp:
    input:
        schedule="results/control/ppf_schedule.h5",
    output:
        "results/sim/spin_ramp.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        ppf=config["smart_beam"]["ppf"],
        ramp=config["smart_beam"]["ramp"],
    log:
        "logs/sim/spin_ramp.log",
    benchmark:
        "benchmarks/sim/spin_ramp.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_spin_ramp.py"


rule simulate_smc:
    input:
        design="results/control/smc.h5",
    output:
        "results/sim/smc_vs_lqr.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        saturated=config["smart_beam"]["saturated"],
        smc=config["smart_beam"]["smc"],
    log:
        "logs/sim/smc_vs_lqr.log",
    benchmark:
        "benchmarks/sim/smc_vs_lqr.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_smc_sim.py"


# --- input shaping (issue 5) ---


rule shaping_simulate:
    input:
        system=SHAPING_SYSTEM,
        design="results/shaping/{shaper}.h5",
    output:
        "results/sim/slew_{shaper}.h5",
    wildcard_constraints:
        shaper="unshaped|zv|zvd|zvdd",
    params:
        cfg={k: SHAPING[k] for k in ("maneuver", "design", "torque", "robustness", "solver")},
    log:
        "logs/sim/slew_{shaper}.log",
    benchmark:
        "benchmarks/sim/slew_{shaper}.tsv"
    conda:
        ENV
    script:
        "../scripts/shaping_simulate.py"


rule shaping_sweep_chunk:
    input:
        system=SHAPING_SYSTEM,
        designs=expand("results/shaping/{shaper}.h5", shaper=SHAPING["shapers"]),
    output:
        "results/shaping/sweep/chunk_{chunk}.h5",
    wildcard_constraints:
        chunk=r"\d+",
    params:
        cfg={k: SHAPING[k] for k in ("maneuver", "design", "torque", "shapers", "sweep", "solver")},
    log:
        "logs/shaping/sweep_chunk_{chunk}.log",
    benchmark:
        "benchmarks/shaping/sweep_chunk_{chunk}.tsv"
    conda:
        ENV
    script:
        "../scripts/shaping_sweep.py"


rule shaping_tradeoff:
    input:
        system=SHAPING_SYSTEM,
    output:
        table="results/tables/shaping_tradeoff.csv",
        figure="results/figures/shaping_tradeoff.png",
    params:
        cfg={k: SHAPING[k] for k in ("maneuver", "design", "torque", "tradeoff", "solver")},
    log:
        "logs/shaping/tradeoff.log",
    benchmark:
        "benchmarks/shaping/tradeoff.tsv"
    conda:
        ENV
    script:
        "../scripts/shaping_tradeoff.py"
