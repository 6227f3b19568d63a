"""Provenance (README, "Resuming after an interruption"): every HDF5, CSV and PNG output can be
traced to its config, its inputs and its code; code hashes follow the package modules a rule
imports, transitively."""
import json
import shutil
import subprocess
import sys

import h5py
import numpy as np
import pandas as pd
import pytest

from flexsc.io import provenance as prov
from flexsc.io.artefacts import Q, load, sidecar_path, write_h5, write_table
from flexsc.io.config import config_hash
from flexsc.io.figures import plt, png_metadata, save_figure

VERSION_KEYS = ("python_version", "numpy_version", "scipy_version", "control_version", "slycot_version",
                "pandas_version", "matplotlib_version", "h5py_version", "snakemake_version", "blas_json",
                "git_commit", "git_dirty", "flexsc_version")


def _data(scale=1.0):
    return {"x": Q(scale * np.arange(5000.0), "m"), "g": {"y": Q(np.eye(3) * scale, "1", "identity")}}


def test_h5_records_config_inputs_code_and_environment(tmp_path, root):
    up = write_h5(tmp_path / "up.h5", _data(), config={"u": 1})
    down = write_h5(tmp_path / "down.h5", {"z": Q(1.0, "s")}, config={"d": 2}, inputs={"up": up}, code="abc123")
    a = load(down)
    assert a.attrs["config_sha256"] == config_hash({"d": 2}) and a.attrs["code_sha256"] == "abc123"
    for key in VERSION_KEYS:
        assert key in a.attrs, key
    blas = json.loads(a.attrs["blas_json"])
    assert blas and all("internal_api" in lib and "num_threads" not in lib for lib in blas)
    [rec] = json.loads(a.attrs["inputs_json"])
    u = load(up)
    assert rec["name"] == "up" and rec["sha256"] == prov.file_sha256(up)
    assert rec["config_sha256"] == u.attrs["config_sha256"] and rec["content_sha256"] == u.attrs["content_sha256"]
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True).stdout.strip()
    assert a.attrs["git_commit"] == head                       # the checkout that ran, not an install
    assert a.attrs["flexsc_version"] == prov.checkout_version()
    assert json.loads(load(up).attrs["inputs_json"]) == []     # no inputs: an empty list, recorded


def test_content_hash_follows_datasets_not_provenance(tmp_path):
    a = load(write_h5(tmp_path / "a.h5", _data(), config={"k": 1}))
    b = load(write_h5(tmp_path / "b.h5", _data(), config={"k": 2}, attrs={"note": "other"}))
    c = load(write_h5(tmp_path / "c.h5", _data(1.0 + 1e-15), config={"k": 1}))
    assert a.attrs["content_sha256"] == b.attrs["content_sha256"] != c.attrs["content_sha256"]
    with h5py.File(tmp_path / "a.h5") as f:
        assert prov.h5_content_sha256(f) == a.attrs["content_sha256"]


