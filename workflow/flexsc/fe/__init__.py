"""Finite elements: 1-D element integrals, the 7-DOF spinning beam, the plate/shell element, the analytic beam solver."""
