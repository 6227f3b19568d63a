"""Rule testbed_figures: Fig 7.1 (the twin's signal chain) and Figs 7.4-7.28 (7.3 bang-bang vs
shaped, 7.4 SMC vs SMC + PPF and the lambda study, 7.4.3 twin vs ideal simulation)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import load
from flexsc.io.rule_io import rule_log
from flexsc.reports import testbed as rep


def main(smk):
    with rule_log(smk):
        sims = {k: load(v) for k, v in smk.input.items()}
        rep.figures(sims, {p.split("/")[-1][:-4]: p for p in smk.output}, config=smk.params.cfg,
                    inputs=list(smk.input))


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
