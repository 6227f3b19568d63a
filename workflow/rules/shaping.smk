# Input shaping (book chapter 5): rest-to-rest slews of the spacecraft with rotating wings
# (plant: SC_SYSTEM of spacecraft.parameter_set, common.smk) -> shaper designs -> slew
# simulations on the nominal and perturbed plants, the residual-vibration sweep and the
# maneuver-time trade-off -> Figs 5.13-5.31 (one rule, shaping_figures) and tables.

SHAPING = config["shaping"]
_R = SHAPING["robustness"]
# the nominal plant's damping (flexsc.stages.shaping.nominal_damping): simulated with every frequency
# error besides the robustness list's dampings (flexsc.stages.shaping.plant_cases)
_Z0 = float(config["spacecraft"]["damping_ratio"])
_DAMPINGS = sorted({*map(float, _R["damping"]), _Z0})
_E_MAX, _Z_MAX = max(_R["freq_error_pct"]), max(_DAMPINGS)
# figure -> (quantity, components, [(shaper, freq error %, damping)], title)
SHAPING_FIGURES = {
    "fig_5_13": ("torque", [0, 1, 2], [("unshaped", 0.0, _Z0), ("zv", 0.0, _Z0)], "Controlled torque"),
    "fig_5_14": ("omega", [0, 1, 2], [("unshaped", 0.0, _Z0), ("zv", 0.0, _Z0)], "Angular velocities"),
    "fig_5_15": ("eta", [0, 1, 2], [("unshaped", 0.0, _Z0), ("zv", 0.0, _Z0)], "Modal coordinates of the solar array"),
    "fig_5_16": ("tip", [1, 2], [("unshaped", 0.0, _Z0), ("zv", 0.0, _Z0)], "Tip displacement of the solar array (floating frame)"),
    "fig_5_17": ("euler_deg", [0, 1, 2], [("unshaped", 0.0, _Z0), ("zv", 0.0, _Z0)], "Attitude (Euler angles, 3-2-1)"),
    "fig_5_18": ("attitude_error_deg", [0], [("unshaped", 0.0, _Z0), ("zv", 0.0, _Z0)], "Attitude error from the target"),
    "fig_5_19": ("eta", [0, 1, 2], [("zv", e, _Z0) for e in _R["freq_error_pct"]], "VA-ZV: modal coordinates with frequency error"),
    "fig_5_20": ("eta", [0, 1, 2], [("zv", 0.0, z) for z in _DAMPINGS], "VA-ZV: modal coordinates with damping"),
    "fig_5_21": ("schematic", 2, [], "ZVD input shaper"),
    "fig_5_22": ("schematic", 3, [], "ZVDD input shaper"),
    "fig_5_23": ("torque", [0, 1, 2], [(s, 0.0, _Z0) for s in ("zv", "zvd", "zvdd")], "Torques of the three shapers"),
    "fig_5_24": ("omega", [0, 1, 2], [(s, 0.0, _Z0) for s in ("zv", "zvd", "zvdd")], "Angular velocities, three shapers"),
    "fig_5_25": ("tip", [1, 2], [(s, 0.0, _Z0) for s in ("zv", "zvd", "zvdd")], "Tip deflection, three shapers"),
    "fig_5_26": ("eta", [0], [("zvd", e, _Z0) for e in _R["freq_error_pct"]], "VA-ZVD: first modal coordinate with frequency error"),
    "fig_5_27": ("eta", [0], [("zvdd", e, _Z0) for e in _R["freq_error_pct"]], "VA-ZVDD: first modal coordinate with frequency error"),
    "fig_5_28": ("tip", [1, 2], [(s, _E_MAX, _Z0) for s in ("zv", "zvd", "zvdd")], f"Tip deflection, frequency error {_E_MAX:g} %"),
    "fig_5_29": ("eta", [0], [("zvd", 0.0, z) for z in _DAMPINGS], "VA-ZVD: first modal coordinate with damping"),
    "fig_5_30": ("eta", [0], [("zvdd", 0.0, z) for z in _DAMPINGS], "VA-ZVDD: first modal coordinate with damping"),
    "fig_5_31": ("tip", [1, 2], [(s, 0.0, _Z_MAX) for s in ("zv", "zvd", "zvdd")], f"Tip deflection, damping {_Z_MAX:g}"),
}
SLEWS = expand(results("sim/slew_{shaper}.h5"), shaper=SHAPING["shapers"])
# the subtrees the rules read (flexsc.stages.shaping: maneuver_spec_from_config, design_from_config):
# a design does not read the settling time, a slew of a design only its intervals
_M, _S = SHAPING["maneuver"], SHAPING["solver"]
SHAPING_DESIGN_MANEUVER = {k: v for k, v in _M.items() if k != "settle"}
SHAPING_INTERVALS = {"n_intervals": SHAPING["design"]["n_intervals"]}
SHAPING_TORQUE_SOLVER = {k: v for k, v in _S.items() if k != "output_step"}

