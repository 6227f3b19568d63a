# Spinning beams (book 3.2.1): mesh -> modal sweep -> Tables 3.2-3.6, the Table 3.1 errata
# table and Figs 3.2-3.7.  Scripts: one per rule; the generated table and figure rules share
# one per family (beam_table.py, beam_figure.py).

BOOK_VALUES = reference("book_values.yaml")
# book tables of 3.2.1: table -> (modal cases it reads, its config under beam_reports)
BEAM_TABLES = {
    "table_3_2": (["symmetric"], "table_3_2"),
    "table_3_3": (["example_1", "example_1_nowarp", "example_2", "example_2_nowarp"], "table_3_3"),
    "table_3_3_saint_venant": (["example_1_saint_venant", "example_2_saint_venant"], "table_3_3"),
    "table_3_4": (["example_3"], "table_3_4"),
    "table_3_5": (["example_1"], "table_3_5"),
    "table_3_6": (["example_2"], "table_3_6"),
}
# figures of 3.2.1: figure -> (kind, [(case, label, linestyle)], title, mode-shape speed index)
BEAM_FIGURES = {
    "fig_3_2": ("mode_shapes", [("example_3", "", "-")], "Mode shapes of Example III, Ω* = {s}", 0),
    "fig_3_3": ("mode_shapes", [("example_3", "", "-")], "Mode shapes of Example III, Ω* = {s}", 1),
    "fig_3_4": ("spin_curves", [("example_1", "", "-")], "Natural frequencies versus spin speed, Example I", None),
    "fig_3_5": ("spin_curves", [("example_2", "", "-")], "Natural frequencies versus spin speed, Example II", None),
    "fig_3_6": ("spin_curves", [("example_1", "warping", "-"), ("example_1_nowarp", "no warping", "--")],
                "Warping effect, Example I", None),
    "fig_3_7": ("spin_curves", [("example_2", "warping", "-"), ("example_2_nowarp", "no warping", "--")],
                "Warping effect, Example II", None),
}

TARGETS["spinning_beam"] = (
    [results(f"tables/{t}.csv") for t in BEAM_TABLES]
    + [results("tables/errata_table_3_1.csv"), results("tables/mode_phases_example_3.csv")]
    + [results(f"figures/{f}.png") for f in BEAM_FIGURES]
)


rule mesh_beam:
    output:
        results("mesh/beam_{case}.h5"),
    params:
        beam=lambda w: beam_cfg(w.case),
        case=lambda w: mesh_case_cfg(w.case),
    log:
        logs("mesh/beam_{case}.log"),
    benchmark:
        benchmarks("mesh/beam_{case}.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/mesh_beam.py"


rule modal_sweep:
    input:
        mesh=results("mesh/beam_{case}.h5"),
    output:
        results("modal/beam_{case}.h5"),
    params:
        case=lambda w: case_cfg(w.case),
        solver=config["modal_solver"],
        extra_omega_star=lambda w: table_points(w.case, BEAM_TABLES, BEAM_FIGURES),
    log:
        logs("modal/beam_{case}.log"),
    benchmark:
        benchmarks("modal/beam_{case}.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/modal_sweep.py"


for _table, (_cases, _spec) in BEAM_TABLES.items():

    rule:
        name:
            _table
        input:
            book=BOOK_VALUES,
            **{c: modal(c) for c in _cases},
        output:
            report_file(results(f"tables/{_table}.csv")),
        params:
            caption=report_caption(results(f"tables/{_table}.csv")),
            table=_table,
            spec=config["beam_reports"][_spec],
        log:
            logs(f"tables/{_table}.log"),
        benchmark:
            benchmarks(f"tables/{_table}.tsv")
        threads: 1
        resources:
            mem_mb=500,
            runtime=2,
        conda:
            ENV
        script:
            "../scripts/beam_table.py"


rule errata_table_3_1:
    input:
        book=BOOK_VALUES,
    output:
        report_file(results("tables/errata_table_3_1.csv")),
    params:
        caption=report_caption(results("tables/errata_table_3_1.csv")),
        beams={k: config["beams"][k] for k in ("example_1", "example_2", "example_3")},
    log:
        logs("tables/errata_table_3_1.log"),
    benchmark:
        benchmarks("tables/errata_table_3_1.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/errata_table_3_1.py"


# the phases between the parts of Example III's complex modes at the speed of Fig 3.3 (3.2.1.3)
rule mode_phases_example_3:
    input:
        modal=modal("example_3"),
        book=BOOK_VALUES,
    output:
        report_file(results("tables/mode_phases_example_3.csv")),
    params:
        caption=report_caption(results("tables/mode_phases_example_3.csv")),
        omega_star=config["beam_reports"]["mode_shapes"]["omega_star"][1],
        n_modes=config["beam_reports"]["mode_shapes"]["n_modes"],
    log:
        logs("tables/mode_phases_example_3.log"),
    benchmark:
        benchmarks("tables/mode_phases_example_3.tsv")
    threads: 1
    resources:
        mem_mb=500,
        runtime=2,
    conda:
        ENV
    script:
        "../scripts/mode_phases.py"


for _fig, (_kind, _series, _title, _k) in BEAM_FIGURES.items():
    _shapes = config["beam_reports"]["mode_shapes"]

    rule:
        name:
            _fig
        input:
            [modal(c) for c, _, _ in _series],
        output:
            report_file(results(f"figures/{_fig}.png")),
        params:
            caption=report_caption(results(f"figures/{_fig}.png")),
            kind=_kind,
            series=[[label, ls] for _, label, ls in _series],
            title=_title.format(s=_shapes["omega_star"][_k]) if _k is not None else _title,
            omega_star=_shapes["omega_star"][_k] if _k is not None else None,
            n_modes=(_shapes if _kind == "mode_shapes" else config["beam_reports"]["spin_curves"])["n_modes"],
        log:
            logs(f"figures/{_fig}.log"),
        benchmark:
            benchmarks(f"figures/{_fig}.tsv")
        threads: 1
        resources:
            mem_mb=500,
            runtime=2,
        conda:
            ENV
        script:
            "../scripts/beam_figure.py"
