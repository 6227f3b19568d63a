"""Rule testbed_ppf_first_swing: the 7.4 in-slew root-strain oscillation under every PPF of two
families, idealised (linear loop 6.65 with the hub free under the SMC-only twin run's wheel torque,
voltage unsaturated) -> results/tables/testbed_7_4_ppf_first_swing.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import testbed as stage


def main(smk):
    with rule_log(smk) as log:
        fs, during = dict(smk.params.first_swing), list(smk.params.during)
        loop = stage.first_swing_loop(load(smk.input.plant), load(smk.input.sim), smk.params.zeta, during)
        table = pd.DataFrame(stage.ppf_first_swing_rows(fs, loop["plant"], loop["design"], loop["tau"], loop["dt"],
                                                        float(smk.params.drag), during, loop["period"]))
        log.info("\n%s", table.sort_values("osc_during_ratio").head(10).to_string())
        write_table(smk.output[0], table, config={"ppf_first_swing": fs, "during": during, "zeta": smk.params.zeta,
                                                  "drag": smk.params.drag}, inputs=[smk.input.plant, smk.input.sim])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
