"""Scenario comparison: the computed value of every validation quantity for the default run (the
book's setting, scenario ``book``) and for each scenario of ``config/scenarios.yaml`` (each built as
its own named run, results/<scenario>/), side by side, and the quantities that move most.

Nothing here computes physics: it reads the ``validation.csv`` of each run (the validation report of
:mod:`flexsc.reports.validation`), so a scenario's value is exactly what its run computed.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

import numpy as np

from ..io.figures import plt, save_figure

if TYPE_CHECKING:  # imported where used
    import pandas as pd

__all__ = ["COLUMNS", "comparison_table", "largest_changes", "plot_largest_changes"]

COLUMNS = ["scenario", "section", "item", "quantity", "unit", "value", "book"]
_KEY = ["section", "item", "quantity", "unit"]


def comparison_table(runs: Mapping[str, "pd.DataFrame"]) -> "pd.DataFrame":
    """Long table (``COLUMNS``) of the computed value of every validation row of each run.

    Parameters
    ----------
    runs : mapping
        Scenario name -> that run's ``validation.csv`` as a DataFrame (``book`` first: the default run).

    Returns
    -------
    pandas.DataFrame
        One row per scenario and validation quantity; ``value`` is the run's ``computed`` column (NaN
        where the run computed none), ``book`` the book's printed number.
    """
    import pandas as pd

    parts = []
    for name, df in runs.items():
        part = df[_KEY + ["computed", "book"]].rename(columns={"computed": "value"})
        part.insert(0, "scenario", name)
        parts.append(part)
    if not parts:
        return pd.DataFrame(columns=COLUMNS)
    return pd.concat(parts, ignore_index=True)[COLUMNS]


def largest_changes(table: "pd.DataFrame", reference: str = "book", n: int = 20) -> "pd.DataFrame":
    """The ``n`` quantities whose value moves most, relative to the ``reference`` scenario's value
    (largest |value / reference - 1| over the other scenarios), wide: one column per scenario."""
    wide = table.pivot_table(index=_KEY, columns="scenario", values="value", aggfunc="first", dropna=False)
    if reference not in wide.columns or wide.shape[1] < 2:
        return wide.iloc[0:0]
    ref = wide[reference]
    others = wide.drop(columns=reference)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = (others.sub(ref, axis=0)).abs().div(ref.abs().where(ref.abs() > 0), axis=0)
    score = rel.max(axis=1, skipna=True).dropna()
    score = score[score > 0]
    order = score.sort_values(ascending=False).index[:n]
    out = wide.loc[order].copy()
    out["max_rel_change"] = score.loc[order]
    return out


def plot_largest_changes(changes: "pd.DataFrame", path, reference: str = "book") -> None:
    """Bar chart of the relative change (scenario / reference - 1) of the quantities in ``changes``."""
    fig, ax = plt.subplots(figsize=(9.0, 0.35 * max(len(changes), 4) + 1.5))
    if len(changes):
        scen = [c for c in changes.columns if c not in (reference, "max_rel_change")]
        labels = [f"{s} | {i} | {q}"[:90] for s, i, q, _ in changes.index]
        y = np.arange(len(changes))
        h = 0.8 / max(len(scen), 1)
        for k, name in enumerate(scen):
            with np.errstate(divide="ignore", invalid="ignore"):
                rel = changes[name].to_numpy(float) / changes[reference].to_numpy(float) - 1.0
            ax.barh(y + k * h, 100.0 * rel, height=h, label=name)
        ax.set_yticks(y + 0.4 - h / 2, labels, fontsize=7)
        ax.invert_yaxis()
        ax.axvline(0.0, color="k", lw=0.8)
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no scenario changes a validation quantity", ha="center", va="center",
                transform=ax.transAxes)
    ax.set_xlabel(f"change against scenario '{reference}' (%)")
    ax.set_title("Validation quantities that move most across the scenarios")
    fig.tight_layout()
    save_figure(fig, path)
