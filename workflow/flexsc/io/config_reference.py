"""The config reference, ``docs/config.md``, rendered from the schema and the default config.

Every leaf of ``workflow/schemas/config.schema.yaml`` carries, besides its JSON Schema
keywords, two custom keywords that validators ignore: ``unit`` (SI; ``1`` for a dimensionless
number, ``-`` for a switch, a name or a value without one unit) and ``source`` (the book's
section, equation, table or figure, ``erratum: ...``, or ``invented: <reason>``).  The
reference has one table per top-level section of the config (and one per nested object of
it) with the dotted key, the unit, the default (from ``config/config.yaml``, the default
config, or else the schema's ``default``), the allowed range (from the schema's type, bounds,
enum and items), the source and the description, so it cannot drift from the schema
(``tests/test_config_reference.py`` compares it with the rendered text).

Regenerate it from the checkout's root::

    python -m flexsc.io.config_reference > docs/config.md
"""
from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

__all__ = ["Leaf", "dotted", "schema_leaves", "schema_node", "config_leaves", "unit_is_valid", "fmt_value",
           "allowed_range", "render", "main"]

ROOT = Path(__file__).resolve().parents[3]          # workflow/flexsc/io/config_reference.py -> checkout
CONFIG = ROOT / "config" / "config.yaml"
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"

#: the wildcard segments of a key: any name of a map (``beams.<name>.L``), every item of a list
NAME, ITEM = "<name>", "[]"

#: the unit symbols a ``unit`` may combine (SI, its derived units, and the angle, frequency and
#: percentage units the config uses), with prefixes where the config needs them
UNIT_SYMBOLS = frozenset({
    "m", "mm", "kg", "s", "A", "K", "N", "Pa", "J", "W", "C", "V", "mV", "F", "Hz", "rad", "deg", "%",
})

_UNIT_TERM = re.compile(r"^(?P<sym>[A-Za-z%]+)(?:\^(?P<exp>-?\d+(?:\.\d+)?))?$")


class Leaf:
    """One leaf of the schema: its key (segments, with :data:`NAME` and :data:`ITEM` wildcards)
    and its schema (``$ref`` resolved, the referring node's own keywords on top)."""

    __slots__ = ("segments", "node")

    def __init__(self, segments: tuple[str, ...], node: dict):
        self.segments, self.node = segments, node

    @property
    def key(self) -> str:
        return dotted(self.segments)

    def __repr__(self) -> str:
        return f"Leaf({self.key!r})"


def dotted(segments) -> str:
    """The dotted key of key segments.

    Parameters
    ----------
    segments : iterable of str or int
        Keys from the top of the config; :data:`ITEM` is appended without a dot.

    Returns
    -------
    str
        E.g. ``('a', '[]', 'b')`` -> ``'a[].b'``.
    """
    out = ""
    for s in segments:
        s = str(s)
        out += s if s == ITEM or not out else "." + s
    return out


def _resolve(node: Any, root: dict) -> Any:
    """The node with a local ``$ref`` replaced by its target (the node's other keywords win)."""
    if not isinstance(node, dict) or "$ref" not in node:
        return node
    ref = node["$ref"]
    if not ref.startswith("#/"):
        raise ValueError(f"only local $ref supported, got {ref!r}")
    target: Any = root
    for part in ref[2:].split("/"):
        target = target[part]
    return {**_resolve(target, root), **{k: v for k, v in node.items() if k != "$ref"}}


def _is_container(node: Any, root: dict) -> bool:
    return bool(_children(node, root))


def _children(node: Any, root: dict) -> list[tuple[str, dict]]:
    """The ``(segment, schema)`` below an object, a map of objects or a list of objects; ``[]``
    for a leaf (a scalar, a list of scalars or of lists, a map of scalars)."""
    node = _resolve(node, root)
    if not isinstance(node, dict):
        return []
    if isinstance(node.get("properties"), dict):
        return list(node["properties"].items())
    extra = node.get("additionalProperties")
    if isinstance(extra, dict) and _is_container(extra, root):
        return [(NAME, extra)]
    items = node.get("items")
    if node.get("type") == "array" and isinstance(items, dict) and isinstance(
            _resolve(items, root).get("properties"), dict):
        return [(ITEM, items)]
    return []


