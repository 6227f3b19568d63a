"""The API reference page (docs/api_reference.md), generated from the docstrings.

Every name of ``flexsc.__all__``, by the topics of ``flexsc.API_SECTIONS``: its signature, the
module that defines it, the docstring's summary and its numpydoc ``Parameters`` and
``Returns`` sections.  Run from the checkout::

    python -m flexsc.io.api_reference > docs/api_reference.md

``tests/test_api.py`` checks that the committed page is the rendered one.  The module reads
only the top-level API of the package (``import flexsc``), as any user of it would.
"""
from __future__ import annotations

import inspect
import re
import sys

__all__ = ["render", "signature", "docstring_sections", "main"]

HEADER = """# API reference

The top-level names of `flexsc` (`flexsc.__all__`), by topic: the signature, the module that
defines the name, the docstring's summary and its Parameters and Returns sections. The tutorial
is [api.md](api.md); the layers and modules are described in [conventions.md](conventions.md).

Generated from the docstrings by `python -m flexsc.io.api_reference > docs/api_reference.md`
(`tests/test_api.py` checks that this page is current): edit the docstrings, not this page.
"""

SECTIONS = ("Parameters", "Returns")
_UNDERLINE = re.compile(r"^-{3,}\s*$")


class _Text:
    """An annotation kept as text (``from __future__ import annotations``), shown unquoted."""

    def __init__(self, text: str):
        self.text = text

    def __repr__(self) -> str:
        return self.text


def signature(name: str, obj) -> str:
    """The call signature of ``obj`` under the name ``name``.

    Parameters
    ----------
    name : str
        The name to show (the top-level name, which may differ from the defining one).
    obj : object
        A function or class.

    Returns
    -------
    str
        ``name(arg: type = default, ...) -> type`` with the annotations as written; ``name``
        alone for an object without a signature (a constant).
    """
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return name

    def text(a):
        return _Text(a) if isinstance(a, str) else a

    params = [p.replace(annotation=text(p.annotation)) for p in sig.parameters.values()]
    sig = sig.replace(parameters=params, return_annotation=text(sig.return_annotation))
    if inspect.isclass(obj):
        sig = sig.replace(return_annotation=inspect.Signature.empty)
    return name + str(sig)


def docstring_sections(doc: str) -> tuple[str, dict[str, list[str]]]:
    """The summary and the numpydoc sections of a (cleaned) docstring.

    Parameters
    ----------
    doc : str
        The docstring, as :func:`inspect.getdoc` returns it.

    Returns
    -------
    summary : str
        The first paragraph, on one line.
    sections : dict
        Section title (``Parameters``, ``Returns``, ...) to its lines.
    """
    lines = doc.splitlines()
    summary = []
    for line in lines:
        if not line.strip():
            break
        summary.append(line.strip())
    sections: dict[str, list[str]] = {}
    current = None
    for i, line in enumerate(lines):
        if i + 1 < len(lines) and line.strip() and _UNDERLINE.match(lines[i + 1]) \
                and len(lines[i + 1].strip()) == len(line.strip()):
            current = line.strip()
            sections[current] = []
        elif current is not None and not _UNDERLINE.match(line):
            sections[current].append(line)
    return " ".join(summary), sections


def _entries(lines: list[str]) -> list[tuple[str, str]]:
    """(header, description) of each entry of a Parameters/Returns section."""
    out: list[list] = []
    for line in lines:
        if line and not line[0].isspace():
            out.append([line.strip(), []])
        elif out and line.strip():
            out[-1][1].append(line.strip())
    return [(head, " ".join(desc)) for head, desc in out]


def _entry_markdown(head: str, desc: str) -> str:
    name, sep, kind = head.partition(" : ")
    label = f"`{name.strip()}` (*{kind.strip()}*)" if sep else f"*{head}*"
    return f"- {label}: {desc}" if desc else f"- {label}"


def _document(name: str, target: str, obj) -> list[str]:
    module, _, attribute = target.partition(":")
    doc = inspect.getdoc(obj) or ""
    if inspect.isclass(obj) and doc.startswith(f"{obj.__name__}("):
        doc = ""                                    # the dataclass's generated signature
    summary, sections = docstring_sections(doc)
    out = [f"### `flexsc.{name}`", "", f"`{signature(name, obj)}`", "", f"Defined as `{module}.{attribute}`."]
    if summary:
        out += ["", summary]
    for title in SECTIONS:
        entries = _entries(sections.get(title, []))
        if entries:
            out += ["", f"**{title}**", ""] + [_entry_markdown(h, d) for h, d in entries]
    return out + [""]


def render() -> str:
    """The page: every name of ``flexsc.__all__`` by the topics of ``flexsc.API_SECTIONS``.

    Returns
    -------
    str
        The Markdown text of docs/api_reference.md.
    """
    import flexsc

    out = [HEADER]
    listed = []
    for title, names in flexsc.API_SECTIONS:
        out += [f"## {title}", ""]
        for name, target in names.items():
            out += _document(name, target, getattr(flexsc, name))
            listed.append(name)
    if listed != list(flexsc.__all__):
        raise RuntimeError("flexsc.__all__ is not the names of flexsc.API_SECTIONS in order")
    return "\n".join(out).rstrip("\n") + "\n"


def main(argv=None) -> int:
    """Write the page to stdout (``python -m flexsc.io.api_reference > docs/api_reference.md``)."""
    sys.stdout.write(render())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
