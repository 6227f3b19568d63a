"""Rules fig_5_13 ... fig_5_31: slew responses of the shapers (book 5.3.2, 5.4.2)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.reports import shaping as rep
from flexsc.io.artefacts import atomic_output, load
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake):
        p = snakemake.params
        arts = {s: load(path) for s, path in zip(p.shapers, snakemake.input)}
        with atomic_output(snakemake.output[0]) as tmp:
            rep.plot_figure(p.spec, arts, p.cfg, tmp)


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
