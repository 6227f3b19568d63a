"""Provenance of every artefact: config, inputs, code and environment.

What an artefact records (HDF5 root attributes, PNG text chunks, the JSON sidecar of a CSV):

* ``config_sha256`` / ``config_json``: the config subtree the rule used (canonical JSON);
* ``inputs_json``: the artefacts it was made from, each ``{"path", "sha256", "content_sha256",
  "config_sha256"}`` (``sha256`` of the file bytes; for an HDF5 artefact of this package also its
  ``content_sha256`` (a hash of its datasets, independent of HDF5 layout and of provenance
  attributes) and its own ``config_sha256``), so the chain from the first mesh to the last table
  can be followed;
* ``code_sha256`` when the rule passes it (:func:`code_hash` of the modules it imports);
* versions of Python, numpy, scipy, python-control, slycot, pandas, matplotlib, h5py,
  Snakemake, threadpoolctl and the BLAS libraries in use (threadpoolctl, without thread counts);
* ``git_commit`` of the checkout whose ``flexsc`` ran (found from this file's directory, which
  ``workflow/scripts/_checkout.py`` puts first on ``sys.path``), ``git_dirty`` (modified *or*
  untracked files, ignored ones excepted), and ``flexsc_version`` from that checkout's
  ``pyproject.toml`` (not from the installed distribution).

No time stamps, host names or thread counts: the same config, inputs and code give the same
attributes.

Code hashes (:func:`module_closure`, :func:`code_hash`, :func:`script_code_hash`): the ``flexsc``
modules a rule script imports, transitively, are found by parsing ``import`` statements (nothing is
imported), and the hash covers their sources; ``params: code=script_code_hash(script)`` in a rule
then re-runs exactly the rules whose code changed (Snakemake re-runs on changed params).
"""
from __future__ import annotations

import ast
import contextlib
import contextvars
import functools
import hashlib
import json
import os
import subprocess
import sys
from importlib import metadata
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

__all__ = ["environment", "git_state", "checkout_version", "file_sha256", "input_record", "inputs_record",
           "provenance_record", "h5_content_sha256", "module_closure", "code_hash", "script_modules",
           "script_code_hash", "job_context", "current_job",
           "PACKAGE_DIR"]

PACKAGE_DIR = Path(__file__).resolve().parents[1]          # .../workflow/flexsc of the checkout that runs
_DISTS = {"numpy": "numpy", "scipy": "scipy", "control": "control", "slycot": "slycot", "pandas": "pandas",
          "matplotlib": "matplotlib", "h5py": "h5py", "snakemake": "snakemake", "threadpoolctl": "threadpoolctl"}


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not-installed"


def _blas() -> list[dict[str, str]]:
    """The BLAS/OpenMP libraries loaded in this process (the ones the job's results came from; a
    job that never imported scipy has only numpy's: importing scipy here would cost 0.2 s a job)."""
    try:
        import numpy  # noqa: F401  (numpy's BLAS at least, so threadpoolctl sees it)
        from threadpoolctl import threadpool_info
        libs = threadpool_info()
    except Exception as err:                               # pragma: no cover - provenance never fails a run
        return [{"error": repr(err)}]
    keep = ("user_api", "internal_api", "prefix", "version", "threading_layer", "architecture")
    out = [{k: str(lib.get(k)) for k in keep} | {"file": os.path.basename(str(lib.get("filepath", "")))}
           for lib in libs]
    return sorted(out, key=lambda d: json.dumps(d, sort_keys=True))


@functools.lru_cache(maxsize=1)
def environment() -> dict[str, str]:
    """Interpreter, library and BLAS versions (cached per process)."""
    env = {"python_version": sys.version.split()[0], "python_implementation": sys.implementation.name}
    env.update({f"{key}_version": _version(dist) for key, dist in _DISTS.items()})
    env["blas_json"] = json.dumps(_blas(), sort_keys=True, separators=(",", ":"))
    return env


def _git(args: Sequence[str], cwd: Path) -> str:
    return subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, timeout=10,
                          check=True).stdout


