"""Integration: the workflow on a reduced config (tests/config/config.yaml) in a temporary
directory: every table and figure is built, the tables agree with the book, a second call
has nothing to do, a beam change re-runs only that beam's rules, and reruns are identical."""
import re
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from flexsc.io.artefacts import load

pytestmark = pytest.mark.integration


def _snakemake(root, workdir, *args, configfile=None):
    cmd = [sys.executable, "-m", "snakemake", "-s", str(root / "Snakefile"), "--directory", str(workdir),
           "--configfile", str(configfile or root / "tests" / "config" / "config.yaml"), *args]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return run.stdout + run.stderr


def _planned_jobs(text):
    stats = text.split("Job stats:")[1].split("total")[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)\s*$", stats, re.M)}


@pytest.fixture(scope="module")
def built(root, tmp_path_factory):
    work = tmp_path_factory.mktemp("workflow")
    _snakemake(root, work, "--cores", "2")
    return work


def test_every_table_and_figure_is_built(built):
    for t in ("table_3_2", "table_3_3", "table_3_3_saint_venant", "table_3_4", "table_3_5", "table_3_6"):
        assert (built / "results" / "tables" / f"{t}.csv").stat().st_size > 0
    for k in range(2, 8):
        assert (built / "results" / "figures" / f"fig_3_{k}.png").stat().st_size > 5000


def test_tables_agree_with_the_book(built):
    t32 = pd.read_csv(built / "results/tables/table_3_2.csv")
    assert set(t32.columns) >= {"omega_star", "mode", "value", "stable", "book", "rel_error"}
    assert t32["rel_error"].max() < 1e-3                          # 12 elements already
    t33 = pd.read_csv(built / "results/tables/table_3_3.csv")
    assert t33.loc[t33.warping, "rel_error"].max() < 1e-2
    t34 = pd.read_csv(built / "results/tables/table_3_4.csv")
    assert len(t34) == 30 and t34["rel_error"].max() < 1e-2
    t35 = pd.read_csv(built / "results/tables/table_3_5.csv")
    crit = t35[t35.critical]
    assert len(crit) == 6 and 2.0 < crit.omega_star.iloc[0] < 2.5 and crit.value.iloc[0] == 0.0
    past = t35[(t35.omega_star == 3.0) & (t35["mode"] == 1)]
    assert not past.stable.iloc[0] and np.isnan(past.value.iloc[0])   # diverged: reported, not garbage


def test_nothing_to_do_on_second_call(root, built):
    out = _snakemake(root, built, "-n")
    assert "Nothing to be done" in out


def test_beam_change_reruns_only_that_beam(root, built, tmp_path):
    cfg = (root / "tests" / "config" / "config.yaml").read_text()
    changed = tmp_path / "changed.yaml"
    changed.write_text(cfg.replace("example_3: {n_elements: 12}", "example_3: {n_elements: 12, EI_y: 190.0}"))
    jobs = _planned_jobs(_snakemake(root, built, "-n", "--quiet", "rules", configfile=changed))
    # the errata table reads every Table 3.1 beam, so it depends on this one too
    assert jobs == {"mesh_beam": 1, "modal_sweep": 1, "table_3_4": 1, "fig_3_2": 1, "fig_3_3": 1,
                    "errata_table_3_1": 1, "all": 1}


def test_rerun_gives_identical_datasets(root, built):
    path = built / "results/modal/beam_example_3.h5"
    before = load(path)
    _snakemake(root, built, "--cores", "1", "--forcerun", "modal_sweep", "--until", "modal_sweep",
               "results/modal/beam_example_3.h5")
    after = load(path)
    for key in ("modes/lam", "modes/Phi", "modes/Psi", "modes/frequency", "modes/branch"):
        np.testing.assert_array_equal(before[key], after[key])
    assert before.attrs["config_sha256"] == after.attrs["config_sha256"]


def test_shaping_stage(built):
    for k in range(13, 32):
        assert (built / "results" / "figures" / f"fig_5_{k}.png").stat().st_size > 5000
    res = pd.read_csv(built / "results/tables/shaping_residuals.csv")
    assert set(res.columns) == {"shaper", "freq_error_pct", "damping_ratio", "quantity", "peak", "rms"}
    nominal = res[(res.freq_error_pct == 0) & (res.damping_ratio == 0) & (res.quantity == "eta1")].set_index("shaper")
    assert nominal.loc["unshaped", "peak"] > 5 * nominal.loc["zv", "peak"]
    sweep = pd.read_csv(built / "results/tables/shaping_sweep.csv")
    assert len(sweep) == 2 * 4 * 6                      # 2 grid points x 4 shapers x 6 quantities


def _datasets(path):
    import h5py

    out = {}
    with h5py.File(path) as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


def test_rule_script_runs_standalone(root, built, tmp_path):
    """`python workflow/scripts/<rule>.py --target X` (flexsc.io.debug) runs the job of X
    in-process, from the Snakefile's DAG, and writes what Snakemake wrote."""
    script = root / "workflow" / "scripts" / "mesh_beam.py"
    help_ = subprocess.run([sys.executable, str(script), "--help"], capture_output=True, text=True, timeout=60)
    assert help_.returncode == 0 and "--target" in help_.stdout
    target = "results/mesh/beam_symmetric.h5"
    run = subprocess.run([sys.executable, str(script), "--target", target, "--directory", str(tmp_path),
                          "--configfile", str(root / "tests" / "config" / "config.yaml")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    assert (tmp_path / "logs" / "mesh" / "beam_symmetric.log").exists()
    ours, theirs = _datasets(tmp_path / target), _datasets(built / target)
    assert ours.keys() == theirs.keys()
    for key in ours:
        np.testing.assert_array_equal(ours[key], theirs[key], err_msg=key)
    assert load(tmp_path / target).attrs["config_sha256"] == load(built / target).attrs["config_sha256"]
    # a target of another rule's script is refused
    wrong = subprocess.run([sys.executable, str(script), "--target", "results/tables/table_3_2.csv", "--directory",
                            str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert wrong.returncode != 0 and "beam_table.py" in wrong.stderr
