# Stage: modal analysis over spin speeds (complex modes, critical speed).


rule modal_sweep:
    input:
        mesh="results/mesh/beam_{case}.h5",
    output:
        "results/modal/beam_{case}.h5",
    params:
        case=lambda w: case_cfg(w.case),
        solver=config["modal_solver"],
        extra_omega_star=lambda w: table_points(w.case),
    log:
        "logs/modal/beam_{case}.log",
    benchmark:
        "benchmarks/modal/beam_{case}.tsv"
    conda:
        ENV
    script:
        "../scripts/modal_sweep.py"


# --- solar wing (issue 4) ---


rule modal_solar_wing:
    input:
        mesh="results/mesh/solar_wing.h5",
        book=WING_BOOK,
    output:
        h5="results/modal/solar_wing.h5",
        table="results/tables/wing_spin_sweep.csv",
    params:
        wing=config.get("solar_wing", {}),
        solver=config["modal_solver"],
    log:
        "logs/modal/solar_wing.log",
    benchmark:
        "benchmarks/modal/solar_wing.tsv"
    conda:
        ENV
    script:
        "../scripts/modal_solar_wing.py"


# --- smart beam and vibration control (issue 3) ---

rule smart_beam_model:
    output:
        "results/modal/smart_beam.h5",
    params:
        model={k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")},
        modal=config["smart_beam"]["modal"],
    log:
        "logs/modal/smart_beam.log",
    benchmark:
        "benchmarks/modal/smart_beam.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_beam_model.py"

