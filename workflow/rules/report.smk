# Stage: tables and figures, named after the book's (results/tables/table_3_2.csv, ...).

TARGETS["spinning_beam"] = beam_report_targets()

for _table, (_cases, _spec) in BEAM_TABLES.items():

    rule:
        name:
            _table
        input:
            book=BOOK_VALUES,
            **{c: modal(c) for c in _cases},
        output:
            f"results/tables/{_table}.csv",
        params:
            table=_table,
            spec=config["beam_reports"][_spec],
        log:
            f"logs/tables/{_table}.log",
        benchmark:
            f"benchmarks/tables/{_table}.tsv"
        conda:
            ENV
        script:
            "../scripts/beam_table.py"


for _fig, (_kind, _series, _title, _k) in BEAM_FIGURES.items():
    _shapes = config["beam_reports"]["mode_shapes"]

    rule:
        name:
            _fig
        input:
            [modal(c) for c, _, _ in _series],
        output:
            f"results/figures/{_fig}.png",
        params:
            kind=_kind,
            series=[[label, ls] for _, label, ls in _series],
            title=_title.format(s=_shapes["omega_star"][_k]) if _k is not None else _title,
            omega_star=_shapes["omega_star"][_k] if _k is not None else None,
            n_modes=(_shapes if _kind == "mode_shapes" else config["beam_reports"]["spin_curves"])["n_modes"],
        log:
            f"logs/figures/{_fig}.log",
        benchmark:
            f"benchmarks/figures/{_fig}.tsv"
        conda:
            ENV
        script:
            "../scripts/beam_figure.py"


rule errata_table_3_1:
    input:
        book=BOOK_VALUES,
    output:
        "results/tables/errata_table_3_1.csv",
    params:
        beams={k: config["beams"][k] for k in ("example_1", "example_2", "example_3")},
    log:
        "logs/tables/errata_table_3_1.log",
    benchmark:
        "benchmarks/tables/errata_table_3_1.tsv"
    conda:
        ENV
    script:
        "../scripts/errata_table.py"


# --- solar wing (issue 4) ---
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
    "results/calibration/solar_wing.h5",
    "results/tables/table_3_8.csv",
    "results/modal/solar_wing.h5",
    "results/tables/wing_spin_sweep.csv",
] + [f"results/figures/{_f}.png" for _f in WING_FIGURES]

for _wfig, (_wkind, _warg, _wtitle) in WING_FIGURES.items():

    rule:
        name:
            _wfig
        input:
            modal="results/modal/solar_wing.h5",
            mesh="results/mesh/solar_wing.h5",
            book=WING_BOOK,
        output:
            f"results/figures/{_wfig}.png",
        params:
            kind=_wkind,
            arg=_warg,
            title=_wtitle,
            n_modes=config.get("solar_wing", {}).get("figures", {}).get("n_modes", 10),
        log:
            f"logs/figures/{_wfig}.log",
        benchmark:
            f"benchmarks/figures/{_wfig}.tsv"
        conda:
            ENV
        script:
            "../scripts/wing_figure.py"


# --- spacecraft with rotating wings (issue 4) ---
SC_BOOK_VALUES = str(Path(workflow.basedir) / "workflow" / "reference" / "book_values_spacecraft.yaml")
SC_FIGS = {}   # rate -> its four figures (Figs 3.21-3.24 for the first rate, 3.25-3.28 the second)
for _i, _rate in enumerate(SC_RATES[:2]):
    SC_FIGS[_rate] = [f"results/figures/fig_3_{21 + 4 * _i + _k}.png" for _k in range(4)]


rule spacecraft_table_3_9:
    input:
        **{s: f"results/system/spacecraft_{s}.h5" for s in SC_SETS},
    output:
        "results/tables/table_3_9.csv",
    params:
        kind="table_3_9",
        sets=SC_SETS,
        angles_deg=SC["frequency_angles_deg"],
        n_modes=SC["n_system_modes"],
    log:
        "logs/tables/table_3_9.log",
    benchmark:
        "benchmarks/tables/table_3_9.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


rule spacecraft_parameters:
    input:
        book="results/system/spacecraft_book.h5",
        fe="results/system/spacecraft_fe.h5",
    output:
        "results/tables/spacecraft_parameters.csv",
    params:
        kind="parameters",
        angles_deg=SC["frequency_angles_deg"],
    log:
        "logs/tables/spacecraft_parameters.log",
    benchmark:
        "benchmarks/tables/spacecraft_parameters.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


