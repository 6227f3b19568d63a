"""Rule wing_calibration_study (book 3.2.2.1): Table 3.8 modes 7-10 against the calibrated
layout: the pinned fit, the linearised trade-off and a 10-mode re-fit, all type-matched
-> results/tables/table_3_8_extended.csv, results/tables/wing_mode_sensitivity.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import json

import yaml

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import solar_wing as ws


def main(snakemake):
    with rule_log(snakemake) as log:
        geometry = ws.geometry_from_calibration(load(snakemake.input.calibration))
        with open(snakemake.input.book) as f:
            book = yaml.safe_load(f)["table_3_8"]
        df, sens, attrs = ws.calibration_extension(snakemake.params.wing, geometry, book, snakemake.params.study, log)
        write_table(snakemake.output.table, df)
        write_table(snakemake.output.sensitivity, sens)
        log.info("\n%s", df.to_string())
        log.info("%s", json.dumps(attrs, indent=1))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
