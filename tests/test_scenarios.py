"""Scenario comparison (flexsc.reports.scenarios) and the config overlay merge it relies on."""
import numpy as np
import pandas as pd

from flexsc.io.config import merge_overlay
from flexsc.reports.scenarios import COLUMNS, comparison_table, largest_changes


def _validation(values):
    return pd.DataFrame({"section": ["6.3", "6.3", "7.3"], "item": ["a", "b", "c"], "quantity": ["t", "x", "y"],
                         "unit": ["s", "mm", "1"], "book": [40.0, 4.2, np.nan], "computed": values})


def test_comparison_lists_every_quantity_of_every_run():
    table = comparison_table({"book": _validation([41.7, 4.17, 0.5]), "slow": _validation([41.7, 2.0, 0.55])})
    assert list(table.columns) == COLUMNS and len(table) == 6
    assert table.groupby("scenario").size().to_dict() == {"book": 3, "slow": 3}
    slow = table[table.scenario == "slow"].set_index("item")
    assert slow.loc["b", "value"] == 2.0 and slow.loc["b", "book"] == 4.2


def test_largest_changes_orders_by_relative_change_and_drops_unchanged():
    table = comparison_table({"book": _validation([41.7, 4.17, 0.5]), "slow": _validation([41.7, 2.0, 0.55])})
    ch = largest_changes(table)
    assert [i for _, i, _, _ in ch.index] == ["b", "c"]               # 52 % before 10 %; "a" unchanged
    np.testing.assert_allclose(ch["max_rel_change"], [1 - 2.0 / 4.17, 0.1])


def test_overlay_merges_mappings_and_replaces_lists():
    base = {"a": {"b": 1, "c": [1, 2]}, "d": 3}
    out = merge_overlay(base, {"a": {"c": [5]}, "e": {"f": 1}})
    assert out == {"a": {"b": 1, "c": [5]}, "d": 3, "e": {"f": 1}}
    assert base == {"a": {"b": 1, "c": [1, 2]}, "d": 3}                 # the base is not changed
