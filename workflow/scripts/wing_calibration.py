"""Rule wing_calibration: verify (or re-fit) the solar wing geometry against Table 3.8 and
the 3.3.1 mass properties -> results/calibration/solar_wing.h5 and results/tables/table_3_8.csv.

A geometry that misses a tolerance or the mode-type order fails the rule with every
residual in the error; nothing is written."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import yaml
from flexsc.stages import solar_wing as ws
from flexsc.io.artefacts import write_h5, write_table
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = snakemake.params.wing
        with open(snakemake.input.book) as f:
            book = yaml.safe_load(f)
        data, attrs, geo = ws.calibration_data(cfg, log)
        modal = {"cantilever/frequency_hz": data["achieved"]["lowest_frequency_hz"].value,
                 "cantilever/description": data["achieved"]["description"].value}
        table = ws.table_3_8(modal, book)
        write_h5(snakemake.output.h5, data, config=cfg, attrs=attrs)
        write_table(snakemake.output.table, table)
        log.info("calibration %s: max |frequency residual| %.4f, max |mass residual| %.4f",
                 attrs["status"], attrs["max_abs_frequency_residual"], attrs["max_abs_mass_residual"])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
