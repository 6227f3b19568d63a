# flexsc: the book "Rigid-Flexible Coupling Dynamics and Control of Flexible Spacecraft
# with Time-Varying Parameters" (Wang & Li, 2021) as one rebuildable workflow.
# Stages (one rules file each): mesh -> modal -> (shaping -> control -> simulate) -> report.
from pathlib import Path

from snakemake.utils import min_version

min_version("8.0")


# the default config (with the book's values); `--configfile other.yaml` overrides it
configfile: str(Path(workflow.basedir) / "config" / "config.yaml")


include: "workflow/rules/common.smk"


wildcard_constraints:
    case="|".join(CASES),


include: "workflow/rules/mesh.smk"
include: "workflow/rules/modal.smk"
include: "workflow/rules/calibration.smk"
include: "workflow/rules/system.smk"
include: "workflow/rules/shaping.smk"
include: "workflow/rules/control.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        [target for stage in TARGETS.values() for target in stage],
