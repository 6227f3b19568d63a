"""Rule smart_beam_model: smart-beam FE model, coupling, critical speed and reduced
complex-mode models -> results/modal/smart_beam.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages.smart_beam import model_data


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        data, attrs = model_data(p.model, p.modal)
        write_h5(snakemake.output[0], data, config={"model": p.model, "modal": p.modal}, attrs=attrs)
        log.info("critical spin speed %.6g rad/s with patches, %.6g rad/s bare",
                 attrs["critical_Omega_rad_s"], attrs["critical_Omega_bare_rad_s"])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
