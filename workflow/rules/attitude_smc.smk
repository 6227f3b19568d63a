# Stage: sliding-mode attitude control on MRPs (book 6.3, Figs 6.8-6.20, Table 6.2)
# and the gathering rule of the attitude metrics table (all five attitude cases).
# config checks: check_attitude_smc (flexsc.stages.attitude_smc) at parse time in common.smk
SMC = config["attitude_smc"]
SMC_BOOK_VALUES = reference("book_values_attitude.yaml")
SMC_COMMON = {k: SMC[k] for k in ("error", "settle_fraction", "tip_window_s")}


rule smc_hub_plate:
    input:
        system=results("system/hub_plate.h5"),
        book=SMC_BOOK_VALUES,
    output:
        sim=results("sim/smc_hub_plate.h5"),
        metrics=results("attitude/metrics/smc_hub_plate.csv"),
    params:
        kind="hub_plate",
        cfg={**SMC_COMMON, "hub_plate": SMC["hub_plate"]},
    log:
        logs("sim/smc_hub_plate.log"),
    benchmark:
        benchmarks("sim/smc_hub_plate.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/smc_attitude_sim.py"


rule smc_spacecraft:
    input:
        system=SC_SYSTEM,   # the system artefact of spacecraft.parameter_set (common.smk)
        book=SMC_BOOK_VALUES,
    output:
        sim=results("sim/smc_spacecraft.h5"),
        metrics=results("attitude/metrics/smc_spacecraft.csv"),
        table=report_file(results("tables/table_6_2.csv")),
    params:
        caption=report_caption(results("tables/table_6_2.csv")),
        kind="spacecraft",
        cfg={**SMC_COMMON, "spacecraft": SMC["spacecraft"]},
    log:
        logs("sim/smc_spacecraft.log"),
    benchmark:
        benchmarks("sim/smc_spacecraft.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/smc_attitude_sim.py"


rule smc_hub_plate_figures:
    input:
        sim=results("sim/smc_hub_plate.h5"),
    output:
        [report_file(results(f"figures/fig_6_{n}.png")) for n in range(8, 14)],
    params:
        caption=report_caption([results(f"figures/fig_6_{n}.png") for n in range(8, 14)]),
        kind="hub_plate",
        theta_target_deg=SMC["hub_plate"]["theta_target_deg"],
        phi=SMC["hub_plate"]["phi"],
    log:
        logs("figures/smc_hub_plate_figures.log"),
    benchmark:
        benchmarks("figures/smc_hub_plate_figures.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/smc_attitude_figures.py"


rule smc_spacecraft_figures:
    input:
        sim=results("sim/smc_spacecraft.h5"),
    output:
        [report_file(results(f"figures/fig_6_{n}.png")) for n in range(14, 21)],
    params:
        caption=report_caption([results(f"figures/fig_6_{n}.png") for n in range(14, 21)]),
        kind="spacecraft",
        euler_target_deg=SMC["spacecraft"]["euler_target_deg"],
        phi=SMC["spacecraft"]["phi"],
    log:
        logs("figures/smc_spacecraft_figures.log"),
    benchmark:
        benchmarks("figures/smc_spacecraft_figures.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/smc_attitude_figures.py"


rule attitude_metrics:
    input:
        [results(f"attitude/metrics/{case}.csv") for case in SMC["metrics_cases"]],
    output:
        report_file(results("tables/attitude_metrics.csv")),
    params:
        caption=report_caption(results("tables/attitude_metrics.csv")),
        cases=SMC["metrics_cases"],
    log:
        logs("tables/attitude_metrics.log"),
    benchmark:
        benchmarks("tables/attitude_metrics.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/attitude_metrics.py"


TARGETS["attitude_smc"] = (
    [results("sim/smc_hub_plate.h5"), results("sim/smc_spacecraft.h5"), results("tables/table_6_2.csv"),
     results("tables/attitude_metrics.csv")]
    + [results(f"figures/fig_6_{n}.png") for n in range(8, 21)]
)
