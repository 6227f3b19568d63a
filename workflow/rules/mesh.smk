# Stage: mesh generation.


rule mesh_beam:
    output:
        "results/mesh/beam_{case}.h5",
    params:
        beam=lambda w: beam_cfg(w.case),
        case=lambda w: mesh_case_cfg(w.case),
    log:
        "logs/mesh/beam_{case}.log",
    benchmark:
        "benchmarks/mesh/beam_{case}.tsv"
    conda:
        ENV
    script:
        "../scripts/mesh_beam.py"


# --- solar wing (issue 4) ---

# --- smart beam and vibration control (issue 3) ---
