# Spinning smart beam and its vibration control (book 2.3.2, 4.2-4.4): FE model, coupling and
# reduced complex-mode models -> controller designs (LQR, saturated, SMC, PPF, PPF schedule)
# -> simulations -> tables and Figs 4.2-4.7.  Every rule passes the model keys SB_MODEL
# (common.smk).

SB = config["smart_beam"]
# the PPF filter-design keys without the fixed design speed of 4.3.2.1-4.3.2.2: the schedule and
# the spin ramp of 4.3.2.3 design on their own speed grid (ramp.schedule_Omega)
PPF_FILTER_DESIGN = {k: v for k, v in SB["ppf"].items() if k not in ("Omega_book", "Omega_if_divergent")}

TARGETS["smart_beam"] = [
    results("modal/smart_beam.h5"),
    results("control/lqr.h5"),
    results("tables/ppf_impulse.csv"),
    results("tables/ppf_random.csv"),
    results("tables/ppf_gains.csv"),
    results("figures/fig_4_5.png"),
    results("figures/fig_4_6.png"),
    results("control/saturated.h5"),
    results("tables/saturated_cases.csv"),
    results("figures/fig_4_2.png"),
    results("figures/fig_4_3.png"),
    results("figures/fig_4_4.png"),
    results("tables/spin_ramp_settling.csv"),
    results("figures/fig_4_7.png"),
    results("control/smc.h5"),
    results("tables/smc_vs_lqr.csv"),
    results("figures/fig_smc_vs_lqr.png"),
]


