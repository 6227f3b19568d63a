"""Rule coupling_sim: one slew of book 6.4.3 / 6.4.4 (SMC alone or SMC + PPF, Eq 6.63-6.67) ->
results/coupling/sim/<case>.h5 and its metric rows results/coupling/metrics/<case>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import math

import pandas as pd
import yaml

from flexsc.io.artefacts import load, write_h5, write_table
from flexsc.io.rule_io import rule_log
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
        sim = stage.run_case(cfg, plant, ppf, case)
        rows = stage.case_metrics(cfg, case, sim, plant, book)
        table = pd.DataFrame(rows)
        log.info("%s: %d evaluations\n%s", case, sim["nfev"], table.to_string())
        data = stage.sim_data(sim, math.radians(cfg["cases"][case]["theta0_deg"]))
        write_h5(smk.output.sim, data, config=cfg, attrs={"case": case}, inputs=[smk.input.plant])
        write_table(smk.output.metrics, table, config=cfg, inputs=[smk.input.plant, smk.input.book])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
