"""Rule testbed_sim: one run of the testbed twin (book 7.3 / 7.4) or, for the ideal case, the
continuous simulation of the same slew (7.4.3) -> results/testbed/sim/<case>.h5 and
results/testbed/metrics/<case>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

import pandas as pd
import yaml

from flexsc.io.artefacts import load, write_h5, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import coupling as stc
from flexsc.stages import testbed as stage


def main(smk):
    with rule_log(smk) as log:
        cfg = dict(smk.params.cfg)
        case = smk.wildcards.testbed_case
        with open(smk.input.book) as f:
            book = yaml.safe_load(f) or {}
        art = load(smk.input.plant)
        plant = stage.twin_plant(cfg, stc.plant_from_data(art["plant"]))
        run = stage.run_case(cfg, plant, case, stc.ppf_from_data(art["ppf"]))
        table = pd.DataFrame(stage.case_metrics(cfg, case, run, plant, book))
        log.info("%s: %.2f s wall for %.1f s of testbed time\n%s", case, run["wall_s"], cfg["cases"][case]["t_end"],
                 table.to_string())
        write_h5(smk.output.sim, stage.run_data(run, cfg["cases"][case]), config=cfg,
                 attrs={"case": case, "ideal": bool(run["ideal"]), "wall_s": float(run["wall_s"])},
                 inputs=[smk.input.plant])
        write_table(smk.output.metrics, table, config=cfg, inputs=[smk.input.plant, smk.input.book])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
