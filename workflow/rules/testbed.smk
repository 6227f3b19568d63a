# Stage: the digital twin of the air-bearing testbed (book chapter 7, Table 7.1,
# Figs 7.4-7.28).  Plant: the hub-plate with the MFC patches of coupling.smk.
# config checks: check_testbed (flexsc.stages.testbed) at parse time in common.smk
TESTBED = config["testbed"]
TESTBED_CASES = list(TESTBED["cases"])
TESTBED_BOOK = reference("book_values_testbed.yaml")
# params of a twin run: the keys its kind reads (testbed.zeta null: the plate's damping, which reaches the
# jobs through results/coupling/plant.h5), not the sensitivity grid, the oscillation windows or other cases
TESTBED_RUN_KEYS = ("sample_rate_hz", "record_step", "backend", "seed", "zeta", "drag", "instruments", "trend_window",
                    "reached_frac")
TESTBED_KIND_KEYS = {"bang_bang": ("bang_bang",), "shaped": ("bang_bang", "shaped"), "smc": ("ideal_solver",)}
TESTBED_CASE_CFG = {
    name: {**{k: TESTBED[k] for k in TESTBED_RUN_KEYS + TESTBED_KIND_KEYS[c["kind"]]}, "cases": {name: c}}
    for name, c in TESTBED["cases"].items()
}
TESTBED_FIG_CASES = ("bang_bang", "shaped", "smc", "smc_ppf", "lambda_0.2", "lambda_0.1", "lambda_0.05",
                     "ideal_smc_ppf")


