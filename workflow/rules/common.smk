# Shared by every rules file (include it first): the config validation, the values that more
# than one rules file uses, the small helpers (the other rules files hold no `def`), TARGETS.
# A rules file uses names of another subsystem's file only through this one.
from copy import deepcopy
from pathlib import Path

from snakemake.utils import validate

# Snakefile put the checkout's own flexsc package (workflow/flexsc) first on sys.path
from flexsc.io.config import validate_config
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

# --- config validation, all of it at parse time: `snakemake -n` refuses a bad value anywhere in
# the config before any job runs, naming the dotted key, its value and the allowed range.
SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")
# the schema, NaN/inf anywhere, integers given as floats, cross-references of beams and cases
validate_config(config, SCHEMA)
# Snakemake's own validation, which also fills the schema's defaults into the config
validate(config, schema=SCHEMA)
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
# chapter 6-7 subsystems: add one `check_<subsystem>(config["<section>"])` line here
check_attitude_smc(config["attitude_smc"])
check_hub_plate(config["hub_plate"])
check_attitude_hinf(config["attitude_hinf"])
check_coupling(config["coupling"])
check_testbed(config["testbed"])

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
