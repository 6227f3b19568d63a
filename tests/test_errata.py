"""The Table 3.1 errata hold: the corrected reading reproduces the book's own tables, the
printed one (or the other reading) does not."""
import copy

import yaml

from flexsc.stages.beam_errata import errata_table


def test_each_erratum_is_decided_by_the_book_tables(root):
    cfg = yaml.safe_load((root / "config" / "config.yaml").read_text())
    book = yaml.safe_load((root / "workflow" / "reference" / "book_values.yaml").read_text())
    beams = copy.deepcopy(cfg["beams"])
    for b in beams.values():
        b["n_elements"] = 20
    df = errata_table(beams, book)
    worst = df.groupby(["erratum", "example"])[["rel_error_used", "rel_error_alternative"]].max()
    assert len(worst) == 6
    assert (worst.rel_error_used < 5e-3).all()
    assert (worst.rel_error_alternative > 0.1).all()
