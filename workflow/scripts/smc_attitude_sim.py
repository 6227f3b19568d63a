"""Rules smc_hub_plate and smc_spacecraft: the sliding-mode attitude runs of book 6.3.2.1
(hub-plate, single axis) and 6.3.2.2 (spacecraft with rotating wings, three axes) ->
results/sim/smc_<case>.h5, results/attitude/metrics/smc_<case>.csv (and Table 6.2)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import math

import yaml

from flexsc.io.artefacts import load, write_h5, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import attitude_smc as stage


def main(smk):
    with rule_log(smk) as log:
        cfg = dict(smk.params.cfg)
        with open(smk.input.book) as f:
            book = yaml.safe_load(f)
        if smk.params.kind == "hub_plate":
            from flexsc.structures.hub_plate import hub_plate_from_artefact
            plant, run = stage.run_hub_plate(hub_plate_from_artefact(load(smk.input.system)), cfg)
            data = stage.hub_plate_h5(plant, run, cfg)
            table = stage.hub_plate_metrics(run, cfg, book, 2 * math.pi / float(plant.omega[0]))
        else:
            from flexsc.stages.spacecraft import model_from_artefact
            J_nom, q0, q_d, run = stage.run_spacecraft(model_from_artefact(load(smk.input.system)), cfg)
            data = stage.spacecraft_h5(J_nom, q0, q_d, run, cfg)
            table = stage.spacecraft_metrics(run, q0, q_d, cfg, book)
            write_table(smk.output.table, stage.table_6_2(cfg["spacecraft"], book), config=cfg["spacecraft"])
        log.info("%s: %d evaluations, %.2f s (%s)\n%s", smk.params.kind, run.nfev, run.seconds, run.method,
                 table.to_string())
        write_h5(smk.output.sim, data, config=cfg, attrs={"case": f"smc_{smk.params.kind}"})
        write_table(smk.output.metrics, table, config=cfg)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
