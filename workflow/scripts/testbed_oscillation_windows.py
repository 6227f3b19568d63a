"""Rule testbed_oscillation_windows: the root-strain oscillation of the 7.4 twin slews per time
window -> results/tables/testbed_7_4_oscillation_windows.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import math

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports import testbed as rep
from flexsc.stages import coupling as stc


def main(smk):
    with rule_log(smk) as log:
        w = dict(smk.params.windows)
        plant = stc.plant_from_data(load(smk.input.plant)["plant"])
        sims = {c: load(f) for c, f in zip(w["cases"], smk.input.sims)}
        table = rep.oscillation_windows(sims, 2 * math.pi / float(plant.omega[0]), float(w["window"]),
                                        float(w["t_end"]))
        log.info("\n%s", table.to_string())
        write_table(smk.output[0], table, config=w, inputs=[smk.input.plant, *smk.input.sims])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
