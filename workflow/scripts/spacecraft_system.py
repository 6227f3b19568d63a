"""Rules spacecraft_system_book, spacecraft_system_fe: the spacecraft model (J(gamma), D(gamma),
C, first-order terms) of one parameter set on a gamma grid -> results/system/spacecraft_<set>.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np

from flexsc import spacecraft as sc
from flexsc.stages import spacecraft as stage
from flexsc.io.artefacts import Q, load, write_h5
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = dict(p.cfg)
        if p.parameter_set == "book":
            model = stage.book_model_from_config(cfg)
        else:
            blocks, omega, desc = sc.wing_from_artefact(load(snakemake.input.wing), cfg["fe"]["n_modes"])
            log.info("wing: mass %.4g kg, hinge inertia diag %s, modes %s Hz", blocks["mass"],
                     np.round(np.diag(blocks["J_h"]), 2), np.round(omega / 2 / np.pi, 4))
            model = stage.fe_model_from_config(cfg, blocks, omega, desc)
        grid = stage.gamma_grid(cfg["gamma_grid_deg"])
        data = stage.model_to_h5(model, grid)
        # the compiled backend on this model (and its kernels compiled once, before the simulations)
        check = stage.compiled_backend_check(model)
        log.info("compiled backend vs reference (of the peak): %s", check)
        data["compiled_backend_check"] = {k: Q(v, "1", "max |compiled - reference| / peak, 2 s free motion")
                                          for k, v in check.items()}
        for g in (0.0, 45.0, 90.0):
            log.info("J(%g deg) = %s", g, np.round(model.coefficients(np.radians(g), False)["J"], 2).tolist())
        write_h5(snakemake.output[0], data, config=cfg, attrs={"parameter_set": p.parameter_set})


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
