"""Rules coupling_figures (Figs 6.22-6.32: the 10 deg and 60 deg slews, SMC alone vs SMC + PPF)
and testbed_figures (Fig 7.1, the twin's signal chain, and Figs 7.4-7.28): one script for the
figure family of the chapter 6-7 case runs.  The report module is the rule's subsystem, the
first word of the rule name (flexsc.reports.coupling, flexsc.reports.testbed)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import importlib

from flexsc.io.artefacts import load
from flexsc.io.rule_io import rule_log

SUBSYSTEMS = ("coupling", "testbed")


def main(snakemake):
    subsystem = str(snakemake.rule).split("_")[0]
    if subsystem not in SUBSYSTEMS:
        raise ValueError(f"rule {snakemake.rule}: case_figures.py draws the figures of {SUBSYSTEMS} only")
    rep = importlib.import_module(f"flexsc.reports.{subsystem}")
    with rule_log(snakemake):
        sims = {k: load(v) for k, v in snakemake.input.items()}
        rep.figures(sims, {p.split("/")[-1][:-4]: p for p in snakemake.output}, config=snakemake.params.cfg,
                    inputs=list(snakemake.input))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