def test_git_dirty_counts_untracked_files(tmp_path):
    repo = tmp_path / "repo"
    repo.mkdir()
    run = lambda *a: subprocess.run(["git", *a], cwd=repo, check=True, capture_output=True)  # noqa: E731
    run("init", "-q")
    (repo / "f.py").write_text("x = 1\n")
    (repo / ".gitignore").write_text("results/\n")
    run("add", ".")
    run("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "init")
    prov.git_state.cache_clear()
    clean = prov.git_state(repo)
    assert not clean["git_dirty"] and len(clean["git_commit"]) == 40
    (repo / "results").mkdir()
    (repo / "results" / "out.h5").write_text("ignored")
    prov.git_state.cache_clear()
    assert not prov.git_state(repo)["git_dirty"]                # ignored outputs do not count
    (repo / "new.py").write_text("y = 2\n")
    prov.git_state.cache_clear()
    dirty = prov.git_state(repo)
    assert dirty["git_dirty"] and dirty["git_commit"] == clean["git_commit"]
    prov.git_state.cache_clear()
    assert prov.git_state(tmp_path / "nowhere" if (tmp_path / "nowhere").mkdir() is None else tmp_path) == {
        "git_commit": "unknown", "git_dirty": True, "git_status_sha256": ""}
    prov.git_state.cache_clear()


def test_csv_sidecar(tmp_path):
    up = write_h5(tmp_path / "up.h5", _data(), config={"u": 1})
    df = pd.DataFrame({"mode": [1, 2], "value": [0.1234567890123, np.nan]})
    path = write_table(tmp_path / "t.csv", df, config={"t": 1}, inputs=[up])
    df.to_csv(tmp_path / "plain.csv", index=False, float_format="%.10g")
    assert path.read_bytes() == (tmp_path / "plain.csv").read_bytes()      # the CSV itself is unchanged
    side = json.loads(sidecar_path(path).read_text())
    assert sidecar_path(path).name == "t.csv.provenance.json"
    assert side["sha256"] == prov.file_sha256(path) and side["config_sha256"] == config_hash({"t": 1})
    assert side["inputs"][0]["content_sha256"] == load(up).attrs["content_sha256"]
    assert side["config"] == {"t": 1} and side["git_commit"] and "snakemake_version" in side
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plain.csv", "t.csv", "t.csv.provenance.json", "up.h5"]
    rec = prov.input_record(path)                    # a table as an input: its sidecar's config hash
    assert rec["config_sha256"] == config_hash({"t": 1}) and rec["sidecar_matches"] == "True"


def test_png_metadata(tmp_path):
    up = write_h5(tmp_path / "up.h5", _data(), config={"u": 1})
    fig, ax = plt.subplots()
    ax.plot([0, 1], [1, 0])
    save_figure(fig, tmp_path / "f.png", config={"fig": 1}, inputs=[up], code="c0de", metadata={"Title": "t"})
    meta = png_metadata(tmp_path / "f.png")
    assert meta["config_sha256"] == config_hash({"fig": 1}) and meta["code_sha256"] == "c0de"
    assert json.loads(meta["inputs_json"])[0]["sha256"] == prov.file_sha256(up)
    for key in VERSION_KEYS:
        assert key in meta, key
    assert meta["Title"] == "t"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.png", "up.h5"]   # no temporary left


# --- code hashes --------------------------------------------------------------------------------
@pytest.fixture()
def scratch(tmp_path, root):
    """A scratch copy of the package and the rule scripts."""
    dst = tmp_path / "checkout" / "workflow"
    shutil.copytree(root / "workflow" / "flexsc", dst / "flexsc", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(root / "workflow" / "scripts", dst / "scripts", ignore=shutil.ignore_patterns("__pycache__"))
    return dst


def _hashes(scripts_dir, pkg):
    return {p.name: prov.script_code_hash(p, pkg) for p in sorted(scripts_dir.glob("*.py")) if p.name != "_checkout.py"}


def test_code_hash_is_path_independent(scratch, root):
    here = _hashes(root / "workflow" / "scripts", root / "workflow" / "flexsc")
    there = _hashes(scratch / "scripts", scratch / "flexsc")
    assert here == there and len(set(here.values())) > 3


def test_module_edit_changes_exactly_the_dependent_rules(scratch):
    pkg, scripts = scratch / "flexsc", scratch / "scripts"
    before = _hashes(scripts, pkg)
    closures = {name: set(prov.module_closure(prov.script_modules(scripts / name, pkg), pkg)) for name in before}
    target = "flexsc.control.lqr"
    dependent = {n for n, c in closures.items() if target in c}
    assert dependent and dependent != set(before)
    # transitively: a script that imports the smart-beam stage (which imports the LQR) but not the LQR
    indirect = {n for n in before if "flexsc.stages.smart_beam" in prov.script_modules(scripts / n, pkg)
                and target not in prov.script_modules(scripts / n, pkg)}
    assert indirect and indirect <= dependent
    (pkg / "control" / "lqr.py").write_text((pkg / "control" / "lqr.py").read_text() + "\n# edited\n")
    after = _hashes(scripts, pkg)
    assert {n for n in before if before[n] != after[n]} == dependent
    # an edit of a module no rule imports changes nothing
    (pkg / "control" / "unused_helper.py").write_text("x = 1\n")
    assert _hashes(scripts, pkg) == after
    # a package __init__ on the path counts (it runs on import)
    (pkg / "control" / "__init__.py").write_text((pkg / "control" / "__init__.py").read_text() + "\n# edited\n")
    final = _hashes(scripts, pkg)
    assert {n for n in after if after[n] != final[n]} == {n for n, c in closures.items() if "flexsc.control" in c}


def test_excluded_modules_do_not_count(scratch):
    pkg, scripts = scratch / "flexsc", scratch / "scripts"
    script = next(p for p in sorted(scripts.glob("*.py")) if "flexsc.io.rule_io" in
                  prov.module_closure(prov.script_modules(p, pkg), pkg))
    full = prov.script_code_hash(script, pkg)
    lean = prov.script_code_hash(script, pkg, exclude=["flexsc.io.rule_io"])
    (pkg / "io" / "rule_io.py").write_text((pkg / "io" / "rule_io.py").read_text() + "\n# edited\n")
    assert prov.script_code_hash(script, pkg) != full
    assert prov.script_code_hash(script, pkg, exclude=["flexsc.io.rule_io"]) == lean
    assert prov.script_code_hash(script, pkg, include_script=True) != prov.script_code_hash(script, pkg)


def test_closure_covers_what_python_imports(root):
    mod = "flexsc.stages.smart_beam"
    code = f"import sys; import {mod}; print(sorted(m for m in sys.modules if m.split('.')[0] == 'flexsc'))"
    out = subprocess.run([sys.executable, "-c", code], cwd=root / "workflow", capture_output=True, text=True,
                         check=True).stdout
    imported = set(eval(out))
    closure = set(prov.module_closure([mod]))
    assert imported <= closure, imported - closure
