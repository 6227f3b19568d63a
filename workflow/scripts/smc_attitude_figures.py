"""Rules smc_hub_plate_figures and smc_spacecraft_figures: Figs 6.8-6.13 and 6.14-6.20 (book
6.3.2) from the sliding-mode simulation artefacts."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from pathlib import Path

from flexsc.io.artefacts import load
from flexsc.io.figures import save_figure
from flexsc.io.rule_io import rule_log
from flexsc.reports import attitude_smc as rep


def main(smk):
    with rule_log(smk):
        art = load(smk.input.sim)
        p = smk.params
        if p.kind == "hub_plate":
            figs = rep.hub_plate_figures(art, p.theta_target_deg, p.phi)
        else:
            figs = rep.spacecraft_figures(art, p.euler_target_deg, p.phi)
        for path in smk.output:
            save_figure(figs[Path(path).stem], path, metadata={"source": smk.input.sim})


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
