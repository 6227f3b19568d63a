# Spacecraft with rotating wings (book 2.4, 3.3): system models of the parameter sets ->
# zero-input responses and the momentum-drift study -> Table 3.9, the parameter comparison,
# Figs 3.16-3.28 and the first- vs zero-order table.
# Parameter sets: book (Eq 3.4/3.5, Table 3.8) always; fe (from the wing FE artefact of
# solar_wing.smk) when spacecraft.fe.enabled.  Each system artefact: the model's blocks and
# J, D, B, h, C, S and their gamma-derivatives (first-order terms, Eq 2.133) on the gamma grid.
# The simulations run on the set spacecraft.parameter_set (SC_SYSTEM, common.smk).
# Scripts: spacecraft_system.py for both sets, spacecraft_report.py (its `kind`) for the
# tables and figures.

SC = config["spacecraft"]
SC_SETS = ["book"] + (["fe"] if SC["fe"]["enabled"] else [])
# what each system rule reads (flexsc.stages.spacecraft.book_params_from_config, fe_params_from_config)
SC_BOOK_MODEL = {"book": SC["book"], "wing": {"hinge_inertia": SC["wing"]["hinge_inertia"]},
                 "damping_ratio": SC["damping_ratio"], "gamma_grid_deg": SC["gamma_grid_deg"]}
SC_FE_MODEL = {"platform_inertia": SC["platform_inertia"], "wing": {"r_os": SC["wing"]["r_os"]},
               "damping_ratio": SC["damping_ratio"], "fe": {"n_modes": SC["fe"]["n_modes"]},
               "gamma_grid_deg": SC["gamma_grid_deg"]}
SC_RATES = [f"{r:g}" for r in SC["simulation"]["wing_rates_dps"]]
SC_BOOK_VALUES = reference("book_values_spacecraft.yaml")
SC_FIGS = {}   # rate -> its four figures (Figs 3.21-3.24 for the first rate, 3.25-3.28 the second)
for _i, _rate in enumerate(SC_RATES[:2]):
    SC_FIGS[_rate] = [results(f"figures/fig_3_{21 + 4 * _i + _k}.png") for _k in range(4)]

TARGETS["spacecraft"] = (
    [results(f"system/spacecraft_{s}.h5") for s in SC_SETS]
    + [results("tables/table_3_9.csv"), results("tables/first_vs_zero_order.csv"),
       results("tables/zero_input_deflection.csv"),
       results("tables/momentum_drift.csv")]
    + ([results("tables/spacecraft_parameters.csv")] if "fe" in SC_SETS else [])
    + [results("figures/fig_3_17.png"), results("figures/fig_3_18.png"), results("figures/fig_3_20.png")]
    + [f for figs in SC_FIGS.values() for f in figs]
    + [results(f"sim/zero_input_{r}.h5") for r in SC_RATES]
)


