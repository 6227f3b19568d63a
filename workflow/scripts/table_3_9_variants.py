"""Rule table_3_9_variants (issue 12, item 6): Table 3.9 for the parameter sets and the choices
of Eq 3.4's constant part (book 3.3.3) -> results/tables/table_3_9_fem.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import yaml

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import spacecraft as stage


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        models = {name: stage.model_from_artefact(load(snakemake.input[name])) for name in p.sets}
        with open(snakemake.input.book_values) as fh:
            fem = yaml.safe_load(fh).get("table_3_9_fem")     # held out in the project's copy of the book
        df = stage.table_3_9_variants(models, p.model, p.angles_deg, p.n_modes, book_fem=fem)
        write_table(snakemake.output[0], df)
        log.info("J_yy(0) - J_zz(0) implied by the 3.3.1 data: %.1f kg m^2", stage.consistent_inertia_gap(p.model))
        log.info("\n%s", df.drop(columns=["description"]).to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