TARGETS["shaping"] = (
    [results(f"figures/{f}.png") for f in SHAPING_FIGURES]
    + [results("tables/shaping_residuals.csv"), results("tables/shaping_sweep.csv"),
       results("figures/shaping_sensitivity.png"), results("tables/shaping_tradeoff.csv"),
       results("figures/shaping_tradeoff.png")]
)


rule shaping_design:
    input:
        system=SC_SYSTEM,
    output:
        results("shaping/{shaper}.h5"),
    wildcard_constraints:
        shaper="unshaped|zv|zvd|zvdd",
    params:
        cfg={"maneuver": SHAPING_DESIGN_MANEUVER, "design": SHAPING["design"], "torque": SHAPING["torque"],
             "tradeoff": {"durations": SHAPING["tradeoff"]["durations"]}, "solver": SHAPING_TORQUE_SOLVER},
    log:
        logs("shaping/{shaper}.log"),
    benchmark:
        benchmarks("shaping/{shaper}.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=3,
    conda:
        ENV
    script:
        "../scripts/shaping_design.py"


rule shaping_simulate:
    input:
        system=SC_SYSTEM,
        design=results("shaping/{shaper}.h5"),
    output:
        sim=results("sim/slew_{shaper}.h5"),
        metrics=results("shaping/metrics/{shaper}.csv"),
    wildcard_constraints:
        shaper="unshaped|zv|zvd|zvdd",
    params:
        cfg={"maneuver": _M, "design": SHAPING_INTERVALS, "torque": SHAPING["torque"],
             "robustness": SHAPING["robustness"], "solver": _S},
    log:
        logs("sim/slew_{shaper}.log"),
    benchmark:
        benchmarks("sim/slew_{shaper}.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/shaping_simulate.py"


rule shaping_sweep_chunk:
    input:
        system=SC_SYSTEM,
        designs=expand(results("shaping/{shaper}.h5"), shaper=SHAPING["shapers"]),
    output:
        results("shaping/sweep/chunk_{chunk}.h5"),
    wildcard_constraints:
        chunk=r"\d+",
    params:
        cfg={"maneuver": _M, "design": SHAPING_INTERVALS, "shapers": SHAPING["shapers"], "sweep": SHAPING["sweep"],
             "solver": _S},
    log:
        logs("shaping/sweep_chunk_{chunk}.log"),
    benchmark:
        benchmarks("shaping/sweep_chunk_{chunk}.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/shaping_sweep_chunk.py"


rule shaping_tradeoff:
    input:
        system=SC_SYSTEM,
    output:
        table=report_file(results("tables/shaping_tradeoff.csv")),
        figure=report_file(results("figures/shaping_tradeoff.png")),
    params:
        caption=report_caption(results("tables/shaping_tradeoff.csv"), results("figures/shaping_tradeoff.png")),
        cfg={k: SHAPING[k] for k in ("maneuver", "design", "torque", "tradeoff", "solver")},
    log:
        logs("shaping/tradeoff.log"),
    benchmark:
        benchmarks("shaping/tradeoff.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=3,
    conda:
        ENV
    script:
        "../scripts/shaping_tradeoff.py"


rule shaping_residuals:
    input:
        SLEWS,
    output:
        report_file(results("tables/shaping_residuals.csv")),
    params:
        caption=report_caption(results("tables/shaping_residuals.csv")),
        cfg={"maneuver": {k: _M[k] for k in ("duration", "settle")}, "shapers": SHAPING["shapers"]},
    log:
        logs("tables/shaping_residuals.log"),
    benchmark:
        benchmarks("tables/shaping_residuals.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/shaping_residuals.py"


rule shaping_sweep:
    input:
        expand(results("shaping/sweep/chunk_{chunk}.h5"), chunk=range(SHAPING["sweep"]["chunks"])),
    output:
        table=report_file(results("tables/shaping_sweep.csv")),
        figure=report_file(results("figures/shaping_sensitivity.png")),
    params:
        caption=report_caption(results("tables/shaping_sweep.csv"), results("figures/shaping_sensitivity.png")),
    log:
        logs("tables/shaping_sweep.log"),
    benchmark:
        benchmarks("tables/shaping_sweep.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/shaping_sweep.py"


# Figs 5.13-5.31: one job draws all of them (they read the same four slews; one job instead of
# nineteen saves their start-up, most of the time of each)
rule shaping_figures:
    input:
        SLEWS,
    output:
        **{_fig: report_file(results(f"figures/{_fig}.png")) for _fig in SHAPING_FIGURES},
    params:
        caption=report_caption([results(f"figures/{_fig}.png") for _fig in SHAPING_FIGURES]),
        specs={_fig: {"quantity": _q, "components": _c if _q != "schematic" else None,
                      "order": _c if _q == "schematic" else None,
                      "series": [list(s) for s in _series], "title": _title}
               for _fig, (_q, _c, _series, _title) in SHAPING_FIGURES.items()},
        shapers=SHAPING["shapers"],
        cfg={"maneuver": {"duration": _M["duration"]}},
    log:
        logs("figures/shaping_figures.log"),
    benchmark:
        benchmarks("figures/shaping_figures.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/shaping_figures.py"


# --- studies beyond the book (docs/shaping.md): the robustness ordering with one cause removed per variant
SHAPING_STUDY = config["shaping_study"]
TARGETS["gaps_shaping"] = ([results("tables/shaping_robustness_variants.csv"),
                            results("tables/shaping_robustness_ordering.csv")] if SHAPING_STUDY["enabled"] else [])


rule shaping_robustness_variant:
    input:
        system=SC_SYSTEM,
        designs=expand(results("shaping/{shaper}.h5"), shaper=SHAPING_STUDY["shapers"]),
    output:
        results("shaping/robustness_{variant}.csv"),
    wildcard_constraints:
        variant="three_modes|all_modes_shaped|tracking_torque|three_modes_tracking|book_setting",
    params:
        cfg={k: SHAPING[k] for k in ("maneuver", "design", "torque", "solver")},
        study={k: SHAPING_STUDY[k] for k in ("shapers", "freq_error_pct")},
    log:
        logs("shaping/robustness_{variant}.log"),
    benchmark:
        benchmarks("shaping/robustness_{variant}.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/shaping_robustness_variant.py"


rule shaping_robustness_variants:
    input:
        residuals=results("tables/shaping_residuals.csv"),
        variants=expand(results("shaping/robustness_{variant}.csv"), variant=SHAPING_STUDY["variants"]),
    output:
        table=report_file(results("tables/shaping_robustness_variants.csv")),
        ordering=report_file(results("tables/shaping_robustness_ordering.csv")),
    params:
        caption=report_caption(results("tables/shaping_robustness_variants.csv"), results("tables/shaping_robustness_ordering.csv")),
        study=SHAPING_STUDY,
        nominal_damping=_Z0,
    log:
        logs("tables/shaping_robustness_variants.log"),
    benchmark:
        benchmarks("tables/shaping_robustness_variants.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/shaping_robustness_variants.py"