rule spacecraft_system_book:
    output:
        results("system/spacecraft_book.h5"),
    params:
        parameter_set="book",
        cfg=SC_BOOK_MODEL,
    log:
        logs("system/spacecraft_book.log"),
    benchmark:
        benchmarks("system/spacecraft_book.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_system.py"


rule spacecraft_system_fe:
    input:
        wing=results("modal/solar_wing.h5"),
    output:
        results("system/spacecraft_fe.h5"),
    params:
        parameter_set="fe",
        cfg=SC_FE_MODEL,
    log:
        logs("system/spacecraft_fe.log"),
    benchmark:
        benchmarks("system/spacecraft_fe.tsv")
    threads: 1
    resources:
        mem_mb=600,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_system.py"


# Zero-input responses of the first- and zero-order models (book 3.3.4), and the
# momentum-drift study over solver tolerances
rule spacecraft_zero_input:
    input:
        system=SC_SYSTEM,
    output:
        results("sim/zero_input_{rate}.h5"),
    wildcard_constraints:
        rate="[0-9.]+",
    params:
        rate_dps=lambda w: float(w.rate),
        simulation={k: v for k, v in SC["simulation"].items() if k not in ("wing_rates_dps", "momentum_rtols")},
    log:
        logs("sim/zero_input_{rate}.log"),
    benchmark:
        benchmarks("sim/zero_input_{rate}.tsv")
    threads: 1
    resources:
        mem_mb=600,
        runtime=3,
    conda:
        ENV
    script:
        "../scripts/spacecraft_zero_input.py"


rule spacecraft_momentum_drift:
    input:
        system=SC_SYSTEM,
    output:
        report_file(results("tables/momentum_drift.csv")),
    params:
        caption=report_caption(results("tables/momentum_drift.csv")),
        simulation={k: v for k, v in SC["simulation"].items() if k not in ("rtol", "atol")},
    log:
        logs("tables/momentum_drift.log"),
    benchmark:
        benchmarks("tables/momentum_drift.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_momentum_drift.py"


rule spacecraft_table_3_9:
    input:
        **{s: results(f"system/spacecraft_{s}.h5") for s in SC_SETS},
    output:
        report_file(results("tables/table_3_9.csv")),
    params:
        caption=report_caption(results("tables/table_3_9.csv")),
        kind="table_3_9",
        sets=SC_SETS,
        angles_deg=SC["frequency_angles_deg"],
        n_modes=SC["n_system_modes"],
    log:
        logs("tables/table_3_9.log"),
    benchmark:
        benchmarks("tables/table_3_9.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


rule spacecraft_parameters:
    input:
        book=results("system/spacecraft_book.h5"),
        fe=results("system/spacecraft_fe.h5"),
    output:
        report_file(results("tables/spacecraft_parameters.csv")),
    params:
        caption=report_caption(results("tables/spacecraft_parameters.csv")),
        kind="parameters",
        angles_deg=SC["frequency_angles_deg"],
    log:
        logs("tables/spacecraft_parameters.log"),
    benchmark:
        benchmarks("tables/spacecraft_parameters.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


# Figs 3.16 (schematic) and 3.19 (system mode shapes) draw the FE wing: fe set only
if "fe" in SC_SETS:

    rule fig_3_16:
        input:
            system=results("system/spacecraft_fe.h5"),
            wing=results("modal/solar_wing.h5"),
        output:
            report_file(results("figures/fig_3_16.png")),
        params:
            caption=report_caption(results("figures/fig_3_16.png")),
            kind="fig_3_16",
            angles_deg=SC["frequency_angles_deg"],
        log:
            logs("figures/fig_3_16.log"),
        benchmark:
            benchmarks("figures/fig_3_16.tsv")
        threads: 1
        resources:
            mem_mb=1000,
            runtime=5,
        conda:
            ENV
        script:
            "../scripts/spacecraft_report.py"

    rule fig_3_19:
        input:
            system=results("system/spacecraft_fe.h5"),
            wing=results("modal/solar_wing.h5"),
        output:
            report_file(results("figures/fig_3_19.png")),
        params:
            caption=report_caption(results("figures/fig_3_19.png")),
            kind="fig_3_19",
            gamma_deg=0.0,
            n_modes=SC["n_system_modes"],
        log:
            logs("figures/fig_3_19.log"),
        benchmark:
            benchmarks("figures/fig_3_19.tsv")
        threads: 1
        resources:
            mem_mb=1000,
            runtime=5,
        conda:
            ENV
        script:
            "../scripts/spacecraft_report.py"

    TARGETS["spacecraft_fe_figures"] = [results("figures/fig_3_16.png"), results("figures/fig_3_19.png")]


rule fig_3_17:
    input:
        **{s: results(f"system/spacecraft_{s}.h5") for s in SC_SETS},
    output:
        report_file(results("figures/fig_3_17.png")),
    params:
        caption=report_caption(results("figures/fig_3_17.png")),
        kind="fig_3_17",
        sets=SC_SETS,
    log:
        logs("figures/fig_3_17.log"),
    benchmark:
        benchmarks("figures/fig_3_17.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


rule fig_3_18:
    input:
        system=SC_SYSTEM,
    output:
        report_file(results("figures/fig_3_18.png")),
    params:
        caption=report_caption(results("figures/fig_3_18.png")),
        kind="fig_3_18",
    log:
        logs("figures/fig_3_18.log"),
    benchmark:
        benchmarks("figures/fig_3_18.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


rule fig_3_20:
    input:
        system=SC_SYSTEM,
    output:
        report_file(results("figures/fig_3_20.png")),
    params:
        caption=report_caption(results("figures/fig_3_20.png")),
        kind="fig_3_20",
        angles_deg=SC["frequency_angles_deg"],
        bode=SC["bode"],
    log:
        logs("figures/fig_3_20.log"),
    benchmark:
        benchmarks("figures/fig_3_20.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


for _rate, _figs in SC_FIGS.items():

    rule:
        name:
            f"spacecraft_sim_figures_{_rate.replace('.', 'p')}"
        input:
            sim=results(f"sim/zero_input_{_rate}.h5"),
        output:
            [report_file(f) for f in _figs],
        params:
            caption=report_caption(_figs),
            kind="sim_figures",
            rate_dps=float(_rate),
        log:
            logs(f"figures/zero_input_{_rate}.log"),
        benchmark:
            benchmarks(f"figures/zero_input_{_rate}.tsv")
        threads: 1
        resources:
            mem_mb=500,
            runtime=2,
        conda:
            ENV
        script:
            "../scripts/spacecraft_report.py"


rule spacecraft_first_vs_zero_order:
    input:
        book=SC_BOOK_VALUES,
        sims=[results(f"sim/zero_input_{r}.h5") for r in SC_RATES],
    output:
        table=report_file(results("tables/first_vs_zero_order.csv")),
        deflection=report_file(results("tables/zero_input_deflection.csv")),
    params:
        caption=report_caption(results("tables/first_vs_zero_order.csv"), results("tables/zero_input_deflection.csv")),
        kind="first_vs_zero",
        rates=[float(r) for r in SC_RATES],
    log:
        logs("tables/first_vs_zero_order.log"),
    benchmark:
        benchmarks("tables/first_vs_zero_order.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


# --- study beyond the book (docs/spacecraft.md): Table 3.9 for the parameter sets and the choices of Eq 3.4's constant part
TARGETS["gaps_spacecraft"] = [results("tables/table_3_9_fem.csv")]


rule table_3_9_variants:
    input:
        **{s: results(f"system/spacecraft_{s}.h5") for s in SC_SETS},
        book_values=SC_BOOK_VALUES,
    output:
        report_file(results("tables/table_3_9_fem.csv")),
    params:
        caption=report_caption(results("tables/table_3_9_fem.csv")),
        sets=SC_SETS,
        model={"platform_inertia": SC["platform_inertia"], "wing": {"hinge_inertia": SC["wing"]["hinge_inertia"]}},
        angles_deg=SC["frequency_angles_deg"],
        n_modes=SC["n_system_modes"],
    log:
        logs("tables/table_3_9_fem.log"),
    benchmark:
        benchmarks("tables/table_3_9_fem.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/table_3_9_variants.py"
