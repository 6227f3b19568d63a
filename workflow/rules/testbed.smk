# Stage: the digital twin of the air-bearing testbed (book chapter 7, Table 7.1,
# Figs 7.4-7.28).  Plant: the hub-plate with the MFC patches of coupling.smk.
# config checks: check_testbed (flexsc.stages.testbed) at parse time in common.smk
TESTBED = config["testbed"]
TESTBED_CASES = list(TESTBED["cases"])
TESTBED_BOOK = reference("book_values_testbed.yaml")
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
        cfg=lambda w: {**{k: v for k, v in TESTBED.items() if k != "cases"},
                       "cases": {w.testbed_case: TESTBED["cases"][w.testbed_case]}},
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


TARGETS["testbed"] = ([results("tables/testbed_metrics.csv"), results("figures/fig_7_1.png")]
                      + [results(f"figures/fig_7_{n}.png") for n in range(4, 29)])
