"""Rule ppf_report: tables ppf_impulse.csv, ppf_random.csv, ppf_gains.csv and Figs 4.5-4.6."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from flexsc.io.artefacts import atomic_output, load, write_table  # noqa: E402
from flexsc.io.rule_io import rule_log  # noqa: E402
from flexsc.stages.smart_beam import ppf_tables  # noqa: E402

with rule_log(snakemake) as log:
    book = yaml.safe_load(open(snakemake.input.book))
    sims = {c: load(getattr(snakemake.input, c)).data for c in ("impulse", "random")}
    imp, ran = ppf_tables(sims, snakemake.params.window,
                          {**book["impulse"], "random_reduction_pct": book["random_reduction_pct"]})
    write_table(snakemake.output.impulse, imp)
    write_table(snakemake.output.random, ran)
    ppf = load(snakemake.input.ppf)
    rows = []
    for label in ("rest", "design"):
        for q in ("Kc", "Cc", "G"):
            for i, v in enumerate(np.asarray(ppf[f"{label}/{q}"])):
                b = book["ppf"][label][q][i]
                rows.append({"speed": label, "Omega": float(np.asarray(ppf[f"{label}/Omega"])), "quantity": q,
                             "mode": i + 1, "value": v, "book": b, "rel_error": (v - b) / b})
    write_table(snakemake.output.gains, pd.DataFrame(rows))
    Om = load(snakemake.input.impulse).attrs["Omega_run_rad_s"]
    for case, out in (("impulse", snakemake.output.fig_4_5), ("random", snakemake.output.fig_4_6)):
        s = sims[case]
        fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
        for k, (lab, sc) in enumerate((("y deflection (mm)", 1e3), ("z deflection (mm)", 1e3),
                                       ("torsion (deg)", 180 / np.pi))):
            axes[k].plot(s["t"], sc * s["open"][:, k], lw=0.8, label="open loop")
            axes[k].plot(s["t"], sc * s["closed"][:, k], lw=0.8, label="closed loop (PPF)")
            axes[k].set_ylabel(lab)
        axes[0].legend()
        axes[-1].set_xlabel("time (s)")
        fig.suptitle(f"Tip response, {case} tip load in z, Omega = {Om:.4g} rad/s")
        fig.tight_layout()
        with atomic_output(out) as tmp:
            fig.savefig(tmp, dpi=110, format="png")
        plt.close(fig)
    log.info("\n%s\n%s", imp.to_string(), ran.to_string())
