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
WING_BOOK = str(Path(workflow.basedir) / "workflow" / "reference" / "book_values_solar_wing.yaml")


rule mesh_solar_wing:
    input:
        calibration="results/calibration/solar_wing.h5",
    output:
        "results/mesh/solar_wing.h5",
    params:
        wing=config.get("solar_wing", {}),
    log:
        "logs/mesh/solar_wing.log",
    benchmark:
        "benchmarks/mesh/solar_wing.tsv"
    conda:
        ENV
    script:
        "../scripts/mesh_solar_wing.py"


# --- smart beam and vibration control (issue 3) ---
