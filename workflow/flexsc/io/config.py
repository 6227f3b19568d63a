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

import contextlib
import copy
import hashlib
import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any

import yaml

__all__ = ["ConfigError", "canonical_json", "config_hash", "validate_config", "check_references",
           "check_finite", "check_moved_keys", "check_yaml_syntax", "load_schema", "load_yaml", "beam_properties",
           "ParseCheckMemo", "BEAM_SECTION_KEYS", "smart_beam_section", "added_entries", "apply_entries",
           "dataclass_from_config", "config_subsection",
           "merge_overlay", "config_differences", "schema_leaf", "book_setting_differences"]


class ConfigError(ValueError):
    """A config value is missing, of the wrong type or out of its allowed range."""


def canonical_json(obj: Any) -> str:
    """JSON with sorted keys and no whitespace: the same config always gives the same text."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False)


def config_hash(obj: Any) -> str:
    return hashlib.sha256(canonical_json(obj).encode()).hexdigest()


# libyaml's loader where PyYAML was built with it (10x faster than the pure-Python one; the
# same documents): the config, the schema and the reference files are read at every parse
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(path: str | Path) -> Any:
    """A YAML file (safe loader)."""
    with open(path, "rb") as f:
        return yaml.load(f, Loader=_SAFE_LOADER)


def load_schema(path: str | Path) -> dict:
    return load_yaml(path)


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
        load_yaml(path)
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


def _strict_validator(schema: dict, fill_defaults: bool = False):
    """Draft 2020-12 validator whose ``integer`` is a Python int (not 12.0, which the draft
    counts as an integer): a count given as a float is a typo.  ``fill_defaults``: the
    validator also sets each missing property that has a ``default`` (a copy of it), where
    validation reaches it, before validating it: the recipe of the jsonschema FAQ that
    ``snakemake.utils.validate(set_default=True)`` uses, so one pass does both."""
    import jsonschema

    base = jsonschema.Draft202012Validator
    checker = base.TYPE_CHECKER.redefine(
        "integer", lambda _checker, inst: isinstance(inst, int) and not isinstance(inst, bool))
    validators = {}
    if fill_defaults:
        validate_properties = base.VALIDATORS["properties"]

        def set_defaults(validator, properties, instance, schema):
            if validator.is_type(instance, "object"):
                for prop, sub in properties.items():
                    if "default" in sub and prop not in instance:
                        instance[prop] = copy.deepcopy(sub["default"])
            yield from validate_properties(validator, properties, instance, schema)

        validators["properties"] = set_defaults
    return jsonschema.validators.extend(base, validators, type_checker=checker)(schema)


def check_moved_keys(config: dict, moved: dict) -> None:
    """Raise :class:`ConfigError` naming every key of ``config`` that an earlier version of the config
    had and that now lives elsewhere: ``moved`` maps a dotted key (``*``: any key at that level) to
    its new home (the schema's ``x-moved-keys``)."""
    def found(node, parts, path):
        if not parts:
            yield ".".join(path)
            return
        if not isinstance(node, dict):
            return
        head, *rest = parts
        for k in (list(node) if head == "*" else [head] if head in node else []):
            yield from found(node[k], rest, path + [str(k)])

    lines = [f"config key '{key}': moved; set {new} instead"
             for pattern, new in moved.items() for key in found(config, pattern.split("."), [])]
    if lines:
        raise ConfigError("invalid config:\n  " + "\n  ".join(lines))


def validate_config(config: dict, schema: dict | str | Path, fill_defaults: bool = False) -> None:
    """Raise :class:`ConfigError` naming the first offending key and its allowed range (a key that
    has moved: its new home, :func:`check_moved_keys`).  ``fill_defaults``: also fill the schema's
    defaults into ``config`` (in place, in the same pass)."""
    if not isinstance(schema, dict):
        schema = load_schema(schema)
    check_finite(config)
    check_moved_keys(config, schema.get("x-moved-keys", {}))
    validator = _strict_validator(schema, fill_defaults)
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


#: the section properties of a ``beams`` entry that a model built on it reads (Table 3.1)
BEAM_SECTION_KEYS = ("EI_y", "EI_z", "GJ", "EGamma", "I_s", "m", "L", "e_y", "e_z", "EA")


def smart_beam_section(config: dict) -> dict:
    """The ``smart_beam`` section with its host beam resolved: ``smart_beam.beam`` names an entry of
    ``beams`` (the Example III beam of Table 3.1 by default), whose section properties
    (:func:`beam_properties`, so ``values: printed`` applies too) replace the name.  One home for
    the host beam: the spinning-beam tables and the smart beam read the same keys."""
    section = config["smart_beam"]
    name = section["beam"]
    beams = config.get("beams", {})
    if name not in beams:
        raise ConfigError(f"config key 'smart_beam.beam': unknown beam {name!r}; allowed: one of {sorted(beams)}")
    props = beam_properties(beams[name])
    return {**section, "beam": {k: props.get(k) for k in BEAM_SECTION_KEYS}}


# --- the parse-time checks, once per (config, schema, code) ------------------------------------
def added_entries(before: Any, after: Any, path: tuple = ()) -> list[list]:
    """``[[key, ..., value], ...]``: the entries of ``after`` that ``before`` lacks (dict keys added
    at any depth, e.g. the schema's defaults filled in), as paths of dict keys and list indices."""
    out: list[list] = []
    if isinstance(after, dict) and isinstance(before, dict):
        for k, v in after.items():
            if k not in before:
                out.append([*path, k, v])
            else:
                out.extend(added_entries(before[k], v, path + (k,)))
    elif isinstance(after, list) and isinstance(before, list) and len(after) == len(before):
        for i, (b, a) in enumerate(zip(before, after)):
            out.extend(added_entries(b, a, path + (i,)))
    return out


def apply_entries(config: dict, entries: list[list]) -> None:
    """Set the entries of :func:`added_entries` into ``config`` (copies of the values)."""
    for *path, key, value in entries:
        node = config
        for k in path:
            node = node[k]
        node[key] = copy.deepcopy(value)


class ParseCheckMemo:
    """The keys of the configs that passed every parse-time check, with the defaults the schema
    filled into each, in a small JSON file (``.snakemake/flexsc/parse_checks.json`` of the working
    directory).  The key hashes the config as given, the schema's bytes and the code of the checks
    (:func:`flexsc.io.provenance.code_hash` of their modules), so a config that passed is not checked
    again with the same code (the checks import the numerics and build two models), while any
    change to the config, the schema or that code checks again.  Only passes are kept: a config
    that fails is refused on every parse."""

    def __init__(self, path: str | Path, keep: int = 32):
        self.path, self.keep = Path(path), keep

    @staticmethod
    def key(config: dict, schema_path: str | Path, code: str) -> str | None:
        """None for a config that is not plain JSON (NaN, say): it is always checked."""
        try:
            text = canonical_json(config)
        except (TypeError, ValueError):
            return None
        h = hashlib.sha256()
        h.update(text.encode())
        h.update(b"\0" + Path(schema_path).read_bytes() + b"\0" + code.encode())
        return h.hexdigest()

    def _read(self) -> dict:
        try:
            data = json.loads(self.path.read_text())
            return data if isinstance(data, dict) else {}
        except (OSError, ValueError):
            return {}

    def get(self, key: str | None) -> list | None:
        """The filled-in defaults of a config that passed, or None."""
        if key is None:
            return None
        entry = self._read().get(key)
        return None if entry is None else entry["defaults"]

    def put(self, key: str | None, defaults: list[list]) -> None:
        if key is None:
            return
        data = self._read()
        data.pop(key, None)
        data[key] = {"defaults": defaults}
        data = dict(list(data.items())[-self.keep:])
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=self.path.parent, prefix=".parse_checks.")
        except OSError:                              # a read-only working directory: check every time
            return
        try:
            with os.fdopen(fd, "w") as f:
                json.dump(data, f)
            os.replace(tmp, self.path)          # atomic: a concurrent parse reads old or new
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
            raise


