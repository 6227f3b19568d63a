"""Structures built from the elements: the solar wing and its calibration, the smart beam, the spin ramp."""
