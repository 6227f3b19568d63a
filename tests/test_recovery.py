"""Recovery and determinism (README, "Resuming after an interruption").

* Fault injection: a writer is SIGKILLed in the middle of its write (a dataset whose conversion
  sleeps, so the kill lands with the temporary half written); the output path then holds the old
  artefact or nothing, never a partial one, and the next write (or the next Snakemake run) neither
  trusts the partial file nor needs manual clean-up: the stale temporary is removed.
* Determinism across processes: two Snakemake runs of a cheap target in fresh directories give
  byte-identical HDF5 datasets.
"""
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from flexsc.io.artefacts import Q, load, remove_stale_temporaries, write_h5

ROOT = Path(__file__).resolve().parents[1]

SLOW_WRITER = textwrap.dedent("""
    import os, sys, time
    sys.path.insert(0, {workflow!r})
    import numpy as np
    from flexsc.io.artefacts import Q, write_h5, write_table
    from flexsc.io.figures import plt, save_figure

    marker, kind, target = sys.argv[1], sys.argv[2], sys.argv[3]

    class Slow:
        '''Converted to an array only after the temporary holds a large dataset: the hook.'''
        def __array__(self, dtype=None, copy=None):
            open(marker, "w").write(str(os.getpid()))
            time.sleep(120)
            return np.zeros(3)

    if kind == "h5":
        write_h5(target, {{"big": Q(np.arange(2_000_000.0), "m"), "slow": Q(Slow(), "m")}}, config={{"v": 2}})
    elif kind == "png":
        fig, ax = plt.subplots()
        ax.plot([0, 1])
        orig = fig.savefig
        def savefig(path, **kw):
            orig(path, **kw)                      # the temporary is complete ...
            with open(path, "r+b") as f:          # ... then truncated, and the job hangs
                f.truncate(100)
            Slow().__array__()
        fig.savefig = savefig
        save_figure(fig, target)
""")


def _kill_during_write(tmp_path, kind, target):
    script = tmp_path / "slow_writer.py"
    script.write_text(SLOW_WRITER.format(workflow=str(ROOT / "workflow")))
    marker = tmp_path / f"marker_{kind}"
    proc = subprocess.Popen([sys.executable, str(script), str(marker), kind, str(target)])
    try:
        deadline = time.monotonic() + 60
        while not marker.exists():
            assert proc.poll() is None, "writer exited before the hook"
            assert time.monotonic() < deadline, "writer never reached the hook"
            time.sleep(0.05)
        os.kill(proc.pid, signal.SIGKILL)
        assert proc.wait(timeout=30) == -signal.SIGKILL
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    return sorted(p.name for p in target.parent.iterdir() if p.name.endswith(".tmp" + target.suffix))


def test_killed_h5_write_leaves_old_artefact_and_rerun_cleans_up(tmp_path):
    out = tmp_path / "results" / "sim.h5"
    write_h5(out, {"x": Q(np.ones(4), "m")}, config={"v": 1})
    old = out.read_bytes()
    stale = _kill_during_write(tmp_path, "h5", out)
    assert len(stale) == 1 and stale[0].startswith(".sim.h5.")        # the killed job's temporary ...
    assert (out.parent / stale[0]).stat().st_size > 0
    assert out.read_bytes() == old                                    # ... and the old artefact intact
    assert load(out).attrs["config_sha256"] == load(out).attrs["config_sha256"]
    # the rerun: no manual clean-up, the stale temporary goes, the new artefact is complete
    write_h5(out, {"x": Q(np.zeros(4), "m")}, config={"v": 2})
    assert sorted(p.name for p in out.parent.iterdir()) == ["sim.h5"]
    np.testing.assert_array_equal(load(out)["x"], np.zeros(4))


def test_killed_first_write_leaves_no_output(tmp_path):
    out = tmp_path / "results" / "first.h5"
    out.parent.mkdir()
    stale = _kill_during_write(tmp_path, "h5", out)
    assert not out.exists() and len(stale) == 1                       # nothing a rerun could trust
    try:                                      # the partial file is unreadable or visibly incomplete
        with h5py.File(out.parent / stale[0], "r") as f:
            assert "content_sha256" not in f.attrs and "slow" not in f
    except (OSError, KeyError):
        pass
    assert [p.name for p in remove_stale_temporaries(out)] == stale
    assert not list(out.parent.iterdir())


