"""One writer and one reader for the workflow's HDF5 artefacts.

Every artefact carries, as root attributes, the provenance of the run that made it:
the SHA-256 of the canonical JSON of the config subtree the rule used, the config
subtree itself, the package and library versions and the git commit.  Every dataset
carries a ``units`` attribute (SI, ``"1"`` for dimensionless).  Files are written to a
temporary name and renamed, so an interrupted run never leaves a half-written
artefact, and datasets are written without time stamps so that the same config gives
identical datasets run after run.
"""
from __future__ import annotations

import contextlib
import os
import subprocess
import tempfile
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any, Mapping

import h5py
import numpy as np
import scipy.sparse as sp

from ..io.config import config_hash, canonical_json

__all__ = ["Q", "write_h5", "write_table", "atomic_output", "load", "Artefact", "provenance"]


@dataclass(frozen=True)
class Q:
    """A quantity to store: a value (array, scalar, string array or sparse matrix) and its units."""

    value: Any
    units: str
    description: str = ""


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not-installed"


def _git_commit() -> str:
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                             text=True, timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                               capture_output=True, text=True, timeout=5).stdout.strip()
        return out + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def provenance(config: Any) -> dict[str, str]:
    """Root attributes describing how an artefact was made (no time stamps: determinism)."""
    return {
        "config_sha256": config_hash(config),
        "config_json": canonical_json(config),
        "flexsc_version": _version("flexsc"),
        "numpy_version": np.__version__,
        "scipy_version": _version("scipy"),
        "control_version": _version("control"),
        "h5py_version": h5py.__version__,
        "git_commit": _git_commit(),
    }


def _write_node(group: h5py.Group, name: str, item: Any) -> None:
    if isinstance(item, Mapping):
        sub = group.create_group(name, track_order=True)
        for key, value in item.items():
            _write_node(sub, str(key), value)
        return
    if not isinstance(item, Q):
        raise TypeError(f"artefact entry {group.name}/{name}: wrap values in Q(value, units)")
    value = item.value
    if sp.issparse(value):
        csr = sp.csr_matrix(value)
        csr.sort_indices()
        sub = group.create_group(name, track_order=True)
        sub.attrs.update({"sparse_format": "csr", "shape": np.asarray(csr.shape, dtype=np.int64),
                          "units": item.units, "description": item.description})
        sub.create_dataset("data", data=csr.data, track_times=False).attrs["units"] = item.units
        sub.create_dataset("indices", data=csr.indices.astype(np.int64), track_times=False).attrs["units"] = "1"
        sub.create_dataset("indptr", data=csr.indptr.astype(np.int64), track_times=False).attrs["units"] = "1"
        return
    if isinstance(value, str):
        data: Any = np.bytes_(value.encode())
    elif isinstance(value, (list, tuple)) and value and all(isinstance(v, str) for v in value):
        data = np.asarray([v.encode() for v in value], dtype=h5py.string_dtype())
    else:
        data = np.asarray(value)
        if data.dtype == object:
            raise TypeError(f"artefact entry {group.name}/{name}: object arrays cannot be stored")
    big = data.ndim > 0 and data.size > 4096
    ds = group.create_dataset(name, data=data, track_times=False,
                              **({"compression": "gzip", "compression_opts": 4, "shuffle": True} if big else {}))
    ds.attrs["units"] = item.units
    if item.description:
        ds.attrs["description"] = item.description


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike):
    """Yield a temporary path beside ``path``; rename it to ``path`` only on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".tmp" + path.suffix, dir=path.parent)
    os.close(fd)
    try:
        yield tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)          # mkstemp's 0600 would survive the rename
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_h5(path: str | os.PathLike, data: Mapping[str, Any], *, config: Any,
             attrs: Mapping[str, Any] | None = None) -> Path:
    """Write ``data`` (nested mapping of groups -> ``Q`` leaves) atomically to ``path``.

    ``config`` is the config subtree the rule used; its hash and content go into the
    provenance attributes.  ``attrs`` are extra root attributes (scalars or strings).
    """
    with atomic_output(path) as tmp:
        with h5py.File(tmp, "w", track_order=True) as f:
            f.attrs.update(provenance(config))
            for key, value in (attrs or {}).items():
                f.attrs[key] = value
            for key, value in data.items():
                _write_node(f, str(key), value)
    return Path(path)


def write_table(path: str | os.PathLike, table) -> Path:
    """Write a pandas DataFrame as CSV atomically (floats with 10 significant digits)."""
    with atomic_output(path) as tmp:
        table.to_csv(tmp, index=False, float_format="%.10g")
    return Path(path)


@dataclass
class Artefact:
    """An artefact read back: nested dict of arrays, root attributes and units by path."""

    data: dict[str, Any]
    attrs: dict[str, Any]
    units: dict[str, str] = field(default_factory=dict)

    def __getitem__(self, key: str) -> Any:
        node: Any = self.data
        for part in key.strip("/").split("/"):
            node = node[part]
        return node

    def __contains__(self, key: str) -> bool:
        try:
            self[key]
        except KeyError:
            return False
        return True


def _attr(value: Any) -> Any:
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value


def _read_node(node: h5py.Group | h5py.Dataset, units: dict[str, str]) -> Any:
    if isinstance(node, h5py.Dataset):
        units[node.name] = _attr(node.attrs.get("units", ""))
        value = node[()]
        if isinstance(value, bytes):
            return value.decode()
        if value.dtype.kind == "O" or (value.dtype.kind == "S"):
            return [v.decode() if isinstance(v, bytes) else v for v in value.tolist()]
        return value
    if node.attrs.get("sparse_format", None) is not None:
        units[node.name] = _attr(node.attrs["units"])
        shape = tuple(int(s) for s in node.attrs["shape"])
        return sp.csr_matrix((node["data"][()], node["indices"][()], node["indptr"][()]), shape=shape)
    return {key: _read_node(child, units) for key, child in node.items()}


def load(path: str | os.PathLike) -> Artefact:
    """Read a whole artefact written by :func:`write_h5`."""
    units: dict[str, str] = {}
    with h5py.File(path, "r") as f:
        data = {key: _read_node(child, units) for key, child in f.items()}
        attrs = {key: _attr(value) for key, value in f.attrs.items()}
    return Artefact(data=data, attrs=attrs, units=units)
