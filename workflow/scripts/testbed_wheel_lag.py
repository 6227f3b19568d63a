"""Rule testbed_wheel_lag: the 7.4 twin slews, attitude control alone and with PPF, run with each
wheel torque lag of testbed.wheel_lag_study -> results/tables/testbed_7_4_wheel_lag.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import coupling as stc
from flexsc.stages import testbed as stage


def main(smk):
    with rule_log(smk) as log:
        cfg, study = dict(smk.params.cfg), dict(smk.params.study)
        art = load(smk.input.plant)
        plant = stage.twin_plant(cfg, stc.plant_from_data(art["plant"]))
        table = pd.DataFrame(stage.wheel_lag_rows(cfg, plant, stc.ppf_from_data(art["ppf"]), study))
        log.info("\n%s", table.pivot_table(index=["metric", "case"], columns="time_constant_s", values="value").to_string())
        write_table(smk.output[0], table, config={**cfg, "wheel_lag_study": study}, inputs=[smk.input.plant])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
