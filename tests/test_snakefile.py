"""The Snakefile's plumbing: one registry of the subsystem chains, and the Snakemake internals it
relies on (see the comment at the bottom of the Snakefile) still behave as it assumes."""
import os
import re
from pathlib import Path

import pytest


@pytest.fixture(scope="module")
def parsed_workflow(root, tmp_path_factory):
    """The default workflow parsed through Snakemake's Python API, in a scratch working directory."""
    from snakemake.api import SnakemakeApi
    from snakemake.settings.enums import Quietness
    from snakemake.settings.types import ConfigSettings, OutputSettings, ResourceSettings

    cwd = os.getcwd()
    try:
        with SnakemakeApi(OutputSettings(quiet={Quietness.ALL}, dryrun=True)) as api:
            wf_api = api.workflow(resource_settings=ResourceSettings(cores=1), config_settings=ConfigSettings(),
                                  snakefile=root / "Snakefile", workdir=tmp_path_factory.mktemp("parse"))
            yield wf_api._workflow
    finally:
        os.chdir(cwd)


def test_every_script_rule_has_its_code_param(parsed_workflow):
    """``workflow.rules``, ``Rule.script``, ``Rule.params`` and ``Rule.set_params`` (Snakemake internals)
    still give every rule with a script the sha256 of the package modules it imports."""
    rules = list(parsed_workflow.rules)
    scripted = [r for r in rules if r.script is not None]
    assert len(scripted) > 50
    for rule in scripted:
        assert "code" in rule.params.keys(), rule.name
        assert re.fullmatch(r"[0-9a-f]{64}", rule.params.code), rule.name


def test_one_registry_of_subsystems(root):
    """flexsc.stages.SUBSYSTEMS names a stage module, a rules file and a check for each subsystem,
    and nothing else includes or lists them."""
    import importlib

    from flexsc.stages import SUBSYSTEMS
    from flexsc.stages.checks import _checks

    assert set(_checks()) == set(SUBSYSTEMS)
    rules = {p.stem for p in (root / "workflow" / "rules").glob("*.smk")}
    assert rules == set(SUBSYSTEMS) | {"common", "validation", "scenarios"}
    for name in SUBSYSTEMS:
        importlib.import_module(f"flexsc.stages.{name}")
    snakefile = (root / "Snakefile").read_text()
    assert not any(f"{name}.smk" in snakefile for name in SUBSYSTEMS)


def test_reference_inputs_are_relative(parsed_workflow):
    """Every input, log and benchmark of every rule is relative to the working directory (the
    book-values files, the schema and the captions included), so a moved tree plans no job."""
    for rule in parsed_workflow.rules:
        for item in [*rule.input, *rule.log, *([rule.benchmark] if rule.benchmark else [])]:
            if isinstance(item, str):
                assert not Path(item).is_absolute(), (rule.name, item)
