"""Reports: tables and figures, one module per subsystem."""
