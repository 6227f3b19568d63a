"""Rule modal_hub_plate: cantilever modes of the clamped plate, r0 calibrated to the total
inertia, the hub-plate model (J_total, D, tip, root strain) -> results/system/hub_plate.h5 and
the calibration report results/tables/hub_plate_calibration.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np
import pandas as pd

from flexsc.io.artefacts import load, write_h5, write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import hub_plate as stage
from flexsc.structures import hub_plate as hpm


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = dict(snakemake.params.cfg)
        art = load(snakemake.input.mesh)
        spec = stage.plate_spec(cfg)
        mesh = hpm.mesh_from_arrays(spec, art["mesh/xyz"], art["mesh/plates"], art["mesh/grid"], art["mesh/dof_map"])
        K, M = art["matrices/K"].tocsc(), art["matrices/M"].tocsc()
        hp, d = hpm.hub_plate_model(mesh, K, M, **stage.model_arguments(cfg))
        if cfg.get("r0") is None:
            log.info("r0 = %.6f m calibrated so that J_total = hub_plate.target_total_inertia = %g kg m^2 (brentq %d "
                     "iterations, residual %.2e kg m^2); J_plate %.5f kg m^2. A heavier plate moves its root inward; "
                     "set hub_plate.r0 (and target_total_inertia: null) to fix the root instead",
                     d["r0"], cfg["target_total_inertia"], d["calibration"]["iterations"], d["calibration"]["residual"],
                     d["J_plate"])
        else:
            log.info("r0 = %.6f m given (hub_plate.r0); J_plate %.5f, J_total %.6f kg m^2", d["r0"], d["J_plate"],
                     hp.J_total)
        log.info("families of the %d lowest modes: %s", len(d["families"]), d["families"].tolist())
        log.info("kept bending modes %s: f = %s Hz, D = %s", d["keep"].tolist(),
                 np.round(hp.omega / 2 / np.pi, 5).tolist(), np.round(hp.D, 5).tolist())
        log.info("max eigen-residual %.2e; residual inertia J - D^T D = %.5f kg m^2", d["residuals"].max(),
                 hp.residual_inertia)
        write_h5(snakemake.output.system, stage.model_to_h5(hp, d), config=cfg, inputs=list(snakemake.input))
        write_table(snakemake.output.calibration, pd.DataFrame(stage.calibration_rows(cfg, d, hp.J_total)),
                    config=cfg, inputs=list(snakemake.input))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
