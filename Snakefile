# flexsc: the book "Rigid-Flexible Coupling Dynamics and Control of Flexible Spacecraft
# with Time-Varying Parameters" (Wang & Li, 2021) as one rebuildable workflow.
# One rules file per subsystem chain (workflow/rules/<subsystem>.smk), its rules in chain
# order (mesh -> modal -> design -> simulate -> tables/figures); common.smk validates the
# whole config when this file is parsed, before any job.
import sys
from pathlib import Path

from snakemake.utils import min_version

min_version("8.0")

# the checkout's own flexsc package, installed or not (see also workflow/scripts/_checkout.py)
sys.path.insert(0, str(Path(workflow.basedir) / "workflow"))

from flexsc.io.config import check_yaml_syntax  # noqa: E402

# the default config (with the book's values); `--configfile other.yaml` overrides it.  A YAML
# syntax error in it is reported with its line and column here (one in a --configfile is
# reported by Snakemake itself, before this file is read).
DEFAULT_CONFIG = str(Path(workflow.basedir) / "config" / "config.yaml")
check_yaml_syntax(DEFAULT_CONFIG)


configfile: DEFAULT_CONFIG


# Snakemake's HTML report (`snakemake --report report.html`): this page is its landing content;
# the figures and tables are flagged in the rules files (report_file, common.smk).
report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"


wildcard_constraints:
    case="|".join(CASES),


include: "workflow/rules/spinning_beam.smk"
include: "workflow/rules/solar_wing.smk"
include: "workflow/rules/spacecraft.smk"
include: "workflow/rules/smart_beam.smk"
include: "workflow/rules/shaping.smk"


# chapters 6-7: each subsystem's rules file is included once it exists
for _chain in ["hub_plate", "attitude_hinf", "attitude_smc", "coupling", "testbed"]:
    if (Path(workflow.basedir) / "workflow" / "rules" / f"{_chain}.smk").exists():

        include: f"workflow/rules/{_chain}.smk"


# the validation report reads the tables of every subsystem registered above
include: "workflow/rules/validation.smk"


rule all:
    default_target: True
    input:
        [target for stage in TARGETS.values() for target in stage],


# Every rule depends on the code it runs: the sha256 of the flexsc modules its script imports
# (transitively) is a param, so Snakemake re-runs exactly the rules whose code changed (params
# are a rerun trigger), and each artefact records it as `code_sha256` (see flexsc.io.provenance).
from flexsc.io.provenance import frozen_sources, script_code_hash  # noqa: E402

# (the parsed imports of each source are kept by content in .snakemake/flexsc/imports.json)
with frozen_sources(cache=Path(".snakemake") / "flexsc" / "imports.json"):
    for _rule in workflow.rules:
        if _rule.script is not None and "code" not in _rule.params.keys():
            _script = Path(workflow.basedir) / "workflow" / "rules" / str(_rule.script)
            _rule.set_params(code=script_code_hash(_script.resolve()))
