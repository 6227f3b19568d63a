"""The numerics' failure type, in the bottom layer (``core``) so that every numerics module may
raise it (the layering, tests/test_architecture.py, lets every layer import ``core``, and the
numerics not ``io``).

* :class:`NumericalFailure` (a ``RuntimeError``): an integrator, eigen-solver, Riccati/Lyapunov
  solve, optimiser or calibration missed its stated tolerance or stopped at a bound.  The numerics
  raise it naming *what* failed and the *arguments* that control it (tolerances, bounds, iteration
  limits); they know nothing of the config.  The stage that called them adds the dotted config keys
  those arguments come from with :func:`controlled_by` (a context manager or a decorator), so the
  rule's error reads, e.g.::

      numerical failure: saturated gain-scheduled closed loop at level 1 (RK45) (solve_ivp) failed:
      status -1, 'Required step size is less than spacing between numbers.', last t = 2.1 s;
      controlled by arguments rtol = 1e-08, atol = 1e-12; config keys: smart_beam.saturated.rtol,
      smart_beam.saturated.atol, smart_beam.saturated.dt

* :func:`check_solve_ivp`: the one status check of every ``solve_ivp`` call.

This module imports nothing from the package.
"""
from __future__ import annotations

import contextlib
from typing import Any, Iterator, Mapping

__all__ = ["NumericalFailure", "controlled_by", "check_solve_ivp"]


class NumericalFailure(RuntimeError):
    """A numerical method did not meet its tolerance or hit a bound.

    ``what``: the failing computation and how it failed; ``arguments``: the function arguments that
    control it (name -> value); ``keys``: the dotted config keys behind them (added by the stage)."""

    def __init__(self, what: str, arguments: Mapping[str, Any] | None = None, keys: tuple[str, ...] = ()):
        self.what = str(what)
        self.arguments = dict(arguments or {})
        self.keys = tuple(keys)
        super().__init__(self._message())

    def _message(self) -> str:
        msg = f"numerical failure: {self.what}"
        if self.arguments:
            msg += "; controlled by arguments " + ", ".join(f"{k} = {v!r}" for k, v in self.arguments.items())
        if self.keys:
            msg += "; config keys: " + ", ".join(self.keys)
        return msg

    def with_keys(self, *keys: str) -> "NumericalFailure":
        """The same failure, naming (also) the config keys ``keys``."""
        new = tuple(dict.fromkeys(self.keys + tuple(keys)))
        return NumericalFailure(self.what, self.arguments, new)


@contextlib.contextmanager
def controlled_by(*keys: str) -> Iterator[None]:
    """Re-raise a :class:`NumericalFailure` from the block naming the dotted config ``keys``
    (for stages: ``with controlled_by("smart_beam.saturated.rtol", ...): simulate(...)``)."""
    try:
        yield
    except NumericalFailure as err:
        raise err.with_keys(*keys) from err


def check_solve_ivp(sol, what: str, t_end: float | None = None, **arguments: Any):
    """Raise :class:`NumericalFailure` unless ``sol`` (a ``solve_ivp`` result) succeeded.

    A terminal event (status 1) counts as success; without one the solution must reach ``t_end``
    (when given).  ``arguments`` (rtol, atol, method, ...) go into the diagnostic.  Returns ``sol``."""
    status = int(getattr(sol, "status", -1))
    t_last = float(sol.t[-1]) if getattr(sol, "t", None) is not None and len(sol.t) else float("nan")
    if status < 0 or not sol.success:
        raise NumericalFailure(f"{what} (solve_ivp) failed: status {status}, {sol.message!r}, "
                               f"last t = {t_last:.6g} s", arguments)
    if status == 0 and t_end is not None and not t_last >= t_end - 1e-9 * max(abs(t_end), 1.0):
        raise NumericalFailure(f"{what} (solve_ivp) stopped at t = {t_last:.6g} s before t_end = {t_end:.6g} s",
                               arguments)
    return sol
