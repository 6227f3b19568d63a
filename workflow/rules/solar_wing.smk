# Solar wing (book 2.3.3, 3.2.2): calibration of the geometry (Table 3.8) -> mesh -> cantilever
# modes and spin sweep -> Figs 3.9-3.15 (one rule, wing_figures).

WING_BOOK = reference("book_values_solar_wing.yaml")
WING = config.get("solar_wing", {})
# figure -> (kind, argument, title)
WING_FIGURES = {
    "fig_3_9": ("shapes", 6, "Mode shapes of the cantilevered solar wing"),
    "fig_3_10": ("frequency", 1, "Influence of spin speed on the first natural frequency"),
    "fig_3_11": ("frequency", 2, "Influence of spin speed on the second natural frequency"),
    "fig_3_12": ("frequency", 3, "Influence of spin speed on the third natural frequency"),
    "fig_3_13": ("family", "out-of-plane bending", "Influence of spin speed: out-of-plane bending modes"),
    "fig_3_14": ("family", "in-plane bending", "Influence of spin speed: in-plane bending modes"),
    "fig_3_15": ("family", "torsion", "Influence of spin speed: torsion modes"),
}

TARGETS["solar_wing"] = [
    results("calibration/solar_wing.h5"),
    results("tables/table_3_8.csv"),
    results("modal/solar_wing.h5"),
    results("tables/wing_spin_sweep.csv"),
] + [results(f"figures/{_f}.png") for _f in WING_FIGURES]


rule wing_calibration:
    input:
        book=WING_BOOK,
    output:
        h5=results("calibration/solar_wing.h5"),
        table=report_file(results("tables/table_3_8.csv")),
    params:
        caption=report_caption(results("tables/table_3_8.csv")),
        wing=WING,
    log:
        logs("calibration/solar_wing.log"),
    benchmark:
        benchmarks("calibration/solar_wing.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/wing_calibration.py"


rule mesh_solar_wing:
    input:
        calibration=results("calibration/solar_wing.h5"),
    output:
        results("mesh/solar_wing.h5"),
    params:
        wing=WING,
    log:
        logs("mesh/solar_wing.log"),
    benchmark:
        benchmarks("mesh/solar_wing.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/mesh_solar_wing.py"


rule modal_solar_wing:
    input:
        mesh=results("mesh/solar_wing.h5"),
        book=WING_BOOK,
    output:
        h5=results("modal/solar_wing.h5"),
        table=report_file(results("tables/wing_spin_sweep.csv")),
    params:
        caption=report_caption(results("tables/wing_spin_sweep.csv")),
        wing=WING,
        solver=config["modal_solver"],
    log:
        logs("modal/solar_wing.log"),
    benchmark:
        benchmarks("modal/solar_wing.tsv")
    threads: 1
    resources:
        mem_mb=600,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/modal_solar_wing.py"


# Figs 3.9-3.15: one job draws all of them (same inputs; one start-up instead of seven)
rule wing_figures:
    input:
        modal=results("modal/solar_wing.h5"),
        mesh=results("mesh/solar_wing.h5"),
        book=WING_BOOK,
    output:
        **{_wfig: report_file(results(f"figures/{_wfig}.png")) for _wfig in WING_FIGURES},
    params:
        caption=report_caption([results(f"figures/{_wfig}.png") for _wfig in WING_FIGURES]),
        figures={_wfig: {"kind": _wkind, "arg": _warg, "title": _wtitle}
                 for _wfig, (_wkind, _warg, _wtitle) in WING_FIGURES.items()},
        n_modes=WING.get("figures", {}).get("n_modes", 10),
    log:
        logs("figures/wing_figures.log"),
    benchmark:
        benchmarks("figures/wing_figures.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/wing_figures.py"


# --- study beyond the book (docs/solar_wing.md): Table 3.8 modes 7-10 against the calibrated layout
TARGETS["gaps_solar_wing"] = ([results("tables/table_3_8_extended.csv"), results("tables/wing_mode_sensitivity.csv")]
                              if config["solar_wing_study"]["enabled"] else [])


rule wing_calibration_study:
    input:
        book=WING_BOOK,
        calibration=results("calibration/solar_wing.h5"),
    output:
        table=report_file(results("tables/table_3_8_extended.csv")),
        sensitivity=report_file(results("tables/wing_mode_sensitivity.csv")),
    params:
        caption=report_caption(results("tables/table_3_8_extended.csv"), results("tables/wing_mode_sensitivity.csv")),
        wing=WING,
        study=config["solar_wing_study"],
    log:
        logs("calibration/solar_wing_study.log"),
    benchmark:
        benchmarks("calibration/solar_wing_study.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=3,
    conda:
        ENV
    script:
        "../scripts/wing_calibration_study.py"
