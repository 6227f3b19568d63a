"""Rule control_ppf_schedule: PPF designs on a spin-speed grid (gain scheduling, book 4.3.1)
-> results/control/ppf_schedule.h5.  A non-converged optimisation raises."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import Q, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam_ramp import ppf_schedule_data, ramp_backend_check


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = {**p.model, "ppf": p.ppf, "ramp": p.ramp}
        data, attrs = ppf_schedule_data(cfg)
        if attrs["max_real_eig"] >= 0:
            raise RuntimeError(f"a scheduled PPF design is unstable: {attrs}")
        # the compiled ramp integrators on this schedule (and compiled once, before the ramp jobs)
        check = ramp_backend_check(cfg, data)
        log.info("compiled spin-ramp backend vs reference (of the peak tip): %s", check)
        data["ramp_backend_check"] = {k: Q(v, "1", "max |fast - reference| / peak tip, first 1 s of the ramp")
                                      for k, v in check.items()}
        write_h5(snakemake.output[0], data, config=cfg, attrs=attrs)
        log.info("%s\nG =\n%s", attrs, data["G"].value)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
