"""Rule shaping_figures: Figs 5.13 ... 5.31, the slew responses of the shapers (book 5.3.2, 5.4.2),
one output per figure (named after it), all drawn from the same four slews."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.reports import shaping as rep
from flexsc.io.artefacts import atomic_output, load
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake):
        p = snakemake.params
        arts = {s: load(path) for s, path in zip(p.shapers, snakemake.input)}
        for fig, spec in p.specs.items():
            with atomic_output(snakemake.output[fig]) as tmp:
                rep.plot_figure(spec, arts, p.cfg, tmp)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