def merge_overlay(base: dict, overlay: dict) -> dict:
    """``overlay`` merged over a deep copy of ``base`` as Snakemake merges a ``--configfile``: mappings
    key by key, recursively; any other value (lists included) replaces the base's."""
    import copy

    out = copy.deepcopy(base)
    for key, value in (overlay or {}).items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge_overlay(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def config_differences(reference: Any, config: Any, path: tuple = ()) -> list[str]:
    """Dotted keys whose value in ``config`` differs from ``reference`` (mappings compared key by key;
    a key present in only one of them counts; any other value, lists included, compared whole)."""
    if isinstance(reference, dict) and isinstance(config, dict):
        out = []
        for key in sorted(set(reference) | set(config), key=str):
            if key not in reference or key not in config:
                out.append(".".join(map(str, path + (key,))))
            else:
                out += config_differences(reference[key], config[key], path + (key,))
        return out
    return [] if canonical_json(reference) == canonical_json(config) else [".".join(map(str, path))]


# ------------------------------------------------------------------ typed parameters from a config section
def dataclass_from_config(cls, section: Any, key: str, base: Any = None, **given: Any) -> Any:
    """An instance of the (frozen) dataclass ``cls`` from the config mapping ``section`` at the
    dotted ``key``: one entry per field, by the field's name (a nested section already built by
    the caller).  The stages build the typed parameters of the numerics with it, so that every
    config key of a parameter object is the name of its field.

    Parameters
    ----------
    cls : type
        A dataclass.
    section : Mapping
        The config section, one key per field of ``cls`` (fields with a default may be absent).
    key : str
        Dotted config key of ``section``, for the error messages (``solar_wing.geometry``).
    base : cls, optional
        A field missing from ``section`` comes from ``base``, else from the field's default.
    **given
        Fields whose value is kept elsewhere in the config (they must not be in ``section``).

    Returns
    -------
    cls

    Raises
    ------
    ConfigError
        Naming ``<key>.<name>`` for a missing or unknown key, or ``key`` when ``section`` is no
        mapping.
    """
    from collections.abc import Mapping
    from dataclasses import MISSING, fields

    names = [f.name for f in fields(cls)]
    if not isinstance(section, Mapping):
        raise ConfigError(f"config key '{key}': value {section!r} not allowed; allowed: a mapping with the keys "
                          f"{', '.join(n for n in names if n not in given)}")
    for k in section:
        if k not in names or k in given:
            raise ConfigError(f"config key '{key}.{k}': unknown key; allowed: "
                              f"{', '.join(n for n in names if n not in given)}")
    values = dict(given)
    for f in fields(cls):
        if f.name in values:
            continue
        if f.name in section:
            values[f.name] = section[f.name]
        elif base is not None:
            values[f.name] = getattr(base, f.name)
        elif f.default is MISSING and f.default_factory is MISSING:
            raise ConfigError(f"config key '{key}.{f.name}': required key is missing")
    return cls(**values)


def config_subsection(section: Any, name: str, key: str) -> Any:
    """``section[name]``; raises :class:`ConfigError` naming ``<key>.<name>`` when it is missing."""
    if name not in section:
        raise ConfigError(f"config key '{key}.{name}': required key is missing")
    return section[name]


def schema_leaf(schema: dict, key: str) -> dict | None:
    """The schema node of the dotted config ``key`` (through ``properties``, ``additionalProperties``
    and local ``$ref``s; list indices are skipped); None where the schema has no such node."""
    node: Any = schema

    def resolve(n):
        while isinstance(n, dict) and "$ref" in n:
            ref = n["$ref"]
            if not ref.startswith("#/"):
                return None
            n = schema
            for part in ref[2:].split("/"):
                n = n.get(part, {}) if isinstance(n, dict) else {}
        return n

    for part in key.replace("]", "").replace("[", ".").split("."):
        node = resolve(node)
        if not isinstance(node, dict) or part.isdigit():
            continue
        props = node.get("properties", {})
        if part in props:
            node = props[part]
        elif isinstance(node.get("additionalProperties"), dict):
            node = node["additionalProperties"]
        else:
            return None
    node = resolve(node)
    return node if isinstance(node, dict) else None


def book_setting_differences(differences, schema: dict) -> list[str]:
    """The keys of ``differences`` that belong to the book's setting: those whose schema ``source``
    is the book (a section, equation, table or figure), not ``invented: ...`` (mesh sizes, solver
    tolerances, output steps, studies beyond the book: the project's choices, whose effect on a
    number shows in its relative error, not in its comparability).  A key without a source counts
    as the book's."""
    out = []
    for key in differences:
        leaf = schema_leaf(schema, key)
        source = str((leaf or {}).get("source", ""))
        if not source.startswith("invented"):
            out.append(key)
    return out
