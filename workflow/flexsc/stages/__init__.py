"""Stages: one module per subsystem, mapping its config subtree (checked) to datasets and attributes.

``SUBSYSTEMS`` is the one list of the workflow's subsystem chains, in dependency order: each name
is a stage module ``flexsc.stages.<name>``, a rules file ``workflow/rules/<name>.smk`` (the
Snakefile includes them in this order) and an entry of :func:`flexsc.stages.checks.check_config`
(the parse-time checks).  Importing this package imports no stage module (the parse of a memoised config imports only this).
"""
SUBSYSTEMS = ("spinning_beam", "solar_wing", "spacecraft", "smart_beam", "shaping",      # chapters 3-5
              "hub_plate", "attitude_hinf", "attitude_smc", "coupling", "testbed",     # chapters 6-7
              "montecarlo")                                                             # beyond the book

# the subdirectories of results/ that the default run (the book's tree) writes: no run is named so
BOOK_TREE_DIRECTORIES = ("attitude", "calibration", "control", "coupling", "figures", "mesh", "modal", "montecarlo",
                         "scenarios", "shaping", "sim", "studies", "system", "tables", "testbed", "validation")


def check_run(run: dict) -> None:
    """``run.name`` may not be a directory of the book's tree (results/<name>/ would mix the two)."""
    from ..io.config import ConfigError     # io.config: already imported by every parse

    if run.get("name", "") in BOOK_TREE_DIRECTORIES:
        raise ConfigError(f"config key 'run.name': value {run['name']!r} not allowed; allowed: a name that is not "
                          f"a directory of the book's results/ tree ({', '.join(BOOK_TREE_DIRECTORIES)})")