rule smart_beam_model:
    output:
        results("modal/smart_beam.h5"),
    params:
        model=SB_MODEL,
        modal=SB["modal"],
    log:
        logs("modal/smart_beam.log"),
    benchmark:
        benchmarks("modal/smart_beam.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/smart_beam_model.py"


# --- controller designs (4.2.1 LQR, 4.2.2 saturated, 4.4 SMC, 4.3.1 PPF and its schedule)
rule control_lqr:
    input:
        model=results("modal/smart_beam.h5"),
    output:
        results("control/lqr.h5"),
    params:
        model=SB_MODEL,
        lqr=SB["lqr"],
    log:
        logs("control/lqr.log"),
    benchmark:
        benchmarks("control/lqr.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/control_lqr.py"


rule control_saturated:
    input:
        model=results("modal/smart_beam.h5"),
    output:
        results("control/saturated.h5"),
    params:
        model=SB_MODEL,
        saturated=SB["saturated"],
    log:
        logs("control/saturated.log"),
    benchmark:
        benchmarks("control/saturated.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/control_saturated.py"


rule control_smc:
    input:
        model=results("modal/smart_beam.h5"),
    output:
        results("control/smc.h5"),
    params:
        model=SB_MODEL,
        saturated=SB["saturated"],
        smc=SB["smc"],
    log:
        logs("control/smc.log"),
    benchmark:
        benchmarks("control/smc.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/control_smc.py"


rule control_ppf:
    input:
        model=results("modal/smart_beam.h5"),
    output:
        results("control/ppf.h5"),
    params:
        model=SB_MODEL,
        ppf=SB["ppf"],
    log:
        logs("control/ppf.log"),
    benchmark:
        benchmarks("control/ppf.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/control_ppf.py"


rule control_ppf_schedule:
    # on the chapter's critical path (schedule -> ramp -> Fig 4.7): start it before the studies
    priority: 10
    input:
        model=results("modal/smart_beam.h5"),
    output:
        results("control/ppf_schedule.h5"),
    params:
        model=SB_MODEL,
        ppf=PPF_FILTER_DESIGN,
        ramp=SB["ramp"],
    log:
        logs("control/ppf_schedule.log"),
    benchmark:
        benchmarks("control/ppf_schedule.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/control_ppf_schedule.py"


# --- simulations (4.2.3.2 Cases I-III, 4.4 SMC vs LQR, 4.3.2 PPF loads, 4.3.2.3 spin ramp)
rule simulate_saturated:
    input:
        design=results("control/saturated.h5"),
    output:
        case_1=results("sim/saturated_case_1.h5"),
        case_2=results("sim/saturated_case_2.h5"),
        case_3=results("sim/saturated_case_3.h5"),
    params:
        model=SB_MODEL,
        saturated=SB["saturated"],
    log:
        logs("sim/saturated.log"),
    benchmark:
        benchmarks("sim/saturated.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/simulate_saturated.py"


rule simulate_smc:
    input:
        design=results("control/smc.h5"),
    output:
        results("sim/smc_vs_lqr.h5"),
    params:
        model=SB_MODEL,
        saturated=SB["saturated"],
        smc=SB["smc"],
    log:
        logs("sim/smc_vs_lqr.log"),
    benchmark:
        benchmarks("sim/smc_vs_lqr.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/simulate_smc.py"


rule simulate_ppf:
    input:
        ppf=results("control/ppf.h5"),
    output:
        impulse=results("sim/ppf_impulse.h5"),
        random=results("sim/ppf_random.h5"),
    params:
        model=SB_MODEL,
        ppf=SB["ppf"],
        sim=SB["sim"],
    log:
        logs("sim/ppf.log"),
    benchmark:
        benchmarks("sim/ppf.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/simulate_ppf.py"


rule simulate_spin_ramp:
    # on the chapter's critical path (schedule -> ramp -> Fig 4.7): start it before the studies
    priority: 10
    input:
        schedule=results("control/ppf_schedule.h5"),
    output:
        results("sim/spin_ramp.h5"),
    params:
        model=SB_MODEL,
        ppf=PPF_FILTER_DESIGN,
        ramp=SB["ramp"],
    log:
        logs("sim/spin_ramp.log"),
    benchmark:
        benchmarks("sim/spin_ramp.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=7,
    conda:
        ENV
    script:
        "../scripts/simulate_spin_ramp.py"


# --- tables and figures
rule saturated_report:
    input:
        case_1=results("sim/saturated_case_1.h5"),
        case_2=results("sim/saturated_case_2.h5"),
        case_3=results("sim/saturated_case_3.h5"),
    output:
        table=report_file(results("tables/saturated_cases.csv")),
        fig_4_2=report_file(results("figures/fig_4_2.png")),
        fig_4_3=report_file(results("figures/fig_4_3.png")),
        fig_4_4=report_file(results("figures/fig_4_4.png")),
    params:
        caption=report_caption(results("tables/saturated_cases.csv"), results("figures/fig_4_2.png"), results("figures/fig_4_3.png"),
                               results("figures/fig_4_4.png")),
        actuators=SB["saturated"]["actuators"],
        voltage_limit=SB["voltage_limit"],
    log:
        logs("tables/saturated_report.log"),
    benchmark:
        benchmarks("tables/saturated_report.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/saturated_report.py"


rule smc_report:
    input:
        results("sim/smc_vs_lqr.h5"),
    output:
        table=report_file(results("tables/smc_vs_lqr.csv")),
        fig=report_file(results("figures/fig_smc_vs_lqr.png")),
    params:
        caption=report_caption(results("tables/smc_vs_lqr.csv"), results("figures/fig_smc_vs_lqr.png")),
        voltage_limit=SB["voltage_limit"],
    log:
        logs("tables/smc_report.log"),
    benchmark:
        benchmarks("tables/smc_report.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/smc_report.py"


rule ppf_report:
    input:
        book=reference("book_values_smart_beam.yaml"),
        ppf=results("control/ppf.h5"),
        impulse=results("sim/ppf_impulse.h5"),
        random=results("sim/ppf_random.h5"),
    output:
        impulse=report_file(results("tables/ppf_impulse.csv")),
        random=report_file(results("tables/ppf_random.csv")),
        gains=report_file(results("tables/ppf_gains.csv")),
        fig_4_5=report_file(results("figures/fig_4_5.png")),
        fig_4_6=report_file(results("figures/fig_4_6.png")),
    params:
        caption=report_caption(results("tables/ppf_impulse.csv"), results("tables/ppf_random.csv"), results("tables/ppf_gains.csv"),
                               results("figures/fig_4_5.png"), results("figures/fig_4_6.png")),
        window=SB["sim"]["envelope_window"],
    log:
        logs("tables/ppf_report.log"),
    benchmark:
        benchmarks("tables/ppf_report.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/ppf_report.py"


rule spin_ramp_report:
    input:
        results("sim/spin_ramp.h5"),
    output:
        table=report_file(results("tables/spin_ramp_settling.csv")),
        fig_4_7=report_file(results("figures/fig_4_7.png")),
    params:
        caption=report_caption(results("tables/spin_ramp_settling.csv"), results("figures/fig_4_7.png")),
        settle_fraction=SB["ramp"]["settle_fraction"],
    log:
        logs("tables/spin_ramp_report.log"),
    benchmark:
        benchmarks("tables/spin_ramp_report.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spin_ramp_report.py"


# --- studies beyond the book (docs/smart_beam.md): evidence for the open gaps of 4.3.2 (new tables only; the defaults are untouched)
# (their own TARGETS entry: `rule all` builds them; the chapter-4 stage list above stays as it was)
TARGETS["gaps_smart_beam"] = [
    results("tables/ppf_damping_models.csv"),
    results("tables/ppf_random_readings.csv"),
    results("tables/spin_ramp_study.csv"),
    results("tables/sec_4_3_2_readings.csv"),
    results("tables/sec_4_3_2_book_rule.csv"),
    results("tables/sec_4_3_2_speed_cases.csv"),
    results("tables/sec_4_3_2_book_gains.csv"),
] if SB["studies"]["enabled"] else []


rule ppf_gap_studies:
    input:
        book=reference("book_values_smart_beam.yaml"),
        model=results("modal/smart_beam.h5"),
    output:
        damping=report_file(results("tables/ppf_damping_models.csv")),
        random=report_file(results("tables/ppf_random_readings.csv")),
    params:
        caption=report_caption(results("tables/ppf_damping_models.csv"), results("tables/ppf_random_readings.csv")),
        model=SB_MODEL,
        ppf=SB["ppf"],
        sim=SB["sim"],
        studies={k: SB["studies"][k] for k in ("damping_models", "random")},
    log:
        logs("tables/ppf_gap_studies.log"),
    benchmark:
        benchmarks("tables/ppf_gap_studies.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/ppf_gap_studies.py"


rule spin_ramp_study_part:
    input:
        schedule=results("control/ppf_schedule.h5"),
    output:
        results("studies/spin_ramp_{damping_model}.csv"),
    wildcard_constraints:
        damping_model="|".join(SB["studies"]["ramp"]["damping_models"]),
    params:
        model=SB_MODEL,
        ppf=SB["ppf"],
        ramp=SB["ramp"],
        study=lambda wc: {**SB["studies"]["ramp"], "damping_models": [wc.damping_model]},
    log:
        logs("studies/spin_ramp_{damping_model}.log"),
    benchmark:
        benchmarks("studies/spin_ramp_{damping_model}.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=4,
    conda:
        ENV
    script:
        "../scripts/spin_ramp_study_part.py"


rule spin_ramp_study:
    input:
        expand(results("studies/spin_ramp_{damping_model}.csv"),
               damping_model=SB["studies"]["ramp"]["damping_models"]),
    output:
        report_file(results("tables/spin_ramp_study.csv")),
    params:
        caption=report_caption(results("tables/spin_ramp_study.csv")),
    log:
        logs("tables/spin_ramp_study.log"),
    benchmark:
        benchmarks("tables/spin_ramp_study.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spin_ramp_study.py"


rule ppf_erratum_study:
    input:
        book=reference("book_values_smart_beam.yaml"),
        model=results("modal/smart_beam.h5"),
    output:
        readings=report_file(results("tables/sec_4_3_2_readings.csv")),
        rule=report_file(results("tables/sec_4_3_2_book_rule.csv")),
        cases=report_file(results("tables/sec_4_3_2_speed_cases.csv")),
        book_gains=report_file(results("tables/sec_4_3_2_book_gains.csv")),
    params:
        caption=report_caption(results("tables/sec_4_3_2_readings.csv"), results("tables/sec_4_3_2_book_rule.csv"),
                               results("tables/sec_4_3_2_speed_cases.csv"), results("tables/sec_4_3_2_book_gains.csv")),
        model=SB_MODEL,
        ppf=SB["ppf"],
        sim=SB["sim"],
        study=SB["studies"]["design_speed"],
    log:
        logs("tables/ppf_erratum_study.log"),
    benchmark:
        benchmarks("tables/ppf_erratum_study.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=3,
    conda:
        ENV
    script:
        "../scripts/ppf_erratum_study.py"
