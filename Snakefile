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


# one rules file per subsystem chain, in dependency order (flexsc.stages.SUBSYSTEMS, imported by
# common.smk; the same list names the stage modules and their parse-time checks)
for _chain in SUBSYSTEMS:

    include: f"workflow/rules/{_chain}.smk"


# the validation report reads the tables of every subsystem registered above
include: "workflow/rules/validation.smk"
# scenarios (config/scenarios.yaml), each a named run built by a nested Snakemake: the default run only
if not RUN_NAME:

    include: "workflow/rules/scenarios.smk"


rule all:
    default_target: True
    input:
        [target for stage in TARGETS.values() for target in stage],


# Every rule depends on the code it runs: the sha256 of the flexsc modules its script imports
# (transitively) is a param, so Snakemake re-runs exactly the rules whose code changed (params
# are a rerun trigger), and each artefact records it as `code_sha256` (see flexsc.io.provenance).
# Snakemake has no documented hook to add a param to every rule after the rules files are read, so
# this uses its internals `workflow.rules`, `Rule.script`, `Rule.params` and `Rule.set_params`
# (Snakemake 8-9): one place instead of a `code=` line in each of ~80 rules, each repeating its
# script's name.  tests/test_snakefile.py::test_every_script_rule_has_its_code_param fails if these
# internals change.
from flexsc.io.provenance import frozen_sources, script_code_hash  # noqa: E402

# (the parsed imports of each source are kept by content in .snakemake/flexsc/imports.json)
with frozen_sources(cache=Path(".snakemake") / "flexsc" / "imports.json"):
    for _rule in workflow.rules:
        if _rule.script is not None and "code" not in _rule.params.keys():
            _script = Path(workflow.basedir) / "workflow" / "rules" / str(_rule.script)
            _rule.set_params(code=script_code_hash(_script.resolve()))


# A job that ends with a message naming its config keys (a ConfigError or NumericalFailure of the
# job: flexsc.io.rule_io.fail_with_message) prints no traceback; the message is repeated after
# Snakemake's own error summary, so that it is the last thing on the console.
onstart:
    from flexsc.io.rule_io import clear_job_errors

    clear_job_errors()


onerror:
    from flexsc.io.rule_io import print_job_errors

    print_job_errors()
