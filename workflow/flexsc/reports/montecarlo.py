"""Figures of the Monte Carlo campaigns: the CDF of each metric (nominal value and requirement
marked) and the Spearman rank correlation of each metric with each dispersed parameter."""
from __future__ import annotations

import math

import numpy as np

from ..control import montecarlo as mc
from ..io.figures import plt, save_figure

__all__ = ["cdf_figure", "correlation_figure"]


def _grid(n: int, ncol: int = 4):
    nrow = max(1, math.ceil(n / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.0 * ncol, 2.3 * nrow), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, axes.flat


def cdf_figure(samples, summary, campaign: str, path, config=None, inputs=None) -> None:
    """One panel per metric of ``summary``: the empirical CDF over the samples (a NaN sample,
    a response that never reaches the metric, counts as above every value), the nominal value
    (dashed) and each requirement's limit (red)."""
    metrics = list(dict.fromkeys(summary["metric"]))
    fig, axes = _grid(len(metrics))
    for ax, m in zip(axes, metrics):
        rows = summary[summary["metric"] == m]
        x, f = mc.empirical_cdf(samples[m].to_numpy(float))
        ax.step(x, f, where="post", lw=1.2)
        nom = float(rows["nominal"].iloc[0])
        if np.isfinite(nom):
            ax.axvline(nom, color="k", ls="--", lw=0.8, label="nominal")
        for _, r in rows.iterrows():
            if np.isfinite(r["limit"]):
                ax.axvline(r["limit"], color="tab:red", lw=1.0,
                           label=f"limit: {r['share']:.0%} [{r['ci_low']:.0%}, {r['ci_high']:.0%}]")
        ax.set_ylim(0, 1.02)
        ax.set_title(f"{m} ({rows['unit'].iloc[0]})", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=5)
    fig.suptitle(f"Monte Carlo {campaign}: CDF of each metric over {len(samples)} samples", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, config=config, inputs=inputs)


def correlation_figure(correlations, campaign: str, path, config=None, inputs=None) -> None:
    """One panel per metric: a bar per dispersed parameter, its Spearman correlation (NaN: none)."""
    c = correlations[np.isfinite(correlations["spearman"].to_numpy(float))]
    metrics = list(dict.fromkeys(c["metric"]))
    params = list(dict.fromkeys(correlations["parameter"]))
    fig, axes = _grid(max(len(metrics), 1))
    for ax, m in zip(axes, metrics):
        d = c[c["metric"] == m].set_index("parameter").reindex(params)
        rho = d["spearman"].to_numpy(float)
        ax.barh(range(len(params)), np.nan_to_num(rho), color=["tab:red" if r < 0 else "tab:blue" for r in rho])
        ax.set_yticks(range(len(params)), params, fontsize=5)
        ax.set_xlim(-1, 1)
        ax.axvline(0, color="k", lw=0.5)
        ax.set_title(m, fontsize=7)
        ax.tick_params(axis="x", labelsize=6)
    fig.suptitle(f"Monte Carlo {campaign}: Spearman rank correlation, metric vs dispersed parameter", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, config=config, inputs=inputs)
