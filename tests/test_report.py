"""Snakemake's own HTML report (README, "The two commands"): `snakemake --report report.html`.

Every book figure and table of the default targets (``rule all``: the union of ``TARGETS``)
is an output flagged with ``report_file`` (workflow/rules/common.smk): a caption from
workflow/report/captions.yaml, the category "Chapter N" and a subcategory (the book section,
"Tables" for tables); the landing page is workflow/report/workflow.rst.

Fast tests parse the workflow (Snakemake's API, no job runs); the integration test builds a
small target subset of the reduced config in a temporary directory, makes the report (a zip)
and checks that every file of the subset is in it, with its caption.  Set FLEXSC_REPORT_BUILD
to a directory where the reduced config was built in full (``snakemake --cores 2 --directory
DIR --configfile tests/config/config.yaml``) to check the report of every default target.
"""
import os
import zipfile
from pathlib import Path

import pytest
import yaml
from conftest import run_snakemake

ROOT = Path(__file__).resolve().parents[1]
TEST_CONFIG = ROOT / "tests" / "config" / "config.yaml"
CATALOGUE = ROOT / "workflow" / "report" / "captions.yaml"
# the small subset of the integration test: one chapter-3 figure and two tables (about 15 s)
SUBSET = ["results/tables/errata_table_3_1.csv", "results/tables/table_3_5.csv", "results/figures/fig_3_4.png"]


def _parse(configfile, workdir):
    """The parsed workflow (Snakefile, ``configfile``), its DAG of the default target not built."""
    from snakemake.api import SnakemakeApi
    from snakemake.settings.enums import Quietness
    from snakemake.settings.types import ConfigSettings, OutputSettings, ResourceSettings

    api = SnakemakeApi(OutputSettings(quiet={Quietness.ALL}, dryrun=True))
    api.__enter__()
    wf_api = api.workflow(resource_settings=ResourceSettings(cores=1),
                          config_settings=ConfigSettings(configfiles=[Path(configfile)] if configfile else []),
                          snakefile=ROOT / "Snakefile", workdir=Path(workdir))
    return wf_api._workflow


@pytest.fixture(scope="module", params=["default", "reduced"])
def parsed(request, tmp_path_factory):
    """(TARGETS, {output path: report flag}) of the workflow with the default or reduced config."""
    from snakemake.io import get_flag_value, is_flagged

    cwd = os.getcwd()
    try:
        wf = _parse(None if request.param == "default" else TEST_CONFIG, tmp_path_factory.mktemp("parse"))
        flags = {}
        for rule in wf.rules:
            for f in rule.output:
                if is_flagged(f, "report"):
                    flags[str(f)] = get_flag_value(f, "report")
        targets = [t for stage in wf.globals["TARGETS"].values() for t in stage]
    finally:
        os.chdir(cwd)  # the API changes into the working directory
    return targets, flags


def _book_results(targets):
    return sorted({t for t in targets if t.startswith(("results/figures/", "results/tables/"))})


def test_every_default_figure_and_table_is_in_the_report(parsed):
    targets, flags = parsed
    results = _book_results(targets)
    assert any(r.endswith(".png") for r in results) and any(r.endswith(".csv") for r in results)
    missing = [r for r in results if r not in flags]
    assert not missing, f"targets not flagged with report_file (workflow/rules/common.smk): {missing}"


def test_categories_subcategories_and_captions(parsed):
    targets, flags = parsed
    for r in _book_results(targets):
        flag = flags[r]
        assert flag.category.startswith("Chapter ") and flag.category[8:] in "34567", (r, flag.category)
        if r.endswith(".csv"):
            assert flag.subcategory == "Tables", r
        else:
            assert flag.subcategory and flag.subcategory != "Tables", r
        assert Path(str(flag.caption)).name == "caption.rst", r
        assert set(flag.labels) == {"result", "section", "file"}, r


def test_captions_render_and_name_the_book_figure():
    """Every caption is valid reStructuredText (docutils raises on any warning) and a book
    figure's caption names it; the invented figures (Figs 6.2-6.7, 7.1) say so."""
    from docutils.core import publish_parts

    cat = yaml.safe_load(CATALOGUE.read_text())
    for name, entry in cat.items():
        assert set(entry) == {"chapter", "section", "label", "caption"}, name
        publish_parts(entry["caption"], writer="html", settings_overrides={"halt_level": 2, "report_level": 5})
        if name.startswith("fig_") and name[4].isdigit():
            number = name[4:-4].replace("_", ".")
            assert f"Fig {number}" in entry["caption"] and entry["label"].startswith(f"Fig {number}"), name
    for name in [f"fig_6_{n}.png" for n in range(2, 8)] + ["fig_7_1.png"]:
        assert "project's own" in cat[name]["caption"], name


def test_multi_output_caption_names_each_file():
    """A rule with several report outputs gets one caption param naming each of them."""
    text = (ROOT / "workflow" / "rules" / "attitude_smc.smk").read_text()
    assert "caption=report_caption([results(f\"figures/fig_6_{n}.png\") for n in range(8, 14)])" in text
    from docutils.core import publish_parts
    cat = yaml.safe_load(CATALOGUE.read_text())
    rst = "\n".join(f"- ``{n}``: {cat[n]['caption']}" for n in ("fig_6_8.png", "fig_6_9.png"))
    html = publish_parts(rst, writer="html", settings_overrides={"halt_level": 2})["body"]
    assert "fig_6_8.png" in html and "fig_6_9.png" in html


def _report_names(report_zip):
    with zipfile.ZipFile(report_zip) as z:
        names = z.namelist()
        html = "\n".join(z.read(n).decode("utf-8", "replace") for n in names if n.endswith((".html", ".js")))
    return names, html


@pytest.mark.integration
def test_report_of_a_built_subset(tmp_path):
    work = tmp_path / "build"
    run_snakemake(ROOT, work, "--cores", "2", *SUBSET)
    report = tmp_path / "report.zip"
    run_snakemake(ROOT, work, "--report", str(report), *SUBSET)
    names, text = _report_names(report)
    for target in SUBSET:  # the zip holds report/data/raw/<id>/<file name>
        assert any(n.endswith("/" + Path(target).name) for n in names), (target, names[:20])
    # the captions, categories and the landing page
    cat = yaml.safe_load(CATALOGUE.read_text())
    assert "Chapter 3" in text and "Tables" in text and "3.2.1 Spinning beams" in text
    assert "Start with the Validation category" in text
    assert cat["fig_3_4.png"]["caption"].split(":")[1].strip()[:40] in text


@pytest.mark.integration
def test_report_of_a_full_reduced_build(tmp_path, request):
    """Every figure and table of the default targets is in the report of a full build (a copy of the
    session's reduced build, or the directory FLEXSC_REPORT_BUILD names)."""
    build = Path(os.environ.get("FLEXSC_REPORT_BUILD") or request.getfixturevalue("reduced_build_copy"))
    cwd = os.getcwd()
    try:
        wf = _parse(TEST_CONFIG, tmp_path)
        targets = [t for stage in wf.globals["TARGETS"].values() for t in stage]
    finally:
        os.chdir(cwd)
    report = tmp_path / "report.zip"
    run_snakemake(ROOT, build, "--report", str(report))
    names, _ = _report_names(report)
    expected = _book_results(targets) + ["results/validation/index.html"]
    missing = [t for t in expected if not any(n.endswith("/" + Path(t).name) for n in names)]
    assert not missing, missing
