"""docs/config.md is generated from the schema and the default config (flexsc.io.config_reference)
and never drifts: every key of the default config has a unit and a source in the schema, every
unit is SI, and the config files carry book references, not process words."""
import re

import pytest

from flexsc.io.config import load_yaml, validate_config
from flexsc.io.config_reference import (config_leaves, render, schema_leaves, schema_node,
                                        unit_is_valid)

#: where a source may point: a book section, equation, table, figure, theorem or lemma, an
#: erratum, or an invented value with its reason
SOURCE = re.compile(r"^(\d+(\.\d+)*\b|(Eq|Eqs|Table|Tables|Fig|Figs|Theorem|Lemma) \d|erratum\b|invented: \S)")


@pytest.fixture(scope="module")
def schema(schema_path):
    return load_yaml(schema_path)


@pytest.fixture(scope="module")
def config(root):
    return load_yaml(root / "config" / "config.yaml")


def test_docs_config_md_is_the_rendered_reference(root, schema, config):
    committed = (root / "docs" / "config.md").read_text(encoding="utf-8")
    assert committed == render(schema, config), (
        "docs/config.md is stale: regenerate it with `python -m flexsc.io.config_reference > docs/config.md`")


def test_every_config_key_has_a_unit_and_a_source(schema, config):
    missing, bare = [], []
    for path in config_leaves(config):
        node = schema_node(schema, path)
        key = ".".join(map(str, path))
        if node is None:
            missing.append(key)
        elif not node.get("unit") or not node.get("source"):
            bare.append(key)
    assert not missing, f"config keys without a schema entry: {missing}"
    assert not bare, f"schema entries without unit or source: {bare}"


def test_every_schema_leaf_has_an_si_unit_and_a_book_source(schema):
    bad_units = {leaf.key: leaf.node.get("unit") for leaf in schema_leaves(schema)
                 if not unit_is_valid(leaf.node.get("unit"))}
    assert not bad_units, f"units outside the vocabulary (SI, '1', '-'): {bad_units}"
    bad_sources = {leaf.key: leaf.node.get("source") for leaf in schema_leaves(schema)
                   if not SOURCE.match(str(leaf.node.get("source", "")))}
    assert not bad_sources, f"sources that are not a book reference, an erratum or 'invented: <reason>': {bad_sources}"


@pytest.mark.parametrize("unit", ["1", "-", "m", "kg m^2", "N m s/rad", "N m s^2/rad^2", "1/(N m)", "m kg^-0.5",
                                  "kg^0.5 m", "1/V^2", "mV s/deg", "deg/s", "%", "C/m^2"])
def test_unit_vocabulary_accepts(unit):
    assert unit_is_valid(unit)


@pytest.mark.parametrize("unit", ["", "dps", "N m (book)", "kg/m/s", "m^x", "V/V per unit", None, "rad/s,"])
def test_unit_vocabulary_refuses(unit):
    assert not unit_is_valid(unit)


def test_custom_keywords_leave_validation_alone(schema, config):
    """unit and source are unknown to JSON Schema: the metaschema accepts them and the
    validator of flexsc.io.config ignores them (the default config validates, a bad value
    is still refused with its key)."""
    import copy

    import jsonschema

    from flexsc.io.config import ConfigError

    jsonschema.Draft202012Validator.check_schema(schema)
    validate_config(copy.deepcopy(config), schema)
    bad = copy.deepcopy(config)
    bad["hub_plate"]["plate"]["nu"] = 0.6
    with pytest.raises(ConfigError, match=r"hub_plate\.plate\.nu"):
        validate_config(bad, schema)


PROCESS = re.compile(r"\bissues? \d|\bissue-\d|\bL\d{3,4}\b|previous default", re.IGNORECASE)


@pytest.mark.parametrize("path", ["config/config.yaml", "tests/config/config.yaml",
                                  "workflow/schemas/config.schema.yaml", "workflow/report/captions.yaml"])
def test_config_files_cite_the_book_not_the_process(root, path):
    hits = [f"{path}:{i}: {line.strip()}" for i, line in
            enumerate((root / path).read_text(encoding="utf-8").splitlines(), 1) if PROCESS.search(line)]
    assert not hits, "\n".join(hits)
