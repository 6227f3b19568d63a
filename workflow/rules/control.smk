# Stage: controller synthesis.

# --- smart beam and vibration control (issue 3) ---

rule control_lqr:
    input:
        model="results/modal/smart_beam.h5",
    output:
        "results/control/lqr.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        lqr=config["smart_beam"]["lqr"],
    log:
        "logs/control/lqr.log",
    benchmark:
        "benchmarks/control/lqr.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_lqr.py"


rule control_ppf:
    input:
        model="results/modal/smart_beam.h5",
    output:
        "results/control/ppf.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        ppf=config["smart_beam"]["ppf"],
    log:
        "logs/control/ppf.log",
    benchmark:
        "benchmarks/control/ppf.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_ppf.py"


rule control_saturated:
    input:
        model="results/modal/smart_beam.h5",
    output:
        "results/control/saturated.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        saturated=config["smart_beam"]["saturated"],
    log:
        "logs/control/saturated.log",
    benchmark:
        "benchmarks/control/saturated.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_saturated.py"


rule control_ppf_schedule:
    input:
        model="results/modal/smart_beam.h5",
    output:
        "results/control/ppf_schedule.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        ppf=config["smart_beam"]["ppf"],
        ramp=config["smart_beam"]["ramp"],
    log:
        "logs/control/ppf_schedule.log",
    benchmark:
        "benchmarks/control/ppf_schedule.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_ppf_schedule.py"


rule control_smc:
    input:
        model="results/modal/smart_beam.h5",
    output:
        "results/control/smc.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        saturated=config["smart_beam"]["saturated"],
        smc=config["smart_beam"]["smc"],
    log:
        "logs/control/smc.log",
    benchmark:
        "benchmarks/control/smc.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_smc.py"

