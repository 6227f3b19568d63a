# Shared helpers: config validation, case lookups, the targets of each stage.
import sys
from pathlib import Path

from snakemake.utils import validate

# the checkout's own flexsc package, installed or not (see also scripts/_checkout.py)
sys.path.insert(0, str(Path(workflow.basedir) / "workflow"))

from flexsc.io.config import validate_config  # noqa: E402

SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")
# friendly message naming the key and its range first, then Snakemake's own validation
validate_config(config, SCHEMA)
validate(config, schema=SCHEMA)

CASES = list(config["modal_cases"])
BOOK_VALUES = str(Path(workflow.basedir) / "workflow" / "reference" / "book_values.yaml")
ENV = "../envs/flexsc.yaml"


def case_cfg(case):
    return config["modal_cases"][case]


def beam_cfg(case):
    return config["beams"][case_cfg(case)["beam"]]


def mesh_case_cfg(case):
    """The part of a modal case the mesh depends on (so a sweep change does not re-mesh)."""
    return {k: case_cfg(case)[k] for k in ("beam", "warping", "root_warping")}


def modal(case):
    return f"results/modal/beam_{case}.h5"


# book tables of 3.2.1: table -> (modal cases it reads, its config under beam_reports)
BEAM_TABLES = {
    "table_3_2": (["symmetric"], "table_3_2"),
    "table_3_3": (["example_1", "example_1_nowarp", "example_2", "example_2_nowarp"], "table_3_3"),
    "table_3_3_saint_venant": (["example_1_saint_venant", "example_2_saint_venant"], "table_3_3"),
    "table_3_4": (["example_3"], "table_3_4"),
    "table_3_5": (["example_1"], "table_3_5"),
    "table_3_6": (["example_2"], "table_3_6"),
}
# figures of 3.2.1: figure -> (kind, [(case, label, linestyle)], title, mode-shape speed index)
BEAM_FIGURES = {
    "fig_3_2": ("mode_shapes", [("example_3", "", "-")], "Mode shapes of Example III, Ω* = {s}", 0),
    "fig_3_3": ("mode_shapes", [("example_3", "", "-")], "Mode shapes of Example III, Ω* = {s}", 1),
    "fig_3_4": ("spin_curves", [("example_1", "", "-")], "Natural frequencies versus spin speed, Example I", None),
    "fig_3_5": ("spin_curves", [("example_2", "", "-")], "Natural frequencies versus spin speed, Example II", None),
    "fig_3_6": ("spin_curves", [("example_1", "warping", "-"), ("example_1_nowarp", "no warping", "--")],
                "Warping effect, Example I", None),
    "fig_3_7": ("spin_curves", [("example_2", "warping", "-"), ("example_2_nowarp", "no warping", "--")],
                "Warping effect, Example II", None),
}


def table_points(case):
    """Spin speeds (Omega*) that the tables and figures read from a case's sweep."""
    pts = []
    for cases, spec in BEAM_TABLES.values():
        if case in cases:
            pts += config["beam_reports"][spec].get("omega_star", [])
    for kind, series, _, _ in BEAM_FIGURES.values():
        if kind == "mode_shapes" and case in [c for c, _, _ in series]:
            pts += config["beam_reports"]["mode_shapes"]["omega_star"]
    return sorted(set(float(p) for p in pts))


# Final targets of each stage: every rules file registers its own, `rule all` builds them all.
TARGETS = {}


def beam_report_targets():
    return (
        [f"results/tables/{t}.csv" for t in BEAM_TABLES]
        + ["results/tables/errata_table_3_1.csv"]
        + [f"results/figures/{f}.png" for f in BEAM_FIGURES]
    )
