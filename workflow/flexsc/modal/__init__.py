"""Modal analysis: complex (gyroscopic) modes and spin-speed sweeps."""
