"""Rule errata_table_3_1: the book's tables computed with each Table 3.1 erratum both ways."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import yaml

from flexsc.io.artefacts import write_table
from flexsc.stages.beam_errata import errata_table
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        with open(snakemake.input.book) as f:
            book = yaml.safe_load(f)
        df = errata_table(snakemake.params.beams, book)
        write_table(snakemake.output[0], df)
        for (erratum, example), g in df.groupby(["erratum", "example"]):
            log.info("%s, %s: max rel error %.3g (used) vs %.3g (alternative)", erratum, example,
                     g.rel_error_used.max(), g.rel_error_alternative.max())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
