# Stage: the validation report: every number the book publishes that the workflow
# computes, from the tables the other rules wrote, against workflow/reference/validation.yaml
# (where each number is, its tolerance, errata and explained deviations).  Include it last: it reads
# the tables every other rules file registered in TARGETS.
VALIDATION_SPEC = reference("validation.yaml")
VALIDATION_BOOKS = sorted(reference(p.name) for p in (Path(workflow.basedir) / "workflow" / "reference").glob("book_values*.yaml"))
# the dotted config keys where this run is not the book's setting (the default config, its schema
# defaults filled in); the numbers that depend on them are `not_comparable` in the report
_BOOK_SETTING = load_yaml(DEFAULT_CONFIG)
validate_config(_BOOK_SETTING, SCHEMA, fill_defaults=True)
# (only keys whose schema source is the book: a changed mesh, tolerance or study setting leaves a
# number comparable, its relative error shows the effect)
BOOK_SETTING_DIFFERS = book_setting_differences(
    [k for k in config_differences(_BOOK_SETTING, config) if k.split(".")[0] != "run"], load_schema(SCHEMA))
_BUILT = {t for stage in TARGETS.values() for t in stage}
VALIDATION_TABLES = sorted(
    {e["table"] for e in load_yaml(VALIDATION_SPEC)["entries"] if "table" in e}
    & {Path(t).stem for t in _BUILT if t.startswith(results("tables/")) and t.endswith(".csv")}
)


rule validation_report:
    input:
        spec=VALIDATION_SPEC,
        books=VALIDATION_BOOKS,
        tables=[results(f"tables/{t}.csv") for t in VALIDATION_TABLES],
    output:
        csv=report_file(results("validation/validation.csv")),
        md=results("validation/index.md"),
        html=report_file(results("validation/index.html")),
        figure=report_file(results("validation/book_vs_computed.png")),
    params:
        caption=report_caption(results("validation/index.html"), results("validation/validation.csv"),
                               results("validation/book_vs_computed.png")),
        tables=VALIDATION_TABLES,
        differs=BOOK_SETTING_DIFFERS,
    log:
        logs("validation/validation_report.log"),
    benchmark:
        benchmarks("validation/validation_report.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/validation_report.py"


TARGETS["validation"] = [results("validation/validation.csv"), results("validation/index.md"),
                         results("validation/index.html"), results("validation/book_vs_computed.png")]
