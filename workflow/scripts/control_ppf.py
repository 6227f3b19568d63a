"""Rule control_ppf: gain-scheduled PPF, gains by differential evolution (book 4.3.1)
-> results/control/ppf.h5.  A non-converged optimisation raises (no result is written)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam import ppf_data


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = {**snakemake.params.model, "ppf": snakemake.params.ppf}
        data, attrs = ppf_data(cfg)
        write_h5(snakemake.output[0], data, config=cfg, attrs=attrs)
        log.info("%s; G(design) = %s; G(rest) = %s", attrs, data["design"]["G"].value, data["rest"]["G"].value)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
