# Stage: coupling control with MFC patches on the hub-plate (book 6.4, Eq 6.58-6.67,
# Figs 6.22-6.32).  Plant: results/system/hub_plate.h5 (hub_plate.smk).
# config checks: check_coupling (flexsc.stages.coupling) at parse time in common.smk
COUPLING = config["coupling"]
COUPLING_CASES = list(COUPLING["cases"])
COUPLING_BOOK = reference("book_values_coupling.yaml")
COUPLING_PLANT = results("coupling/plant.h5")
# case -> the 6.2 H-infinity controller a law: hinf case runs (6.4.3's "robust control"); none for the SMC
COUPLING_CONTROLLER = {name: [results("control/hinf_hub_plate.h5")] if c.get("law") == "hinf" else []
                       for name, c in COUPLING["cases"].items()}
# params of coupling_plant: the keys the plant, the PPF design and its Eq 6.65 eigenvalues read (every
# SMC case's law and PPF flag; the design case's slew too; the law: hinf cases' eigenvalues go with their
# simulations), not the cases' windows or the metrics; the
# plate's damping reaches it through results/system/hub_plate.h5 (hub_plate.damping_ratio).  The cases
# in name order: an overlay that touches one case moves it first in the merged config
COUPLING_DESIGN_CASE = COUPLING["ppf"]["design_case"]
COUPLING_PLANT_CFG = {
    **{k: COUPLING[k] for k in ("n_modes", "patches", "ppf", "voltage_limits", "solver")},
    "cases": {name: {k: c[k] for k in ("law", "lam", "k", "phi", "ppf")
                     + (("theta0_deg", "torque_limit") if name == COUPLING_DESIGN_CASE else ()) if k in c}
              for name, c in sorted(COUPLING["cases"].items()) if c.get("law", "smc") == "smc"},
}


rule coupling_plant:
    input:
        system=results("system/hub_plate.h5"),
    output:
        COUPLING_PLANT,
    params:
        cfg=COUPLING_PLANT_CFG,
        plate_thickness=config["hub_plate"]["plate"]["thickness"],
    log:
        logs("coupling/plant.log"),
    benchmark:
        benchmarks("coupling/plant.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/coupling_plant.py"


rule coupling_sim:
    input:
        plant=COUPLING_PLANT,
        book=COUPLING_BOOK,
        controller=lambda w: COUPLING_CONTROLLER[w.coupling_case],
    output:
        sim=results("coupling/sim/{coupling_case}.h5"),
        metrics=results("coupling/metrics/{coupling_case}.csv"),
    wildcard_constraints:
        coupling_case="|".join(COUPLING_CASES),
    params:
        cfg=lambda w: {**{k: COUPLING[k] for k in ("voltage_limits", "solver", "metrics")},
                       "cases": {w.coupling_case: COUPLING["cases"][w.coupling_case]}},
    log:
        logs("coupling/sim_{coupling_case}.log"),
    benchmark:
        benchmarks("coupling/sim_{coupling_case}.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/coupling_sim.py"


rule coupling_table:
    input:
        [results(f"coupling/metrics/{c}.csv") for c in COUPLING_CASES],
    output:
        report_file(results("tables/coupling_metrics.csv")),
    params:
        caption=report_caption(results("tables/coupling_metrics.csv")),
        cases=COUPLING_CASES,
    log:
        logs("tables/coupling_metrics.log"),
    benchmark:
        benchmarks("tables/coupling_metrics.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/metrics_table.py"


rule coupling_figures:
    input:
        **{c: results(f"coupling/sim/{c}.h5") for c in ("slew_10deg", "slew_10deg_ppf", "slew_60deg", "slew_60deg_ppf")},
    output:
        [report_file(results(f"figures/fig_6_{n}.png")) for n in range(22, 33)],
    params:
        caption=report_caption([results(f"figures/fig_6_{n}.png") for n in range(22, 33)]),
        cfg={c: COUPLING["cases"][c] for c in ("slew_10deg", "slew_10deg_ppf", "slew_60deg", "slew_60deg_ppf")},
    log:
        logs("figures/coupling_figures.log"),
    benchmark:
        benchmarks("figures/coupling_figures.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/case_figures.py"


rule coupling_study:
    input:
        plant=COUPLING_PLANT,
        metrics=results("tables/coupling_metrics.csv"),
    output:
        figure=report_file(results("figures/fig_coupling_ppf_tradeoff.png")),
        table=report_file(results("tables/coupling_attitude_law_study.csv")),
    params:
        caption=report_caption([results("figures/fig_coupling_ppf_tradeoff.png"),
                                results("tables/coupling_attitude_law_study.csv")]),
        limits=COUPLING["voltage_limits"],
        readings=COUPLING["attitude_law_study"],
    log:
        logs("coupling/study.log"),
    benchmark:
        benchmarks("coupling/study.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/coupling_study.py"


TARGETS["coupling"] = [results("tables/coupling_metrics.csv"), results("figures/fig_coupling_ppf_tradeoff.png"),
                       results("tables/coupling_attitude_law_study.csv")] + [results(f"figures/fig_6_{n}.png") for n in range(22, 33)]
