"""Stages: one module per subsystem, mapping its config subtree (checked) to datasets and attributes.

``SUBSYSTEMS`` is the one list of the workflow's subsystem chains, in dependency order: each name
is a stage module ``flexsc.stages.<name>``, a rules file ``workflow/rules/<name>.smk`` (the
Snakefile includes them in this order) and an entry of :func:`flexsc.stages.checks.check_config`
(the parse-time checks).  Importing this package imports no stage module.
"""
SUBSYSTEMS = ("spinning_beam", "solar_wing", "spacecraft", "smart_beam", "shaping",      # chapters 3-5
              "hub_plate", "attitude_hinf", "attitude_smc", "coupling", "testbed",     # chapters 6-7
              "montecarlo")                                                             # beyond the book