def schema_leaves(schema: dict) -> list[Leaf]:
    """Every leaf of the config schema.

    A leaf is a schema node with nothing below it to document: a scalar, a list of scalars
    or of lists, a map of scalars.  Objects are descended into by their ``properties``, maps
    of objects (``additionalProperties``) with the wildcard :data:`NAME`, lists of objects
    (``items``) with :data:`ITEM`; a local ``$ref`` is resolved.

    Parameters
    ----------
    schema : dict
        The config schema (``workflow/schemas/config.schema.yaml`` as loaded).

    Returns
    -------
    list of Leaf
        In the schema's order.
    """
    out: list[Leaf] = []

    def walk(node, segments):
        kids = _children(node, schema)
        if not kids:
            out.append(Leaf(segments, _resolve(node, schema)))
            return
        for seg, child in kids:
            walk(child, segments + (seg,))

    for name, sub in schema.get("properties", {}).items():
        walk(sub, (name,))
    return out


def schema_node(schema: dict, path) -> dict | None:
    """The schema of one config entry.

    Parameters
    ----------
    schema : dict
        The config schema.
    path : sequence of str or int
        Dict keys and list indices from the top of the config (as :func:`config_leaves`
        gives them).

    Returns
    -------
    dict or None
        The entry's schema, ``$ref`` resolved; None if the schema has no entry for it.
    """
    node: Any = schema
    for key in path:
        node = _resolve(node, schema)
        props = node.get("properties") if isinstance(node, dict) else None
        if isinstance(key, int):
            node = node.get("items") if isinstance(node, dict) else None
        elif isinstance(props, dict) and key in props:
            node = props[key]
        elif isinstance(node, dict) and isinstance(node.get("additionalProperties"), dict):
            node = node["additionalProperties"]
        else:
            return None
        if node is None:
            return None
    return _resolve(node, schema)


def config_leaves(config: Any, path: tuple = ()) -> Iterator[tuple]:
    """The paths of every leaf value of a config.

    Parameters
    ----------
    config : object
        A config (a dict as loaded from YAML) or a part of it.
    path : tuple, optional
        The path of ``config`` itself (for the recursion).

    Yields
    ------
    tuple
        Dict keys and list indices: dicts and lists of dicts are descended into, any other
        value (a number, a string, a list of numbers or of lists, an empty dict) is a leaf.
    """
    if isinstance(config, dict) and config:
        for k, v in config.items():
            yield from config_leaves(v, path + (k,))
    elif isinstance(config, list) and config and all(isinstance(v, dict) for v in config):
        for i, v in enumerate(config):
            yield from config_leaves(v, path + (i,))
    else:
        yield path


def unit_is_valid(unit: str) -> bool:
    """Whether a ``unit`` keyword is in the vocabulary.

    Parameters
    ----------
    unit : str
        ``-``, ``1``, or a product of :data:`UNIT_SYMBOLS` with optional exponents
        (``kg m^2``, ``m kg^-0.5``), optionally divided by one such product, which may be
        parenthesised (``N m s/rad``, ``1/(N m)``).

    Returns
    -------
    bool
    """
    if not isinstance(unit, str) or not unit:
        return False
    if unit in ("-", "1"):
        return True

    def product(text: str) -> bool:
        text = text.strip()
        if text.startswith("(") and text.endswith(")"):
            text = text[1:-1]
        terms = text.split()
        if not terms:
            return False
        for t in terms:
            m = _UNIT_TERM.match(t)
            if not m or m["sym"] not in UNIT_SYMBOLS:
                return False
        return True

    num, _, den = unit.partition("/")
    if "/" in den:
        return False
    ok_num = num.strip() == "1" or product(num)
    return ok_num and (not den or product(den))


