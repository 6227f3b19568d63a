"""One compilation of the numba kernels per machine, also when jobs start together.

numba compiles a kernel at its first call in each process and caches the result on disk
(``cache=True``, in the ``__pycache__`` beside the module); two jobs that call a kernel for the
first time at once both compile it (~10 s of CPU each for the spacecraft integrator).  The rules
that run the kernels first (the backend checks of flexsc.stages) hold this lock while they do:
the second job waits for the first and then loads the cached code."""
from __future__ import annotations

import contextlib
import os
from pathlib import Path


@contextlib.contextmanager
def kernel_compile_lock(module_file: str | os.PathLike):
    """Exclusive ``flock`` on ``__pycache__/.numba-compile.lock`` beside ``module_file`` (the module
    of the kernels) for the duration of the block.  Where the lock cannot be taken (a read-only
    checkout, a file system without flock) the block runs unlocked: the lock only saves CPU."""
    try:
        import fcntl

        lock_dir = Path(module_file).resolve().parent / "__pycache__"
        lock_dir.mkdir(exist_ok=True)
        fd = os.open(lock_dir / ".numba-compile.lock", os.O_RDWR | os.O_CREAT, 0o644)
    except (ImportError, OSError):
        yield
        return
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
        except OSError:
            pass
        yield
    finally:
        os.close(fd)                                   # closing releases the lock


def call_kernel(kernel, module_file: str | os.PathLike, *args, **kwargs):
    """``kernel(*args, **kwargs)``; the first call of this process (the kernel has no compiled
    signature yet: numba compiles it or loads it from the cache) holds
    :func:`kernel_compile_lock` on ``module_file``, the kernel's module."""
    if kernel.signatures:
        return kernel(*args, **kwargs)
    with kernel_compile_lock(module_file):
        return kernel(*args, **kwargs)
