"""Config validation and hashing.

The workflow's config is validated when the Snakefile is parsed, before any rule runs
(workflow/rules/common.smk): here against the JSON schema (types, required keys, allowed
ranges; integers must be integers, 12.0 is refused; no NaN or infinity anywhere; the
message names the dotted key and the allowed range) and by :func:`check_references` for
what a schema cannot say (a case naming a beam that does not exist, a printed-value
override of an unknown property); then by each subsystem's ``check_<subsystem>`` in
``flexsc.stages``.  :func:`check_yaml_syntax` reports a YAML syntax error with its file,
line and column.
"""
from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path
from typing import Any

import yaml

__all__ = ["ConfigError", "canonical_json", "config_hash", "validate_config", "check_references",
           "check_finite", "check_yaml_syntax", "load_schema", "beam_properties"]


class ConfigError(ValueError):
    """A config value is missing, of the wrong type or out of its allowed range."""


def canonical_json(obj: Any) -> str:
    """JSON with sorted keys and no whitespace: the same config always gives the same text."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False)


def config_hash(obj: Any) -> str:
    return hashlib.sha256(canonical_json(obj).encode()).hexdigest()


def load_schema(path: str | Path) -> dict:
    with open(path) as f:
        return yaml.safe_load(f)


def _allowed(schema: dict) -> str:
    parts = []
    if "type" in schema:
        parts.append(f"type {schema['type']}")
    for key, word in (("minimum", ">="), ("exclusiveMinimum", ">"), ("maximum", "<="),
                      ("exclusiveMaximum", "<")):
        if key in schema:
            parts.append(f"{word} {schema[key]}")
    if "enum" in schema:
        parts.append(f"one of {schema['enum']}")
    if "minItems" in schema:
        parts.append(f"at least {schema['minItems']} items")
    if "description" in schema:
        parts.append(f"({schema['description']})")
    return ", ".join(parts)


def check_yaml_syntax(path: str | Path) -> None:
    """Raise :class:`ConfigError` with file, line and column if ``path`` is not valid YAML."""
    try:
        with open(path) as f:
            yaml.safe_load(f)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark is not None else str(path)
        raise ConfigError(f"{where}: YAML syntax error: {err.problem or err.context}") from None
    except yaml.YAMLError as err:
        raise ConfigError(f"{path}: YAML syntax error: {err}") from None


def _walk(node, path=()):
    yield path, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _walk(v, path + (str(k),))
    elif isinstance(node, (list, tuple)):
        for i, v in enumerate(node):
            yield from _walk(v, path + (str(i),))


def check_finite(config: dict) -> None:
    """Raise :class:`ConfigError` naming every NaN or infinite number in the config (a schema
    range does not exclude NaN: every comparison with it is false)."""
    bad = [(".".join(p), v) for p, v in _walk(config) if isinstance(v, float) and not math.isfinite(v)]
    if bad:
        raise ConfigError("invalid config:\n  " + "\n  ".join(
            f"config key '{k}': value {v!r} not allowed; allowed: a finite number" for k, v in bad[:10]))


def _strict_validator(schema: dict):
    """Draft 2020-12 validator whose ``integer`` is a Python int (not 12.0, which the draft
    counts as an integer): a count given as a float is a typo."""
    import jsonschema

    base = jsonschema.Draft202012Validator
    checker = base.TYPE_CHECKER.redefine(
        "integer", lambda _checker, inst: isinstance(inst, int) and not isinstance(inst, bool))
    return jsonschema.validators.extend(base, type_checker=checker)(schema)


def validate_config(config: dict, schema: dict | str | Path) -> None:
    """Raise :class:`ConfigError` naming the first offending key and its allowed range."""
    if not isinstance(schema, dict):
        schema = load_schema(schema)
    check_finite(config)
    validator = _strict_validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    if errors:
        lines = []
        for err in errors[:10]:
            key = ".".join(str(p) for p in err.absolute_path) or "<top level>"
            if err.validator == "required":
                missing = err.message.split("'")[1] if "'" in err.message else err.message
                key = f"{key}.{missing}" if key != "<top level>" else missing
                lines.append(f"config key '{key}': required key is missing")
            elif err.validator == "additionalProperties":
                lines.append(f"config key '{key}': {err.message}")
            else:
                lines.append(f"config key '{key}': value {err.instance!r} not allowed; allowed: {_allowed(err.schema)}")
        raise ConfigError("invalid config:\n  " + "\n  ".join(lines))
    check_references(config)


def check_references(config: dict) -> None:
    beams = config.get("beams", {})
    for name, case in config.get("modal_cases", {}).items():
        if case["beam"] not in beams:
            raise ConfigError(f"config key 'modal_cases.{name}.beam': unknown beam '{case['beam']}'; "
                              f"allowed: one of {sorted(beams)}")
        if case.get("warping", False) and not beams[case["beam"]].get("EGamma"):
            raise ConfigError(f"config key 'modal_cases.{name}.warping': true needs "
                              f"'beams.{case['beam']}.EGamma' > 0")
    for name, beam in beams.items():
        for prop in beam.get("printed", {}):
            if prop not in beam:
                raise ConfigError(f"config key 'beams.{name}.printed.{prop}': not a property of the beam")
        if beam.get("GJ") is not None and beam.get("I_s") is None:
            raise ConfigError(f"config key 'beams.{name}.I_s': required when GJ is given (torsion modelled)")
        if beam.get("I_s") is not None:
            e2 = beam.get("e_y", 0.0) ** 2 + beam.get("e_z", 0.0) ** 2
            if beam["I_s"] <= beam["m"] * e2:
                raise ConfigError(f"config key 'beams.{name}.I_s': {beam['I_s']} must exceed "
                                  f"m*(e_y^2+e_z^2) = {beam['m'] * e2:.4g} kg m (it is about the shear centre)")


def beam_properties(beam: dict) -> dict:
    """The section properties to use: the corrected defaults, or the book's printed values
    when ``values: printed`` (Table 3.1 errata, see docs/errata.md)."""
    props = {k: v for k, v in beam.items() if k not in ("printed", "values", "description")}
    if beam.get("values", "corrected") == "printed":
        props.update(beam.get("printed", {}))
    return props
