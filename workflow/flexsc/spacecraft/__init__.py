"""Spacecraft with rotating flexible wings (book 2.4, 3.3): kinematics, the model, FE-wing
coupling, linearisation and dynamics.  The public names of the submodules are re-exported here
(``from flexsc import spacecraft as sc; sc.simulate(...)``)."""
from .dynamics import (SimResult, angular_momentum_body, kinetic_energy, momentum_inertial, rhs_factory,
                       simulate, static_tip_initial)
from .kinematics import E_X, Rx, dRx, dcm_to_euler321, quat_to_dcm, skew
from .linearisation import classify, coefficient_grid, linear_modes, state_space
from .model import MODE_TYPES, BookParams, Part, SpacecraftModel, book_model
from .wing_coupling import FeParams, fe_model, wing_blocks, wing_from_artefact

__all__ = ["Part", "SpacecraftModel", "Rx", "dRx", "skew", "E_X", "BookParams", "book_model", "FeParams", "fe_model",
           "wing_from_artefact", "wing_blocks", "linear_modes", "classify", "state_space", "simulate",
           "SimResult", "rhs_factory", "quat_to_dcm", "dcm_to_euler321", "static_tip_initial",
           "momentum_inertial", "angular_momentum_body", "kinetic_energy", "coefficient_grid", "MODE_TYPES"]
