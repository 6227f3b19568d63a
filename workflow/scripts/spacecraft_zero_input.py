"""Rule spacecraft_zero_input: zero-input responses of the first- and zero-order models
(book 3.3.4) at one constant wing rate -> results/sim/zero_input_<rate>.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np

from flexsc import spacecraft as sc
from flexsc.stages import spacecraft as stage
from flexsc.reports import spacecraft as rep
from flexsc.io.artefacts import load, write_h5
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        sim = dict(p.simulation)
        model = stage.model_from_artefact(load(snakemake.input.system))
        eta0 = stage.initial_state(model, sim)
        ini = sim["initial"]
        rate = float(p.rate_dps)
        runs = {}
        for order, name in ((1, "first_order"), (0, "zero_order")):
            runs[name] = sc.simulate(model, rate=np.radians(rate), duration=sim["duration"], order=order,
                                     eta0=eta0, q0=ini["attitude_quaternion"], w0=ini["angular_velocity"],
                                     gamma0=np.radians(sim["gamma0_deg"]), output_step=sim["output_step"],
                                     method=sim["method"], rtol=sim["rtol"], atol=sim["atol"],
                                     backend=sim.get("backend", "reference"))
            H = runs[name].H_inertial
            log.info("%s at %g deg/s: %d evaluations, %.2f s, momentum drift %.3g N m s", name, rate,
                     runs[name].nfev, runs[name].seconds, np.linalg.norm(H - H[0], axis=1).max())
        write_h5(snakemake.output[0], rep.sim_to_h5(model, runs, rate, eta0),
                 config={"simulation": sim, "rate_dps": rate}, attrs={"parameter_set": model.name})


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
