"""Evidence for the Table 3.1 errata: the book's own tables computed with the value the
project uses and with the alternative (the printed value or the other reading).

Each erratum is a pair of section variants of one beam; both are run through the same FE
model and compared with the book's Table 3.3 or 3.4, so the claims of docs/errata.md rest on
numbers the workflow rebuilds.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import replace

import numpy as np

from ..fe.beam import BeamSection, assemble, build_mesh, omega0
from ..modal.complex_modes import complex_modes
from ..io.config import beam_properties
from ..modal.spin_sweep import lowest_frequency

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["section_of", "frequencies_hz", "errata_table"]


def section_of(props: dict) -> tuple[BeamSection, float]:
    return BeamSection(EI_y=props["EI_y"], EI_z=props["EI_z"], m=props["m"], GJ=props.get("GJ"),
                       EGamma=props.get("EGamma") or 0.0, I_s=props.get("I_s"), e_y=props.get("e_y", 0.0),
                       e_z=props.get("e_z", 0.0), EA=props.get("EA")), props["L"]


def frequencies_hz(section: BeamSection, L: float, n_elements: int, omega_star: float, n_modes: int,
                   omega_ref: BeamSection | None = None) -> np.ndarray:
    """Lowest rotating-frame frequencies [Hz] at Omega* = Omega / omega0 (Eq 3.2) of
    ``omega_ref`` (default: of the section itself, as the book would have computed it)."""
    mats = assemble(build_mesh(section, L, n_elements))
    Om = omega_star * omega0(omega_ref or section, L)
    cm = complex_modes(*mats.at_spin(Om), n_modes, sigma=-0.5 * lowest_frequency(mats))
    return np.sort(cm.frequency) / (2 * np.pi)


def _rows(erratum, table, example, book_rows, used, alt, n_elements):
    """book_rows: [(omega_star, [book values by mode])]; used/alt: (label, section, L)."""
    rows = []
    for s, book in book_rows:
        fu = frequencies_hz(used[1], used[2], n_elements, s, len(book), omega_ref=used[1])
        fa = frequencies_hz(alt[1], alt[2], n_elements, s, len(book))
        for i, b in enumerate(book):
            if b is None:
                continue
            rows.append({"erratum": erratum, "table": table, "example": example, "omega_star": s,
                         "mode": i + 1, "book": b, "used": used[0], "value_used": fu[i],
                         "rel_error_used": abs(fu[i] / b - 1), "alternative": alt[0],
                         "value_alternative": fa[i], "rel_error_alternative": abs(fa[i] / b - 1)})
    return rows


def errata_table(beams: dict, book: dict) -> pd.DataFrame:
    """Long-form table: every book value each erratum touches, computed both ways (each
    beam with its own configured mesh)."""
    import pandas as pd

    n_el = {k: beams[k]["n_elements"] for k in ("example_1", "example_2", "example_3")}
    rows = []
    t33 = book["table_3_3"]
    t34 = list(zip(book["table_3_4"]["omega_star"], book["table_3_4"]["values"]))
    ex1, L1 = section_of(beam_properties(beams["example_1"]))
    ex2, L2 = section_of(beam_properties(beams["example_2"]))
    ex3, L3 = section_of(beam_properties(beams["example_3"]))
    printed1 = {**beams["example_1"], "values": "printed"}
    printed3 = {**beams["example_3"], "values": "printed"}
    p1, _ = section_of(beam_properties(printed1))
    p3, _ = section_of(beam_properties(printed3))
    rows += _rows("Example I EI_z", "3.3", "example_1", [(0.0, t33["example_1"]["with_warping"])],
                  (f"EI_z = {ex1.EI_z:g}", ex1, L1), (f"EI_z = {p1.EI_z:g} (printed)", p1, L1), n_el["example_1"])
    rows += _rows("Example III m", "3.4", "example_3", t34,
                  (f"m = {ex3.m:g}", ex3, L3), (f"m = {p3.m:g} (printed)", p3, L3), n_el["example_3"])
    for name, sec, L in (("example_1", ex1, L1), ("example_2", ex2, L2)):
        ref = [(0.0, t33[name]["with_warping"])]
        swapped = replace(sec, e_y=0.0, e_z=sec.e_y)
        rows += _rows("e is e_y", "3.3", name, ref, ("e along y", sec, L), ("e along z", swapped, L), n_el[name])
        added = replace(sec, I_s=sec.I_s + sec.m * sec.e_y**2)
        rows += _rows("I_s about the shear centre", "3.3", name, ref, ("I_s", sec, L),
                      ("I_s + m e^2", added, L), n_el[name])
    return pd.DataFrame(rows)
