"""Rule mode_phases_example_3: the phases between the y bending, z bending and torsion parts of
Example III's complex modes at the free end (book 3.2.1.3, Fig 3.3) -> results/tables/mode_phases_example_3.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.reports import spinning_beam as br
from flexsc.io.artefacts import load, write_table
from flexsc.io.config import load_yaml
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        book = load_yaml(snakemake.input.book)["mode_phases_example_3"]
        df = br.mode_phase_table(load(snakemake.input.modal), p.omega_star, p.n_modes, book["v_w_deg"])
        log.info("\n%s", df.to_string())
        write_table(snakemake.output[0], df)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
