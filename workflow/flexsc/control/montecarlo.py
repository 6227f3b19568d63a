"""Monte Carlo campaigns of a controller on a dispersed plant: the draws, the statistics of the
metrics, the share of samples meeting a requirement and what drives a metric.

A sample is defined by the campaign seed and its index alone: its generator is
``numpy.random.default_rng([seed, index])`` (a SeedSequence of the two integers), from which the
dispersed values are drawn in the order of the dispersions (one uniform number each, mapped
through the inverse CDF of the distribution) and then the seed of the sample's sensor noise.
No state passes from one sample to the next, so the samples do not depend on how a campaign is
cut into chunks.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

__all__ = ["Dispersion", "Requirement", "PERCENTILES", "chunk_ranges", "chunk_names", "draw_sample", "draw_samples",
           "metric_statistics", "requirement_met", "binomial_interval", "rank_correlations", "empirical_cdf"]

PERCENTILES = (1, 5, 50, 95, 99)
COMPARISONS = ("<=", "<", ">=", ">")


@dataclass(frozen=True)
class Dispersion:
    """One dispersed parameter: ``uniform`` on [lo, hi] or ``normal`` (mean, std) truncated to
    [lo, hi] (SI units of the parameter)."""
    name: str
    distribution: str
    lo: float
    hi: float
    mean: float = math.nan
    std: float = math.nan

    def __post_init__(self):
        if self.distribution not in ("uniform", "normal"):
            raise ValueError(f"dispersion {self.name}: distribution {self.distribution!r} not uniform or normal")
        if not self.lo < self.hi:
            raise ValueError(f"dispersion {self.name}: bounds [{self.lo}, {self.hi}] not increasing")
        if self.distribution == "normal" and not (self.std > 0 and self.lo <= self.mean <= self.hi):
            raise ValueError(f"dispersion {self.name}: normal needs std > 0 and lo <= mean <= hi")

    def from_uniform(self, u: float) -> float:
        """The value at quantile ``u`` in [0, 1) of the distribution (inverse CDF)."""
        if self.distribution == "uniform":
            return self.lo + (self.hi - self.lo) * u
        from scipy.stats import truncnorm

        a, b = (self.lo - self.mean) / self.std, (self.hi - self.mean) / self.std
        return float(truncnorm.ppf(u, a, b, loc=self.mean, scale=self.std))


@dataclass(frozen=True)
class Requirement:
    """``metric <comparison> threshold`` (times the nominal value of the metric if ``relative``)."""
    metric: str
    comparison: str
    threshold: float
    relative: bool = False

    def __post_init__(self):
        if self.comparison not in COMPARISONS:
            raise ValueError(f"requirement on {self.metric}: comparison {self.comparison!r} not in {COMPARISONS}")

    def limit(self, nominal: float) -> float:
        return self.threshold * nominal if self.relative else self.threshold

    def label(self, nominal: float, unit: str = "") -> str:
        rel = f" ({self.threshold:g} x nominal)" if self.relative else ""
        return f"{self.metric} {self.comparison} {self.limit(nominal):.4g} {unit}".rstrip() + rel


def draw_sample(dispersions: Sequence[Dispersion], seed: int, index: int) -> tuple[dict[str, float], int]:
    """(dispersed values by name, noise seed) of sample ``index`` of the campaign ``seed``."""
    if index < 0 or seed < 0:
        raise ValueError(f"seed {seed} and index {index} must be >= 0")
    rng = np.random.default_rng([int(seed), int(index)])
    u = rng.random(len(dispersions))
    values = {d.name: d.from_uniform(float(x)) for d, x in zip(dispersions, u)}
    return values, int(rng.integers(0, 2**63 - 1))


def draw_samples(dispersions: Sequence[Dispersion], seed: int, indices: Sequence[int]) -> list[tuple[dict, int]]:
    return [draw_sample(dispersions, seed, int(i)) for i in indices]


def requirement_met(values: np.ndarray, req: Requirement, nominal: float = math.nan) -> np.ndarray:
    """Boolean per sample; a NaN metric (the response never reaches it) does not meet it."""
    v = np.asarray(values, float)
    lim = req.limit(nominal)
    with np.errstate(invalid="ignore"):
        ok = {"<=": v <= lim, "<": v < lim, ">=": v >= lim, ">": v > lim}[req.comparison]
    return ok & np.isfinite(v)


def binomial_interval(k: int, n: int, confidence: float = 0.95, method: str = "wilson") -> tuple[float, float]:
    """Confidence interval on a share k/n (scipy.stats.binomtest: ``wilson`` or ``exact``, the
    Clopper-Pearson interval)."""
    if n <= 0 or not 0 <= k <= n:
        raise ValueError(f"binomial interval needs 0 <= k <= n, n > 0: k={k}, n={n}")
    from scipy.stats import binomtest

    ci = binomtest(int(k), int(n)).proportion_ci(confidence_level=confidence, method=method)
    return float(ci.low), float(ci.high)


def metric_statistics(values: np.ndarray) -> dict[str, float]:
    """n_finite, mean, std (ddof 1), p1, p5, p50, p95, p99 over the finite values (NaN if none)."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    out = {"n_finite": float(v.size)}
    if v.size == 0:
        out.update({"mean": math.nan, "std": math.nan, **{f"p{p}": math.nan for p in PERCENTILES}})
        return out
    out["mean"] = float(np.mean(v))
    out["std"] = float(np.std(v, ddof=1)) if v.size > 1 else math.nan
    for p, q in zip(PERCENTILES, np.percentile(v, PERCENTILES)):
        out[f"p{p}"] = float(q)
    return out


def rank_correlations(params: np.ndarray, metric: np.ndarray) -> np.ndarray:
    """Spearman rank correlation of ``metric`` (n,) with each column of ``params`` (n, p), over
    the samples where the metric is finite; NaN for a constant column or metric."""
    from scipy.stats import spearmanr

    x = np.asarray(params, float)
    y = np.asarray(metric, float)
    ok = np.isfinite(y)
    out = np.full(x.shape[1], math.nan)
    if ok.sum() < 3 or np.ptp(y[ok]) == 0:
        return out
    for j in range(x.shape[1]):
        if np.ptp(x[ok, j]) > 0:
            out[j] = float(spearmanr(x[ok, j], y[ok]).statistic)
    return out


def empirical_cdf(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(sorted finite values, share of samples at or below each) over all samples (NaN counted)."""
    v = np.asarray(values, float)
    f = np.sort(v[np.isfinite(v)])
    return f, np.arange(1, f.size + 1) / max(v.size, 1)


def chunk_ranges(samples: int, chunk: int) -> list[tuple[int, int]]:
    """[start, stop) of every chunk of ``samples`` samples in chunks of ``chunk`` (the last may be
    shorter); a sample's values depend on its index only, so the chunking changes no sample."""
    return [(a, min(a + chunk, samples)) for a in range(0, samples, chunk)]


def chunk_names(samples: int, chunk: int) -> list[str]:
    """The chunk names ``start-stop`` (zero-padded) of :func:`chunk_ranges`: one job each."""
    return [f"{a:07d}-{b:07d}" for a, b in chunk_ranges(samples, chunk)]