rule testbed_sim:
    input:
        plant=results("coupling/plant.h5"),
        book=TESTBED_BOOK,
    output:
        sim=results("testbed/sim/{testbed_case}.h5"),
        metrics=results("testbed/metrics/{testbed_case}.csv"),
    wildcard_constraints:
        testbed_case="|".join(c.replace(".", r"\.") for c in TESTBED_CASES),
    params:
        cfg=lambda w: TESTBED_CASE_CFG[w.testbed_case],
    log:
        logs("testbed/sim_{testbed_case}.log"),
    benchmark:
        benchmarks("testbed/sim_{testbed_case}.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/testbed_sim.py"


rule testbed_table:
    input:
        [results(f"testbed/metrics/{c}.csv") for c in TESTBED_CASES],
    output:
        report_file(results("tables/testbed_metrics.csv")),
    params:
        caption=report_caption(results("tables/testbed_metrics.csv")),
        cases=TESTBED_CASES,
    log:
        logs("tables/testbed_metrics.log"),
    benchmark:
        benchmarks("tables/testbed_metrics.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/metrics_table.py"


rule testbed_figures:
    input:
        **{c: results(f"testbed/sim/{c}.h5") for c in TESTBED_FIG_CASES},
    output:
        [report_file(f) for f in [results("figures/fig_7_1.png")] + [results(f"figures/fig_7_{n}.png") for n in range(4, 29)]],
    params:
        caption=report_caption([results("figures/fig_7_1.png")] + [results(f"figures/fig_7_{n}.png") for n in range(4, 29)]),
        cfg={"cases": {c: TESTBED["cases"][c] for c in TESTBED_FIG_CASES},
             "instruments": TESTBED["instruments"], "sample_rate_hz": TESTBED["sample_rate_hz"]},
    log:
        logs("figures/testbed_figures.log"),
    benchmark:
        benchmarks("figures/testbed_figures.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/case_figures.py"


TESTBED_SENS = TESTBED["sensitivity"]


rule testbed_sensitivity_case:
    input:
        plant=results("coupling/plant.h5"),
    output:
        results("testbed/sensitivity/{sens_case}.csv"),
    wildcard_constraints:
        sens_case="|".join(TESTBED_SENS["cases"]),
    params:
        cfg=lambda w: {**TESTBED_CASE_CFG[w.sens_case],
                       "sensitivity": {k: TESTBED_SENS[k] for k in ("frequency_scale", "damping")}},
    log:
        logs("testbed/sensitivity_{sens_case}.log"),
    benchmark:
        benchmarks("testbed/sensitivity_{sens_case}.tsv")
    resources:
        mem_mb=500,
        runtime=15,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/testbed_sensitivity_case.py"


rule testbed_sensitivity:
    input:
        [results(f"testbed/sensitivity/{c}.csv") for c in TESTBED_SENS["cases"]],
    output:
        table=report_file(results("tables/testbed_7_3_sensitivity.csv")),
        figure=report_file(results("figures/testbed_7_3_sensitivity.png")),
    params:
        caption=report_caption([results("tables/testbed_7_3_sensitivity.csv"),
                                results("figures/testbed_7_3_sensitivity.png")]),
        sensitivity=TESTBED_SENS,
    log:
        logs("tables/testbed_7_3_sensitivity.log"),
    benchmark:
        benchmarks("tables/testbed_7_3_sensitivity.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/testbed_sensitivity.py"


rule testbed_oscillation_windows:
    input:
        plant=results("coupling/plant.h5"),
        sims=[results(f"testbed/sim/{c}.h5") for c in TESTBED["oscillation_windows"]["cases"]],
    output:
        report_file(results("tables/testbed_7_4_oscillation_windows.csv")),
    params:
        caption=report_caption(results("tables/testbed_7_4_oscillation_windows.csv")),
        windows=TESTBED["oscillation_windows"],
    log:
        logs("tables/testbed_7_4_oscillation_windows.log"),
    benchmark:
        benchmarks("tables/testbed_7_4_oscillation_windows.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/testbed_oscillation_windows.py"



rule testbed_ppf_first_swing:
    input:
        plant=results("coupling/plant.h5"),
        sim=results(f"testbed/sim/{TESTBED['ppf_first_swing']['torque_case']}.h5"),
    output:
        report_file(results("tables/testbed_7_4_ppf_first_swing.csv")),
    params:
        caption=report_caption(results("tables/testbed_7_4_ppf_first_swing.csv")),
        first_swing=TESTBED["ppf_first_swing"],
        during=TESTBED["cases"][TESTBED["ppf_first_swing"]["torque_case"]]["during"],
        zeta=TESTBED["zeta"],
        drag=TESTBED["drag"]["viscous"],
    log:
        logs("tables/testbed_7_4_ppf_first_swing.log"),
    benchmark:
        benchmarks("tables/testbed_7_4_ppf_first_swing.tsv")
    resources:
        mem_mb=500,
        runtime=6,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/testbed_ppf_first_swing.py"


rule testbed_wheel_lag:
    input:
        plant=results("coupling/plant.h5"),
    output:
        report_file(results("tables/testbed_7_4_wheel_lag.csv")),
    params:
        caption=report_caption(results("tables/testbed_7_4_wheel_lag.csv")),
        # a twin run's config (both cases are of kind smc, check_testbed) with the two cases
        cfg={**TESTBED_CASE_CFG[TESTBED["wheel_lag_study"]["cases"][0]],
             "cases": {c: TESTBED["cases"][c] for c in TESTBED["wheel_lag_study"]["cases"]}},
        study=TESTBED["wheel_lag_study"],
    log:
        logs("tables/testbed_7_4_wheel_lag.log"),
    benchmark:
        benchmarks("tables/testbed_7_4_wheel_lag.tsv")
    resources:
        mem_mb=500,
        runtime=3,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/testbed_wheel_lag.py"


rule testbed_voltage_bound:
    input:
        plant=results("coupling/plant.h5"),
        sim=results(f"testbed/sim/{TESTBED['ppf_first_swing']['torque_case']}.h5"),
    output:
        table=report_file(results("tables/testbed_7_4_voltage_bound.csv")),
        figure=report_file(results("figures/testbed_7_4_voltage_bound.png")),
    params:
        caption=report_caption([results("tables/testbed_7_4_voltage_bound.csv"),
                                results("figures/testbed_7_4_voltage_bound.png")]),
        voltage_bound=TESTBED["voltage_bound"],
        during=TESTBED["cases"][TESTBED["ppf_first_swing"]["torque_case"]]["during"],
        first_window=TESTBED["ppf_first_swing"]["first_window"],
        v_limits=TESTBED["instruments"]["amplifier"]["v_limits"],
        zeta=TESTBED["zeta"],
        drag=TESTBED["drag"]["viscous"],
    log:
        logs("tables/testbed_7_4_voltage_bound.log"),
    benchmark:
        benchmarks("tables/testbed_7_4_voltage_bound.tsv")
    resources:
        mem_mb=2000,
        runtime=10,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/testbed_voltage_bound.py"


TARGETS["testbed"] = ([results("tables/testbed_metrics.csv"), results("figures/fig_7_1.png"),
                       results("tables/testbed_7_3_sensitivity.csv"), results("figures/testbed_7_3_sensitivity.png"),
                       results("tables/testbed_7_4_oscillation_windows.csv"),
                       results("tables/testbed_7_4_ppf_first_swing.csv"), results("tables/testbed_7_4_wheel_lag.csv"),
                       results("tables/testbed_7_4_voltage_bound.csv"),
                       results("figures/testbed_7_4_voltage_bound.png")]
                      + [results(f"figures/fig_7_{n}.png") for n in range(4, 29)])
