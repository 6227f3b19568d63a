"""Rule simulate_spin_ramp: spin ramp 0 -> Omega_end, open loop, invariable and scheduled PPF
(book 4.3.2.3) -> results/sim/spin_ramp.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam import ramp_simulations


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
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
