"""Rules of the spacecraft report (book 3.3): Table 3.9, the parameter comparison, Figs 3.17,
3.18, 3.20, Figs 3.21-3.28, the first- vs zero-order table and the zero-input deflections."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np
import yaml

from flexsc.stages import spacecraft as stage
from flexsc.reports import spacecraft as rep
from flexsc.io.artefacts import atomic_output, load, write_table
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        inp = snakemake.input
        kind = p.kind
        if kind == "table_3_9":
            models = {name: stage.model_from_artefact(load(inp[name])) for name in p.sets}
            df = rep.table_3_9(models, p.angles_deg, p.n_modes)
            log.info("\n%s", df.to_string())
            write_table(snakemake.output[0], df)
        elif kind == "parameters":
            df = rep.parameters_table(stage.model_from_artefact(load(inp.book)), stage.model_from_artefact(load(inp.fe)),
                                      p.angles_deg)
            log.info("\n%s", df.to_string())
            write_table(snakemake.output[0], df)
        elif kind == "fig_3_17":
            rep.fig_inertia({name: load(inp[name]) for name in p.sets}, snakemake.output[0])
        elif kind == "fig_3_18":
            rep.fig_coupling(load(inp.system), snakemake.output[0])
        elif kind == "fig_3_20":
            b = p.bode
            f = np.logspace(np.log10(b["f_min_hz"]), np.log10(b["f_max_hz"]), b["n_points"])
            rep.fig_sigma(stage.model_from_artefact(load(inp.system)), p.angles_deg, f, snakemake.output[0])
        elif kind in ("fig_3_16", "fig_3_19"):
            model = stage.model_from_artefact(load(inp.system))
            wing = load(inp.wing)
            with atomic_output(snakemake.output[0]) as tmp:
                if kind == "fig_3_16":
                    rep.fig_schematic(model, wing, p.angles_deg, tmp)
                else:
                    rep.fig_system_mode_shapes(model, wing, p.gamma_deg, p.n_modes, tmp)
        elif kind == "sim_figures":
            rep.sim_figures(load(inp.sim), list(snakemake.output), p.rate_dps)
        elif kind == "first_vs_zero":
            with open(inp.book) as fh:
                book = yaml.safe_load(fh)
            arts = {float(r): load(path) for r, path in zip(p.rates, inp.sims)}
            df = rep.first_vs_zero_table(arts, book["first_vs_zero_order"])
            log.info("\n%s", df.to_string())
            write_table(snakemake.output.table, df)
            df = rep.zero_input_deflection_table(arts, book["zero_input_deflection_m"])
            log.info("\n%s", df.to_string())
            write_table(snakemake.output.deflection, df)
        else:
            raise ValueError(f"unknown report kind {kind}")


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
