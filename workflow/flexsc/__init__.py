"""flexsc: rigid-flexible coupling dynamics and control of flexible spacecraft with
time-varying parameters (Wang & Li, 2021), as an importable, unit-tested library behind
the project's Snakemake workflow.

The curated API is importable from the top level (``flexsc.complex_modes``,
``flexsc.WingParams``, ``flexsc.zv``, ...; tutorial in docs/api.md, reference in
docs/api_reference.md).  It is lazy (PEP 562): ``import flexsc`` imports nothing but this
module, and a name's defining module is imported on its first use.  Every rule job imports
``flexsc.<submodule>``, which runs this file first, so it must stay free of imports.

``API_SECTIONS`` lists the public names by topic, each as ``"module:attribute"`` of the module
that defines it; ``__all__`` is their union.  A name renamed at the top level
(``build_beam_mesh`` for :func:`flexsc.fe.beam.build_mesh`) keeps its own name in its module.
"""
__version__ = "0.1.0"

API_SECTIONS = (
    ("Spinning beam: section, mesh, matrices (book 2.3.1.3, Eq 2.27-2.49)", {
        "BeamSection": "flexsc.fe.beam:BeamSection",
        "BeamMesh": "flexsc.fe.beam:BeamMesh",
        "BeamMatrices": "flexsc.fe.beam:BeamMatrices",
        "build_beam_mesh": "flexsc.fe.beam:build_mesh",
        "assemble_beam": "flexsc.fe.beam:assemble",
        "omega0": "flexsc.fe.beam:omega0",
    }),
    ("Complex modes, spin sweeps, critical speed (Eq 2.50-2.66, book 3.2.1.4)", {
        "ComplexModes": "flexsc.modal.complex_modes:ComplexModes",
        "complex_modes": "flexsc.modal.complex_modes:complex_modes",
        "SweepResult": "flexsc.modal.spin_sweep:SweepResult",
        "spin_sweep": "flexsc.modal.spin_sweep:spin_sweep",
        "lowest_frequency": "flexsc.modal.spin_sweep:lowest_frequency",
        "critical_spin_speed": "flexsc.modal.spin_sweep:critical_spin_speed",
    }),
    ("Solar wing (book 2.3.3, 3.2.2, Eq 2.100-2.108)", {
        "Material": "flexsc.structures.solar_wing:Material",
        "WingGeometry": "flexsc.structures.solar_wing:WingGeometry",
        "WingMeshSpec": "flexsc.structures.solar_wing:WingMeshSpec",
        "WingParams": "flexsc.structures.solar_wing:WingParams",
        "WingMesh": "flexsc.structures.solar_wing:WingMesh",
        "wing_params_from_config": "flexsc.stages.solar_wing:wing_params_from_config",
        "build_wing_mesh": "flexsc.structures.solar_wing:build_mesh",
        "assemble_wing": "flexsc.structures.solar_wing:assemble",
        "wing_cantilever_modes": "flexsc.structures.solar_wing:cantilever_modes",
        "classify_wing_modes": "flexsc.structures.solar_wing:classify_modes",
        "describe_wing_modes": "flexsc.structures.solar_wing:describe",
        "wing_mass_properties": "flexsc.structures.solar_wing:mass_properties",
    }),
    ("Smart beam with piezoelectric patches (book 2.3.2, Eq 2.67-2.87)", {
        "SmartBeam": "flexsc.structures.smart_beam:SmartBeam",
        "ReducedModel": "flexsc.structures.smart_beam:ReducedModel",
        "SmartBeamSpec": "flexsc.structures.smart_beam:SmartBeamSpec",
        "build_smart_beam": "flexsc.structures.smart_beam:build_smart_beam",
        "reduced_model": "flexsc.structures.smart_beam:reduced_model",
    }),
    ("Spacecraft with rotating wings (book 2.4, 3.3, Eq 2.109-2.135)", {
        "Part": "flexsc.spacecraft.model:Part",
        "SpacecraftModel": "flexsc.spacecraft.model:SpacecraftModel",
        "BookParams": "flexsc.spacecraft.model:BookParams",
        "book_model": "flexsc.spacecraft.model:book_model",
        "FeParams": "flexsc.spacecraft.wing_coupling:FeParams",
        "fe_model": "flexsc.spacecraft.wing_coupling:fe_model",
        "SimResult": "flexsc.spacecraft.dynamics:SimResult",
        "simulate": "flexsc.spacecraft.dynamics:simulate",
        "linear_modes": "flexsc.spacecraft.linearisation:linear_modes",
        "state_space": "flexsc.spacecraft.linearisation:state_space",
    }),
    ("Controllers: LQR, PPF, sliding mode (book 4.2-4.4), H-infinity and attitude SMC (6.2-6.4)", {
        "complex_lqr": "flexsc.control.lqr:complex_lqr",
        "simulate_lti": "flexsc.control.lti_sim:simulate_lti",
        "ppf_closed_loop": "flexsc.control.ppf:ppf_closed_loop",
        "optimise_ppf_gains": "flexsc.control.ppf:optimise_ppf_gains",
        "PPF": "flexsc.control.coupling_ppf:PPF",
        "design_ppf": "flexsc.control.coupling_ppf:design_ppf",
        "smc_design": "flexsc.control.smc:smc_design",
        "smc_control": "flexsc.control.smc:smc_control",
        "GenPlant": "flexsc.control.hinf:GenPlant",
        "attitude_plant": "flexsc.control.hinf:attitude_plant",
        "hinfsyn_design": "flexsc.control.hinf:hinfsyn_design",
        "hinf_norm": "flexsc.control.hinf:hinf_norm",
        "SmcGains": "flexsc.control.attitude_smc:SmcGains",
        "smc_torque": "flexsc.control.attitude_smc:smc_torque",
    }),
    ("Input shapers (book chapter 5, Eq 5.16-5.47)", {
        "Shaper": "flexsc.shaping.shapers:Shaper",
        "zv": "flexsc.shaping.shapers:zv",
        "zvd": "flexsc.shaping.shapers:zvd",
        "zvdd": "flexsc.shaping.shapers:zvdd",
        "residual_vibration": "flexsc.shaping.shapers:residual_vibration",
        "shape_signal": "flexsc.shaping.shapers:shape_signal",
        "VAProblem": "flexsc.shaping.shapers:VAProblem",
        "VAResult": "flexsc.shaping.shapers:VAResult",
        "solve_va_shaper": "flexsc.shaping.shapers:solve_va_shaper",
    }),
    ("Attitude kinematics: quaternions, Euler angles, MRPs (book 2.4, Eq 2.109-2.115; MRPs 6.3)", {
        "quat_multiply": "flexsc.spacecraft.kinematics:quat_multiply",
        "quat_conjugate": "flexsc.spacecraft.kinematics:quat_conjugate",
        "quat_to_dcm": "flexsc.spacecraft.kinematics:quat_to_dcm",
        "euler321_to_quat": "flexsc.spacecraft.kinematics:euler321_to_quat",
        "dcm_to_euler321": "flexsc.spacecraft.kinematics:dcm_to_euler321",
        "quat_to_mrp": "flexsc.spacecraft.kinematics:quat_to_mrp",
        "mrp_to_quat": "flexsc.spacecraft.kinematics:mrp_to_quat",
    }),
    ("Errors", {
        "NumericalFailure": "flexsc.core.errors:NumericalFailure",
        "ConfigError": "flexsc.io.config:ConfigError",
    }),
)

_API = {name: target for _, names in API_SECTIONS for name, target in names.items()}
__all__ = list(_API)


def __getattr__(name: str):
    """The public name ``name``, imported from its defining module on first use (PEP 562)."""
    try:
        target = _API[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    from importlib import import_module

    module, _, attribute = target.partition(":")
    value = getattr(import_module(module), attribute)
    globals()[name] = value                 # later look-ups bypass __getattr__
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
