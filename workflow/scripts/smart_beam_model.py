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
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
