# Shared by every rules file (include it first): the config validation, the values that more
# than one rules file uses, the small helpers (the other rules files hold no `def`), TARGETS.
# A rules file uses names of another subsystem's file only through this one.
from copy import deepcopy
from pathlib import Path

# Snakefile put the checkout's own flexsc package (workflow/flexsc) first on sys.path
from flexsc.io.config import ParseCheckMemo, added_entries, apply_entries, load_yaml, validate_config
from flexsc.io.provenance import code_hash, frozen_sources

# --- config validation, all of it at parse time: `snakemake -n` refuses a bad value anywhere in
# the config before any job runs, naming the dotted key, its value and the allowed range.
SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")
# the modules of the checks: a change to their code checks every config again
CHECK_MODULES = ["flexsc.io.config"] + [f"flexsc.stages.{s}" for s in (
    "spinning_beam", "solar_wing", "spacecraft", "smart_beam", "shaping", "attitude_smc", "hub_plate",
    "attitude_hinf", "coupling", "testbed")]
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
    from flexsc.stages.shaping import check_shaping_section
    from flexsc.stages.smart_beam import check_smart_beam, check_smart_beam_speeds
    from flexsc.stages.solar_wing import check_solar_wing
    from flexsc.stages.spacecraft import check_spacecraft
    from flexsc.stages.spinning_beam import check_spinning_beam
    from flexsc.stages.attitude_smc import check_attitude_smc
    from flexsc.stages.hub_plate import check_hub_plate
    from flexsc.stages.attitude_hinf import check_attitude_hinf
    from flexsc.stages.coupling import check_coupling
    from flexsc.stages.testbed import check_testbed

    _given = deepcopy(config)
    # the schema (filling its defaults in, as snakemake.utils.validate would), NaN/inf anywhere,
    # integers given as floats, cross-references of beams and cases
    validate_config(config, SCHEMA, fill_defaults=True)
    # the semantic checks of each subsystem, once each (no rule script repeats them); the two
    # that need a model build it from the config here (smart beam: its critical spin speed;
    # shaping: the book-set spacecraft model).  Checks that need an artefact stay in their rule:
    # shaping on the fe parameter set (shaping_design, shaping_tradeoff: check_shaping_fe).
    check_spinning_beam(config)
    check_solar_wing(config["solar_wing"])
    check_spacecraft(config["spacecraft"], solar_wing=config["solar_wing"])
    check_smart_beam(config["smart_beam"])
    check_smart_beam_speeds(deepcopy(config["smart_beam"]))
    check_shaping_section(config["shaping"], deepcopy(config["spacecraft"]))
    # chapter 6-7 subsystems: add one `check_<subsystem>(config["<section>"])` line here and
    # its module to CHECK_MODULES
    check_attitude_smc(config["attitude_smc"])
    check_hub_plate(config["hub_plate"])
    check_attitude_hinf(config["attitude_hinf"])
    check_coupling(config["coupling"])
    check_testbed(config["testbed"])
    _PARSE_MEMO.put(_PARSE_KEY, added_entries(_given, config))

ENV = "../envs/flexsc.yaml"


def reference(name):
    """A book-values file of workflow/reference (an input of the rules that compare with it)."""
    return str(Path(workflow.basedir) / "workflow" / "reference" / name)


# --- values used by more than one rules file
# the spacecraft system artefact of spacecraft.parameter_set: the plant of the spacecraft
# simulations (spacecraft.smk) and of the input-shaping slews (shaping.smk)
SC_SYSTEM = f"results/system/spacecraft_{config['spacecraft']['parameter_set']}.h5"
# the smart-beam model keys: every smart-beam rule passes them (smart_beam.smk)
SB_MODEL = {k: config["smart_beam"][k] for k in ("beam", "n_elements", "patch", "patches", "voltage_limit")}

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
    return f"results/modal/beam_{case}.h5"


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

REPORT_CATALOGUE = load_yaml(Path(workflow.basedir) / "workflow" / "report" / "captions.yaml")
REPORT_CAPTION = "../report/caption.rst"  # relative to workflow/rules, the directory of every rules file


def _report_entry(path):
    name = Path(str(path)).name
    if name not in REPORT_CATALOGUE:
        raise ValueError(f"{path}: no entry {name!r} in workflow/report/captions.yaml "
                         "(every figure and table of the report needs a caption there)")
    return REPORT_CATALOGUE[name]


def report_file(path):
    """``path`` flagged for the report: caption template, category, subcategory, labels."""
    entry = _report_entry(path)
    chapter = str(entry["chapter"])
    category = chapter if chapter == "Validation" else f"Chapter {chapter}"
    table = str(path).endswith(".csv") and chapter != "Validation"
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