@functools.lru_cache(maxsize=8)
def git_state(directory: str | os.PathLike | None = None) -> dict[str, Any]:
    """``{"git_commit": sha or "unknown", "git_dirty": bool, "git_status_sha256": ...}`` of the
    checkout containing ``directory`` (default: this package's directory).  Dirty counts modified,
    staged and untracked files (``git status --porcelain``; files the checkout ignores, such as
    ``results/``, do not count).  ``git_status_sha256`` hashes the porcelain status plus the diff
    against HEAD, so two dirty states can be told apart."""
    here = Path(directory or PACKAGE_DIR).resolve()
    try:
        commit = _git(["rev-parse", "HEAD"], here).strip()
        status = _git(["status", "--porcelain", "--untracked-files=all"], here)
        diff = _git(["diff", "HEAD"], here) if status else ""
    except (OSError, subprocess.SubprocessError):
        return {"git_commit": "unknown", "git_dirty": True, "git_status_sha256": ""}
    dirty = bool(status.strip())
    digest = hashlib.sha256((status + "\0" + diff).encode()).hexdigest() if dirty else ""
    return {"git_commit": commit, "git_dirty": dirty, "git_status_sha256": digest}


@functools.lru_cache(maxsize=8)
def checkout_version(package_dir: str | os.PathLike | None = None) -> str:
    """``project.version`` of the checkout's pyproject.toml (two levels above the package), or the
    installed distribution's version when the package does not sit in a checkout."""
    pkg = Path(package_dir or PACKAGE_DIR)
    pyproject = pkg.parents[1] / "pyproject.toml"
    if pyproject.is_file():
        try:
            import tomllib
            with open(pyproject, "rb") as f:
                return str(tomllib.load(f)["project"]["version"])
        except Exception:                                   # pragma: no cover
            pass
    return _version("flexsc")


def file_sha256(path: str | os.PathLike) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def h5_content_sha256(group) -> str:
    """SHA-256 of the datasets of an open h5py file/group: for each dataset in name order its path,
    dtype, shape, bytes and attributes, and each group's attributes (sparse matrices are groups);
    the root's attributes (provenance) are left out.  Independent of chunking, compression and
    HDF5 library layout, so equal contents give equal hashes."""
    import h5py
    import numpy as np

    h = hashlib.sha256()

    def attrs_text(obj) -> str:
        return json.dumps({k: _plain(obj.attrs[k]) for k in sorted(obj.attrs)}, sort_keys=True, default=str)

    def visit(name, obj):
        h.update(name.encode() + b"\0")
        if isinstance(obj, h5py.Dataset):
            value = obj[()]
            arr = np.asarray(value)
            if arr.dtype.kind == "O":
                payload = json.dumps([v.decode() if isinstance(v, bytes) else str(v) for v in arr.ravel()]).encode()
            else:
                payload = np.ascontiguousarray(arr).tobytes()
            h.update(f"{arr.dtype.str}|{arr.shape}|".encode() + payload)
        h.update(attrs_text(obj).encode() + b"\0")

    items: list[tuple[str, Any]] = []
    group.visititems(lambda name, obj: items.append((name, obj)))
    for name, obj in sorted(items, key=lambda item: item[0]):
        visit(name, obj)
    return h.hexdigest()


def _plain(value: Any) -> Any:
    import numpy as np
    if isinstance(value, bytes):
        return value.decode(errors="replace")
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def input_record(path: str | os.PathLike) -> dict[str, str]:
    """What identifies one input artefact: its path, the sha256 of its bytes and, for an HDF5
    artefact written by :func:`flexsc.io.artefacts.write_h5`, its ``content_sha256`` and
    ``config_sha256`` attributes."""
    p = Path(path)
    if p.is_dir():                               # a directory input: the hash of its files' hashes
        files = sorted(f for f in p.rglob("*") if f.is_file())
        listing = "".join(f"{f.relative_to(p).as_posix()}\0{file_sha256(f)}\n" for f in files)
        return {"path": str(path), "sha256": hashlib.sha256(listing.encode()).hexdigest(), "kind": "directory"}
    rec = {"path": str(path), "sha256": file_sha256(p)}
    if p.suffix in (".h5", ".hdf5"):
        try:
            import h5py
            with h5py.File(p, "r") as f:
                for key in ("content_sha256", "config_sha256", "code_sha256"):
                    if key in f.attrs:
                        rec[key] = str(_plain(f.attrs[key]))
        except OSError:
            pass
    side = p.with_name(p.name + ".provenance.json")      # a table written by write_table
    if side.is_file():
        try:
            meta = json.loads(side.read_text())
            rec.update({k: str(meta[k]) for k in ("config_sha256", "code_sha256") if k in meta})
            rec["sidecar_matches"] = str(meta.get("sha256") == rec["sha256"])
        except (OSError, ValueError):
            pass
    return rec


