"""Rule spacecraft_momentum_drift: the drift of the inertial angular momentum of the
zero-input responses against the solver tolerance -> results/tables/momentum_drift.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.stages import spacecraft as stage
from flexsc.reports import spacecraft as rep
from flexsc.io.artefacts import load, write_table
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        sim = dict(snakemake.params.simulation)
        model = stage.model_from_artefact(load(snakemake.input.system))
        eta0 = stage.initial_state(model, sim)
        df = rep.momentum_drift_table(model, sim["wing_rates_dps"], sim["momentum_rtols"], sim, eta0)
        log.info("\n%s", df.to_string())
        write_table(snakemake.output[0], df)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
