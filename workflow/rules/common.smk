# Shared by every rules file (include it first): the config validation, the values that more
# than one rules file uses, the small helpers (the other rules files hold no `def`), TARGETS.
# A rules file uses names of another subsystem's file only through this one.
import functools
import os
from copy import deepcopy
from pathlib import Path

# Snakefile put the checkout's own flexsc package (workflow/flexsc) first on sys.path
from flexsc.io.config import (ConfigError, ParseCheckMemo, added_entries, apply_entries, book_setting_differences,
                              config_differences, config_hash, load_schema, load_yaml, merge_overlay, smart_beam_section,
                              validate_config)
from flexsc.io.provenance import code_hash, frozen_sources, tree_sha256
from flexsc.stages import SUBSYSTEMS, check_run


def checkout_file(*parts):
    """A file of the checkout (the directory of the Snakefile), as a path relative to the working
    directory: Snakemake's convention for every input, so that the metadata of a built tree
    names no absolute path and a copied or moved tree plans no job (docs/conventions.md)."""
    return os.path.relpath(Path(workflow.basedir, *parts), Path.cwd())


# --- config validation, all of it at parse time: `snakemake -n` refuses a bad value anywhere in
# the config before any job runs, naming the dotted key, its value and the allowed range.
SCHEMA = checkout_file("workflow", "schemas", "config.schema.yaml")
# the modules of the checks: a change to their code checks every config again
CHECK_MODULES = ["flexsc.io.config", "flexsc.stages", "flexsc.stages.checks"] + [f"flexsc.stages.{s}" for s in SUBSYSTEMS]
# a config that passed every check below with the same schema and code is not checked again
# (the checks import the numerics and build two models: most of a no-op run's time otherwise);
# the schema's defaults it got are filled in from the memo
_PARSE_MEMO = ParseCheckMemo(Path(".snakemake") / "flexsc" / "parse_checks.json")
with frozen_sources(cache=Path(".snakemake") / "flexsc" / "imports.json"):   # see Snakefile
    _PARSE_KEY = _PARSE_MEMO.key(config, SCHEMA, code_hash(CHECK_MODULES))
_defaults = _PARSE_MEMO.get(_PARSE_KEY)
if _defaults is not None:
    apply_entries(config, _defaults)
else:
    from flexsc.stages.checks import check_config

    _given = deepcopy(config)
    # the schema (filling its defaults in, as snakemake.utils.validate would), NaN/inf anywhere,
    # integers given as floats, cross-references of beams and cases
    validate_config(config, SCHEMA, fill_defaults=True)
    # the semantic checks of each subsystem, once each (no rule script repeats them)
    check_config(config)
    _PARSE_MEMO.put(_PARSE_KEY, added_entries(_given, config))

# --- named runs: `run: {name: <name>}` in an overlay sends every output, log and benchmark of the
# run to results/<name>/, logs/<name>/, benchmarks/<name>/, so an experiment never overwrites the
# book's tree; the default run (name "") keeps results/, logs/, benchmarks/ (README, "Your own study")
RUN_NAME = config["run"]["name"]
RUN_DIR = f"{RUN_NAME}/" if RUN_NAME else ""


def results(path):
    """``results/<path>`` of the default run, ``results/<run.name>/<path>`` of a named run."""
    return f"results/{RUN_DIR}{path}"


def logs(path):
    return f"logs/{RUN_DIR}{path}"


def benchmarks(path):
    return f"benchmarks/{RUN_DIR}{path}"


ENV = "../envs/flexsc.yaml"


# --- scenarios (scenarios.smk): config/scenarios.yaml maps a name to an overlay; each scenario is
# the config of this run with the overlay merged over it and run.name set to the scenario's name.
# The schema is checked here, at parse time, for every scenario; a scenario's semantic checks run
# when its nested build parses (its job then fails naming the key).
def _load_scenarios():
    path = Path(checkout_file("config", "scenarios.yaml"))
    if RUN_NAME or not path.exists():
        return {}
    scenarios = load_yaml(path) or {}
    if not isinstance(scenarios, dict):
        raise ConfigError(f"{path}: a mapping of scenario name to overlay, not {type(scenarios).__name__}")
    for name, overlay in scenarios.items():
        merged = merge_overlay(config, {**(overlay or {}), "run": {"name": str(name)}})
        try:
            validate_config(merged, SCHEMA)
            check_run(merged["run"])
        except ConfigError as err:
            raise ConfigError(f"scenario {name!r} of {path}: {err}") from None
    return {str(k): v or {} for k, v in scenarios.items()}


SCENARIOS = _load_scenarios()


@functools.lru_cache(maxsize=1)
def _scenario_hashes():
    """(config hash, code hash of the whole workflow) of a scenario job: a nested build depends on all
    of the workflow's code (it decides itself what to rebuild).  Called by the params of
    scenario_run only when a scenario is in the DAG, not on every parse."""
    code = tree_sha256(workflow.basedir, ["Snakefile", "workflow/rules/*.smk", "workflow/scripts/*.py",
                                          "workflow/flexsc/**/*.py", "workflow/schemas/*.yaml"])
    return config_hash(config), code


