"""Rule simulate_spin_ramp: spin ramp 0 -> Omega_end, open loop, invariable and scheduled PPF
(book 4.3.2.3) -> results/sim/spin_ramp.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam_ramp import ramp_simulations


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = {**p.model, "ppf": p.ppf, "ramp": p.ramp}
        art = load(snakemake.input.schedule)
        sched = {k: art[k] for k in ("Omega", "frequency", "G")}
        out = ramp_simulations(cfg, sched)
        write_h5(snakemake.output[0], out, config=cfg)
        for k in ("open", "invariable", "variable"):
            log.info("%s: settling (y, z, torsion) %s s", k, out[k]["settling_time"].value)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
