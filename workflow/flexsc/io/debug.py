"""Run one rule's job in-process, outside Snakemake's job machinery (to step into it with a
debugger, or to re-run one job by hand).

From the command line (the inputs must exist; run in the working directory of the build)::

    python workflow/scripts/<rule>.py --help
    python workflow/scripts/table_3_2.py --target results/tables/table_3_2.csv
    python workflow/scripts/mesh_beam.py --target results/mesh/beam_symmetric.h5 \\
        --configfile my.yaml --directory /path/to/build
    python -m flexsc.io.debug results/tables/table_3_2.csv     # any target: finds its script

From Python (a notebook, a debugger)::

    from flexsc.io.debug import mock_snakemake
    smk = mock_snakemake("results/mesh/beam_symmetric.h5", workdir="build")
    import runpy; mod = runpy.run_path("workflow/scripts/mesh_beam.py"); mod["main"](smk)

:func:`mock_snakemake` builds, from the Snakefile through Snakemake's Python API
(``snakemake.api``: the workflow is parsed with the same config files as on the command
line, including the parse-time config checks, and the DAG of the target is built as for
``snakemake -n <target>``), the ``snakemake`` object that the rule's script gets under
``script:``: a :class:`snakemake.iocontainers.Snakemake` with input, output, params,
wildcards, threads, resources, log, config and rule of the job that makes the target.  A
rule name without wildcards may be given instead of a file.  Nothing else of the job
machinery runs: no locks, no metadata, no benchmark, no conda environment; the output and
log directories are created.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

__all__ = ["mock_snakemake", "job_script", "snakemake_from_cli", "main"]

ROOT = Path(__file__).resolve().parents[3]          # workflow/flexsc/io/debug.py -> checkout
SNAKEFILE = ROOT / "Snakefile"


def _find_job(target_or_rule: str, configfile=None, workdir=".", snakefile=None):
    """(job, workflow) of the job that makes ``target_or_rule``, from the Snakefile's DAG."""
    from snakemake.api import SnakemakeApi
    from snakemake.settings.enums import Quietness
    from snakemake.settings.types import ConfigSettings, DAGSettings, OutputSettings, ResourceSettings

    workdir = Path(workdir).resolve()
    configfiles = [Path(configfile).resolve()] if configfile else []
    api = SnakemakeApi(OutputSettings(quiet={Quietness.ALL}, dryrun=True))
    with api:
        wf_api = api.workflow(resource_settings=ResourceSettings(cores=1),
                              config_settings=ConfigSettings(configfiles=configfiles),
                              snakefile=Path(snakefile or SNAKEFILE).resolve(), workdir=workdir)
        workflow = wf_api._workflow          # parses the Snakefile (and checks the config)
        is_rule = workflow.is_rule(target_or_rule)
        if is_rule and workflow.get_rule(target_or_rule).has_wildcards():
            raise SystemExit(f"rule {target_or_rule} has wildcards: give one of its output files as --target")
        workflow.dag_settings = DAGSettings(targets={target_or_rule})
        workflow._prepare_dag(forceall=False, ignore_incomplete=True, lock_warn_only=True, nolock=True)
        workflow._build_dag()
        for job in workflow.dag.jobs:
            if (job.rule.name == target_or_rule) if is_rule else (target_or_rule in job.output):
                return job, workflow
    raise SystemExit(f"no job of the workflow makes {target_or_rule!r}")


def mock_snakemake(target_or_rule: str, configfile: str | os.PathLike | None = None, workdir=".",
                   snakefile: str | os.PathLike | None = None):
    """The ``snakemake`` object of the job that makes ``target_or_rule`` (an output path
    relative to ``workdir``, or a rule without wildcards).  Its paths are relative to
    ``workdir``: run the script's ``main`` there (:func:`snakemake_from_cli` changes to it)."""
    from snakemake.iocontainers import Snakemake

    cwd = os.getcwd()
    try:
        job, workflow = _find_job(str(target_or_rule), configfile, workdir, snakefile)
        smk = Snakemake(job.input, job.output, job.params, job.wildcards, job.threads, job.resources, job.log,
                        workflow.config, job.rule.name, None, str(ROOT / "workflow" / "scripts"))
        smk.script = job_script(job)
    finally:
        os.chdir(cwd)
    return smk


