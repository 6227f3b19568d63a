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

``--baseline REV`` first builds commit REV the same way (``git archive``: a clean tree, no numba
cache) and prints every figure of both runs with the ratio, so that both are measured under the
same machine load.  The targets are printed with each figure: clean build under 120 s,
no job over 20 s, no-op rerun under 2 s (on 2 cores).

Run:  python tests/benchmarks/bench_workflow.py [--fresh] [--baseline REV] [--cores 2] [--keep] [--top 15]
"""
import argparse
import io
import tarfile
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


TARGETS = {"clean build wall [s]": 120.0, "slowest job wall [s]": 20.0, "no-op rerun wall [s]": 2.0}


def export_revision(rev: str, dest: Path) -> None:
    """The tree of commit ``rev`` (``git archive``) into ``dest``."""
    data = subprocess.run(["git", "archive", "--format=tar", rev], cwd=ROOT, check=True, capture_output=True).stdout
    with tarfile.open(fileobj=io.BytesIO(data)) as tar:
        tar.extractall(dest, filter="data")


def measure(tree: Path | None, workdir: Path, cores: int) -> tuple[dict, pd.DataFrame]:
    """Clean build then no-op rerun of the Snakefile of ``tree`` (the checkout when None) in ``workdir``."""
    snakefile = (tree or ROOT) / "Snakefile"
    cmd = ["snakemake", "--snakefile", str(snakefile), "--cores", str(cores), "--directory", str(workdir),
           "--quiet", "rules"]
    print("command:", " ".join(cmd), flush=True)
    load0 = os.getloadavg()
    wall, cpu = run(cmd, workdir)
    load1 = os.getloadavg()
    noop, _ = run(cmd, workdir)
    bt = benchmark_table(workdir)
    figures = {"clean build wall [s]": wall, "clean build CPU [s]": cpu, "jobs": float(len(bt)),
               "sum of job wall [s]": bt.s.sum(), "sum of job cpu_time [s]": bt.cpu_time.sum(),
               "slowest job wall [s]": bt.s.max(), "max max_rss [MB]": bt.max_rss.max(),
               "no-op rerun wall [s]": noop, "load before (1 min)": load0[0], "load after (1 min)": load1[0]}
    return figures, bt


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--fresh", action="store_true", help="copy the checkout first (no numba cache)")
    ap.add_argument("--baseline", default=None, help="git revision to build first, for the ratios")
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory")
    ap.add_argument("--top", type=int, default=15, help="slowest rules to print")
    ap.add_argument("--dir", type=Path, default=None, help="build here instead of a new temp dir")
    args = ap.parse_args()
    tmp = args.dir or Path(tempfile.mkdtemp(prefix="flexsc_bench_"))
    tmp.mkdir(parents=True, exist_ok=True)
    runs = {}
    if args.baseline:
        base = tmp / "baseline"
        base.mkdir()
        export_revision(args.baseline, base)
        runs[f"baseline {args.baseline}"] = measure(base, base, args.cores)
    new = tmp / "new"
    new.mkdir()
    if args.fresh:
        copy_checkout(new)
    runs["this checkout" + (" (fresh copy)" if args.fresh else "")] = measure(new if args.fresh else None, new,
                                                                             args.cores)
    names = list(runs)
    table = pd.DataFrame({n: runs[n][0] for n in names})
    if len(names) == 2:
        table["ratio"] = table[names[1]] / table[names[0]]
    table["target"] = [f"< {TARGETS[k]:g}" if k in TARGETS else "" for k in table.index]
    table["met"] = ["yes" if k in TARGETS and table.loc[k, names[-1]] < TARGETS[k] else ("no" if k in TARGETS else "")
                    for k in table.index]
    with pd.option_context("display.width", 160, "display.max_colwidth", 40):
        print(table.to_string(float_format=lambda v: f"{v:9.2f}"))
        for n in names:
            print(f"\n{n}: slowest {args.top} jobs by wall time (s; under the machine's load):")
            print(runs[n][1].sort_values("s", ascending=False).head(args.top).to_string(
                index=False, float_format=lambda v: f"{v:8.2f}"))
    if args.keep or args.dir:
        print("kept:", tmp)
    else:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