# --- rendering ---------------------------------------------------------------------------------
def _fmt_float(x: float) -> str:
    if x == 0:
        return "0.0"
    if 1e-3 <= abs(x) < 1e5:
        return repr(x)
    for p in range(17):
        s = f"{x:.{p}e}"
        if float(s) == x:
            break
    mant, exp = s.split("e")
    if "." not in mant:
        mant += ".0"
    return f"{mant}e{int(exp):+d}"


def fmt_value(v: Any) -> str:
    """A config value in YAML flow style.

    Parameters
    ----------
    v : object
        None, a bool, a number, a string, or a list or dict of these.

    Returns
    -------
    str
        Floats in their shortest round-trip form, in exponent notation outside
        [1e-3, 1e5) (``1.0e-8``, ``7.0e+10``); strings that YAML would read as something
        else quoted (``"321"``).
    """
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return _fmt_float(v)
    if isinstance(v, str):
        plain = re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.\-]*", v) and v not in ("null", "true", "false", "yes", "no")
        return v if plain else '"' + v + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(fmt_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {fmt_value(x)}" for k, x in v.items()) + "}"
    return str(v)


def _values(node: Any, segments, labels=()) -> Iterator[tuple[tuple, Any]]:
    """``(labels, value)`` of every config entry matching ``segments`` (the labels are the
    names and indices the wildcards stand for)."""
    if not segments:
        yield labels, node
        return
    s, rest = segments[0], segments[1:]
    if s == NAME:
        if isinstance(node, dict):
            for k, v in node.items():
                yield from _values(v, rest, labels + (k,))
    elif s == ITEM:
        if isinstance(node, list):
            for i, v in enumerate(node):
                yield from _values(v, rest, labels + (i,))
    elif isinstance(node, dict) and s in node:
        yield from _values(node[s], rest, labels)


def _default(leaf: Leaf, config: dict) -> str:
    """The default of a leaf: its value in the default config, for a wildcard key the value of
    each entry (the schema's ``default`` where an entry lacks the key), else the schema's."""
    segs, node = leaf.segments, leaf.node
    wild = [i for i, s in enumerate(segs) if s in (NAME, ITEM)]
    if not wild:
        found = list(_values(config, segs))
        if found:
            return f"`{fmt_value(found[0][1])}`"
        return f"`{fmt_value(node['default'])}`" if "default" in node else "—"
    cut = wild[-1] + 1
    pairs = []
    for labels, parent in _values(config, segs[:cut]):
        got = list(_values(parent, segs[cut:]))
        if got:
            pairs.append((labels, got[0][1]))
        elif "default" in node:
            pairs.append((labels, node["default"]))
    if not pairs:
        return f"`{fmt_value(node['default'])}`" if "default" in node else "—"
    vals = [v for _, v in pairs]
    n_parents = sum(1 for _ in _values(config, segs[:cut]))
    if len(pairs) == n_parents > 1 and all(v == vals[0] and type(v) is type(vals[0]) for v in vals):
        return f"`{fmt_value(vals[0])}` (every {'item' if segs[wild[-1]] == ITEM else 'entry'})"
    if all(isinstance(x, int) for lab, _ in pairs for x in lab) and len(pairs) == n_parents:
        return f"`{fmt_value(vals)}` (by item)"
    return "; ".join(f"{'.'.join(map(str, lab))}: `{fmt_value(v)}`" for lab, v in pairs)


def _interval(node: dict) -> str:
    lo = hi = None
    if "minimum" in node:
        lo = ("[", node["minimum"])
    if "exclusiveMinimum" in node:
        lo = ("(", node["exclusiveMinimum"])
    if "maximum" in node:
        hi = ("]", node["maximum"])
    if "exclusiveMaximum" in node:
        hi = (")", node["exclusiveMaximum"])
    if lo and hi:
        return f" in {lo[0]}{fmt_value(lo[1])}, {fmt_value(hi[1])}{hi[0]}"
    if lo:
        return f" {'≥' if lo[0] == '[' else '>'} {fmt_value(lo[1])}"
    if hi:
        return f" {'≤' if hi[0] == ']' else '<'} {fmt_value(hi[1])}"
    return ""


