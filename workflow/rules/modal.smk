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

# --- smart beam and vibration control (issue 3) ---
