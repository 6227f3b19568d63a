"""Timing helper shared by the benchmark scripts (run as `python tests/benchmarks/bench_<x>.py`)."""
import time

import numpy as np


def best_of(fn, repeat):
    """(result, best wall seconds) of ``repeat`` calls of ``fn``."""
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return out, best


def cpu(fn):
    """(result, CPU seconds of this process) of one call of ``fn``."""
    t = time.process_time()
    out = fn()
    return out, time.process_time() - t
