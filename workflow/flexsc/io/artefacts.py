"""One writer and one reader for the workflow's HDF5 artefacts, and the atomic writer of every output.

Every artefact carries, as root attributes, the provenance of the run that made it
(:mod:`flexsc.io.provenance`): the SHA-256 of the canonical JSON of the config subtree the rule
used and the subtree itself, the records of the input artefacts it was made from (``inputs=``),
optionally the hash of the code that ran (``code=``), a ``content_sha256`` of its own datasets,
the library and BLAS versions and the git commit (with a dirty flag) of the checkout that ran.
Every dataset carries a ``units`` attribute (SI, ``"1"`` for dimensionless).

Recovery: every output (HDF5, CSV and its provenance sidecar, PNG) is written to a temporary
``.<name>.<random>.tmp<suffix>`` beside it, flushed to disk (``fsync``), renamed into place and the
directory entry ``fsync``-ed, so a job killed at any moment leaves either the old file or the new
one on the output path, never a partial one.  The temporaries a killed job leaves behind are
removed by the next write of the same output (:func:`remove_stale_temporaries`).  Datasets are
written without time stamps so that the same config gives identical datasets run after run.
"""
from __future__ import annotations

import contextlib
import hashlib
import json
import os
import re
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import h5py
import numpy as np

from . import provenance as _prov

__all__ = ["Q", "write_h5", "write_table", "atomic_output", "load", "Artefact", "provenance",
           "remove_stale_temporaries", "fsync_directory", "sidecar_path", "SIDECAR_SUFFIX"]

SIDECAR_SUFFIX = ".provenance.json"


@dataclass(frozen=True)
class Q:
    """A quantity to store: a value (array, scalar, string array or sparse matrix) and its units."""

    value: Any
    units: str
    description: str = ""


def provenance(config: Any, *, inputs=None, code: str | None = None) -> dict[str, Any]:
    """Root attributes describing how an artefact was made (no time stamps: determinism);
    see :func:`flexsc.io.provenance.provenance_record`."""
    return _prov.provenance_record(config, inputs=inputs, code=code)


def _write_node(group: h5py.Group, name: str, item: Any) -> None:
    if isinstance(item, Mapping):
        sub = group.create_group(name, track_order=True)
        for key, value in item.items():
            _write_node(sub, str(key), value)
        return
    if not isinstance(item, Q):
        raise TypeError(f"artefact entry {group.name}/{name}: wrap values in Q(value, units)")
    value = item.value
    sp = sys.modules.get("scipy.sparse")   # a sparse value implies scipy.sparse is loaded
    if sp is not None and sp.issparse(value):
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
    # gzip for large integer/boolean/text arrays only: solver output (float, complex) shrinks by ~20 %
    # at 5-8 x the write time and 4 x the read time (measured on the solar wing's 97 MB of modes)
    big = data.ndim > 0 and data.size > 4096 and data.dtype.kind not in "fc"
    ds = group.create_dataset(name, data=data, track_times=False,
                              **({"compression": "gzip", "compression_opts": 4, "shuffle": True} if big else {}))
    ds.attrs["units"] = item.units
    if item.description:
        ds.attrs["description"] = item.description


def _tmp_pattern(path: Path) -> re.Pattern:
    """Names of the temporaries of ``path``: ``.<name>.<8 random>.tmp<suffix>`` (this writer) and
    ``.<stem>.<8 random>.tmp<suffix>`` (the writer before it).  The random part of
    ``tempfile.mkstemp`` has no dots, so another output's temporaries never match."""
    suffix = re.escape(".tmp" + path.suffix)
    return re.compile(rf"^\.(?:{re.escape(path.name)}|{re.escape(path.stem)})\.[A-Za-z0-9_]{{8}}{suffix}$")


def remove_stale_temporaries(path: str | os.PathLike) -> list[Path]:
    """Delete the temporaries a killed writer of ``path`` left beside it; returns them.

    Only one job writes a given output at a time (Snakemake), so a temporary of the same output
    found when a new write starts belongs to a job that died."""
    path = Path(path)
    if not path.parent.is_dir():
        return []
    pat = _tmp_pattern(path)
    removed = []
    for entry in path.parent.iterdir():
        if pat.match(entry.name):
            with contextlib.suppress(FileNotFoundError):
                entry.unlink()
                removed.append(entry)
    return removed


