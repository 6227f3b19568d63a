import copy
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow"))

from flexsc.fe.beam import BeamSection  # noqa: E402,F401

# Table 3.1 of the book, corrected values (see docs/errata.md and docs/spinning_beam.md, Deviations)
EXAMPLES = {
    "example_1": (BeamSection(EI_y=6380.0, EI_z=2.702e4, GJ=43.46, EGamma=0.10473, I_s=0.501e-3,
                              m=0.835, e_y=0.0155), 0.82),
    "example_2": (BeamSection(EI_y=1.436e5, EI_z=2.367e5, GJ=346.71, EGamma=536.51, I_s=3.17e-2,
                              m=4.256, e_y=0.0735), 2.7),
    "example_3": (BeamSection(EI_y=185.5, EI_z=1670.0, GJ=0.022, EGamma=0.057, I_s=6.739e-5,
                              m=0.1134, e_y=0.0218), 5.91),
}
SYMMETRIC = (BeamSection(EI_y=582.996, EI_z=582.996, m=2.87), 1.29)


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def default_config(root):
    """config/config.yaml as loaded; copy it before changing anything."""
    with open(root / "config" / "config.yaml") as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="session")
def schema_path(root):
    return root / "workflow" / "schemas" / "config.schema.yaml"


@pytest.fixture(scope="module")
def smart_beam_cfg(default_config):
    """The smart-beam config on a 16-element mesh (fast tests)."""
    from flexsc.io.config import smart_beam_section

    c = copy.deepcopy(smart_beam_section(default_config))
    c["n_elements"] = 16
    return c


def run_snakemake(checkout, workdir, *args, configfiles=None, timeout=600, check=True):
    """``python -m snakemake *args`` on ``checkout``'s Snakefile in ``workdir`` (made if missing; also
    the current directory) with ``configfiles`` (default: the checkout's reduced config, tests/config/config.yaml).
    The options and targets go first: --configfile takes several values and would swallow them.
    Returns the CompletedProcess; with ``check``, a non-zero return code fails the test with the
    command and the end of its output."""
    configfiles = configfiles or [checkout / "tests" / "config" / "config.yaml"]
    cmd = [sys.executable, "-m", "snakemake", *map(str, args), "-s", str(checkout / "Snakefile"),
           "--directory", str(workdir), "--configfile", *map(str, configfiles)]
    Path(workdir).mkdir(parents=True, exist_ok=True)
    run = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout)
    assert not check or run.returncode == 0, f"{' '.join(cmd)}\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}"
    return run


def snakemake_output(*args, **kwargs) -> str:
    """stdout + stderr of :func:`run_snakemake` (which must succeed)."""
    run = run_snakemake(*args, **kwargs)
    return run.stdout + run.stderr


def planned_jobs(text: str) -> dict:
    """{rule: jobs} of a Snakemake dry run's "Job stats" (``-n --quiet rules`` or ``-n``); {} when
    it has nothing to do."""
    if "Nothing to be done" in text:
        return {}
    stats = text.split("Job stats:")[1].split("total")[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)\s*$", stats, re.M)}


def expect_config_error(cfg, schema, path, value, words, root_key=None):
    """Set cfg[root_key][path...] = value in a copy and check that validation fails with
    every one of ``words`` in the message."""
    from flexsc.io.config import ConfigError, validate_config
    bad = copy.deepcopy(cfg)
    node = bad if root_key is None else bad[root_key]
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    with pytest.raises(ConfigError) as err:
        validate_config(bad, schema)
    for w in words:
        assert w in str(err.value)


@pytest.fixture(scope="session")
def reduced_build(root, tmp_path_factory, request):
    """The whole workflow on the reduced config (tests/config/config.yaml) in a temp directory,
    built once per test session and read, never changed, by the tests that use it (the cluster
    and stage-table tests; a test that runs Snakemake in the tree takes ``reduced_build_copy``).
    Under pytest-xdist the workers share it: the first to ask builds it (``--cores 2``) under an
    exclusive lock and the others wait on the lock."""
    import fcntl

    shared = tmp_path_factory.getbasetemp()
    if hasattr(request.config, "workerinput"):
        shared = shared.parent                 # the run's base directory, above every worker's own
    work, status = shared / "reduced_build", shared / "reduced_build.status"
    with open(shared / "reduced_build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)       # released when the file closes
        if not status.is_file():
            work.mkdir()
            try:
                run = run_snakemake(root, work, "--cores", "2", timeout=1800, check=False)
            except subprocess.TimeoutExpired as err:    # the waiting workers fail too, with the reason
                status.write_text(f"timed out after {err.timeout} s")
                raise
            status.write_text("built" if run.returncode == 0 else
                              f"returncode {run.returncode}\n{run.stdout[-3000:]}{run.stderr[-3000:]}")
    text = status.read_text()
    assert text == "built", text
    return work


@pytest.fixture
def reduced_build_copy(reduced_build, tmp_path):
    """A private copy of the session's reduced build (contents and times, as ``cp -a``) for a test
    that runs Snakemake in it: tests on other workers keep reading the original unchanged.  The copy
    sits beside the original, at the same depth: the metadata records the checkout's files (the
    book values) relative to the working directory, so the tree is up to date wherever it goes with
    the checkout at the same relative place (docs/conventions.md); removed after the test."""
    import shutil

    copy = reduced_build.with_name(f"{reduced_build.name}-{tmp_path.parent.name}-{tmp_path.name}")
    shutil.copytree(reduced_build, copy, symlinks=True)
    yield copy
    shutil.rmtree(copy, ignore_errors=True)
