# Stage: system models assembled from component models (spacecraft with rotating wings).

# --- spacecraft with rotating wings (issue 4) ---
# Parameter sets: book (Eq 3.4/3.5, Table 3.8) always; fe (from the wing FE artefact) when
# spacecraft.fe.enabled.  Each artefact: the model's blocks and J, D, B, h, C, S and their
# gamma-derivatives (first-order terms, Eq 2.133) on the gamma grid.
SC = config["spacecraft"]
SC_SETS = ["book"] + (["fe"] if SC["fe"]["enabled"] else [])
SC_MODEL_KEYS = ["platform_inertia", "wing", "damping_ratio", "gamma_grid_deg"]


rule spacecraft_system_book:
    output:
        "results/system/spacecraft_book.h5",
    params:
        parameter_set="book",
        cfg={k: SC[k] for k in SC_MODEL_KEYS + ["book"]},
    log:
        "logs/system/spacecraft_book.log",
    benchmark:
        "benchmarks/system/spacecraft_book.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_system.py"


rule spacecraft_system_fe:
    input:
        wing="results/modal/solar_wing.h5",
    output:
        "results/system/spacecraft_fe.h5",
    params:
        parameter_set="fe",
        cfg={k: SC[k] for k in SC_MODEL_KEYS + ["fe"]},
    log:
        "logs/system/spacecraft_fe.log",
    benchmark:
        "benchmarks/system/spacecraft_fe.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_system.py"

