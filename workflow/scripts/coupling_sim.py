"""Rule coupling_sim: one slew of book 6.4.3 / 6.4.4 (the attitude law alone or with PPF, Eq
6.63-6.67; the law the SMC of 6.67 or, law: hinf, the H-infinity controller of 6.2) ->
results/coupling/sim/<case>.h5 and its metric rows results/coupling/metrics/<case>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import math

import pandas as pd
import yaml

from flexsc.io.artefacts import load, write_h5, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import attitude_hinf
from flexsc.stages import coupling as stage


def main(smk):
    with rule_log(smk) as log:
        cfg = dict(smk.params.cfg)
        case = smk.wildcards.coupling_case
        with open(smk.input.book) as f:
            book = yaml.safe_load(f) or {}
        art = load(smk.input.plant)
        plant = stage.plant_from_data(art["plant"])
        ppf = stage.ppf_from_data(art["ppf"])
        c = cfg["cases"][case]
        inputs = [smk.input.plant]
        controller, extra = None, {}
        if stage.needs_controller(c):
            controller = attitude_hinf.controller_from_h5(load(smk.input.controller[0]))
            inputs += list(smk.input.controller)
            extra = {"closed_loop": stage.controller_eigenvalues(plant, ppf if c["ppf"] else None, controller)}
            log.info("H-infinity law: %d controller states, slowest closed-loop decay %.4f 1/s", controller.A.shape[0],
                     -extra["closed_loop"]["eig_6_65"].value[:, 0].max())
        sim = stage.run_case(cfg, plant, ppf, case, controller=controller)
        rows = stage.case_metrics(cfg, case, sim, plant, book)
        table = pd.DataFrame(rows)
        log.info("%s: %d evaluations\n%s", case, sim["nfev"], table.to_string())
        data = {**stage.sim_data(sim, math.radians(c["theta0_deg"])), **extra}
        write_h5(smk.output.sim, data, config=cfg, attrs={"case": case}, inputs=inputs)
        write_table(smk.output.metrics, table, config=cfg, inputs=[smk.input.plant, smk.input.book])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
