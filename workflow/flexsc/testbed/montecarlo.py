"""Dispersed runs of the testbed twin (book chapter 7) for the Monte Carlo campaigns.

The controller (the sliding-mode law on the design inertia, the PPF of the design plant) or the
open-loop torque (bang-bang, shaped on the design plant) is the nominal one; the simulated plant,
the instruments and the initial state carry the dispersed values of one sample.  Every
parameter is in SI units: :data:`TWIN_PARAMETERS` names them.
"""
from __future__ import annotations

import math
from dataclasses import replace
from typing import Mapping

from . import twin as tw

__all__ = ["TWIN_PARAMETERS", "PLANT_PARAMETERS", "dispersed_plant", "dispersed_twin", "run_dispersed"]

# name -> (unit, what it sets)
TWIN_PARAMETERS: dict[str, tuple[str, str]] = {
    "plate_frequency_scale": ("1", "every plate frequency times this factor (a stiffness error)"),
    "plate_damping": ("1", "modal damping ratio of every plate mode"),
    "rigid_inertia_offset": ("kg m^2", "added to the rigid inertia J_total of hub, yoke and plate"),
    "fog_bias": ("rad/s", "FOG rate bias"),
    "fog_noise": ("rad/s", "FOG white-noise standard deviation per sample"),
    "fog_scale_factor_error": ("1", "relative FOG scale-factor error"),
    "gauge_factor_error": ("1", "relative strain-gauge factor error"),
    "strain_noise": ("V", "strain-amplifier output noise standard deviation per sample"),
    "wheel_torque_limit": ("N m", "reaction-wheel torque saturation"),
    "wheel_time_constant": ("s", "reaction-wheel first-order torque lag"),
    "initial_attitude_offset": ("rad", "added to the initial hub angle"),
    "initial_rate": ("rad/s", "initial hub rate"),
}


#: the parameters of :data:`TWIN_PARAMETERS` that set the plant (the hub-plate with its patches)
PLANT_PARAMETERS = ("plate_frequency_scale", "plate_damping", "rigid_inertia_offset")


def dispersed_plant(plant, values: Mapping[str, float]):
    """The plant (:class:`flexsc.structures.piezo_plate.PiezoHubPlate`, or the bare
    :class:`flexsc.structures.hub_plate.HubPlate` of 6.2 / 6.3.2.1: both have ``J_total``,
    ``with_frequency_scale`` and ``with_damping``) with the values of :data:`PLANT_PARAMETERS` in
    ``values`` applied (the other names are left to the caller)."""
    v = dict(values)
    if "plate_frequency_scale" in v:
        plant = plant.with_frequency_scale(v["plate_frequency_scale"])
    if "plate_damping" in v:
        plant = plant.with_damping(v["plate_damping"])
    if "rigid_inertia_offset" in v:
        J = plant.J_total + v["rigid_inertia_offset"]
        if not J > 0:
            raise ValueError(f"rigid inertia {J} kg m^2 not > 0")
        plant = replace(plant, J_total=float(J))
    return plant


def dispersed_twin(plant, inst: tw.Instruments, setup: tw.TwinSetup, values: Mapping[str, float],
                   noise_seed: int) -> tuple[object, tw.Instruments, tw.TwinSetup]:
    """(plant, instruments, setup) of one sample: the nominal ones with ``values`` (names of
    :data:`TWIN_PARAMETERS`, SI) applied and the sensor noise drawn from ``noise_seed``."""
    unknown = set(values) - set(TWIN_PARAMETERS)
    if unknown:
        raise ValueError(f"unknown twin dispersions {sorted(unknown)}; known: {sorted(TWIN_PARAMETERS)}")
    v = dict(values)
    plant = dispersed_plant(plant, v)
    fog = inst.fog
    if "fog_bias" in v:
        fog = replace(fog, bias_dps=math.degrees(v["fog_bias"]))
    if "fog_noise" in v:
        fog = replace(fog, noise_dps=math.degrees(v["fog_noise"]))
    if "fog_scale_factor_error" in v:
        fog = replace(fog, scale_factor_error=v["fog_scale_factor_error"])
    strain = inst.strain
    if "gauge_factor_error" in v:
        strain = replace(strain, gauge_factor_error=v["gauge_factor_error"])
    if "strain_noise" in v:
        strain = replace(strain, noise_V=v["strain_noise"])
    wheel = inst.wheel
    if "wheel_torque_limit" in v:
        wheel = replace(wheel, torque_limit=v["wheel_torque_limit"])
    if "wheel_time_constant" in v:
        wheel = replace(wheel, time_constant=v["wheel_time_constant"])
    inst = replace(inst, fog=fog, strain=strain, wheel=wheel)
    setup = replace(setup, seed=int(noise_seed), theta0=setup.theta0 + v.get("initial_attitude_offset", 0.0),
                    omega0=setup.omega0 + v.get("initial_rate", 0.0))
    return plant, inst, setup


def run_dispersed(plant, controller, inst: tw.Instruments, setup: tw.TwinSetup, values: Mapping[str, float],
                  noise_seed: int) -> tuple[dict, object]:
    """(twin run, simulated plant) of one sample (see :func:`dispersed_twin`)."""
    sim_plant, sim_inst, sim_setup = dispersed_twin(plant, inst, setup, values, noise_seed)
    return tw.run_twin(sim_plant, controller, sim_inst, sim_setup), sim_plant
