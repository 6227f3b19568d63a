"""What every rule script shares: logging to the rule's log file and timing."""
from __future__ import annotations

import contextlib
import logging
import sys
import time

from threadpoolctl import threadpool_limits

from .provenance import job_context

__all__ = ["rule_log"]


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
