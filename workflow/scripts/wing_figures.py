"""Rule wing_figures: Figs 3.9 ... 3.15, the solar wing's mode shapes and its frequencies against
spin speed, one output per figure (named after it)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.reports import solar_wing as wr
from flexsc.io.artefacts import load
from flexsc.io.config import load_yaml
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake):
        p = snakemake.params
        modal, mesh = load(snakemake.input.modal), load(snakemake.input.mesh)
        book = load_yaml(snakemake.input.book)
        for fig, f in p.figures.items():
            if f["kind"] == "shapes":
                wr.plot_mode_shapes(modal, mesh, f["arg"], snakemake.output[fig], f["title"])
            else:
                wr.plot_spin(modal, f["kind"], f["arg"], snakemake.output[fig], f["title"], p.n_modes, book)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