def inputs_record(inputs: Iterable[str | os.PathLike] | Mapping[str, str | os.PathLike] | None) -> list[dict]:
    """Records of ``inputs`` (paths, or a mapping name -> path), sorted by name or path."""
    if not inputs:
        return []
    if isinstance(inputs, (str, os.PathLike)):
        inputs = [inputs]
    if isinstance(inputs, Mapping):
        return [{"name": str(k), **input_record(v)} for k, v in sorted(inputs.items())]
    return sorted((input_record(p) for p in inputs), key=lambda r: r["path"])


# --- the job a rule script runs: its defaults for every writer ------------------------------------
_JOB: contextvars.ContextVar = contextvars.ContextVar("flexsc_job", default=None)


@contextlib.contextmanager
def job_context(*, rule: str, inputs=None, code: str | None = None, params: Mapping[str, Any] | None = None):
    """Inside a rule job (entered by :func:`flexsc.io.rule_io.rule_log`), every writer that is not
    told otherwise records the job's rule, its input files, its code hash and, for writers given no
    config (CSV tables, figures), the rule's params as the config it depended on."""
    token = _JOB.set({"rule": rule, "inputs": list(inputs or []), "code": code,
                      "params": dict(params) if params is not None else None})
    try:
        yield
    finally:
        _JOB.reset(token)


def current_job() -> dict | None:
    """The job context of :func:`job_context`, or None outside a rule job."""
    return _JOB.get()


def provenance_record(config: Any = None, *, inputs=None, code: str | None = None) -> dict[str, Any]:
    """All provenance fields, as attribute values (str or bool).  ``config`` None: no config fields
    (inside a rule job: the rule's params).  ``inputs``/``code`` None: those of the rule job."""
    from .config import canonical_json, config_hash

    job = current_job()
    rec: dict[str, Any] = {}
    if job is not None:
        rec["rule"] = job["rule"]
        inputs = job["inputs"] if inputs is None else inputs
        code = job["code"] if code is None else code
        if config is None and job["params"] is not None:
            try:
                canonical_json(job["params"])
                config = job["params"]
            except (TypeError, ValueError):
                config = None
    if config is not None:
        rec["config_sha256"] = config_hash(config)
        rec["config_json"] = canonical_json(config)
    rec["inputs_json"] = json.dumps(inputs_record(inputs), sort_keys=True, separators=(",", ":"))
    if code is not None:
        rec["code_sha256"] = str(code)
    rec["flexsc_version"] = checkout_version()
    rec.update(environment())
    rec.update(git_state())
    return rec


# --- code hashes ---------------------------------------------------------------------------------
@functools.lru_cache(maxsize=4096)
def _parse_imports(path: str, mtime_ns: int, size: int, module: str, is_pkg: bool) -> tuple[str, ...]:
    """Absolute dotted names imported by the source at ``path`` (module ``module``)."""
    tree = ast.parse(Path(path).read_bytes(), filename=path)
    pkg = module if is_pkg else module.rpartition(".")[0]
    names: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.extend(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".") if pkg else []
                base = base[: len(base) - (node.level - 1)] if node.level > 1 else base
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            names.append(mod)
            names.extend(f"{mod}.{a.name}" for a in node.names if a.name != "*")
    return tuple(n for n in names if n)


def _package_state(pkg_dir: Path) -> tuple[tuple[str, int, int], ...]:
    """(module file relative to the package, mtime_ns, size) of every source of the package: the
    key of :func:`_import_graph` (one directory walk, no reads)."""
    out = []
    for f in sorted(pkg_dir.rglob("*.py")):
        st = f.stat()
        out.append((f.relative_to(pkg_dir).as_posix(), st.st_mtime_ns, st.st_size))
    return tuple(out)


