"""The validation report's row builder (flexsc.reports.validation.validation_table): the computed
value from a column (with scale and offset), the status from the tolerance, overrides, book
values by path, entries a config may leave out (``needs``), and the refusal of an entry that
selects nothing."""
import math

import pandas as pd
import pytest

from flexsc.reports.validation import validation_table

BOOKS = {"book_values_x": {"spin": {"reduction_pct": 0.8}, "f": [1.0, 2.0]}}
TABLES = {"t": pd.DataFrame({"case": ["a", "b"], "ratio": [0.992, 0.5], "f_hz": [1.005, 2.5], "book": [1.0, 2.0]})}


def _one(entry):
    df = validation_table({"tolerance": 0.01, "entries": [entry]}, TABLES, BOOKS)
    return df


def test_percentage_from_a_ratio_by_scale_and_offset():
    df = _one({"section": "s", "table": "t", "where": "case == 'a'", "label": "r", "quantity": "q",
               "computed": "ratio", "scale": -100.0, "offset": 100.0,
               "book_ref": "book_values_x:spin.reduction_pct", "tolerance": 0.05})
    (r,) = df.itertuples()
    assert r.computed == pytest.approx(0.8) and r.book == 0.8 and r.status == "ok"


def test_status_follows_the_tolerance_and_overrides():
    df = _one({"section": "s", "table": "t", "label": "{case}", "quantity": "f", "computed": "f_hz", "book": "book",
               "overrides": [{"where": "case == 'b'", "status": "erratum", "evidence": "the book is wrong"}]})
    a, b = df.itertuples()
    assert a.status == "ok" and a.rel_error == pytest.approx(0.005) and a.evidence == ""
    assert b.status == "erratum" and b.evidence == "the book is wrong"
    tight = _one({"section": "s", "table": "t", "where": "case == 'a'", "label": "a", "quantity": "f",
                  "computed": "f_hz", "book": "book", "tolerance": 0.001})
    assert tight.status.item() == "deviation" and tight.evidence.item() == "not explained yet"


def test_an_entry_that_selects_nothing_is_refused_unless_a_config_may_leave_it_out():
    entry = {"section": "s", "table": "t", "where": "case == 'c'", "label": "c", "quantity": "f",
             "computed": "f_hz", "book_ref": "book_values_x:f[1]"}
    with pytest.raises(ValueError, match="no row of t matches"):
        _one(entry)
    df = _one({**entry, "needs": "case c in the config"})
    (r,) = df.itertuples()
    assert r.status == "missing" and math.isnan(r.computed) and r.book == 2.0
    assert "case c in the config" in r.evidence


def test_a_config_that_is_not_the_books_setting_is_not_comparable():
    """An entry whose section depends on a changed key is `not_comparable` (computed values kept, the
    keys named), even where its `where` then selects nothing; other sections keep their status."""
    spec = {"tolerance": 0.01, "depends_by_section": {"6.3": ["hub_plate", "attitude_smc"], "6.3.2.2": ["spacecraft"],
                                                      "7": ["testbed"]},
            "entries": [
                {"section": "6.3.2.1 x", "table": "t", "label": "{case}", "quantity": "f", "computed": "f_hz",
                 "book": "book"},
                {"section": "6.3.2.1 y", "table": "t", "where": "case == 'c'", "label": "c", "quantity": "f",
                 "computed": "f_hz", "book_ref": "book_values_x:f[1]"},
                {"section": "6.3.2.2", "table": "t", "where": "case == 'a'", "label": "a", "quantity": "f",
                 "computed": "f_hz", "book": "book"},
                {"section": "7.3", "table": "t", "where": "case == 'a'", "label": "a", "quantity": "f",
                 "computed": "f_hz", "book": "book"}]}
    df = validation_table(spec, TABLES, BOOKS, differs=["hub_plate.plate.thickness", "shaping.maneuver.duration"])
    assert list(df.status) == ["not_comparable"] * 3 + ["ok", "ok"]
    assert df.computed.iloc[0] == 1.005 and math.isnan(df.computed.iloc[2])
    assert all("hub_plate.plate.thickness" in ev for ev in df.evidence.iloc[:3])
    assert "shaping" not in df.evidence.iloc[0]
    # the longest section prefix wins: 6.3.2.2 depends on the spacecraft only
    spec["entries"][1]["needs"] = "case c"
    other = validation_table(spec, TABLES, BOOKS, differs=["spacecraft.platform_inertia"])
    assert other.status.tolist() == ["ok", "deviation", "missing", "not_comparable", "ok"]
