"""Dispersed spacecraft with rotating wings (book 6.3.2.2) for the Monte Carlo campaigns.

The attitude law keeps the nominal inertia J_nom = J(45 deg) of the nominal model (Eq 6.57);
the simulated model carries the dispersed platform inertia, wing frequencies and damping of one
sample, and the run its dispersed wing rate and initial rate.  Every parameter is in SI units:
:data:`SPACECRAFT_PARAMETERS` names them.
"""
from __future__ import annotations

from dataclasses import replace
from typing import Mapping

import numpy as np

from .model import SpacecraftModel

__all__ = ["SPACECRAFT_PARAMETERS", "MODEL_PARAMETERS", "dispersed_model", "initial_rate_offset"]

# name -> (unit, what it sets)
SPACECRAFT_PARAMETERS: dict[str, tuple[str, str]] = {
    "platform_inertia_scale": ("1", "the platform inertia J_fixed (about o, body axes) times this factor"),
    "wing_frequency_scale": ("1", "every wing cantilever frequency times this factor (a stiffness error)"),
    "wing_damping": ("1", "modal damping ratio of every wing coordinate"),
    "wing_rate_scale": ("1", "the wings' rotation rate (6.3.2.2: 2 deg/s) times this factor"),
    "initial_rate_x": ("rad/s", "added to the initial body rate about x"),
    "initial_rate_y": ("rad/s", "added to the initial body rate about y"),
    "initial_rate_z": ("rad/s", "added to the initial body rate about z"),
}

#: the parameters of :data:`SPACECRAFT_PARAMETERS` that set the model (the others set the run)
MODEL_PARAMETERS = ("platform_inertia_scale", "wing_frequency_scale", "wing_damping")


def dispersed_model(model: SpacecraftModel, values: Mapping[str, float]) -> SpacecraftModel:
    """A copy of ``model`` with the values of :data:`MODEL_PARAMETERS` in ``values`` applied
    (the wing parts, their mode shapes and couplings unchanged)."""
    v = dict(values)
    unknown = set(v) - set(SPACECRAFT_PARAMETERS)
    if unknown:
        raise ValueError(f"unknown spacecraft dispersions {sorted(unknown)}; known: {sorted(SPACECRAFT_PARAMETERS)}")
    kw = {}
    if "platform_inertia_scale" in v:
        if not v["platform_inertia_scale"] > 0:
            raise ValueError(f"platform inertia scale {v['platform_inertia_scale']} not > 0")
        kw["J_fixed"] = np.asarray(model.J_fixed, float) * float(v["platform_inertia_scale"])
    if "wing_frequency_scale" in v:
        if not v["wing_frequency_scale"] > 0:
            raise ValueError(f"wing frequency scale {v['wing_frequency_scale']} not > 0")
        kw["omega"] = np.asarray(model.omega, float) * float(v["wing_frequency_scale"])
    if "wing_damping" in v:
        kw["zeta"] = np.full(model.N, float(v["wing_damping"]))
    return replace(model, **kw) if kw else model


def initial_rate_offset(values: Mapping[str, float]) -> np.ndarray:
    """(3,) rad/s added to the initial body rate."""
    return np.array([float(values.get(f"initial_rate_{a}", 0.0)) for a in "xyz"])
