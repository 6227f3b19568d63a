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
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
