"""The parse-time semantic checks of every subsystem (what a JSON schema cannot express: cross
references, physical consistency, a model's critical spin speed), called once per parse by
``workflow/rules/common.smk`` after the schema validation, before any job.

One entry per name of :data:`flexsc.stages.SUBSYSTEMS`; a new subsystem adds its stage module
there and its check here.  Checks that need an artefact stay in their rule (shaping on the ``fe``
parameter set: ``check_shaping_fe``).
"""
from __future__ import annotations

from copy import deepcopy

from ..io.config import smart_beam_section
from . import SUBSYSTEMS, check_run

__all__ = ["check_config"]

def _checks() -> dict:
    """Subsystem name -> its check of the whole (schema-validated, defaults filled) config."""
    from .attitude_hinf import check_attitude_hinf
    from .attitude_smc import check_attitude_smc
    from .coupling import check_coupling
    from .hub_plate import check_hub_plate, check_hub_plate_consumers
    from .montecarlo import check_montecarlo
    from .shaping import check_shaping_section
    from .smart_beam import check_smart_beam, check_smart_beam_speeds
    from .solar_wing import check_solar_wing
    from .spacecraft import check_spacecraft
    from .spinning_beam import check_spinning_beam
    from .testbed import check_testbed

    def smart_beam(c):
        section = smart_beam_section(c)                         # the host beam resolved from beams
        check_smart_beam(section, c["smart_beam"]["beam"])
        check_smart_beam_speeds(deepcopy(section))              # builds the model: its critical speed

    return {
        "spinning_beam": check_spinning_beam,
        "solar_wing": lambda c: check_solar_wing(c["solar_wing"]),
        "spacecraft": lambda c: check_spacecraft(c["spacecraft"], solar_wing=c["solar_wing"]),
        "smart_beam": smart_beam,
        # builds the book-set spacecraft model from the config
        "shaping": lambda c: check_shaping_section(c["shaping"], deepcopy(c["spacecraft"])),
        "hub_plate": lambda c: (check_hub_plate(c["hub_plate"]), check_hub_plate_consumers(c)),
        "attitude_hinf": lambda c: check_attitude_hinf(c["attitude_hinf"]),
        "attitude_smc": lambda c: check_attitude_smc(c["attitude_smc"]),
        "coupling": lambda c: check_coupling(c["coupling"]),
        "testbed": lambda c: check_testbed(c["testbed"]),
        "montecarlo": check_montecarlo,
    }


def check_config(config: dict) -> None:
    """Run every subsystem's semantic check on ``config`` (raises ``flexsc.io.config.ConfigError``
    naming the dotted key, its value and the allowed range)."""
    check_run(config.get("run", {}))
    checks = _checks()
    if set(checks) != set(SUBSYSTEMS):
        raise RuntimeError(f"flexsc.stages.checks: checks for {sorted(checks)} but SUBSYSTEMS lists {sorted(SUBSYSTEMS)}")
    for name in SUBSYSTEMS:
        checks[name](config)
