"""Rules fig_3_9 ... fig_3_15: solar-wing mode shapes and frequencies against spin speed."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import yaml
from flexsc.reports import solar_wing as wr
from flexsc.io.artefacts import load
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake):
        p = snakemake.params
        modal = load(snakemake.input.modal)
        with open(snakemake.input.book) as f:
            book = yaml.safe_load(f)
        if p.kind == "shapes":
            wr.plot_mode_shapes(modal, load(snakemake.input.mesh), p.arg, snakemake.output[0], p.title)
        else:
            wr.plot_spin(modal, p.kind, p.arg, snakemake.output[0], p.title, p.n_modes, book)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