_FROZEN: dict[Path, tuple] = {}
_IMPORT_MEMO: dict | None = None      # inside frozen_sources(cache=...): {"known": ..., "used": ...}


@contextlib.contextmanager
def frozen_sources(package_dir: str | os.PathLike | None = None, cache: str | os.PathLike | None = None):
    """Inside the block the package's sources are listed once (not at every :func:`code_hash`):
    for hashing the code of every rule at parse time, when no source changes.  ``cache``: a JSON
    file of the parsed imports of each source keyed by the sha256 of its bytes and its module
    name, read at entry and rewritten at exit, so an unchanged source is not parsed again by the
    next run; content-addressed, it cannot go stale."""
    global _IMPORT_MEMO
    pkg_dir = Path(package_dir or PACKAGE_DIR).resolve()
    _FROZEN[pkg_dir] = _package_state(pkg_dir)
    if cache is not None:
        known = {}
        with contextlib.suppress(OSError, ValueError):
            known = json.loads(Path(cache).read_text())
        _IMPORT_MEMO = {"known": known if isinstance(known, dict) else {}, "used": {}}
    try:
        yield
    finally:
        _FROZEN.pop(pkg_dir, None)
        memo, _IMPORT_MEMO = _IMPORT_MEMO, None
        if cache is not None:
            # this run's entries first, then the others (a later block of the same parse, or an
            # older version of a script), at most 4096 in all
            merged = dict(list({**memo["used"], **{k: v for k, v in memo["known"].items()
                                                   if k not in memo["used"]}}.items())[:4096])
            if merged != memo["known"]:
                with contextlib.suppress(OSError):
                    target = Path(cache)
                    target.parent.mkdir(parents=True, exist_ok=True)
                    tmp = target.with_name(f".{target.name}.{os.getpid()}")
                    tmp.write_text(json.dumps(merged))
                    os.replace(tmp, target)


def _imports_of(path: str, mtime_ns: int, size: int, module: str, is_pkg: bool) -> tuple[str, ...]:
    """:func:`_parse_imports`, through the cache of :func:`frozen_sources` when there is one."""
    if _IMPORT_MEMO is None:
        return _parse_imports(path, mtime_ns, size, module, is_pkg)
    key = f"{_source_sha256(path, mtime_ns, size)}:{module}:{int(is_pkg)}"
    names = _IMPORT_MEMO["known"].get(key)
    if not isinstance(names, list):
        names = list(_parse_imports(path, mtime_ns, size, module, is_pkg))
    _IMPORT_MEMO["used"][key] = names
    return tuple(names)


def _package_index(pkg_dir: Path):
    state = _FROZEN.get(pkg_dir) or _package_state(pkg_dir)
    return _import_graph(pkg_dir, state)


@functools.lru_cache(maxsize=8)
def _import_graph(pkg_dir: Path, state: tuple) -> tuple[dict, dict]:
    """(module name -> (source path, mtime_ns, size, is package), module name -> the package modules
    it imports (parsed) and its parent packages), for every module of the package in ``state``
    (:func:`_package_state`): built once per parse, so the closures of a hundred rule scripts are
    walks of one graph."""
    top = pkg_dir.name
    files = {}
    for rel, mtime_ns, size in state:
        parts = [top, *rel[:-3].split("/")]
        is_pkg = parts[-1] == "__init__"
        if is_pkg:
            parts.pop()
        files[".".join(parts)] = (str(pkg_dir / rel), mtime_ns, size, is_pkg)
    graph = {}
    for name, (path, mtime_ns, size, is_pkg) in files.items():
        parts = name.split(".")
        deps = [".".join(parts[:i]) for i in range(1, len(parts))]          # parent packages
        # ``from pkg.mod import function``: the name is not a module and is dropped
        deps += [n for n in _imports_of(path, mtime_ns, size, name, is_pkg) if n in files]
        graph[name] = tuple(dict.fromkeys(deps))
    return files, graph


