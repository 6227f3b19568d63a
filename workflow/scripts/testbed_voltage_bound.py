"""Rule testbed_voltage_bound: the least 7.4 in-slew root-strain oscillation that any patch voltage
within the amplifier's limits leaves under the SMC-only twin run's wheel torque (linear loop 6.65
with the hub free, the torque known in advance; a linear programme per voltage hold)
-> results/tables/testbed_7_4_voltage_bound.csv and its figure results/figures/testbed_7_4_voltage_bound.png."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports import testbed as rep
from flexsc.stages import testbed as stage


def main(smk):
    with rule_log(smk) as log:
        vb, during = dict(smk.params.voltage_bound), list(smk.params.during)
        loop = stage.first_swing_loop(load(smk.input.plant), load(smk.input.sim), smk.params.zeta, during)
        rows, hist = stage.voltage_bound_study(vb, loop["plant"], loop["design"], loop["tau"], loop["dt"],
                                               float(smk.params.drag), during, loop["period"], smk.params.v_limits,
                                               float(smk.params.first_window))
        table = pd.DataFrame(rows)
        log.info("\n%s", table.to_string())
        config = {"voltage_bound": vb, "during": during, "zeta": smk.params.zeta, "drag": smk.params.drag,
                  "v_limits": list(smk.params.v_limits), "first_window": smk.params.first_window}
        inputs = [smk.input.plant, smk.input.sim]
        rep.voltage_bound_figure(hist, smk.params.v_limits, 2 * float(smk.params.first_window), smk.output.figure,
                                 config=config, inputs=inputs)
        write_table(smk.output.table, table, config=config, inputs=inputs)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