def _count(node: dict) -> str:
    lo, hi = node.get("minItems"), node.get("maxItems")
    if lo is not None and lo == hi:
        return f"{lo} items"
    if lo is not None and hi is not None:
        return f"{lo} to {hi} items"
    if lo is not None:
        return f"≥ {lo} items"
    if hi is not None:
        return f"≤ {hi} items"
    return ""


def allowed_range(node: Any, root: dict) -> str:
    """The values a schema node admits, in words.

    Parameters
    ----------
    node : dict
        A schema node.
    root : dict
        The whole schema (to resolve ``$ref``).

    Returns
    -------
    str
        From ``anyOf``, ``enum``, ``type``, the bounds (``minimum``, ``exclusiveMinimum``,
        ``maximum``, ``exclusiveMaximum``, in interval notation), ``multipleOf``,
        ``pattern`` and, for lists, ``minItems``/``maxItems`` and ``items``.
    """
    node = _resolve(node, root)
    if not isinstance(node, dict):
        return "any"
    if "anyOf" in node:
        return ", or ".join(allowed_range(b, root) for b in node["anyOf"])
    if "enum" in node:
        return "one of " + ", ".join(f"`{fmt_value(v)}`" for v in node["enum"])
    t = node.get("type")
    if t == "array":
        count = _count(node)
        head = f"list ({count})" if count else "list"
        items = node.get("items")
        return f"{head} of: {allowed_range(items, root)}" if items is not None else head
    if t in ("number", "integer"):
        text = t + _interval(node)
        if "multipleOf" in node:
            text += ", even" if node["multipleOf"] == 2 else f", multiple of {fmt_value(node['multipleOf'])}"
        return text
    if t == "boolean":
        return "true or false"
    if t == "string":
        return f"string matching `{node['pattern']}`" if "pattern" in node else "string"
    if t == "null":
        return "null"
    if t == "object":
        extra = node.get("additionalProperties")
        return f"map of: {allowed_range(extra, root)}" if isinstance(extra, dict) else "object"
    return "any"


def _cell(text: Any) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ").strip()


def _text(text: Any) -> str:
    """Prose for a table cell: ``<`` escaped, so that ``results/<name>/`` is not read as HTML."""
    return _cell(text).replace("<", "&lt;")


def _sentence(text: str) -> str:
    """A description as a sentence: capitalised, one full stop."""
    text = _text(text).rstrip(".")
    return text[:1].upper() + text[1:] + "."


def _anchor(title: str) -> str:
    """GitHub's heading anchor of a heading made of one code span."""
    return re.sub(r"[^a-z0-9_\- ]", "", title.lower()).replace(" ", "-")


HEADER = """\
# Config reference

Every key of `config/config.yaml`, generated from `workflow/schemas/config.schema.yaml` and the
default config by `python -m flexsc.io.config_reference > docs/config.md` (module
`flexsc.io.config_reference`; `tests/test_config_reference.py` fails when this page differs from
the generated text, when a key of the default config has no `unit` or `source` in the schema, or
when a unit is not SI). Do not edit it by hand: change the schema or the config and regenerate.

Columns:

- **key**: the dotted config key. `<name>` stands for any entry of a map (a beam, a case), `[]`
  for every item of a list.
- **unit**: SI (`deg`, `Hz` and `%` where the key's name says so); `1` for a dimensionless number
  (a ratio, a count, a tolerance), `-` for a switch, a name, a seed, or a value without one unit
  (an absolute tolerance on a state of mixed units).
- **default**: the value in `config/config.yaml` (for a map or a list, the value of each entry;
  "every entry" when all entries agree), or else the schema's `default` (filled in at parse
  time); `—`: optional and absent.
- **allowed**: what the schema accepts (intervals: `[` includes, `(` excludes the bound). Checks
  the schema cannot express (cross references, physical consistency) are the `check_<subsystem>`
  functions of `flexsc.stages`, run at parse time ([conventions.md](conventions.md), section 4).
- **source**: where the value comes from: a section (`6.4.3`), equation (`Eq 6.62`), table or
  figure of the book; `erratum` (the book's printed value is wrong, see [errata.md](errata.md));
  `invented` with the reason, where the book gives no value (a modelling choice, a numerical
  setting, a study beyond the book); the subsystem pages under `docs/` hold the evidence.
"""


