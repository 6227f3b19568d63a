"""Controllers: complex-mode LQR, saturated nested design, PPF, sliding mode, LTI simulation."""
