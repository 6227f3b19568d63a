# Stage: shaper optimisation (book chapter 5).

# --- input shaping (issue 5) ---
SHAPING = config["shaping"]
SHAPING_SYSTEM = f"results/system/spacecraft_{config['spacecraft']['parameter_set']}.h5"


rule shaping_design:
    input:
        system=SHAPING_SYSTEM,
    output:
        "results/shaping/{shaper}.h5",
    wildcard_constraints:
        shaper="unshaped|zv|zvd|zvdd",
    params:
        cfg={k: SHAPING[k] for k in ("maneuver", "design", "torque", "tradeoff", "solver")},
    log:
        "logs/shaping/{shaper}.log",
    benchmark:
        "benchmarks/shaping/{shaper}.tsv"
    conda:
        ENV
    script:
        "../scripts/shaping_design.py"