def module_closure(roots: Iterable[str], package_dir: str | os.PathLike | None = None) -> list[str]:
    """Dotted names of the package modules that importing ``roots`` (dotted names) executes,
    transitively: every imported module of the package and the ``__init__`` of every package
    on its path.  Found by parsing the sources (nothing is imported).  Sorted."""
    pkg_dir = Path(package_dir or PACKAGE_DIR).resolve()
    _, graph = _package_index(pkg_dir)
    seen: set[str] = set()
    stack = [r for r in roots if r in graph]
    while stack:
        name = stack.pop()
        if name in seen:
            continue
        seen.add(name)
        stack.extend(graph[name])
    return sorted(seen)


@functools.lru_cache(maxsize=4096)
def _source_sha256(path: str, mtime_ns: int, size: int) -> str:
    """sha256 of a source file, cached by (path, mtime, size): one read per module and process."""
    return file_sha256(path)


def code_hash(modules: Iterable[str], package_dir: str | os.PathLike | None = None,
              extra_files: Iterable[str | os.PathLike] = (), exclude: Iterable[str] = ()) -> str:
    """SHA-256 over the sources of :func:`module_closure` ``(modules)`` (each as its dotted name and
    the sha256 of its bytes, in name order) and of ``extra_files`` (e.g. the rule script itself,
    by file name).  Stable across machines and checkouts: paths do not enter, only names and bytes.
    ``exclude``: dotted names (and their submodules) left out of the hash, e.g. ``["flexsc.io.debug"]``
    for code that cannot change a result."""
    pkg_dir = Path(package_dir or PACKAGE_DIR).resolve()
    skip = tuple(exclude)
    h = hashlib.sha256()
    files, _ = _package_index(pkg_dir)
    for name in module_closure(modules, pkg_dir):
        if any(name == x or name.startswith(x + ".") for x in skip):
            continue
        if name == pkg_dir.name:
            # the package's __init__ is the lazy name map of `import flexsc` (it runs nothing:
            # tests/test_api.py), so an API change re-runs no rule
            continue
        path, mtime_ns, size, _ = files[name]
        h.update(f"{name}\0{_source_sha256(path, mtime_ns, size)}\n".encode())
    for f in sorted(Path(p) for p in extra_files):
        h.update(f"file:{f.name}\0{file_sha256(f)}\n".encode())
    return h.hexdigest()


def script_modules(script: str | os.PathLike, package_dir: str | os.PathLike | None = None) -> list[str]:
    """Dotted names of the package modules a script imports directly (parsed, not imported)."""
    pkg_dir = Path(package_dir or PACKAGE_DIR).resolve()
    p = Path(script)
    st = p.stat()
    names = _imports_of(str(p), st.st_mtime_ns, st.st_size, "__main__", False)
    return sorted({n for n in names if n.split(".")[0] == pkg_dir.name})


def script_code_hash(script: str | os.PathLike, package_dir: str | os.PathLike | None = None,
                     include_script: bool = False, exclude: Iterable[str] = ()) -> str:
    """:func:`code_hash` of the package modules a rule script imports (transitively).  The script
    itself is left out by default (Snakemake already re-runs a rule whose script changed); with
    ``include_script`` it is hashed too.  For a rule: ``params: code=script_code_hash(path)``."""
    return code_hash(script_modules(script, package_dir), package_dir,
                     extra_files=[script] if include_script else (), exclude=exclude)



def tree_sha256(root: str | os.PathLike, patterns: Iterable[str]) -> str:
    """SHA-256 over the files of ``root`` matching the glob ``patterns`` (each as its path relative
    to ``root`` and the sha256 of its bytes, in path order): the code of a whole workflow, e.g. for
    a nested build that decides itself what to rebuild.  Paths enter relative, so a moved checkout
    hashes the same."""
    top = Path(root)
    files = sorted({p for pattern in patterns for p in top.glob(pattern) if p.is_file() and "__pycache__" not in p.parts})
    h = hashlib.sha256()
    for p in files:
        h.update(f"{p.relative_to(top).as_posix()}\0{file_sha256(p)}\n".encode())
    return h.hexdigest()
