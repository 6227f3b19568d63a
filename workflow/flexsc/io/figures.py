"""The one figure helper: matplotlib's non-interactive backend and an atomic PNG writer.

Every figure of the workflow goes through :func:`save_figure`, so all PNGs are written the same
way: atomically (temporary beside the output, ``fsync``, rename, directory ``fsync``; stale
temporaries of a killed job removed), closed after writing, and with the provenance of the run in
their PNG text chunks (the same fields as an HDF5 artefact's attributes: config hash, input
records, code hash, versions, BLAS, git commit and dirty flag; :mod:`flexsc.io.provenance`)."""
from __future__ import annotations

import os
from typing import Any, Mapping

from .artefacts import atomic_output, provenance

__all__ = ["plt", "pyplot", "save_figure", "png_metadata"]


def pyplot():
    """matplotlib.pyplot on the Agg backend (imported at the first call: 0.3-0.5 s that a job
    writing only tables of a report module does not pay)."""
    import matplotlib

    matplotlib.use("Agg")  # rule jobs have no display; set before pyplot is imported
    import matplotlib.pyplot

    return matplotlib.pyplot


class _Pyplot:
    """``plt``: matplotlib.pyplot (Agg), imported at the first attribute used (``plt.subplots``)."""

    def __getattr__(self, name: str):
        return getattr(pyplot(), name)


plt = _Pyplot()


def save_figure(fig, path: str | os.PathLike, *, dpi: int = 110, metadata: Mapping[str, Any] | None = None,
                config: Any = None, inputs=None, code: str | None = None) -> None:
    """Write ``fig`` to ``path`` as PNG atomically (a job killed mid-write leaves no partial PNG on
    the output path) and close it.  The PNG text chunks hold the provenance (``config``: the config
    subtree the figure depends on, ``inputs``: the artefacts it was drawn from, ``code``: a code
    hash) and ``metadata`` (extra key -> value)."""
    meta = {"Software": "flexsc"}
    meta.update({str(k): v if isinstance(v, str) else str(v)
                 for k, v in provenance(config, inputs=inputs, code=code).items()})
    meta.update({str(k): str(v) for k, v in (metadata or {}).items()})
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png", metadata=meta)
    plt.close(fig)


def png_metadata(path: str | os.PathLike) -> dict[str, str]:
    """The text chunks of a PNG (to read the provenance back)."""
    from PIL import Image

    with Image.open(path) as im:
        im.load()
        return {str(k): str(v) for k, v in getattr(im, "text", {}).items()}
