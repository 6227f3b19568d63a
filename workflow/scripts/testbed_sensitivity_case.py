"""Rule testbed_sensitivity_case: the 7.3 metrics of one open-loop twin case over the off-design
plates of config testbed.sensitivity -> results/testbed/sensitivity/<case>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import coupling as stc
from flexsc.stages import testbed as stage


def main(smk):
    with rule_log(smk) as log:
        cfg = dict(smk.params.cfg)
        case = smk.wildcards.sens_case
        plant = stc.plant_from_data(load(smk.input.plant)["plant"])
        table = pd.DataFrame(stage.sensitivity_rows(cfg, plant, case))
        log.info("%s\n%s", case, table.pivot_table(index=["zeta", "frequency_scale"], columns="metric",
                                                     values="value").to_string())
        write_table(smk.output[0], table, config=cfg, inputs=[smk.input.plant])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
