"""Rules fig_3_9 ... fig_3_15: solar-wing mode shapes and frequencies against spin speed."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import yaml
from flexsc.stages import solar_wing as ws
from flexsc.io.artefacts import atomic_output, load
from flexsc.io.rule_io import rule_log

with rule_log(snakemake) as log:
    p = snakemake.params
    modal = load(snakemake.input.modal)
    with open(snakemake.input.book) as f:
        book = yaml.safe_load(f)
    with atomic_output(snakemake.output[0]) as tmp:
        if p.kind == "shapes":
            ws.plot_mode_shapes(modal, load(snakemake.input.mesh), p.arg, tmp, p.title)
        else:
            ws.plot_spin(modal, p.kind, p.arg, tmp, p.title, p.n_modes, book)