rule fig_3_17:
    input:
        **{s: f"results/system/spacecraft_{s}.h5" for s in SC_SETS},
    output:
        "results/figures/fig_3_17.png",
    params:
        kind="fig_3_17",
        sets=SC_SETS,
    log:
        "logs/figures/fig_3_17.log",
    benchmark:
        "benchmarks/figures/fig_3_17.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


rule fig_3_18:
    input:
        system=SC_SIM_SYSTEM,
    output:
        "results/figures/fig_3_18.png",
    params:
        kind="fig_3_18",
    log:
        "logs/figures/fig_3_18.log",
    benchmark:
        "benchmarks/figures/fig_3_18.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


# Figs 3.16 (schematic) and 3.19 (system mode shapes) draw the FE wing: fe set only
if "fe" in SC_SETS:

    rule fig_3_16:
        input:
            system="results/system/spacecraft_fe.h5",
            wing="results/modal/solar_wing.h5",
        output:
            "results/figures/fig_3_16.png",
        params:
            kind="fig_3_16",
            angles_deg=SC["frequency_angles_deg"],
        log:
            "logs/figures/fig_3_16.log",
        benchmark:
            "benchmarks/figures/fig_3_16.tsv"
        conda:
            ENV
        script:
            "../scripts/spacecraft_report.py"

    rule fig_3_19:
        input:
            system="results/system/spacecraft_fe.h5",
            wing="results/modal/solar_wing.h5",
        output:
            "results/figures/fig_3_19.png",
        params:
            kind="fig_3_19",
            gamma_deg=0.0,
            n_modes=SC["n_system_modes"],
        log:
            "logs/figures/fig_3_19.log",
        benchmark:
            "benchmarks/figures/fig_3_19.tsv"
        conda:
            ENV
        script:
            "../scripts/spacecraft_report.py"

    TARGETS["spacecraft_fe_figures"] = ["results/figures/fig_3_16.png", "results/figures/fig_3_19.png"]


rule fig_3_20:
    input:
        system=SC_SIM_SYSTEM,
    output:
        "results/figures/fig_3_20.png",
    params:
        kind="fig_3_20",
        angles_deg=SC["frequency_angles_deg"],
        bode=SC["bode"],
    log:
        "logs/figures/fig_3_20.log",
    benchmark:
        "benchmarks/figures/fig_3_20.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


for _rate, _figs in SC_FIGS.items():

    rule:
        name:
            f"spacecraft_sim_figures_{_rate.replace('.', 'p')}"
        input:
            sim=f"results/sim/zero_input_{_rate}.h5",
        output:
            _figs,
        params:
            kind="sim_figures",
            rate_dps=float(_rate),
        log:
            f"logs/figures/zero_input_{_rate}.log",
        benchmark:
            f"benchmarks/figures/zero_input_{_rate}.tsv"
        conda:
            ENV
        script:
            "../scripts/spacecraft_report.py"


rule spacecraft_first_vs_zero_order:
    input:
        book=SC_BOOK_VALUES,
        sims=[f"results/sim/zero_input_{r}.h5" for r in SC_RATES],
    output:
        "results/tables/first_vs_zero_order.csv",
    params:
        kind="first_vs_zero",
        rates=[float(r) for r in SC_RATES],
    log:
        "logs/tables/first_vs_zero_order.log",
    benchmark:
        "benchmarks/tables/first_vs_zero_order.tsv"
    conda:
        ENV
    script:
        "../scripts/spacecraft_report.py"


TARGETS["spacecraft"] = (
    [f"results/system/spacecraft_{s}.h5" for s in SC_SETS]
    + ["results/tables/table_3_9.csv", "results/tables/first_vs_zero_order.csv",
       "results/tables/momentum_drift.csv"]
    + (["results/tables/spacecraft_parameters.csv"] if "fe" in SC_SETS else [])
    + ["results/figures/fig_3_17.png", "results/figures/fig_3_18.png", "results/figures/fig_3_20.png"]
    + [f for figs in SC_FIGS.values() for f in figs]
    + [f"results/sim/zero_input_{r}.h5" for r in SC_RATES]
)


# --- smart beam and vibration control (issue 3) ---