def scenario_config_sha256(wildcards):
    return _scenario_hashes()[0]


def scenario_workflow_code(wildcards):
    return _scenario_hashes()[1]


def reference(name):
    """A book-values file of workflow/reference (an input of the rules that compare with it)."""
    return checkout_file("workflow", "reference", name)


# --- values used by more than one rules file
# the spacecraft system artefact of spacecraft.parameter_set: the plant of the spacecraft
# simulations (spacecraft.smk) and of the input-shaping slews (shaping.smk)
SC_SYSTEM = results(f"system/spacecraft_{config['spacecraft']['parameter_set']}.h5")
# the smart-beam model keys (beam, mesh, patches, voltage limit), the one list of them: every
# smart-beam rule passes them (smart_beam.smk)
_SB_RESOLVED = smart_beam_section(config)
SB_MODEL = {k: _SB_RESOLVED[k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")}

# --- spinning beams: modal-case lookups (spinning_beam.smk)
CASES = list(config["modal_cases"])


def case_cfg(case):
    return config["modal_cases"][case]


def beam_cfg(case):
    return config["beams"][case_cfg(case)["beam"]]


def mesh_case_cfg(case):
    """The part of a modal case the mesh depends on (so a sweep change does not re-mesh)."""
    return {k: case_cfg(case)[k] for k in ("beam", "warping", "root_warping")}


def modal(case):
    return results(f"modal/beam_{case}.h5")


def table_points(case, tables, figures):
    """Spin speeds (Omega*) that the book tables and figures (catalogues of spinning_beam.smk)
    read from a case's sweep."""
    pts = []
    for cases, spec in tables.values():
        if case in cases:
            pts += config["beam_reports"][spec].get("omega_star", [])
    for kind, series, _, _ in figures.values():
        if kind == "mode_shapes" and case in [c for c, _, _ in series]:
            pts += config["beam_reports"]["mode_shapes"]["omega_star"]
    return sorted(set(float(p) for p in pts))


# Final targets of each subsystem: every rules file registers its own, `rule all` builds them all.
TARGETS = {}


# --- Snakemake's HTML report (`snakemake --report report.html`): every book figure and table is
# an output flagged with report_file(path) (caption, category "Chapter N", subcategory: the
# section for a figure, "Tables" for a table) and its rule has the param
# caption=report_caption(<its report outputs>), which workflow/report/caption.rst renders.  The
# captions, chapters and sections are in workflow/report/captions.yaml (keyed by file name).

REPORT_CATALOGUE = load_yaml(checkout_file("workflow", "report", "captions.yaml"))
REPORT_CAPTION = "../report/caption.rst"  # relative to workflow/rules, the directory of every rules file


def _report_entry(path):
    name = Path(str(path)).name
    parts = Path(str(path)).parts
    if "montecarlo" in parts[:-1]:
        # a campaign's files (results/montecarlo/<campaign>/<file>): entry "montecarlo/<file>",
        # its caption and label formatted with the campaign's name, category "Monte Carlo"
        campaign = parts[parts.index("montecarlo") + 1]
        entry = REPORT_CATALOGUE.get(f"montecarlo/{name}")
        if entry is None:
            raise ValueError(f"{path}: no entry 'montecarlo/{name}' in workflow/report/captions.yaml")
        return {**entry, "section": campaign, "label": f"{campaign}: {entry['label']}",
                "caption": entry["caption"].format(campaign=campaign)}
    if name not in REPORT_CATALOGUE:
        raise ValueError(f"{path}: no entry {name!r} in workflow/report/captions.yaml "
                         "(every figure and table of the report needs a caption there)")
    return REPORT_CATALOGUE[name]


def report_file(path):
    """``path`` flagged for the report: caption template, category, subcategory, labels."""
    entry = _report_entry(path)
    chapter = str(entry["chapter"])
    category = chapter if chapter in ("Validation", "Monte Carlo") else f"Chapter {chapter}"
    table = str(path).endswith(".csv") and chapter not in ("Validation", "Monte Carlo")
    return report(path, caption=REPORT_CAPTION, category=category,
                  subcategory="Tables" if table else entry["section"],
                  labels={"result": entry["label"], "section": entry["section"], "file": Path(str(path)).name})


def report_caption(*paths):
    """The caption param for report outputs ``paths`` (strings or lists of them):
    the caption of its one output, or an RST list naming each output with its caption."""
    flat = [str(p) for item in paths for p in ([item] if isinstance(item, (str, Path)) else item)]
    entries = [(Path(p).name, _report_entry(p)) for p in flat]
    if len(entries) == 1:
        return entries[0][1]["caption"]
    return "\n".join(f"- ``{name}``: {e['caption']}" for name, e in entries)
