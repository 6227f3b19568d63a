"""Rules fig_3_2 ... fig_3_7: mode shapes and frequency-versus-spin curves of 3.2.1."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.reports import spinning_beam as br
from flexsc.io.artefacts import atomic_output, load
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake):
        p = snakemake.params
        with atomic_output(snakemake.output[0]) as tmp:
            if p.kind == "mode_shapes":
                br.plot_mode_shapes(load(snakemake.input[0]), p.omega_star, p.n_modes, tmp, p.title)
            else:
                series = [(label, ls, load(path)) for (label, ls), path in zip(p.series, snakemake.input)]
                br.plot_spin_curves(series, p.n_modes, tmp, p.title)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
