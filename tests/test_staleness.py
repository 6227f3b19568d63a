"""Staleness (README, "Resuming after an interruption"): in a scratch copy of the checkout, a few
cheap targets are built; then an edit of a ``flexsc`` module makes ``snakemake -n`` plan exactly the built rules whose
script imports that module (transitively), and an edit of a module no built rule imports plans
nothing.  The expected rule set is found by *importing* each rule's script in a fresh interpreter
(sys.modules), independently of the AST parser behind ``flexsc.io.provenance.script_code_hash``."""
import contextlib
import json
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from conftest import planned_jobs, snakemake_output

pytestmark = pytest.mark.integration

TARGETS = ["results/mesh/beam_symmetric.h5", "results/modal/beam_symmetric.h5", "results/tables/table_3_2.csv",
           "results/mesh/hub_plate.h5", "results/system/hub_plate.h5"]
BUILT_RULES = {"mesh_beam", "modal_sweep", "table_3_2", "mesh_hub_plate", "modal_hub_plate"}
UPSTREAM = {"modal_sweep": {"mesh_beam"}, "table_3_2": {"modal_sweep"}, "modal_hub_plate": {"mesh_hub_plate"}}

IMPORTED = textwrap.dedent("""
    import importlib.util, json, sys
    script = sys.argv[1]
    sys.path.insert(0, str(__import__("pathlib").Path(script).parent))
    spec = importlib.util.spec_from_file_location("rule_script", script)
    spec.loader.exec_module(importlib.util.module_from_spec(spec))      # top level only: no main()
    print(json.dumps(sorted(m for m in sys.modules if m.split(".")[0] == "flexsc")))
""")


def _run(cmd, cwd, timeout=300):
    run = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    return run.stdout + run.stderr


def _snakemake(checkout, *args):
    return snakemake_output(checkout, checkout, *args, timeout=300)


def _rule_scripts(checkout):
    """The scripts of the built rules (table_3_2 is one of the beam_table rules made in a loop)."""
    names = {"mesh_beam": "mesh_beam", "modal_sweep": "modal_sweep", "table_3_2": "beam_table",
             "mesh_hub_plate": "mesh_hub_plate", "modal_hub_plate": "modal_hub_plate"}
    rules = "".join(p.read_text() for p in (checkout / "workflow" / "rules").glob("*.smk"))
    for script in names.values():
        assert f'"../scripts/{script}.py"' in rules, script
    return {rule: checkout / "workflow" / "scripts" / f"{script}.py" for rule, script in names.items()}


def _imports(script, checkout):
    out = _run([sys.executable, "-c", IMPORTED, str(script)], checkout / "workflow", timeout=120)
    return set(json.loads(out.strip().splitlines()[-1]))


@pytest.fixture(scope="module")
def checkout(root, tmp_path_factory):
    """A scratch copy of the tracked and untracked (not ignored) files, the targets built in it."""
    dst = tmp_path_factory.mktemp("staleness") / "checkout"
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=root, capture_output=True,
                           text=True, check=True).stdout.split("\n")
    for rel in filter(None, files):
        src = root / rel
        if src.is_file():
            (dst / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst / rel)
    _snakemake(dst, "--cores", "2", *TARGETS)
    assert planned_jobs(_snakemake(dst, *TARGETS, "-n", "--quiet", "rules")) == {}
    return dst


@contextlib.contextmanager
def _appended(path, text):
    """``text`` appended to ``path`` for the block, then the original restored."""
    original = path.read_text()
    path.write_text(original + text)
    try:
        yield
    finally:
        path.write_text(original)


def _reasons(text):
    """rule -> its `reason:` line, from a dry run's job blocks."""
    return {m.group(1): m.group(2) for m in re.finditer(r"^(?:local)?rule (\w+):\n(?:    .*\n)*?    reason: (.*)$",
                                                        text, re.M)}


@pytest.mark.parametrize("module", ["flexsc.modal.spin_sweep", "flexsc.reports.spinning_beam",
                                    "flexsc.structures.hub_plate"])
def test_module_edit_plans_exactly_its_importers(checkout, module):
    """The rules planned are the importers of the edited module and what consumes their outputs;
    each importer is planned for its changed code param, each consumer only for its updated input."""
    scripts = _rule_scripts(checkout)
    importers = {r for r in BUILT_RULES if module in _imports(scripts[r], checkout)}
    assert importers and importers != BUILT_RULES          # the test can tell the two apart
    downstream = set(importers)
    while True:
        more = {r for r, ups in UPSTREAM.items() if ups & downstream} - downstream
        if not more:
            break
        downstream |= more
    path = checkout / "workflow" / Path(*module.split(".")).with_suffix(".py")
    with _appended(path, "\n_STALENESS_TEST_EDIT = 1\n"):
        out = _snakemake(checkout, *TARGETS, "-n")
    jobs, reasons = planned_jobs(out), _reasons(out)
    assert set(jobs) == downstream and all(n == 1 for n in jobs.values()), (jobs, importers)
    assert reasons.keys() == jobs.keys()
    for rule, reason in reasons.items():
        if UPSTREAM.get(rule, set()) & downstream:
            assert reason.startswith("Input files updated by another job"), (rule, reason)
        else:
            assert rule in importers and reason.startswith("Params have changed"), (rule, reason)
    assert planned_jobs(_snakemake(checkout, *TARGETS, "-n", "--quiet", "rules")) == {}    # edit undone: up to date


def test_unrelated_module_edit_plans_nothing(checkout):
    module = "flexsc.testbed.twin"
    scripts = _rule_scripts(checkout)
    assert not any(module in _imports(scripts[r], checkout) for r in BUILT_RULES)
    with _appended(checkout / "workflow" / "flexsc" / "testbed" / "twin.py", "\n_STALENESS_TEST_EDIT = 1\n"):
        assert planned_jobs(_snakemake(checkout, *TARGETS, "-n", "--quiet", "rules")) == {}


def _relocated_plan(tree):
    return planned_jobs(_snakemake(tree, *TARGETS, "-n", "--quiet", "rules"))


def test_copied_or_moved_tree_plans_nothing(checkout, tmp_path):
    """A built tree copied elsewhere (``cp -a``: another scratch space, a colleague, a cluster's mount
    point) or moved (``mv``) is up to date there: every input, output, log and param the Snakemake
    metadata records is relative to the working directory, the book-values files included (Table 3.2
    reads one), and no artefact's provenance names the directory it was built in."""
    copied = tmp_path / "copied"
    shutil.copytree(checkout, copied, symlinks=True)            # copy2: contents and times, as cp -a
    assert _relocated_plan(copied) == {}
    moved = tmp_path / "elsewhere" / "moved"
    moved.parent.mkdir()
    shutil.move(str(copied), str(moved))                        # a rename, as mv
    assert _relocated_plan(moved) == {}
    old = str(checkout)
    for path in [*(checkout / ".snakemake" / "metadata").iterdir(), *(checkout / "results").rglob("*.json"),
                 *(checkout / "results").rglob("*.h5")]:
        assert old.encode() not in path.read_bytes(), path