def test_killed_png_write(tmp_path):
    from flexsc.io.figures import plt, save_figure

    out = tmp_path / "figures" / "fig.png"
    out.parent.mkdir()
    stale = _kill_during_write(tmp_path, "png", out)
    assert not out.exists() and len(stale) == 1
    fig, ax = plt.subplots()
    ax.plot([1, 0])
    save_figure(fig, out)
    assert sorted(p.name for p in out.parent.iterdir()) == ["fig.png"]
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_stale_temporaries_of_other_outputs_are_kept(tmp_path):
    d = tmp_path / "r"
    d.mkdir()
    mine = [d / ".a.h5.abcd1234.tmp.h5", d / ".a.k9_xYz12.tmp.h5"]     # both forms: .<name>. and .<stem>.
    others = [d / ".a.b.h5.abcd1234.tmp.h5", d / ".a.h5.abcd1234.tmp.csv", d / ".ab.h5.abcd1234.tmp.h5",
              d / "a.h5.abcd1234.tmp.h5"]
    for p in mine + others:
        p.write_bytes(b"x")
    assert sorted(remove_stale_temporaries(d / "a.h5")) == sorted(mine)
    assert all(p.exists() for p in others)


SNAKEFILE = textwrap.dedent("""
    rule all:
        input: "results/out.h5"

    rule write:
        output: "results/out.h5"
        params: slow=lambda w: bool(config.get("slow", False))
        script: "write.py"
""")

SCRIPT = textwrap.dedent("""
    import os, sys, time
    sys.path.insert(0, {workflow!r})
    import numpy as np
    from flexsc.io.artefacts import Q, write_h5

    class Slow:
        def __array__(self, dtype=None, copy=None):
            open("job.pid", "w").write(str(os.getpid()))
            time.sleep(120)
            return np.zeros(3)

    data = {{"big": Q(np.arange(1_000_000.0), "m")}}
    if snakemake.params.slow:
        data["slow"] = Q(Slow(), "m")
    write_h5(snakemake.output[0], data, config={{"slow": snakemake.params.slow}})
""")


def test_snakemake_rerun_after_a_killed_job(tmp_path):
    """Kill the job (not Snakemake) during its write: Snakemake reports the failure, and the next
    plain run rebuilds the output without --unlock, --rerun-incomplete or deleting anything."""
    (tmp_path / "Snakefile").write_text(SNAKEFILE)
    (tmp_path / "write.py").write_text(SCRIPT.format(workflow=str(ROOT / "workflow")))
    cmd = [sys.executable, "-m", "snakemake", "-c1", "all"]
    first = subprocess.Popen(cmd + ["--config", "slow=1"], cwd=tmp_path, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 90
        while not (tmp_path / "job.pid").exists():
            assert first.poll() is None, first.stdout.read()
            assert time.monotonic() < deadline
            time.sleep(0.1)
        time.sleep(0.2)
        os.kill(int((tmp_path / "job.pid").read_text()), signal.SIGKILL)
        log = first.communicate(timeout=60)[0]
    finally:
        if first.poll() is None:
            first.kill()
            first.wait()
    assert first.returncode != 0, log
    res = tmp_path / "results"
    assert not (res / "out.h5").exists()
    assert [p.name for p in res.iterdir()][0].startswith(".out.h5.")    # the stale temporary
    second = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert second.returncode == 0, second.stdout + second.stderr
    assert sorted(p.name for p in res.iterdir()) == ["out.h5"]
    art = load(res / "out.h5")
    assert art["big"].size == 1_000_000 and "slow" not in art.data


# --- determinism across processes ---------------------------------------------------------------
def _datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                arr = np.asarray(obj[()])
                out[name] = (arr.dtype.str, arr.shape, arr.tobytes() if arr.dtype.kind != "O" else
                             json.dumps([v.decode() if isinstance(v, bytes) else str(v) for v in arr.ravel()]),
                             dict(obj.attrs))
        f.visititems(visit)
        root_attrs = {k: f.attrs[k] for k in ("config_sha256", "content_sha256") if k in f.attrs}
    return out, root_attrs


@pytest.mark.integration
def test_two_snakemake_runs_give_identical_datasets(tmp_path):
    targets = ["results/mesh/beam_symmetric.h5", "results/modal/beam_symmetric.h5"]
    dirs = [tmp_path / "a", tmp_path / "b"]
    procs = []
    for i, d in enumerate(dirs):
        d.mkdir()
        env = {**os.environ, "PYTHONHASHSEED": str(11 + i)}
        procs.append(subprocess.Popen([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"),
                                       "--directory", str(d), "-c1", *targets],
                                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env))
    for p in procs:
        log = p.communicate(timeout=300)[0]
        assert p.returncode == 0, log
    for t in targets:
        (a, ra), (b, rb) = _datasets(dirs[0] / t), _datasets(dirs[1] / t)
        assert a.keys() == b.keys() and len(a) > 3
        for name in a:
            assert a[name][:3] == b[name][:3], f"{t}:{name} differs between the two runs"
        assert ra == rb and ra["content_sha256"]
