"""Config validation and hashing.

The workflow's config is validated twice before any rule runs: against the JSON schema
(types, required keys, allowed ranges; the message names the dotted key and the allowed
range) and by :func:`check_references` for what a schema cannot say (a case naming a beam
that does not exist, a printed-value override of an unknown property).
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import yaml

__all__ = ["ConfigError", "canonical_json", "config_hash", "validate_config", "check_references",
           "load_schema", "beam_properties"]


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


def validate_config(config: dict, schema: dict | str | Path) -> None:
    """Raise :class:`ConfigError` naming the first offending key and its allowed range."""
    import jsonschema

    if not isinstance(schema, dict):
        schema = load_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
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
    when ``values: printed`` (Table 3.1 errata, see README)."""
    props = {k: v for k, v in beam.items() if k not in ("printed", "values", "description")}
    if beam.get("values", "corrected") == "printed":
        props.update(beam.get("printed", {}))
    return props
