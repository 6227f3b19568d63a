"""Rules table_3_2 ... table_3_6: book tables of 3.2.1 from the modal artefacts."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import yaml

from flexsc.reports import spinning_beam as br
from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        with open(snakemake.input.book) as f:
            book = yaml.safe_load(f)
        modal = {name: load(path) for name, path in snakemake.input.items() if name != "book"}
        if p.table == "table_3_2":
            df = br.table_3_2(modal["symmetric"], p.spec["omega_star"], p.spec["n_modes"], book["table_3_2"])
        elif p.table in ("table_3_3", "table_3_3_saint_venant"):
            # inputs are named after their cases: example_N (with warping), example_N_<variant>
            pairs = {("_".join(name.split("_")[:2]), "_" not in name[len("example_1"):]): art
                     for name, art in modal.items()}
            df = br.table_3_3(pairs, p.spec["n_modes"], book["table_3_3"])
        elif p.table == "table_3_4":
            df = br.table_3_4(modal["example_3"], p.spec["omega_star"], p.spec["n_modes"], book["table_3_4"])
        else:
            (art,) = modal.values()
            df = br.table_spin(art, p.spec["omega_star"], p.spec["n_modes"])
        write_table(snakemake.output[0], df)
        if "rel_error" in df:
            log.info("largest rel_error vs book: %.3g", df["rel_error"].max())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