TARGETS["smart_beam"] = [
    "results/modal/smart_beam.h5",
    "results/control/lqr.h5",
    "results/tables/ppf_impulse.csv",
    "results/tables/ppf_random.csv",
    "results/tables/ppf_gains.csv",
    "results/figures/fig_4_5.png",
    "results/figures/fig_4_6.png",
    "results/control/saturated.h5",
    "results/tables/saturated_cases.csv",
    "results/figures/fig_4_2.png",
    "results/figures/fig_4_3.png",
    "results/figures/fig_4_4.png",
    "results/tables/spin_ramp_settling.csv",
    "results/figures/fig_4_7.png",
    "results/control/smc.h5",
    "results/tables/smc_vs_lqr.csv",
    "results/figures/fig_smc_vs_lqr.png",
]


rule ppf_report:
    input:
        book=str(Path(workflow.basedir) / "workflow" / "reference" / "book_values_smart_beam.yaml"),
        ppf="results/control/ppf.h5",
        impulse="results/sim/ppf_impulse.h5",
        random="results/sim/ppf_random.h5",
    output:
        impulse="results/tables/ppf_impulse.csv",
        random="results/tables/ppf_random.csv",
        gains="results/tables/ppf_gains.csv",
        fig_4_5="results/figures/fig_4_5.png",
        fig_4_6="results/figures/fig_4_6.png",
    params:
        window=config["smart_beam"]["sim"]["envelope_window"],
    log:
        "logs/tables/ppf_report.log",
    benchmark:
        "benchmarks/tables/ppf_report.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_ppf_report.py"


rule saturated_report:
    input:
        case_1="results/sim/saturated_case_1.h5",
        case_2="results/sim/saturated_case_2.h5",
        case_3="results/sim/saturated_case_3.h5",
    output:
        table="results/tables/saturated_cases.csv",
        fig_4_2="results/figures/fig_4_2.png",
        fig_4_3="results/figures/fig_4_3.png",
        fig_4_4="results/figures/fig_4_4.png",
    params:
        actuators=config["smart_beam"]["saturated"]["actuators"],
        voltage_limit=config["smart_beam"]["voltage_limit"],
    log:
        "logs/tables/saturated_report.log",
    benchmark:
        "benchmarks/tables/saturated_report.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_saturated_report.py"


rule spin_ramp_report:
    input:
        "results/sim/spin_ramp.h5",
    output:
        table="results/tables/spin_ramp_settling.csv",
        fig_4_7="results/figures/fig_4_7.png",
    params:
        settle_fraction=config["smart_beam"]["ramp"]["settle_fraction"],
    log:
        "logs/tables/spin_ramp_report.log",
    benchmark:
        "benchmarks/tables/spin_ramp_report.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_spin_ramp_report.py"


rule smc_report:
    input:
        "results/sim/smc_vs_lqr.h5",
    output:
        table="results/tables/smc_vs_lqr.csv",
        fig="results/figures/fig_smc_vs_lqr.png",
    params:
        voltage_limit=config["smart_beam"]["voltage_limit"],
    log:
        "logs/tables/smc_report.log",
    benchmark:
        "benchmarks/tables/smc_report.tsv"
    conda:
        ENV
    script:
        "../scripts/smart_smc_report.py"