def job_script(job) -> str | None:
    """Absolute path of the rule's ``script:`` (None for a rule without one)."""
    if not job.rule.script:
        return None
    return str((Path(job.rule.basedir.get_path_or_uri(secret_free=True)) / job.rule.script).resolve())


def _parser(prog: str, script: str | None, target_required: bool = True) -> argparse.ArgumentParser:
    what = f"the rule(s) of {Path(script).name}" if script else "a rule"
    p = argparse.ArgumentParser(
        prog=prog,
        description=f"Run one job of {what} in-process, outside Snakemake's job machinery: the "
                    "`snakemake` object (input, output, params, wildcards, threads, log, config) is "
                    "built from the Snakefile's DAG for the target, as `snakemake -n TARGET` would "
                    "plan it; the target's inputs must already exist.",
        epilog="example: python workflow/scripts/mesh_beam.py --target results/mesh/beam_symmetric.h5")
    p.add_argument("--target", required=target_required, help="an output file of the job (relative to "
                   "--directory), or a rule name without wildcards")
    p.add_argument("--configfile", help="a config overlay, as `snakemake --configfile`")
    p.add_argument("--directory", "-d", default=".", help="the working directory of the build (default: .)")
    p.add_argument("--snakefile", "-s", default=None, help=f"default: {SNAKEFILE}")
    return p


def snakemake_from_cli(script: str, argv=None):
    """For a rule script run from the command line: parse ``--target`` etc., build the job's
    ``snakemake`` object, change to the build directory and create the output and log
    directories.  Refuses a target whose rule runs another script."""
    args = _parser(f"python {os.path.relpath(script)}", script).parse_args(argv)
    smk = mock_snakemake(args.target, args.configfile, args.directory, args.snakefile)
    mine = Path(script).resolve()
    if smk.script is None or Path(smk.script) != mine:
        raise SystemExit(f"{args.target} is made by rule {smk.rule}, whose script is {smk.script}, not {mine}")
    os.chdir(Path(args.directory).resolve())
    for path in list(smk.output) + list(smk.log):
        Path(path).parent.mkdir(parents=True, exist_ok=True)
    print(f"rule {smk.rule}: {list(smk.input)} -> {list(smk.output)}", file=sys.stderr)
    return smk


def run_rule_script(main, namespace: dict, script: str) -> None:
    """The entry of every rule script: ``main(snakemake)`` with Snakemake's ``snakemake`` object
    when run by Snakemake's ``script:`` (a global of the script), else with the job built from
    the command line (``--target``, ``--help``: :func:`snakemake_from_cli`).

    A :class:`flexsc.io.config.ConfigError` or :class:`flexsc.core.errors.NumericalFailure` of
    the job (a message naming the config keys and what to do) ends it with that message only,
    no traceback (:func:`flexsc.io.rule_io.fail_with_message`; the job's log has the traceback);
    any other exception propagates with its traceback."""
    from .rule_io import fail_with_message

    smk = namespace.get("snakemake")
    with fail_with_message(smk.rule if smk is not None else None):
        main(smk if smk is not None else snakemake_from_cli(script))


def main(argv=None) -> None:
    """``python -m flexsc.io.debug TARGET``: run the script of the job that makes TARGET."""
    import runpy

    p = _parser("python -m flexsc.io.debug", None, target_required=False)
    p.add_argument("target_pos", nargs="?", metavar="TARGET", help="same as --target")
    args = p.parse_args(argv)
    target = args.target or args.target_pos
    if not target:
        p.error("give a TARGET (an output file or a rule name)")
    smk = mock_snakemake(target, args.configfile, args.directory, args.snakefile)
    if smk.script is None:
        raise SystemExit(f"rule {smk.rule} has no script")
    scripts = str(Path(smk.script).parent)
    if scripts not in sys.path:
        sys.path.insert(0, scripts)
    os.chdir(Path(args.directory).resolve())
    for path in list(smk.output) + list(smk.log):
        Path(path).parent.mkdir(parents=True, exist_ok=True)
    print(f"rule {smk.rule} ({smk.script}): {list(smk.input)} -> {list(smk.output)}", file=sys.stderr)
    runpy.run_path(smk.script, run_name="__flexsc_debug__")["main"](smk)


if __name__ == "__main__":
    main()
