"""What every rule script shares: logging to the rule's log file and timing."""
from __future__ import annotations

import contextlib
import logging
import os
import sys
import time

from threadpoolctl import threadpool_limits

from .provenance import job_context

__all__ = ["rule_log", "fail_with_message", "clear_job_errors", "print_job_errors", "ERROR_DIR"]

# where a job that ends with a message (fail_with_message) leaves it, for the workflow's
# `onerror` handler (Snakefile) to repeat it after Snakemake's own error summary
ERROR_DIR = os.path.join(".snakemake", "flexsc", "job_errors")


@contextlib.contextmanager
def fail_with_message(rule: str | None = None):
    """End the job with the message of a :class:`flexsc.io.config.ConfigError` or a
    :class:`flexsc.core.errors.NumericalFailure` raised in the block (they name the dotted config
    keys, the value and what to do), without a Python traceback: the message goes to stderr and
    to ``ERROR_DIR/<rule>.txt`` (the Snakefile's ``onerror`` prints it again as the last thing a
    user sees) and the process exits with status 1.  Other exceptions propagate unchanged."""
    from ..core.errors import NumericalFailure
    from .config import ConfigError

    try:
        yield
    except (ConfigError, NumericalFailure) as err:
        text = f"{type(err).__name__}: {err}"
        if rule:
            try:
                os.makedirs(ERROR_DIR, exist_ok=True)
                with open(os.path.join(ERROR_DIR, f"{rule}.txt"), "a") as fh:
                    fh.write(f"rule {rule}: {text}\n")
            except OSError:
                pass
        print(f"\n{'rule ' + rule + ': ' if rule else ''}{text}\n", file=sys.__stderr__, flush=True)
        raise SystemExit(1) from None


def clear_job_errors() -> None:
    """Forget the messages of earlier runs' failed jobs (the Snakefile's ``onstart``)."""
    import shutil

    shutil.rmtree(ERROR_DIR, ignore_errors=True)


def print_job_errors(stream=None) -> None:
    """Print the messages of this run's failed jobs (:func:`fail_with_message`) and forget them
    (the Snakefile's ``onerror``, after Snakemake's error summary)."""
    stream = stream or sys.stderr
    if not os.path.isdir(ERROR_DIR):
        return
    texts = [open(os.path.join(ERROR_DIR, f)).read().strip() for f in sorted(os.listdir(ERROR_DIR))]
    if texts:
        print("\nThe workflow stopped (no traceback: the message names the config keys and what to do):",
              file=stream)
        for t in texts:
            print(t, file=stream)
    clear_job_errors()


@contextlib.contextmanager
def rule_log(smk):
    """Send the script's logging, stdout and stderr to ``smk.log[0]``, limit BLAS to the
    rule's threads, time the run, and set the job's provenance (rule, input files, code hash,
    params) as the default of every artefact, table and figure the job writes."""
    path = smk.log[0] if len(smk.log) else None
    stream = open(path, "w") if path else sys.stderr
    handler = logging.StreamHandler(stream)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    root = logging.getLogger()
    root.addHandler(handler)
    root.setLevel(logging.INFO)
    log = logging.getLogger(f"rule.{smk.rule}")
    t0 = time.perf_counter()
    try:
        # one BLAS thread per Snakemake thread: the matrices are small and jobs run in parallel
        params = {k: v for k, v in smk.params.items() if k not in ("code", "caption")} if hasattr(smk.params, "items") else None
        code = smk.params.get("code") if hasattr(smk.params, "get") else None
        with contextlib.redirect_stdout(stream), contextlib.redirect_stderr(stream), \
                threadpool_limits(limits=max(int(getattr(smk, "threads", 1)), 1), user_api="blas"), \
                job_context(rule=str(smk.rule), inputs=[str(f) for f in smk.input], code=code, params=params):
            log.info("start: outputs %s", list(smk.output))
            yield log
            log.info("done in %.3f s", time.perf_counter() - t0)
    except BaseException:
        log.exception("failed after %.3f s", time.perf_counter() - t0)
        raise
    finally:
        root.removeHandler(handler)
        if path:
            stream.close()