def fsync_directory(directory: str | os.PathLike) -> None:
    """Flush a directory entry (a rename into it) to disk."""
    fd = os.open(directory, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _fsync_file(path: str | os.PathLike) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike):
    """Yield a temporary path beside ``path``; on success flush it to disk, rename it to ``path``
    and flush the directory.  Stale temporaries of ``path`` from a killed job are removed first;
    on failure the temporary is removed and ``path`` is left as it was."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp" + path.suffix, dir=path.parent)
    os.close(fd)
    try:
        yield tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)          # mkstemp's 0600 would survive the rename
        _fsync_file(tmp)
        os.replace(tmp, path)
        fsync_directory(path.parent)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_h5(path: str | os.PathLike, data: Mapping[str, Any], *, config: Any,
             attrs: Mapping[str, Any] | None = None, inputs=None, code: str | None = None) -> Path:
    """Write ``data`` (nested mapping of groups -> ``Q`` leaves) atomically to ``path``.

    ``config`` is the config subtree the rule used; its hash and content go into the
    provenance attributes.  ``inputs``: the artefacts the data was made from (paths, or a mapping
    name -> path; recorded with their hashes in ``inputs_json``).  ``code``: the hash of the code
    that ran (``code_sha256``, e.g. :func:`flexsc.io.provenance.script_code_hash`).  ``attrs`` are
    extra root attributes (scalars or strings).  ``content_sha256`` hashes the datasets written.
    """
    prov = provenance(config, inputs=inputs, code=code)
    with atomic_output(path) as tmp:
        with h5py.File(tmp, "w", track_order=True) as f:
            f.attrs.update(prov)
            for key, value in (attrs or {}).items():
                f.attrs[key] = value
            for key, value in data.items():
                _write_node(f, str(key), value)
            f.attrs["content_sha256"] = _prov.h5_content_sha256(f)
    return Path(path)


def sidecar_path(path: str | os.PathLike) -> Path:
    """``<name>.csv`` -> ``<name>.csv.provenance.json``."""
    path = Path(path)
    return path.with_name(path.name + SIDECAR_SUFFIX)


def _write_bytes_atomic(path: Path, payload: bytes) -> None:
    with atomic_output(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(payload)


def write_table(path: str | os.PathLike, table, *, config: Any = None, inputs=None,
                code: str | None = None) -> Path:
    """Write a pandas DataFrame as CSV atomically (floats with 10 significant digits), with its
    provenance in the sidecar ``<name>.csv.provenance.json`` (the same fields as an HDF5
    artefact's attributes, plus the ``sha256`` of the CSV bytes it describes).  The sidecar is
    written first, each file atomically: a job killed between the two leaves a sidecar whose
    ``sha256`` does not match the CSV on disk (or no CSV), never a CSV without provenance."""
    path = Path(path)
    payload = table.to_csv(None, index=False, float_format="%.10g").encode("utf-8")
    record: dict[str, Any] = {"file": path.name, "sha256": hashlib.sha256(payload).hexdigest(),
                              **provenance(config, inputs=inputs, code=code)}
    for key in ("inputs", "blas", "config"):             # JSON strings as JSON in the JSON sidecar
        if f"{key}_json" in record:
            record[key] = json.loads(record.pop(f"{key}_json"))
    _write_bytes_atomic(sidecar_path(path), (json.dumps(record, sort_keys=True, indent=1) + "\n").encode())
    _write_bytes_atomic(path, payload)
    return path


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


def as_artefact(data: Mapping[str, Any], attrs: Mapping[str, Any] | None = None) -> Artefact:
    """Stage data (nested dict of :class:`Q`) as the :class:`Artefact` that :func:`load` would give
    after writing it (values as computed, units by path): to build tables from what a job has just
    computed instead of reading its artefact back."""
    units: dict[str, str] = {}

    def unwrap(node, path):
        if isinstance(node, Mapping):
            return {str(k): unwrap(v, f"{path}/{k}") for k, v in node.items()}
        if isinstance(node, Q):
            units[path] = node.units
            return node.value
        return node

    return Artefact(data=unwrap(data, ""), attrs=dict(attrs or {}), units=units)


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
        import scipy.sparse as sp

        return sp.csr_matrix((node["data"][()], node["indices"][()], node["indptr"][()]), shape=shape)
    return {key: _read_node(child, units) for key, child in node.items()}


def load(path: str | os.PathLike) -> Artefact:
    """Read a whole artefact written by :func:`write_h5`."""
    units: dict[str, str] = {}
    with h5py.File(path, "r") as f:
        data = {key: _read_node(child, units) for key, child in f.items()}
        attrs = {key: _attr(value) for key, value in f.attrs.items()}
    return Artefact(data=data, attrs=attrs, units=units)