# --- input shaping (issue 5) ---
_R = SHAPING["robustness"]
_E_MAX, _Z_MAX = max(_R["freq_error_pct"]), max(_R["damping"])
# figure -> (quantity, components, [(shaper, freq error %, damping)], title)
SHAPING_FIGURES = {
    "fig_5_13": ("torque", [0, 1, 2], [("unshaped", 0.0, 0.0), ("zv", 0.0, 0.0)], "Controlled torque"),
    "fig_5_14": ("omega", [0, 1, 2], [("unshaped", 0.0, 0.0), ("zv", 0.0, 0.0)], "Angular velocities"),
    "fig_5_15": ("eta", [0, 1, 2], [("unshaped", 0.0, 0.0), ("zv", 0.0, 0.0)], "Modal coordinates of the solar array"),
    "fig_5_16": ("tip", [1, 2], [("unshaped", 0.0, 0.0), ("zv", 0.0, 0.0)], "Tip displacement of the solar array (floating frame)"),
    "fig_5_17": ("euler_deg", [0, 1, 2], [("unshaped", 0.0, 0.0), ("zv", 0.0, 0.0)], "Attitude (Euler angles, 3-2-1)"),
    "fig_5_18": ("attitude_error_deg", [0], [("unshaped", 0.0, 0.0), ("zv", 0.0, 0.0)], "Attitude error from the target"),
    "fig_5_19": ("eta", [0, 1, 2], [("zv", e, 0.0) for e in _R["freq_error_pct"]], "VA-ZV: modal coordinates with frequency error"),
    "fig_5_20": ("eta", [0, 1, 2], [("zv", 0.0, z) for z in _R["damping"]], "VA-ZV: modal coordinates with damping"),
    "fig_5_21": ("schematic", 2, [], "ZVD input shaper"),
    "fig_5_22": ("schematic", 3, [], "ZVDD input shaper"),
    "fig_5_23": ("torque", [0, 1, 2], [(s, 0.0, 0.0) for s in ("zv", "zvd", "zvdd")], "Torques of the three shapers"),
    "fig_5_24": ("omega", [0, 1, 2], [(s, 0.0, 0.0) for s in ("zv", "zvd", "zvdd")], "Angular velocities, three shapers"),
    "fig_5_25": ("tip", [1, 2], [(s, 0.0, 0.0) for s in ("zv", "zvd", "zvdd")], "Tip deflection, three shapers"),
    "fig_5_26": ("eta", [0], [("zvd", e, 0.0) for e in _R["freq_error_pct"]], "VA-ZVD: first modal coordinate with frequency error"),
    "fig_5_27": ("eta", [0], [("zvdd", e, 0.0) for e in _R["freq_error_pct"]], "VA-ZVDD: first modal coordinate with frequency error"),
    "fig_5_28": ("tip", [1, 2], [(s, _E_MAX, 0.0) for s in ("zv", "zvd", "zvdd")], f"Tip deflection, frequency error {_E_MAX:g} %"),
    "fig_5_29": ("eta", [0], [("zvd", 0.0, z) for z in _R["damping"]], "VA-ZVD: first modal coordinate with damping"),
    "fig_5_30": ("eta", [0], [("zvdd", 0.0, z) for z in _R["damping"]], "VA-ZVDD: first modal coordinate with damping"),
    "fig_5_31": ("tip", [1, 2], [(s, 0.0, _Z_MAX) for s in ("zv", "zvd", "zvdd")], f"Tip deflection, damping {_Z_MAX:g}"),
}

for _fig, (_q, _c, _series, _title) in SHAPING_FIGURES.items():

    rule:
        name:
            _fig
        input:
            expand("results/sim/slew_{shaper}.h5", shaper=SHAPING["shapers"]),
        output:
            f"results/figures/{_fig}.png",
        params:
            spec={"quantity": _q, "components": _c if _q != "schematic" else None,
                  "order": _c if _q == "schematic" else None,
                  "series": [list(s) for s in _series], "title": _title},
            shapers=SHAPING["shapers"],
            cfg={"maneuver": SHAPING["maneuver"]},
        log:
            f"logs/figures/{_fig}.log",
        benchmark:
            f"benchmarks/figures/{_fig}.tsv"
        conda:
            ENV
        script:
            "../scripts/shaping_figure.py"


rule shaping_residuals:
    input:
        expand("results/sim/slew_{shaper}.h5", shaper=SHAPING["shapers"]),
    output:
        "results/tables/shaping_residuals.csv",
    params:
        cfg={k: SHAPING[k] for k in ("maneuver", "shapers")},
    log:
        "logs/tables/shaping_residuals.log",
    benchmark:
        "benchmarks/tables/shaping_residuals.tsv"
    conda:
        ENV
    script:
        "../scripts/shaping_table.py"


rule shaping_sweep:
    input:
        expand("results/shaping/sweep/chunk_{chunk}.h5", chunk=range(SHAPING["sweep"]["chunks"])),
    output:
        table="results/tables/shaping_sweep.csv",
        figure="results/figures/shaping_sensitivity.png",
    params:
        cfg={k: SHAPING[k] for k in ("sweep",)},
    log:
        "logs/tables/shaping_sweep.log",
    benchmark:
        "benchmarks/tables/shaping_sweep.tsv"
    conda:
        ENV
    script:
        "../scripts/shaping_sweep.py"


TARGETS["shaping"] = (
    [f"results/figures/{f}.png" for f in SHAPING_FIGURES]
    + ["results/tables/shaping_residuals.csv", "results/tables/shaping_sweep.csv",
       "results/figures/shaping_sensitivity.png", "results/tables/shaping_tradeoff.csv",
       "results/figures/shaping_tradeoff.png"]
)
