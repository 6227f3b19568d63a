"""Benchmark: the whole book (default config) as a clean build, then the no-op rerun.

Builds the default workflow from nothing in a temporary directory with
``snakemake --cores N --directory <tmp>`` (results/, logs/, benchmarks/ and .snakemake/ are
created there, the checkout is not touched), then runs the same command again (nothing to do).
Prints the wall time and the CPU time of the build (of snakemake and all its jobs, from
``resource.getrusage(RUSAGE_CHILDREN)``), the load average before and after, the slowest rules
from the per-job benchmark files (``benchmarks/**/*.tsv``: wall ``s``, ``cpu_time``, ``max_rss``)
and the no-op rerun time.

``--fresh`` first copies the checkout's files (``git ls-files``: tracked and untracked, not
ignored, so no ``__pycache__`` and thus no numba cache) to the temporary directory and runs its
own Snakefile: the closest to a clean clone that keeps uncommitted changes.

Run:  python tests/benchmarks/bench_workflow.py [--fresh] [--cores 2] [--keep] [--top 15]
"""
import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[2]


def copy_checkout(dest: Path) -> None:
    """Copy the checkout's non-ignored files (tracked and untracked) to ``dest``."""
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           cwd=ROOT, check=True, capture_output=True).stdout.decode().split("\0")
    for name in filter(None, files):
        src = ROOT / name
        if src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)


def children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd, cwd) -> tuple[float, float]:
    """Run ``cmd``; return its wall time and the CPU time of it and its children (s)."""
    c0, t0 = children_cpu(), time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    wall, cpu = time.perf_counter() - t0, children_cpu() - c0
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr[-6000:])
        raise SystemExit(f"failed ({proc.returncode}): {' '.join(cmd)}")
    return wall, cpu


def benchmark_table(workdir: Path) -> pd.DataFrame:
    rows = []
    for f in sorted((workdir / "benchmarks").rglob("*.tsv")):
        d = pd.read_csv(f, sep="\t").iloc[-1]
        rows.append({"job": str(f.relative_to(workdir / "benchmarks"))[:-4], "s": float(d["s"]),
                     "cpu_time": float(d.get("cpu_time", float("nan"))), "max_rss": float(d["max_rss"])})
    return pd.DataFrame(rows).sort_values("cpu_time", ascending=False, ignore_index=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--fresh", action="store_true", help="copy the checkout first (no numba cache)")
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory")
    ap.add_argument("--top", type=int, default=15, help="slowest rules to print")
    ap.add_argument("--dir", type=Path, default=None, help="build here instead of a new temp dir")
    args = ap.parse_args()
    tmp = args.dir or Path(tempfile.mkdtemp(prefix="flexsc_bench_"))
    tmp.mkdir(parents=True, exist_ok=True)
    if args.fresh:
        copy_checkout(tmp)
        snakefile = tmp / "Snakefile"
    else:
        snakefile = ROOT / "Snakefile"
    cmd = ["snakemake", "--snakefile", str(snakefile), "--cores", str(args.cores), "--directory", str(tmp),
           "--quiet", "rules"]
    print("command:", " ".join(cmd))
    load0 = os.getloadavg()
    wall, cpu = run(cmd, tmp)
    load1 = os.getloadavg()
    noop, _ = run(cmd, tmp)
    bt = benchmark_table(tmp)
    print(f"load average before {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}, "
          f"after {load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f} (1/5/15 min)")
    print(f"clean build   wall {wall:7.1f} s   CPU {cpu:7.1f} s   ({len(bt)} jobs; cores {args.cores})")
    print(f"jobs (benchmark files): sum of s {bt.s.sum():7.1f} s, sum of cpu_time {bt.cpu_time.sum():7.1f} s, "
          f"max max_rss {bt.max_rss.max():.0f} MB")
    print(f"no-op rerun   wall {noop:7.2f} s")
    print(f"slowest {args.top} jobs by CPU time (s: wall, under the machine's load):")
    with pd.option_context("display.width", 120):
        print(bt.head(args.top).to_string(float_format=lambda v: f"{v:8.2f}"))
    if args.keep or args.dir:
        print("kept:", tmp)
    else:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