def render(schema: dict, config: dict) -> str:
    """The markdown of ``docs/config.md``.

    Parameters
    ----------
    schema : dict
        The config schema; every leaf carries ``unit``, ``source`` and ``description``.
    config : dict
        The default config (``config/config.yaml`` as loaded), for the defaults.

    Returns
    -------
    str
        One section per top-level key of the config (in its order, then any the schema
        adds), a table of the section's own leaves and one per object below it.
    """
    leaves = schema_leaves(schema)
    order = list(config) + [k for k in schema.get("properties", {}) if k not in config]
    groups: dict[str, dict[tuple, list[Leaf]]] = {}
    for leaf in leaves:
        top = leaf.segments[0]
        sub = tuple(leaf.segments[:2]) if len(leaf.segments) > 2 else (top,)
        groups.setdefault(top, {}).setdefault(sub, []).append(leaf)

    lines = [HEADER, "Sections: " + ", ".join(f"[`{t}`](#{_anchor(t)})" for t in order if t in groups) + ".", ""]
    for top in order:
        if top not in groups:
            continue
        top_schema = _resolve(schema["properties"][top], schema)
        lines += [f"## `{top}`", ""]
        if top_schema.get("description"):
            lines += [_sentence(top_schema["description"]), ""]
        subs = sorted(groups[top].items(), key=lambda kv: len(kv[0]) > 1)   # the section's own keys first
        for sub, sub_leaves in subs:
            if len(sub) > 1:
                node = _resolve(schema["properties"][top], schema)
                for seg in sub[1:]:
                    node = dict(_children(node, schema))[seg]
                node = _resolve(node, schema)
                lines += [f"### `{dotted(sub)}`", ""]
                if node.get("description"):
                    lines += [_sentence(node["description"]), ""]
            lines += ["| key | unit | default | allowed | source | description |",
                      "|---|---|---|---|---|---|"]
            for leaf in sub_leaves:
                n = leaf.node
                lines.append("| " + " | ".join((
                    _cell(f"`{leaf.key}`"), _cell(f"`{n['unit']}`" if "unit" in n else ""),
                    _cell(_default(leaf, config)), _cell(allowed_range(n, schema)),
                    _text(n.get("source", "")), _text(n.get("description", "")))) + " |")
            lines.append("")
    moved = schema.get("x-moved-keys", {})
    if moved:
        lines += ["## Keys that moved", "",
                  "Keys of earlier versions of this config. Each is refused at parse time naming its new home.", "",
                  "| earlier key | now |", "|---|---|"]
        lines += [f"| `{old}` | {_text(new)} |" for old, new in moved.items()]
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def main(argv: list[str] | None = None) -> int:
    """Print the config reference.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments: ``--schema`` and ``--config`` (default: the checkout's).

    Returns
    -------
    int
        The exit status, 0.
    """
    from flexsc.io.config import load_yaml

    parser = argparse.ArgumentParser(prog="python -m flexsc.io.config_reference",
                                     description="Render docs/config.md from the schema and the default config.")
    parser.add_argument("--schema", default=str(SCHEMA), help="config schema (default: %(default)s)")
    parser.add_argument("--config", default=str(CONFIG), help="default config (default: %(default)s)")
    args = parser.parse_args(argv)
    sys.stdout.write(render(load_yaml(args.schema), load_yaml(args.config)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
