"""Rule control_ppf_schedule: PPF designs on a spin-speed grid (gain scheduling, book 4.3.1)
-> results/control/ppf_schedule.h5.  A non-converged optimisation raises."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam import ppf_schedule_data


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = {**p.model, "ppf": p.ppf, "ramp": p.ramp}
        data, attrs = ppf_schedule_data(cfg)
        if attrs["max_real_eig"] >= 0:
            raise RuntimeError(f"a scheduled PPF design is unstable: {attrs}")
        write_h5(snakemake.output[0], data, config=cfg, attrs=attrs)
        log.info("%s\nG =\n%s", attrs, data["G"].value)


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
