"""Rule montecarlo_chunk: samples [start, stop) of one Monte Carlo campaign (each drawn from the
campaign seed and its index alone) -> results/montecarlo/<campaign>/chunks/<start>-<stop>.csv."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.stages import montecarlo as stage


def main(smk):
    with rule_log(smk) as log:
        campaign = dict(smk.params.campaign)
        start, stop = (int(x) for x in smk.wildcards.chunk.split("-"))
        inputs = stage.load_inputs(campaign, smk.input.plant, smk.input.design[0] if smk.input.design else None)
        table = stage.run_chunk(dict(smk.params.cfg), campaign=campaign, start=start, stop=stop, log=log, **inputs)
        write_table(smk.output[0], table, config={"campaign": campaign, campaign["subsystem"]: dict(smk.params.cfg)},
                    inputs=[smk.input.plant, *smk.input.design])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
