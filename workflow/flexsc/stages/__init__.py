"""Stages: one module per subsystem, mapping its config subtree (checked) to datasets and attributes."""
