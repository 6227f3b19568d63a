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

# --- spacecraft with rotating wings (issue 4) ---

# --- smart beam and vibration control (issue 3) ---
