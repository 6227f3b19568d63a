# Scenarios beyond the book (README, "Your own study"): every scenario of config/scenarios.yaml is
# built as its own named run (results/<scenario>/) by a nested Snakemake of this workflow, and
# results/scenarios/comparison.csv lists the computed value of every validation quantity of the
# default run (scenario "book") and of each scenario.  Not part of `rule all`: it builds whole runs.


rule scenario_run:
    output:
        validation=results("scenarios/{scenario}/validation.csv"),
        config=results("scenarios/{scenario}/config.yaml"),
    params:
        overlay=lambda w: SCENARIOS[w.scenario],
        config_sha256=scenario_config_sha256,
        workflow_code=scenario_workflow_code,
        snakefile=checkout_file("Snakefile"),
    log:
        logs("scenarios/{scenario}.log"),
    benchmark:
        benchmarks("scenarios/{scenario}.tsv")
    resources:
        mem_mb=4000,
        runtime=60,
    threads: lambda wildcards: max(int(workflow.cores or 1), 1)   # the nested build takes the cores the run has
    conda:
        ENV
    script:
        "../scripts/scenario_run.py"


rule scenario_comparison:
    input:
        book=results("validation/validation.csv"),
        scenarios=expand(results("scenarios/{scenario}/validation.csv"), scenario=list(SCENARIOS)),
    output:
        csv=results("scenarios/comparison.csv"),
        figure=results("scenarios/comparison.png"),
    params:
        scenarios=list(SCENARIOS),
    log:
        logs("scenarios/comparison.log"),
    benchmark:
        benchmarks("scenarios/comparison.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/scenario_comparison.py"
