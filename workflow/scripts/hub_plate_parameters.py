"""Rule hub_plate_parameters: results/tables/hub_plate_parameters.csv (quantity, value, unit,
book) from results/system/hub_plate.h5, and the mesh-convergence table
results/tables/hub_plate_convergence.csv (f1..f4 per mesh vs the Euler-Bernoulli cantilever)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np
import pandas as pd
import yaml

from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports.attitude_hinf import convergence_table
from flexsc.stages import hub_plate as stage
from flexsc.structures import hub_plate as hpm


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = dict(snakemake.params.cfg)
        art = load(snakemake.input.system)
        hp = hpm.hub_plate_from_artefact(art)
        book = yaml.safe_load(open(snakemake.input.book))["hub_plate"]
        rows = stage.parameter_rows(hp, float(art["r0"]), float(art["plate_mass"]), book)
        write_table(snakemake.output.table, pd.DataFrame(rows), config=cfg, inputs=list(snakemake.input))
        spec = stage.plate_spec(cfg)
        f_eb, f_beam = hpm.euler_bernoulli_f1(spec), hpm.euler_bernoulli_f1(spec, plate_rigidity=False)
        conv = []
        res = {}
        for nx, ny in cfg["convergence_meshes"]:
            hpk, _ = stage.build(cfg, mesh={"n_length": nx, "n_width": ny})
            res[(nx, ny)] = hpk.omega / (2 * np.pi)
        finest = res[max(res, key=lambda k: k[0] * k[1])]
        for (nx, ny), f in res.items():
            for i, fi in enumerate(f):
                conv.append({"n_length": nx, "n_width": ny, "mode": i + 1, "frequency_hz": fi,
                             "euler_bernoulli_hz": f_eb if i == 0 else np.nan,
                             "euler_bernoulli_beam_hz": f_beam if i == 0 else np.nan,
                             "rel_to_finest": fi / finest[i] - 1})
            log.info("mesh %d x %d: f = %s Hz", nx, ny, np.round(f, 5).tolist())
        log.info("Euler-Bernoulli f1: %.5f Hz (EI = D b), %.5f Hz (EI = E b h^3/12)", f_eb, f_beam)
        write_table(snakemake.output.convergence, convergence_table(conv), config=cfg)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
