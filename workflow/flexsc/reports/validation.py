"""The validation report: every published number of the book that the workflow computes, beside
the computed value, from the workflow's own tables.

The spec (``workflow/reference/validation.yaml``) says, per book number or per group of numbers,
where the computed value is (a table, a pandas query selecting rows, a column), where the book
value is (a column of the same table, which the table took from ``workflow/reference/
book_values_*.yaml``, or a path into one of those files), the tolerance, and, where the book is
wrong or not reproduced, the status and the evidence.  Nothing here computes physics: it reads the
tables the other rules wrote, so it can never disagree with them.

Statuses: ``ok`` (within tolerance), ``erratum`` (the book is wrong; ``evidence`` names the doc
section that proves it), ``deviation`` (not reproduced; ``evidence`` says why), ``held_out`` (the
number is published but withheld from the text the project has: computed, not compared),
``missing`` (not computed yet).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import math
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ..io.figures import plt, save_figure

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["COLUMNS", "STATUSES", "book_value", "entry_settings", "changed_settings", "validation_table", "status_summary",
           "write_index"]

COLUMNS = ["section", "item", "quantity", "unit", "book", "computed", "rel_error", "tolerance", "status",
           "evidence"]
STATUSES = ("ok", "erratum", "deviation", "held_out", "missing", "not_comparable")


def book_value(books: Mapping[str, Any], ref: str) -> float:
    """A number in the book-value files by its path ``file_stem:key.key[index]...``."""
    stem, _, path = ref.partition(":")
    node: Any = books[stem]
    for part in path.replace("]", "").replace("[", ".").split("."):
        if part == "":
            continue
        node = node[int(part)] if isinstance(node, list) else node[part]
    return float(node)


def _rel_error(computed: float, book: float) -> float:
    if not (np.isfinite(computed) and np.isfinite(book)):
        return math.nan
    if book == 0.0:
        return abs(computed)
    return (computed - book) / abs(book)


def _status(computed, book, rel, tol, override):
    if override:
        return override
    if not np.isfinite(computed):
        return "missing"
    if not np.isfinite(book):
        return "held_out"
    return "ok" if abs(rel) <= tol else "deviation"


def _fmt(label: str, row: Mapping[str, Any]) -> str:
    return label.format(**{k: (v if not isinstance(v, float) or not v.is_integer() else int(v))
                           for k, v in row.items()})


def _select(table: pd.DataFrame, where: str | None) -> pd.DataFrame:
    return table.query(where, engine="python") if where else table


def entry_settings(spec: Mapping[str, Any], entry: Mapping[str, Any]) -> list[str]:
    """The config key prefixes that set the book's setting of ``entry``: its own ``depends`` or those
    of the longest prefix of its section in ``spec['depends_by_section']``."""
    if "depends" in entry:
        return list(entry["depends"])
    section = str(entry["section"]).split()[0]
    best = ""
    for prefix in spec.get("depends_by_section", {}):
        if (section == prefix or section.startswith(prefix + ".")) and len(prefix) > len(best):
            best = prefix
    return list(spec.get("depends_by_section", {}).get(best, []))


def changed_settings(spec: Mapping[str, Any], entry: Mapping[str, Any], differs) -> list[str]:
    """The keys of ``differs`` (dotted, where the run's config is not the book's setting) that ``entry``
    depends on."""
    deps = entry_settings(spec, entry)
    return [k for k in differs if any(k == d or k.startswith(d + ".") for d in deps)]


def validation_table(spec: Mapping[str, Any], tables: Mapping[str, pd.DataFrame],
                     books: Mapping[str, Any], differs=()) -> pd.DataFrame:
    """One row per book number (columns :data:`COLUMNS`).

    ``spec['entries']`` is a list of entries; each has ``section``, ``quantity``, ``unit`` and either
    ``table`` + ``computed`` (a column; ``where`` a query; ``label`` formatted from the row) with
    ``book`` (a column of the same table) or ``book_ref`` (a path into the book-value files), or no
    table at all (``status: missing``, ``book`` or ``book_ref``); ``scale`` and ``offset`` make the
    computed value ``scale * column + offset`` (a unit, or a percentage 100 (1 - ratio)).  An entry
    whose ``where`` matches no row raises, unless it has ``needs`` (the config it needs, e.g. a case
    in a list): then it is a ``missing`` row saying so.  ``overrides`` (list of
    ``where``/``status``/``evidence``) mark errata and explained deviations; ``evidence`` of the
    entry explains a deviation found by the tolerance.  ``tolerance`` falls back to
    ``spec['tolerance']``.

    ``differs``: the dotted config keys where this run's config is not the book's setting (the
    default config).  An entry that depends on one of them (:func:`entry_settings`) is
    ``not_comparable``: its computed values are listed, the evidence names the keys, and an entry
    whose ``where`` then matches no row gives one such row instead of an error.
    """
    import pandas as pd

    default_tol = float(spec.get("tolerance", 0.01))
    rows = []
    for e in spec["entries"]:
        tol = float(e.get("tolerance", default_tol))
        base = {"section": str(e["section"]), "quantity": e["quantity"], "unit": e.get("unit", "1"),
                "tolerance": tol}

        def uncomputed(status, evidence, book=math.nan, e=e, base=base):
            """The row of an entry without a computed value (``e``, ``base``: this entry's)."""
            book = book_value(books, e["book_ref"]) if "book_ref" in e else book
            return {**base, "item": e.get("item", e.get("label", "")), "book": book, "computed": math.nan,
                    "rel_error": math.nan, "status": status, "evidence": evidence}

        if "table" not in e:                       # published, not computed (yet)
            rows.append(uncomputed(e.get("status", "missing"), e.get("evidence", ""), float(e.get("book", math.nan))))
            continue
        changed = changed_settings(spec, e, differs)
        not_comparable = ("config differs from the book's setting: " + ", ".join(changed[:8])
                          + (f" and {len(changed) - 8} more" if len(changed) > 8 else "")) if changed else ""
        if e["table"] not in tables:               # its subsystem is not built in this config
            rows.append(uncomputed("missing", f"results/tables/{e['table']}.csv is not built in this config"))
            continue
        sel = _select(tables[e["table"]], e.get("where"))
        if sel.empty and changed:
            rows.append(uncomputed("not_comparable", not_comparable))
            continue
        if sel.empty and "needs" in e:              # a case a config may leave out (``needs`` says which)
            rows.append(uncomputed("missing", f"not computed in this config: {e['needs']}"))
            continue
        if sel.empty:
            raise ValueError(f"validation entry {e.get('item', e['section'])!r}: no row of {e['table']} "
                             f"matches {e.get('where')!r}")
        if "book_ref" in e and len(sel) != 1:
            raise ValueError(f"validation entry {e['item']!r}: {len(sel)} rows match; a book_ref needs exactly one")
        scale, offset = float(e.get("scale", 1.0)), float(e.get("offset", 0.0))
        for _, r in sel.iterrows():
            computed = scale * float(r[e["computed"]]) + offset if pd.notna(r[e["computed"]]) else math.nan
            if "book_ref" in e:
                book = book_value(books, e["book_ref"])
            elif "book" in e:
                book = float(r[e["book"]]) if pd.notna(r[e["book"]]) else math.nan
            else:
                book = math.nan
            rel = _rel_error(computed, book)
            override, evidence = None, e.get("evidence", "")
            for o in e.get("overrides", []):
                if not _select(pd.DataFrame([r]), o["where"]).empty:
                    override, evidence = o["status"], o["evidence"]
                    break
            status = _status(computed, book, rel, tol, override)
            if changed:
                status, evidence = "not_comparable", not_comparable
            if status == "deviation" and not evidence:
                evidence = "not explained yet"
            rows.append({**base, "item": _fmt(e.get("label", e.get("item", "")), r), "book": book,
                         "computed": computed, "rel_error": rel, "status": status,
                         "evidence": evidence if status != "ok" else ""})
    df = pd.DataFrame(rows, columns=COLUMNS)
    bad = set(df.status) - set(STATUSES)
    if bad:
        raise ValueError(f"unknown validation status {sorted(bad)}; allowed: {STATUSES}")
    return df


def _chapter(section: str) -> str:
    return section.split(".")[0]


def status_summary(df: pd.DataFrame) -> pd.DataFrame:
    """Share of each status per chapter (rows: chapters; columns: counts and percentages)."""
    df = df.assign(chapter=df.section.map(_chapter))
    shown = [s for s in STATUSES if s != "not_comparable" or (df.status == s).any()]   # only a non-book config has it
    counts = df.groupby(["chapter", "status"]).size().unstack(fill_value=0).reindex(columns=shown, fill_value=0)
    counts["total"] = counts.sum(axis=1)
    return counts


def write_index(df: pd.DataFrame, md_path, fig_path, html_path=None) -> None:
    """``index.md`` (and ``index.html``): the status shares per chapter, a book-vs-computed figure and
    the rows by chapter."""
    summ = status_summary(df)
    shown = [s for s in STATUSES if s in summ.columns]
    fig, ax = plt.subplots(figsize=(6.4, 5.4))
    comp = df[np.isfinite(df.book) & np.isfinite(df.computed) & (df.book != 0) & (df.computed != 0)]
    for ch, g in comp.groupby(comp.section.map(_chapter)):
        ax.loglog(np.abs(g.book), np.abs(g.computed), "o", ms=4, alpha=0.7, label=f"chapter {ch} ({len(g)})")
    if not comp.empty:
        lo = min(np.abs(comp.book).min(), np.abs(comp.computed).min()) * 0.5
        hi = max(np.abs(comp.book).max(), np.abs(comp.computed).max()) * 2
        ax.plot([lo, hi], [lo, hi], "k-", lw=0.6)
    ax.set_xlabel("|book value|")
    ax.set_ylabel("|computed value|")
    ax.set_title("Book against computed (every compared number)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, fig_path, dpi=110)
    lines = ["# Validation against the book", "",
             "Generated by the workflow (`results/validation/validation.csv`); every number the book "
             "publishes that the workflow computes, with the computed value, the relative error, the "
             "tolerance and a status: `ok` within tolerance, `erratum` (the book is wrong; evidence "
             "linked), `deviation` (not reproduced; evidence says why), `held_out` (published but "
             "withheld from the project's copy of the text: computed, not compared), `missing` (not "
             "computed yet)" + (", `not_comparable` (this run's config is not the book's setting for the "
                                "number: the evidence names the keys)" if "not_comparable" in summ else "")
             + ".", "", "## Status per chapter", "",
             "| chapter | " + " | ".join(shown) + " | total |",
             "|---|" + "---|" * (len(shown) + 1)]
    for ch, r in summ.iterrows():
        cells = [f"{int(r[s])} ({100 * r[s] / r['total']:.0f} %)" for s in shown]
        lines.append(f"| {ch} | " + " | ".join(cells) + f" | {int(r['total'])} |")
    lines += ["", f"![book vs computed]({Path(fig_path).name})", ""]
    for ch, g in df.groupby(df.section.map(_chapter), sort=False):
        lines += [f"## Chapter {ch}", "", "| section | item | quantity | unit | book | computed | rel. error | "
                  "tol. | status | evidence |", "|---|---|---|---|---|---|---|---|---|---|"]
        for _, r in g.iterrows():
            rel = f"{100 * r.rel_error:+.2f} %" if np.isfinite(r.rel_error) else ""
            lines.append(f"| {r.section} | {r['item']} | {r.quantity} | {r.unit} | {_num(r.book)} | "
                         f"{_num(r.computed)} | {rel} | {100 * r.tolerance:g} % | {r.status} | {r.evidence} |")
        lines.append("")
    _write_text(md_path, "\n".join(lines) + "\n")
    if html_path is not None:
        _write_text(html_path, _html(df, summ, Path(fig_path).name))


def _write_text(path, text: str) -> None:
    from ..io.artefacts import atomic_output

    with atomic_output(path) as tmp:
        Path(tmp).write_text(text)


def _html(df: pd.DataFrame, summ: pd.DataFrame, fig_name: str) -> str:
    """The same report as a self-contained HTML page (for Snakemake's report)."""
    import html

    esc = html.escape
    colour = {"ok": "#d8f0d8", "erratum": "#dde6f7", "deviation": "#f7dede", "held_out": "#eeeeee",
              "missing": "#f7efd2", "not_comparable": "#e8e0f0"}
    shown = [s for s in STATUSES if s in summ.columns]
    out = ["<!doctype html><html><head><meta charset='utf-8'><title>Validation against the book</title>",
           "<style>body{font-family:sans-serif;margin:1.5em} table{border-collapse:collapse;font-size:12px}"
           " td,th{border:1px solid #ccc;padding:2px 6px} th{background:#f4f4f4}</style></head><body>",
           "<h1>Validation against the book</h1>",
           "<p>Every number the book publishes that the workflow computes (results/validation/validation.csv). "
           "Status: ok (within tolerance), erratum (the book is wrong; evidence), deviation (not reproduced; "
           "evidence), held_out (withheld from the project's copy of the text: computed, not compared), "
           "missing (not computed).</p>", "<h2>Status per chapter</h2><table><tr><th>chapter</th>"
           + "".join(f"<th>{s}</th>" for s in shown) + "<th>total</th></tr>"]
    for ch, r in summ.iterrows():
        out.append(f"<tr><td>{esc(str(ch))}</td>" + "".join(
            f"<td>{int(r[s])} ({100 * r[s] / r['total']:.0f} %)</td>" for s in shown) + f"<td>{int(r['total'])}</td></tr>")
    out.append(f"</table><p>Book against computed: {esc(fig_name)} (same folder).</p>")
    for ch, g in df.groupby(df.section.map(_chapter), sort=False):
        out.append(f"<h2>Chapter {esc(str(ch))}</h2><table><tr><th>section</th><th>item</th><th>quantity</th>"
                   "<th>unit</th><th>book</th><th>computed</th><th>rel. error</th><th>tol.</th><th>status</th>"
                   "<th>evidence</th></tr>")
        for _, r in g.iterrows():
            rel = f"{100 * r.rel_error:+.2f} %" if np.isfinite(r.rel_error) else ""
            out.append(f"<tr style='background:{colour.get(r.status, '#fff')}'><td>{esc(r.section)}</td>"
                       f"<td>{esc(str(r['item']))}</td><td>{esc(str(r.quantity))}</td><td>{esc(str(r.unit))}</td>"
                       f"<td>{_num(r.book)}</td><td>{_num(r.computed)}</td><td>{rel}</td>"
                       f"<td>{100 * r.tolerance:g} %</td><td>{r.status}</td><td>{esc(str(r.evidence))}</td></tr>")
        out.append("</table>")
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def _num(v) -> str:
    return "" if not np.isfinite(v) else f"{v:.6g}"
