$schema: "https://json-schema.org/draft/2020-12/schema"
description: flexsc workflow configuration (SI units)
type: object
additionalProperties: false
required: [beams, modal_cases, modal_solver, beam_reports]
# keys of earlier versions of this config, where their values live now ('*': any key below);
# flexsc.io.config.check_moved_keys refuses each naming its new home
x-moved-keys:
  smart_beam.beam.*: "beams.<smart_beam.beam>.* (smart_beam.beam names the host beam in beams, Table 3.1 Example III by default)"
  solar_wing.calibration.refit: "solar_wing.calibration.mode (verify | refit | none)"
  attitude_smc.hub_plate.zeta: "hub_plate.damping_ratio (the plate's damping, one key for every stage that simulates the plate)"
  attitude_hinf.hub_plate.damping_ratio: "hub_plate.damping_ratio (the plate's damping, one key for every stage that simulates the plate)"
  coupling.zeta: "hub_plate.damping_ratio (the plate's damping, one key for every stage that simulates the plate)"
  attitude_hinf.spacecraft.wing_rate_deg_s: "attitude_hinf.spacecraft.wing_rate_dps"
  coupling.ppf.xi_c: "coupling.ppf.zeta_c"
  testbed.ppf: "coupling.ppf (the twin uses the PPF design of 6.4)"
  spacecraft.wing.mass: "solar_wing.calibration.targets.mass_kg (the wing mass of 3.3.1: the FE wing of the fe set is calibrated to it; the book set's printed J(gamma), Eq 3.4, holds it)"

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  positive_or_null:
    anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
    description: "> 0, or null"
  omega_star_list:
    type: array
    minItems: 1
    items: {type: number, minimum: 0, maximum: 100}
    unit: "1"
  n_modes: {type: integer, minimum: 1, maximum: 50, unit: "1"}
  beam:
    type: object
    additionalProperties: false
    required: [EI_y, EI_z, m, L, n_elements]
    properties:
      description: {type: string, unit: "-", source: "Table 3.1, Table 3.2", description: "what the beam is"}
      EI_y: {type: number, exclusiveMinimum: 0, unit: "N m^2", source: "Table 3.1, Table 3.2", description: "bending stiffness for w (deflection along z)"}
      EI_z: {type: number, exclusiveMinimum: 0, unit: "N m^2", source: "Table 3.1, Table 3.2; erratum (Example I, printed 2702): see docs/errata.md", description: "bending stiffness for v (deflection along y)"}
      GJ:
        anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
        unit: "N m^2"
        source: "Table 3.1"
        description: "Saint-Venant torsional stiffness, > 0, or null: torsion not modelled (the symmetric beam of Table 3.2)"
      EGamma: {type: number, minimum: 0, default: 0.0, unit: "N m^4", source: "Table 3.1", description: "warping rigidity E Gamma (used when a modal case has warping: true)"}
      I_s:
        anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
        unit: "kg m"
        source: "Table 3.1; erratum (about the shear centre, m e^2 already in it): see docs/errata.md"
        description: "polar mass moment per length about the shear centre, > 0 (and > m (e_y^2 + e_z^2); required when GJ is given), or null without torsion"
      m: {type: number, exclusiveMinimum: 0, unit: "kg/m", source: "Table 3.1, Table 3.2; erratum (Example III, printed 0.133): see docs/errata.md", description: "mass per length"}
      L: {type: number, exclusiveMinimum: 0, unit: "m", source: "Table 3.1, Table 3.2", description: "length"}
      e_y: {type: number, minimum: -10, maximum: 10, default: 0.0, unit: "m", source: "Table 3.1 (e); erratum (e is e_y): see docs/errata.md", description: "centroid offset from the shear centre along the symmetry axis y"}
      e_z: {type: number, minimum: -10, maximum: 10, default: 0.0, unit: "m", source: "Table 3.1; erratum (e is e_y): see docs/errata.md", description: "centroid offset along z (0 for the book's mono-symmetric sections)"}
      EA:
        anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
        default: null
        unit: "N"
        source: "invented: the book's beams give no axial stiffness (the axial motion decouples)"
        description: "axial stiffness, > 0, or null: the decoupled axial motion is not modelled"
      n_elements: {type: integer, minimum: 1, maximum: 2000, unit: "1", source: "invented: mesh size (docs/spinning_beam.md, Validation: 20/50/100 elements)", description: "finite elements along the span"}
      values: {type: string, enum: [corrected, printed], default: corrected, unit: "-", source: "erratum: see docs/errata.md", description: "corrected: the values above; printed: the values under `printed` instead"}
      printed:
        type: object
        description: "the values the book prints where they differ from the corrected defaults, used when values: printed (any property of the beam; checked)"
        additionalProperties: {type: number}
        properties:
          EI_y: {type: number, unit: "N m^2", source: "Table 3.1 (as printed)", description: "the printed EI_y"}
          EI_z: {type: number, unit: "N m^2", source: "Table 3.1 (as printed)", description: "the printed EI_z"}
          GJ: {type: number, unit: "N m^2", source: "Table 3.1 (as printed)", description: "the printed GJ"}
          EGamma: {type: number, unit: "N m^4", source: "Table 3.1 (as printed)", description: "the printed EGamma"}
          I_s: {type: number, unit: "kg m", source: "Table 3.1 (as printed)", description: "the printed I_s"}
          m: {type: number, unit: "kg/m", source: "Table 3.1 (as printed)", description: "the printed m"}
          L: {type: number, unit: "m", source: "Table 3.1 (as printed)", description: "the printed L"}
          e_y: {type: number, unit: "m", source: "Table 3.1 (as printed)", description: "the printed e_y"}
          e_z: {type: number, unit: "m", source: "Table 3.1 (as printed)", description: "the printed e_z"}
          EA: {type: number, unit: "N", source: "Table 3.1 (as printed)", description: "the printed EA"}
  dispersion_1:
    type: object
    additionalProperties: false
    required: [distribution, min, max]
    description: "a dispersed parameter (1): uniform on [min, max] or normal (mean, std) truncated to [min, max]"
    properties:
      distribution: {enum: [uniform, normal], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "uniform or normal (truncated to [min, max])"}
      min: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "1", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "lower bound, [-1e6, 1e6]"}
      max: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "1", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "upper bound (> min), [-1e6, 1e6]"}
      mean: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "1", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "mean of the normal, in [min, max]"}
      std: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, unit: "1", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "standard deviation of the normal, > 0"}
  dispersion_rad_s:
    type: object
    additionalProperties: false
    required: [distribution, min, max]
    description: "a dispersed parameter (rad/s): uniform on [min, max] or normal (mean, std) truncated to [min, max]"
    properties:
      distribution: {enum: [uniform, normal], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "uniform or normal (truncated to [min, max])"}
      min: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "rad/s", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "lower bound, [-1e6, 1e6]"}
      max: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "rad/s", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "upper bound (> min), [-1e6, 1e6]"}
      mean: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "rad/s", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "mean of the normal, in [min, max]"}
      std: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, unit: "rad/s", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "standard deviation of the normal, > 0"}
  dispersion_kg_m2:
    type: object
    additionalProperties: false
    required: [distribution, min, max]
    description: "a dispersed parameter (kg m^2): uniform on [min, max] or normal (mean, std) truncated to [min, max]"
    properties:
      distribution: {enum: [uniform, normal], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "uniform or normal (truncated to [min, max])"}
      min: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "kg m^2", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "lower bound, [-1e6, 1e6]"}
      max: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "kg m^2", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "upper bound (> min), [-1e6, 1e6]"}
      mean: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "kg m^2", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "mean of the normal, in [min, max]"}
      std: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, unit: "kg m^2", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "standard deviation of the normal, > 0"}
  dispersion_V:
    type: object
    additionalProperties: false
    required: [distribution, min, max]
    description: "a dispersed parameter (V): uniform on [min, max] or normal (mean, std) truncated to [min, max]"
    properties:
      distribution: {enum: [uniform, normal], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "uniform or normal (truncated to [min, max])"}
      min: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "V", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "lower bound, [-1e6, 1e6]"}
      max: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "V", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "upper bound (> min), [-1e6, 1e6]"}
      mean: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "V", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "mean of the normal, in [min, max]"}
      std: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, unit: "V", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "standard deviation of the normal, > 0"}
  dispersion_N_m:
    type: object
    additionalProperties: false
    required: [distribution, min, max]
    description: "a dispersed parameter (N m): uniform on [min, max] or normal (mean, std) truncated to [min, max]"
    properties:
      distribution: {enum: [uniform, normal], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "uniform or normal (truncated to [min, max])"}
      min: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "N m", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "lower bound, [-1e6, 1e6]"}
      max: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "N m", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "upper bound (> min), [-1e6, 1e6]"}
      mean: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "N m", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "mean of the normal, in [min, max]"}
      std: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, unit: "N m", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "standard deviation of the normal, > 0"}
  dispersion_s:
    type: object
    additionalProperties: false
    required: [distribution, min, max]
    description: "a dispersed parameter (s): uniform on [min, max] or normal (mean, std) truncated to [min, max]"
    properties:
      distribution: {enum: [uniform, normal], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "uniform or normal (truncated to [min, max])"}
      min: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "s", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "lower bound, [-1e6, 1e6]"}
      max: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "s", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "upper bound (> min), [-1e6, 1e6]"}
      mean: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "s", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "mean of the normal, in [min, max]"}
      std: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, unit: "s", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "standard deviation of the normal, > 0"}
  dispersion_rad:
    type: object
    additionalProperties: false
    required: [distribution, min, max]
    description: "a dispersed parameter (rad): uniform on [min, max] or normal (mean, std) truncated to [min, max]"
    properties:
      distribution: {enum: [uniform, normal], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "uniform or normal (truncated to [min, max])"}
      min: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "rad", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "lower bound, [-1e6, 1e6]"}
      max: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "rad", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "upper bound (> min), [-1e6, 1e6]"}
      mean: {type: number, minimum: -1.0e+6, maximum: 1.0e+6, unit: "rad", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "mean of the normal, in [min, max]"}
      std: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, unit: "rad", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "standard deviation of the normal, > 0"}

properties:
  run:
    type: object
    additionalProperties: false
    default: {}
    description: "a named run: its outputs go to results/<name>/ (logs/<name>/, benchmarks/<name>/)"
    properties:
      name:
        type: string
        pattern: "^([A-Za-z0-9][A-Za-z0-9_-]{0,63})?$"
        default: ""
        unit: "-"
        source: "invented: named runs keep an experiment's outputs apart from the book's tree"
        description: "name of the run: '' (the default run, results/) or letters, digits, '_' and '-', at most 64 characters, not a directory of the book's results/ tree"
  montecarlo:
    type: object
    additionalProperties: false
    default: {}
    description: "Monte Carlo campaigns: a case of the workflow on dispersed plants and instruments (docs/montecarlo.md)"
    properties:
      confidence: {type: number, minimum: 0.5, maximum: 0.9999, default: 0.95, unit: "1", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "confidence level of the binomial interval on each requirement's share, [0.5, 0.9999]"}
      interval: {enum: [wilson, exact], default: wilson, unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "binomial interval: wilson or exact (Clopper-Pearson)"}
      campaigns:
        type: object
        default: {}
        description: "one campaign per name"
        additionalProperties:
          type: object
          additionalProperties: false
          required: [subsystem, case, samples, chunk, seed, dispersions]
          properties:
            subsystem: {enum: [testbed, coupling, attitude_smc, attitude_hinf, shaping], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "the subsystem of the case: testbed (chapter 7 twin, instruments on), coupling (the 6.4 slews, no instruments: plant dispersions and the initial attitude only), attitude_smc (the 6.3.2 SMC runs: hub_plate or spacecraft), attitude_hinf (the 6.2 H-infinity run: hub_plate) or shaping (the chapter-5 slew of a design of shaping.shapers, open loop: the model dispersions only)"}
            case: {type: string, unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "a case of <subsystem>.cases (for the twin: not ideal); for attitude_smc hub_plate or spacecraft, for attitude_hinf hub_plate, for shaping a design of shaping.shapers"}
            samples: {type: integer, minimum: 2, maximum: 10000000, unit: "1", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "number of samples, [2, 1e7]"}
            chunk: {type: integer, minimum: 1, maximum: 1000000, unit: "1", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "samples per job, [1, 1e6]"}
            seed: {type: integer, minimum: 0, maximum: 4294967295, unit: "1", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "campaign seed: sample i draws from numpy default_rng([seed, i])"}
            dispersions:
              type: object
              additionalProperties: false
              minProperties: 1
              description: "the dispersed parameters (SI), applied to the simulated plant, instruments and initial state; the controller stays the nominal design"
              properties:
                  plate_frequency_scale: {$ref: "#/$defs/dispersion_1", description: "every plate frequency times this factor"}
                  plate_damping: {$ref: "#/$defs/dispersion_1", description: "modal damping ratio of every plate mode"}
                  rigid_inertia_offset: {$ref: "#/$defs/dispersion_kg_m2", description: "added to the rigid inertia J_total"}
                  fog_bias: {$ref: "#/$defs/dispersion_rad_s", description: "FOG rate bias"}
                  fog_noise: {$ref: "#/$defs/dispersion_rad_s", description: "FOG white-noise standard deviation per sample"}
                  fog_scale_factor_error: {$ref: "#/$defs/dispersion_1", description: "relative FOG scale-factor error"}
                  gauge_factor_error: {$ref: "#/$defs/dispersion_1", description: "relative strain-gauge factor error"}
                  strain_noise: {$ref: "#/$defs/dispersion_V", description: "strain-amplifier output noise standard deviation per sample"}
                  wheel_torque_limit: {$ref: "#/$defs/dispersion_N_m", description: "reaction-wheel torque saturation"}
                  wheel_time_constant: {$ref: "#/$defs/dispersion_s", description: "reaction-wheel torque lag"}
                  initial_attitude_offset: {$ref: "#/$defs/dispersion_rad", description: "added to the initial hub angle"}
                  initial_rate: {$ref: "#/$defs/dispersion_rad_s", description: "initial hub rate"}
                  platform_inertia_scale: {$ref: "#/$defs/dispersion_1", description: "spacecraft (6.3.2.2, chapter 5): the platform inertia times this factor"}
                  wing_frequency_scale: {$ref: "#/$defs/dispersion_1", description: "spacecraft (6.3.2.2, chapter 5): every wing cantilever frequency times this factor"}
                  wing_damping: {$ref: "#/$defs/dispersion_1", description: "spacecraft (6.3.2.2, chapter 5): modal damping ratio of every wing coordinate"}
                  wing_rate_scale: {$ref: "#/$defs/dispersion_1", description: "spacecraft: the wings' rotation rate times this factor"}
                  initial_rate_x: {$ref: "#/$defs/dispersion_rad_s", description: "spacecraft: added to the initial body rate about x"}
                  initial_rate_y: {$ref: "#/$defs/dispersion_rad_s", description: "spacecraft: added to the initial body rate about y"}
                  initial_rate_z: {$ref: "#/$defs/dispersion_rad_s", description: "spacecraft: added to the initial body rate about z"}
            requirements:
              type: array
              default: []
              items:
                type: object
                additionalProperties: false
                required: [metric, comparison, threshold]
                properties:
                  metric: {type: string, unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "a metric of the case (flexsc.control.metrics via the testbed metrics)"}
                  comparison: {enum: ["<=", "<", ">=", ">"], unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "metric <comparison> limit"}
                  threshold: {type: number, minimum: -1.0e+9, maximum: 1.0e+9, unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "the limit, in the metric's unit, or a factor on its nominal value if relative"}
                  relative: {type: boolean, default: false, unit: "-", source: "invented: Monte Carlo campaigns beyond the book (docs/montecarlo.md)", description: "limit = threshold x the nominal value of the metric"}
  coupling:
    type: object
    description: "Coupling control with piezo patches: the 6.3 attitude law plus PPF (book 6.4; docs/coupling_testbed.md)"
    additionalProperties: false
    required: [n_modes, patches, ppf, voltage_limits, solver, metrics, cases]
    properties:
      n_modes: {type: integer, minimum: 1, maximum: 20, unit: "1", source: "6.4.3", description: "plate bending modes kept (their modal damping: hub_plate.damping_ratio)"}
      patches:
        type: object
        description: "MFC M-8514-P1 patches (Table 6.3) bonded at the plate root (6.4.3)"
        additionalProperties: false
        required: [n_basis, mfc, sites]
        properties:
          n_basis: {type: integer, minimum: 1, maximum: 50, unit: "1", source: "invented: the kept modes of the hub-plate artefact (docs/coupling_testbed.md)", description: "bare-plate modes of results/system/hub_plate.h5 in the Rayleigh-Ritz basis"}
          mfc: &mfc
            type: object
            additionalProperties: false
            required: [length, width, thickness, E, nu, rho, d33, d31, pitch]
            properties:
              length: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "m", source: "6.4.3, Table 6.3", description: "patch length along the fibres (85 mm)"}
              width: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "m", source: "6.4.3, Table 6.3", description: "patch width (14 mm)"}
              thickness: {type: number, exclusiveMinimum: 0, maximum: 0.01, unit: "m", source: "6.4.3, Table 6.3", description: "patch thickness (0.3 mm)"}
              E: {type: number, exclusiveMinimum: 0, unit: "Pa", source: "Table 6.3", description: "Young's modulus"}
              nu: {type: number, minimum: 0, exclusiveMaximum: 0.5, unit: "1", source: "Table 6.3", description: "Poisson's ratio"}
              rho: {type: number, exclusiveMinimum: 0, unit: "kg/m^3", source: "Table 6.3", description: "density"}
              d33: {type: number, exclusiveMinimum: 0, unit: "m/V", source: "Table 6.3", description: "piezoelectric strain constant d33 (C/N)"}
              d31: {type: number, unit: "m/V", source: "Table 6.3", description: "piezoelectric strain constant d31 (C/N; recorded only)"}
              pitch: {type: number, exclusiveMinimum: 0, maximum: 0.01, unit: "m", source: "invented: not in the book; Smart Material's IDE pitch of P1 patches (0.5 mm)", description: "interdigitated-electrode pitch"}
          sites: &sites
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [x0, y_c]
              properties:
                x0: {type: number, minimum: 0, unit: "m", source: "invented: patch layout (docs/coupling_testbed.md, Invented parts)", description: "root-side patch edge from the clamped root"}
                y_c: {type: number, unit: "m", source: "invented: patch layout (docs/coupling_testbed.md, Invented parts)", description: "patch centre from the plate mid-line"}
                face: {enum: [1, -1], unit: "-", source: "invented: patch layout (docs/coupling_testbed.md, Invented parts)", description: "+1: +z face, -1: -z face"}
                channel: {enum: [0], unit: "-", source: "invented: patch layout (docs/coupling_testbed.md, Invented parts)", description: "voltage channel (one channel)"}
      ppf:
        type: object
        description: "PPF compensators (Eq 6.59-6.62), one per retained mode (Lambda_c = Lambda)"
        additionalProperties: false
        required: [zeta_c, rule, criterion, kappa, kappa_grid, kappa_max, voltage_margin, n_steps, design_case, design_t_end]
        properties:
          zeta_c: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, unit: "1", source: "6.4.3, 7.4 (xi_c of Eq 6.59)", description: "compensator damping ratio"}
          rule: {enum: [designed, equal_share], unit: "-", source: "invented: PPF design (docs/coupling_testbed.md, PPF design)", description: "designed: per-filter gains maximising the slowest 6.61 decay rate under the softening and voltage bounds; equal_share: kappa / n_c per filter"}
          kappa: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, unit: "1", source: "invented: gain rule, 20 % margin (docs/coupling_testbed.md, Invented parts)", description: "equal_share rule: static softening kappa_s (fraction of the 6.62 limit), (0, 1)"}
          kappa_grid: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}, unit: "1", source: "invented: PPF design (docs/coupling_testbed.md, PPF design)", description: "designed rule: static softening values scanned, each in (0, 1)"}
          criterion: {type: string, enum: [free_hub_energy, clamped_decay], unit: "-", source: "invented: PPF design (docs/coupling_testbed.md, PPF design)", description: "designed rule: free_hub_energy, the split and kappa_s with the least plate vibration energy under a hub torque (H2 norm of 6.65 with the hub free, the chapter-4 trace criterion for a torque impulse); clamped_decay, the largest slowest decay rate of the hub-clamped 6.61"}
          kappa_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, unit: "1", source: "invented: PPF design (docs/coupling_testbed.md, PPF design)", description: "designed rule: bound on the static softening kappa_s, (0, 1)"}
          voltage_margin: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", source: "invented: PPF design (docs/coupling_testbed.md, PPF design)", description: "designed rule: the design slew's voltage inside this fraction of each limit, (0, 1]"}
          n_steps: {type: integer, minimum: 1, maximum: 40, unit: "1", source: "invented: PPF design (docs/coupling_testbed.md, PPF design)", description: "designed rule: simplex grid of the per-filter split, step kappa_s / n_steps, 1..40"}
          design_case: {type: string, unit: "-", source: "invented: PPF design (docs/coupling_testbed.md, PPF design)", description: "designed rule: the coupling case (with ppf) whose slew bounds the voltage"}
          design_t_end: {type: number, exclusiveMinimum: 0, maximum: 600, unit: "s", source: "invented: PPF design (docs/coupling_testbed.md, PPF design)", description: "designed rule: simulated length of the design slew, (0, 600]"}
          n_c: {type: integer, minimum: 1, maximum: 20, unit: "1", source: "6.4.2 (Lambda_c = Lambda: one per mode)", description: "compensators (first n_c modes), 1..20; default all retained modes"}
      voltage_limits: &vlim
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: -2000, maximum: 2000}
        unit: "V"
        source: "6.4.3 (Table 6.3's [-1000, 1000] selectable)"
        description: "[lo, hi] of the patch voltage, lo < 0 < hi"
      solver:
        type: object
        additionalProperties: false
        required: [rtol, atol, max_step, output_step, backend]
        properties:
          backend: &hub_plate_backend {enum: [fast, reference], default: fast, unit: "-", source: "invented: implementation switch", description: "fast: the compiled loop and DOP853 of flexsc.control.hub_plate_loop (scipy's steps); reference: scipy solve_ivp on a Python right-hand side (the two agree to the integration tolerance)"}
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "1", source: "invented: numerical setting", description: "DOP853 relative tolerance of the ideal simulation"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "-", source: "invented: numerical setting", description: "DOP853 absolute tolerance, in the units of each state component"}
          max_step: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "s", source: "invented: numerical setting", description: "largest step"}
          output_step: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "s", source: "invented: numerical setting", description: "output step"}
      metrics:
        type: object
        additionalProperties: false
        required: [trend_window, reached_frac]
        properties:
          trend_window: {type: number, exclusiveMinimum: 0, maximum: 60, unit: "s", source: "invented: metric definition (docs/coupling_testbed.md, Metric definitions)", description: "moving-average window of the trend of rate_jitter"}
          reached_frac: {type: number, exclusiveMinimum: 0, maximum: 0.5, unit: "1", source: "invented: metric definition (docs/coupling_testbed.md, Metric definitions)", description: "band of attitude_reached_s, a fraction of the slew"}
      attitude_law_study:
        type: object
        minProperties: 1
        description: "6.4.3 attitude-law readings: name -> [case without PPF, case with PPF] (coupling case names)"
        unit: "-"
        source: "6.4.3 (docs/coupling_testbed.md, 6.4.3 attitude law)"
        additionalProperties: {type: array, minItems: 2, maxItems: 2, items: {type: string}, unit: "-", source: "6.4.3 (docs/coupling_testbed.md, 6.4.3 attitude law)", description: "[case without PPF, case with PPF]"}
      cases:
        type: object
        description: "one simulation per case: theta0_deg is the initial attitude error, slewed to 0"
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [theta0_deg, ppf, t_end, during, after]
          properties:
            theta0_deg: {type: number, minimum: -180, maximum: 180, unit: "deg", source: "6.4.3 (10 deg), 6.4.4 (60 deg)", description: "initial attitude error"}
            law: {type: string, enum: [smc, hinf], default: smc, unit: "-", source: "6.4.3 (\"robust control\"; docs/coupling_testbed.md, 6.4.3 attitude law)", description: "attitude law: smc, the sliding mode of Eq 6.67 (lam, k, phi required); hinf, the hub-plate H-infinity controller of 6.2 (results/control/hinf_hub_plate.h5; lam, k, phi refused)"}
            lam: {type: number, exclusiveMinimum: 0, maximum: 100, unit: "1/s", source: "6.4.3, 6.4.4", description: "sliding-surface gain lambda (law smc)"}
            k: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, unit: "N m", source: "6.4.3, 6.4.4", description: "switching gain (law smc)"}
            phi: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "rad/s", source: "6.4.3, 6.4.4", description: "boundary layer Phi (law smc)"}
            ppf: {type: boolean, unit: "-", source: "6.4.3, 6.4.4", description: "with PPF (coupling control) or the attitude law alone"}
            torque_limit: {anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}], unit: "N m", source: "invented: the book's law is unlimited", description: "optional torque limit, > 0, or null: unlimited"}
            t_end: {type: number, exclusiveMinimum: 0, maximum: 600, unit: "s", source: "Figs 6.22-6.32", description: "simulated time"}
            during: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}, unit: "s", source: "invented: metric windows (docs/coupling_testbed.md, Metric definitions)", description: "[start, end] of the 'during the maneuver' window"}
            after: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}, unit: "s", source: "invented: metric windows (docs/coupling_testbed.md, Metric definitions)", description: "[start, end] of the 'after the maneuver' window"}
  testbed:
    type: object
    description: "Digital twin of the air-bearing testbed (book chapter 7, Table 7.1; docs/coupling_testbed.md)"
    additionalProperties: false
    required: [sample_rate_hz, record_step, seed, zeta, drag, instruments, bang_bang, shaped, sensitivity,
               oscillation_windows, ppf_first_swing, wheel_lag_study, voltage_bound, ideal_solver, trend_window, reached_frac,
               cases]
    properties:
      sample_rate_hz: {type: number, minimum: 10, maximum: 20000, unit: "Hz", source: "invented: the dSPACE rate is not in the book", description: "controller rate"}
      record_step: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "s", source: "invented: output step", description: "stored history step"}
      backend: {type: string, enum: [fast, reference], default: fast, unit: "-", source: "invented: numerical setting", description: "twin sample loop: fast, compiled (flexsc.testbed.twin_fast); reference, the same arithmetic in Python (the histories agree to rounding). The ideal runs: fast, the compiled loop of flexsc.control.hub_plate_loop; reference, solve_ivp (agreeing to the integration tolerance)"}
      seed: {type: integer, minimum: 0, unit: "-", source: "invented: seed", description: "numpy default_rng seed of the sensor noise (per case + seed_offset)"}
      zeta: {anyOf: [{type: number, minimum: 0, exclusiveMaximum: 1}, {type: "null"}], unit: "1", source: "invented: null = the simulation's (hub_plate.damping_ratio, 6.4.3), so that 7.4.3 isolates the instruments; its own key because 7.4.3 finds the experiment decaying more slowly than the simulation", description: "plate modal damping of the twin's plant; null: the plate's, hub_plate.damping_ratio"}
      drag:
        type: object
        additionalProperties: false
        required: [viscous, quadratic]
        properties:
          viscous: {type: number, minimum: 0, maximum: 10, unit: "N m s/rad", source: "invented: gives the negative rate after the 7.3 slew (Fig 7.8)", description: "viscous air drag on the hub"}
          quadratic: {type: number, minimum: 0, maximum: 100, unit: "N m s^2/rad^2", source: "invented: off", description: "quadratic air drag on the hub"}
      instruments:
        type: object
        description: "instrument models of Table 7.1 (each switched off with enabled: false)"
        additionalProperties: false
        required: [fog, strain, adc, lpf_rate, lpf_strain, wheel, amplifier]
        properties:
          fog:
            type: object
            additionalProperties: false
            properties:
              scale_factor_mV_per_dps: {type: number, exclusiveMinimum: 0, unit: "mV s/deg", source: "Table 7.1 (FOG VG910)", description: "scale factor"}
              scale_factor_error: {type: number, minimum: -0.1, maximum: 0.1, unit: "1", source: "Table 7.1 (scale-factor stability 0.1 %)", description: "relative scale-factor error"}
              bias_dps: {type: number, minimum: -10, maximum: 10, unit: "deg/s", source: "invented: not in Table 7.1 (docs/coupling_testbed.md, Invented parts)", description: "rate bias"}
              noise_dps: {type: number, minimum: 0, maximum: 10, unit: "deg/s", source: "invented: not in Table 7.1 (docs/coupling_testbed.md, Invented parts)", description: "rate noise per sample (standard deviation)"}
              enabled: {type: boolean, unit: "-", source: "invented: instrument switch", description: "model the FOG (false: the true rate)"}
          strain:
            type: object
            additionalProperties: false
            properties:
              gauge_factor: {type: number, exclusiveMinimum: 0, unit: "1", source: "Table 7.1 (BF350-3AA)", description: "gauge factor"}
              gauge_factor_error: {type: number, minimum: -0.1, maximum: 0.1, unit: "1", source: "invented: Table 7.1 gives +-1 %; 0", description: "relative gauge-factor error"}
              excitation_V: {type: number, exclusiveMinimum: 0, maximum: 30, unit: "V", source: "invented: not in Table 7.1 (docs/coupling_testbed.md, Invented parts)", description: "bridge excitation (quarter bridge)"}
              amplifier_gain: {type: number, exclusiveMinimum: 0, unit: "1", source: "invented: the MP30 gain is not given", description: "strain-amplifier gain"}
              noise_V: {type: number, minimum: 0, maximum: 1, unit: "V", source: "invented: not in Table 7.1 (docs/coupling_testbed.md, Invented parts)", description: "amplifier output noise (standard deviation)"}
              enabled: {type: boolean, unit: "-", source: "invented: instrument switch", description: "model the strain chain (false: the true strain)"}
          adc:
            type: object
            additionalProperties: false
            properties:
              bits: {type: integer, minimum: 4, maximum: 32, unit: "1", source: "invented: DS2002-class A/D", description: "resolution"}
              full_scale_V: {type: number, exclusiveMinimum: 0, maximum: 100, unit: "V", source: "invented: DS2002-class A/D", description: "full scale +-"}
              enabled: {type: boolean, unit: "-", source: "invented: instrument switch", description: "quantise the sensor signals"}
          lpf_rate: &lpf
            type: object
            additionalProperties: false
            properties:
              order: {type: integer, minimum: 1, maximum: 8, unit: "1", source: "invented: 7.2 names the low-pass filters without type, order or cutoff", description: "Butterworth order"}
              cutoff_hz: {type: number, exclusiveMinimum: 0, unit: "Hz", source: "invented: 7.2 names the low-pass filters without type, order or cutoff", description: "cutoff (< sample_rate_hz / 2)"}
              enabled: {type: boolean, unit: "-", source: "invented: instrument switch", description: "filter the signal"}
          lpf_strain: *lpf
          wheel:
            type: object
            additionalProperties: false
            properties:
              torque_limit: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "N m", source: "Table 7.1 (+-0.1 N m)", description: "wheel torque limit"}
              h_max: {type: number, exclusiveMinimum: 0, maximum: 100, unit: "N m s", source: "Table 7.1 (4 N m s)", description: "wheel momentum limit"}
              time_constant: {type: number, minimum: 0, maximum: 5, unit: "s", source: "invented: not in Table 7.1 (docs/coupling_testbed.md, Invented parts)", description: "first-order torque lag"}
              delay_steps: {type: integer, minimum: 0, maximum: 1000, unit: "1", source: "invented: the serial port of 7.2 (10 ms)", description: "command delay in samples"}
              enabled: {type: boolean, unit: "-", source: "invented: instrument switch", description: "model the wheel (false: the commanded torque, limited)"}
          amplifier:
            type: object
            additionalProperties: false
            properties:
              gain: {type: number, exclusiveMinimum: 0, maximum: 10000, unit: "1", source: "invented: the E-500 gain is not given", description: "piezo-amplifier gain (V/V)"}
              v_limits: *vlim
              dac_bits: {type: integer, minimum: 4, maximum: 32, unit: "1", source: "invented: DS2103-class D/A", description: "D/A resolution"}
              dac_full_scale_V: {type: number, exclusiveMinimum: 0, maximum: 100, unit: "V", source: "invented: DS2103-class D/A", description: "D/A full scale +-"}
              enabled: {type: boolean, unit: "-", source: "invented: instrument switch", description: "model the D/A and the amplifier"}
      bang_bang:
        type: object
        description: "the bang-bang torque of 7.3"
        additionalProperties: false
        required: [t0, t_switch, t_end, level]
        properties:
          t0: {type: number, minimum: 0, unit: "s", source: "7.3", description: "start of the torque"}
          t_switch: {type: number, minimum: 0, unit: "s", source: "7.3", description: "sign change"}
          t_end: {type: number, minimum: 0, unit: "s", source: "7.3", description: "end of the torque"}
          level: {type: number, minimum: -10, maximum: 10, unit: "N m", source: "7.3", description: "torque level"}
      shaped:
        type: object
        description: "the shaped torque of 7.3: a variable-amplitude design by the chapter 5 solver, |tau| <= the wheel limit"
        additionalProperties: false
        required: [t0, duration, n_intervals, n_modes, order, formulation, tol, maxiter, max_residual, robust_order,
                   robust_mode]
        properties:
          t0: {type: number, minimum: 0, unit: "s", source: "7.3 (start at 5 s)", description: "start of the torque"}
          duration: {type: number, exclusiveMinimum: 0, maximum: 300, unit: "s", source: "invented: the 7.3 shaped design is not given (docs/coupling_testbed.md, Invented parts)", description: "duration of the shaped slew"}
          n_intervals: {type: integer, minimum: 2, maximum: 1000, unit: "1", source: "invented: the 7.3 shaped design is not given (docs/coupling_testbed.md, Invented parts)", description: "piecewise-constant intervals"}
          n_modes: {type: integer, minimum: 1, maximum: 20, unit: "1", source: "invented: the 7.3 shaped design is not given (docs/coupling_testbed.md, Invented parts)", description: "designed (free-hub) modes"}
          order: {enum: [1, 2, 3], unit: "-", source: "invented: the 7.3 shaped design is not given (docs/coupling_testbed.md, Invented parts)", description: "1: ZV, 2: ZVD, 3: ZVDD"}
          formulation: {enum: [exact, book], unit: "-", source: "invented: the 7.3 shaped design is not given (docs/coupling_testbed.md, Invented parts)", description: "exact or book, as shaping.design.formulation"}
          tol: {type: number, exclusiveMinimum: 0, unit: "1", source: "invented: numerical setting", description: "SLSQP ftol"}
          maxiter: {type: integer, minimum: 1, unit: "1", source: "invented: numerical setting", description: "SLSQP iterations"}
          max_residual: {type: number, exclusiveMinimum: 0, unit: "1", source: "invented: numerical setting", description: "largest constraint residual of the design"}
          robust_order: {enum: [0, 1, 2, 3], unit: "-", source: "invented: 7.3 robust shaped torque (docs/coupling_testbed.md, 7.3 robustness)", description: "classic shaper convolved with the VA torque: 0 none, 1 ZV, 2 ZVD, 3 ZVDD"}
          robust_mode: {type: integer, minimum: 1, maximum: 20, unit: "1", source: "invented: 7.3 robust shaped torque (docs/coupling_testbed.md, 7.3 robustness)", description: "1-based free-hub mode of the robust shaper"}
      sensitivity:
        type: object
        description: "the 7.3 comparison on off-design plates (torques designed on the nominal plate)"
        additionalProperties: false
        required: [cases, frequency_scale, damping]
        properties:
          cases: {type: array, minItems: 1, items: {type: string}, unit: "-", source: "invented: 7.3 robust shaped torque (docs/coupling_testbed.md, 7.3 robustness)", description: "open-loop cases of testbed.cases"}
          frequency_scale:
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, minimum: 0.5, maximum: 1, unit: "1", source: "invented: 7.3 robust shaped torque (docs/coupling_testbed.md, 7.3 robustness)", description: "lowest plate-frequency scale, [0.5, 1]"}
              max: {type: number, minimum: 1, maximum: 2, unit: "1", source: "invented: 7.3 robust shaped torque (docs/coupling_testbed.md, 7.3 robustness)", description: "highest plate-frequency scale, [1, 2]"}
              n: {type: integer, minimum: 3, maximum: 101, unit: "1", source: "invented: 7.3 robust shaped torque (docs/coupling_testbed.md, 7.3 robustness)", description: "number of scales, [3, 101]"}
          damping: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 0.2}, unit: "1", source: "invented: 7.3 robust shaped torque (docs/coupling_testbed.md, 7.3 robustness)",
                    description: "plate modal damping ratios of the simulated plate, [0, 0.2]"}
      oscillation_windows:
        type: object
        description: "the 7.4 strain oscillation per window (evidence of the first swing before the PPF acts)"
        additionalProperties: false
        required: [cases, window, t_end]
        properties:
          cases: {type: array, minItems: 1, maxItems: 2, items: {type: string}, unit: "-", source: "invented: 7.4 evidence table (docs/coupling_testbed.md)", description: "twin cases (reference first)"}
          window: {type: number, exclusiveMinimum: 0, maximum: 60, unit: "s", source: "invented: 7.4 evidence table (docs/coupling_testbed.md)", description: "window length, (0, 60]"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 600, unit: "s", source: "invented: 7.4 evidence table (docs/coupling_testbed.md)", description: "end of the last window, (0, 600]"}
      ppf_first_swing:
        type: object
        description: "the 7.4 in-slew strain oscillation under every PPF of two families, idealised (linear loop 6.65, hub free, voltage unsaturated): can any PPF halve it"
        additionalProperties: false
        required: [torque_case, first_window, kappa, mode1_share, omega_c_scale, zeta_c, optimised]
        properties:
          torque_case: {type: string, unit: "-", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "twin case of kind smc without PPF whose actual wheel torque drives every loop"}
          first_window: {type: number, exclusiveMinimum: 0, maximum: 30, unit: "s", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "length of the first window [0, first_window] and of the second, (0, 30]"}
          kappa: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}, unit: "1", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "static softening kappa_s of each PPF, (0, 1) (Eq 6.62)"}
          mode1_share: {type: integer, minimum: 2, maximum: 101, unit: "1", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "family book: number of shares 0..1 of kappa_s on the mode-1 filter (the rest on mode 2), [2, 101]"}
          omega_c_scale: {type: array, minItems: 1, items: {type: number, minimum: 0.1, maximum: 10}, unit: "1", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "family single: filter frequency over the plate's first, [0.1, 10]"}
          zeta_c: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 5}, unit: "1", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "family single: filter damping ratio, (0, 5]"}
          optimised:
            type: object
            description: "the PPF of a family with the least in-slew oscillation under each strain bound, by differential evolution (rows book_optimised, single_optimised)"
            additionalProperties: false
            required: [families, strain_bounds, kappa_max, omega_c_scale, zeta_c, de]
            properties:
              families: {type: array, minItems: 0, uniqueItems: true, items: {enum: [book, single]}, unit: "-", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "book: Omega_c = Omega, the design's zeta_c, one free kappa_j per filter; single: one filter, kappa_s, Omega_c and zeta_c free; [] none"}
              strain_bounds:
                type: array
                minItems: 1
                items: {anyOf: [{type: number, minimum: 1, maximum: 100}, {type: "null"}], description: "a number in [1, 100] or null"}
                unit: "1"
                source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)"
                description: "strain during the slew at most this times the loop without PPF (1.5: the 7.4 requirement), [1, 100], or null: unbounded"
              kappa_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, unit: "1", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "largest static softening kappa_s searched, (0, 1) (Eq 6.62)"}
              omega_c_scale: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0.1, maximum: 10}, unit: "1", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "family single: search range [min, max] of Omega_c / Omega_1, in [0.1, 10]"}
              zeta_c: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 5}, unit: "1", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "family single: search range [min, max] of the filter damping ratio, in (0, 5]"}
              de:
                type: object
                description: "differential evolution (scipy, no polish)"
                additionalProperties: false
                required: [seed, popsize, maxiter, tol]
                properties:
                  seed: {type: integer, minimum: 0, unit: "-", source: "invented: seed", description: "seed of the differential evolution"}
                  popsize: {type: integer, minimum: 2, maximum: 1000, unit: "1", source: "invented: optimiser setting", description: "population size (times the number of parameters)"}
                  maxiter: {type: integer, minimum: 1, maximum: 100000, unit: "1", source: "invented: optimiser setting", description: "generations; not converged within them fails the rule"}
                  tol: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", source: "invented: optimiser setting", description: "relative tolerance of the convergence test"}
      wheel_lag_study:
        type: object
        description: "the 7.4 in-slew strain of attitude control alone and with PPF against the wheel's torque lag: does the first swing that the PPF cannot halve hang on the invented lag"
        additionalProperties: false
        required: [cases, time_constant]
        properties:
          cases: {type: array, minItems: 2, maxItems: 2, items: {type: string}, unit: "-", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "two twin cases of kind smc: without PPF (the reference), then with PPF"}
          time_constant: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 5}, unit: "s", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "wheel torque lags (instruments.wheel.time_constant) of the study, (0, 5]"}
      voltage_bound:
        type: object
        description: "the 7.4 evidence of what the patch could do at best: the least in-slew strain oscillation that any patch voltage within the amplifier's limits leaves under the torque of ppf_first_swing.torque_case, known in advance (a linear programme per hold)"
        additionalProperties: false
        required: [hold, strain_bound]
        properties:
          hold: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 5}, unit: "s", source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)", description: "voltage held over each step, one row each: multiples of the twin's record step, (0, 5]"}
          strain_bound:
            anyOf: [{type: number, minimum: 1, maximum: 100}, {type: "null"}]
            unit: "1"
            source: "invented: 7.4 evidence table (docs/coupling_testbed.md, Deviations)"
            description: "the strain during the slew at most this times the value without voltage (1.5: the 7.4 requirement), [1, 100], or null: unbounded"
      ideal_solver:
        type: object
        additionalProperties: false
        required: [rtol, atol, max_step]
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "1", source: "invented: numerical setting", description: "DOP853 relative tolerance of the ideal runs"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "-", source: "invented: numerical setting", description: "DOP853 absolute tolerance, in the units of each state component"}
          max_step: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "s", source: "invented: numerical setting", description: "largest step"}
      trend_window: {type: number, exclusiveMinimum: 0, maximum: 60, unit: "s", source: "invented: metric definition (docs/coupling_testbed.md, Metric definitions)", description: "moving-average window of the trend of rate_jitter"}
      reached_frac: {type: number, exclusiveMinimum: 0, maximum: 0.5, unit: "1", source: "invented: metric definition (docs/coupling_testbed.md, Metric definitions)", description: "band of attitude_reached_s, a fraction of the slew"}
      cases:
        type: object
        description: "one twin run per case"
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [kind, t_end, during, after]
          properties:
            kind: {enum: [bang_bang, shaped, smc], unit: "-", source: "7.3, 7.4", description: "bang_bang and shaped: the 7.3 open-loop slews; smc: the 7.4 closed loop"}
            theta0_deg: {type: number, minimum: -180, maximum: 180, unit: "deg", source: "7.4", description: "initial attitude error of an smc case"}
            lam: {type: number, exclusiveMinimum: 0, maximum: 100, unit: "1/s", source: "7.4 (the lambda study: 0.2, 0.1, 0.05)", description: "sliding-surface gain lambda"}
            k: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, unit: "N m", source: "7.4", description: "switching gain"}
            phi: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "rad/s", source: "7.4", description: "boundary layer Phi"}
            ppf: {type: boolean, unit: "-", source: "7.4", description: "with PPF (case 2) or SMC only (case 1)"}
            ideal: {type: boolean, unit: "-", source: "invented: the ideal simulation of 7.4.3", description: "true: every instrument off (Instruments.ideal)"}
            seed_offset: {type: integer, minimum: 0, unit: "-", source: "invented: seed", description: "added to testbed.seed"}
            robust_order: {enum: [0, 1, 2, 3], unit: "-", source: "invented: 7.3 robust shaped torque (docs/coupling_testbed.md, 7.3 robustness)", description: "shaped cases: overrides shaped.robust_order"}
            t_end: {type: number, exclusiveMinimum: 0, maximum: 600, unit: "s", source: "invented: 7.3 runs 35 s (the book's axes 30 s), 7.4 runs 60 s (docs/coupling_testbed.md)", description: "simulated time"}
            during: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}, unit: "s", source: "invented: metric windows (docs/coupling_testbed.md, Metric definitions)", description: "[start, end] of the 'during the maneuver' window"}
            after: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}, unit: "s", source: "invented: metric windows (docs/coupling_testbed.md, Metric definitions)", description: "[start, end] of the 'after the maneuver' window; from trend_window/2 past the maneuver"}
  hub_plate:
    type: object
    description: "Hub-plate system: the plant of 6.2.2.1, 6.3.2.1, 6.4 and the testbed of 7.2, whose parameters (Table 6.1) are lost (docs/attitude.md, Hub-plate)"
    additionalProperties: false
    required: [hub_inertia, yoke_inertia, target_total_inertia, r0_bracket, calibration_tol, plate, mesh,
               drilling_factor, n_modes, n_eig, eig_residual_tol, damping_ratio, gauge_x, convergence_meshes]
    properties:
      hub_inertia: {type: number, exclusiveMinimum: 0, unit: "kg m^2", source: "7.2", description: "platform about the vertical axis y"}
      yoke_inertia: {type: number, minimum: 0, unit: "kg m^2", source: "invented: not given in 7.2 (0: r0 absorbs it)", description: "yoke about the axis"}
      target_total_inertia:
        anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
        unit: "kg m^2"
        source: "7.2; it also gives the 19.8 s of 6.3.2.1"
        description: "hub + yoke + plate (> hub_inertia + yoke_inertia), the plate-root offset r0 calibrated to it (a heavier plate moves its root inward); null: r0 given"
      r0:
        anyOf: [{type: number, minimum: 0, maximum: 10}, {type: "null"}]
        default: null
        unit: "m"
        source: "7.2 (the root offset is not printed)"
        description: "plate-root offset from the hub axis: null, calibrated to target_total_inertia; a number in [0, 10], the root there and J_total follows (target_total_inertia: null)"
      r0_bracket: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}, unit: "m", source: "invented: numerical setting", description: "brentq bracket [lo, hi] of the plate-root offset from the hub axis, 0 <= lo < hi"}
      calibration_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "kg m^2", source: "invented: numerical setting", description: "|J_total - target| after the calibration"}
      plate:
        type: object
        description: "the aluminium plate of 7.2"
        additionalProperties: false
        required: [length, width, thickness, E, nu, rho]
        properties:
          length: {type: number, exclusiveMinimum: 0, unit: "m", source: "7.2; erratum (printed '1.5 x 0.4 x 1.4 mm', read as m x m x mm): see docs/attitude.md", description: "radial length"}
          width: {type: number, exclusiveMinimum: 0, unit: "m", source: "7.2; erratum (printed '1.5 x 0.4 x 1.4 mm', read as m x m x mm): see docs/attitude.md", description: "width, vertical (along the hub axis)"}
          thickness: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: "m", source: "7.2", description: "thickness"}
          E: {type: number, exclusiveMinimum: 0, unit: "Pa", source: "Table 3.7 (Al; not given in 7.2)", description: "Young's modulus"}
          nu: {type: number, minimum: 0, exclusiveMaximum: 0.5, unit: "1", source: "Table 3.7 (Al; not given in 7.2)", description: "Poisson's ratio"}
          rho: {type: number, exclusiveMinimum: 0, unit: "kg/m^3", source: "Table 3.7 (Al; not given in 7.2)", description: "density"}
      mesh:
        type: object
        additionalProperties: false
        required: [n_length, n_width]
        properties:
          n_length: {type: integer, minimum: 2, maximum: 200, unit: "1", source: "invented: mesh size (docs/attitude.md, mesh convergence)", description: "ACM plate elements along the length"}
          n_width: {type: integer, minimum: 2, maximum: 40, multipleOf: 2, unit: "1", source: "invented: mesh size (docs/attitude.md, mesh convergence)", description: "ACM plate elements across the width (even)"}
      drilling_factor: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", source: "invented: element penalty", description: "drilling penalty (times G t) of the plate element"}
      n_modes: {type: integer, minimum: 1, maximum: 8, unit: "1", source: "6.3.2.1 (four modes)", description: "out-of-plane bending modes kept"}
      n_eig: {type: integer, minimum: 2, maximum: 60, unit: "1", source: "invented: numerical setting", description: "eigenpairs computed (torsion modes interleave; >= 2 n_modes)"}
      eig_residual_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "1", source: "invented: numerical setting", description: "largest relative eigen-residual ||K phi - lam M phi|| / ||K phi||"}
      damping_ratio: {type: number, minimum: 0, exclusiveMaximum: 1, unit: "1", source: "6.3.2.1, 6.4.3", description: "modal damping ratio of the plate: the one key of every stage that simulates the hub-plate (attitude_smc, attitude_hinf, coupling; the twin's testbed.zeta when null)"}
      gauge_x: {type: number, minimum: 0, unit: "m", source: "invented: 7.2 says 'at the root'", description: "root strain-gauge position from the root, mid-width (< plate.length)"}
      convergence_meshes:
        type: array
        minItems: 2
        items: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 2}}
        unit: "1"
        source: "invented: mesh-convergence study"
        description: "(n_length, n_width) of each mesh of the convergence table"
  attitude_hinf:
    type: object
    description: "Robust H-infinity attitude control (book 6.2, Eq 6.1-6.22; the simulations of 6.2.2 and Figs 6.2-6.7 are lost; docs/attitude.md, H-infinity)"
    additionalProperties: false
    required: [epsilon, level_factor, gamma_bracket, gamma_rtol, agreement_rtol, tolerances, hub_plate, spacecraft]
    properties:
      epsilon: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.01, unit: "1", source: "Eq 6.11-6.14 ('small'); invented: value", description: "regularisation of the aided system"}
      level_factor: {type: number, exclusiveMinimum: 1, maximum: 100, unit: "1", source: "invented: the central controller near the optimum is ill-conditioned (docs/attitude.md, H-infinity)", description: "design level = factor x the bisected optimal level"}
      gamma_bracket: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "1", source: "invented: numerical setting", description: "bisection bracket [lo, hi] of the level, 0 < lo < hi (an unreachable upper level is refused)"}
      gamma_rtol: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: "1", source: "invented: numerical setting", description: "relative tolerance of the level bisection"}
      agreement_rtol: {type: number, exclusiveMinimum: 0, maximum: 0.01, unit: "1", source: "invented: numerical setting", description: "largest relative difference of the own DGKF and the SLICOT SB10FD closed-loop norms at the same level"}
      tolerances:
        type: object
        additionalProperties: false
        required: [rtol, atol]
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "1", source: "invented: numerical setting", description: "solve_ivp (DOP853) relative tolerance of the closed-loop simulations (metrics unchanged to 5 digits at 1e-6)"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "-", source: "invented: numerical setting", description: "solve_ivp absolute tolerance, in the units of each state component"}
      hub_plate:
        type: object
        description: "the hub-plate case: plant results/system/hub_plate.h5"
        additionalProperties: false
        required: [n_modes, weights, torque_limit, slew_deg, duration, output_step, disturbance,
                   hinfsyn_initial_level, backend]
        properties:
          backend: *hub_plate_backend
          n_modes: {type: integer, minimum: 1, maximum: 8, unit: "1", source: "6.3.2.1 (four modes)", description: "bending modes in the design and the plant (their modal damping: hub_plate.damping_ratio)"}
          weights: &hinf_weights
            type: object
            description: "controlled output z = [theta, rate, tip, torque] weighted, exogenous input w = [disturbance, noise_theta, noise_rate] scaled"
            additionalProperties: false
            required: [theta, rate, tip, torque, disturbance, noise_theta, noise_rate]
            properties:
              theta: {type: number, exclusiveMinimum: 0, unit: "1/rad", source: "invented: no weights printed (docs/attitude.md, H-infinity)", description: "weight on the attitude error"}
              rate: {type: number, minimum: 0, unit: "s/rad", source: "invented: no weights printed (docs/attitude.md, H-infinity)", description: "weight on the rate"}
              tip: {type: number, minimum: 0, unit: "1/m", source: "invented: no weights printed (docs/attitude.md, H-infinity)", description: "weight on the tip displacement"}
              torque: {type: number, exclusiveMinimum: 0, unit: "1/(N m)", source: "invented: no weights printed (docs/attitude.md, H-infinity)", description: "weight on the torque (1/torque_limit)"}
              disturbance: {type: number, exclusiveMinimum: 0, unit: "N m", source: "invented: no weights printed (docs/attitude.md, H-infinity)", description: "disturbance torque per unit w"}
              noise_theta: {type: number, exclusiveMinimum: 0, unit: "rad", source: "invented: no weights printed (docs/attitude.md, H-infinity)", description: "attitude-measurement noise per unit w"}
              noise_rate: {type: number, exclusiveMinimum: 0, unit: "rad/s", source: "invented: no weights printed (docs/attitude.md, H-infinity)", description: "rate-measurement noise per unit w"}
          torque_limit: {type: number, exclusiveMinimum: 0, unit: "N m", source: "Table 7.1 (the testbed wheel, +-0.1 N m)", description: "torque limit (the torque is clipped in the simulation)"}
          slew_deg: {type: number, minimum: -20, maximum: 20, unit: "deg", source: "invented: 6.4.3's 10 deg case, the only surviving hint of the 6.2.2 scenario", description: "rest-to-rest slew (not 0)"}
          duration: {type: number, exclusiveMinimum: 0, unit: "s", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "simulated time of the slew"}
          output_step: {type: number, exclusiveMinimum: 0, unit: "s", source: "invented: numerical setting", description: "output step (<= duration)"}
          disturbance:
            type: object
            additionalProperties: false
            required: [torque, start, stop, duration]
            properties:
              torque: {type: number, unit: "N m", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "disturbance pulse at rest"}
              start: {type: number, minimum: 0, unit: "s", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "start of the pulse"}
              stop: {type: number, minimum: 0, unit: "s", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "end of the pulse (> start; the pulse acts on [start, stop))"}
              duration: {type: number, exclusiveMinimum: 0, unit: "s", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "simulated time of the disturbance run"}
          hinfsyn_initial_level: {$ref: "#/$defs/positive_or_null", unit: "1", source: "invented: numerical setting (docs/attitude.md, H-infinity)", description: "SLICOT check of the optimal level: the SB10FD level search starts below this; null: control.hinfsyn as shipped (4-20 s)"}
      spacecraft:
        type: object
        description: "the spacecraft cases (wings held, wings turning): plant results/system/spacecraft_book.h5"
        additionalProperties: false
        required: [gamma_nominal_deg, wing_rate_dps, gamma0_deg, damping_ratio, weights, torque_limit,
                   target_euler321_deg, duration, output_step, disturbance, uncertainty_radius,
                   frozen_grid_step_deg, hinfsyn_initial_level]
        properties:
          gamma_nominal_deg: {type: number, minimum: 0, maximum: 360, unit: "deg", source: "Eq 6.57 (J_nom at 45 deg)", description: "nominal wing angle of the design"}
          wing_rate_dps: {type: number, minimum: -20, maximum: 20, unit: "deg/s", source: "6.3.2.2", description: "wing rate of the time-varying case"}
          gamma0_deg: {type: number, minimum: 0, maximum: 360, unit: "deg", source: "6.3.2.2", description: "wing angle at t = 0 of the time-varying case"}
          damping_ratio: {type: number, minimum: 0, exclusiveMaximum: 1, unit: "1", source: "invented: the H-infinity scenario (6.2.2) is lost; with the book set's 0 (spacecraft.damping_ratio, 3.3.1, 6.3.2.2) the frozen-gamma check fails (docs/attitude.md, H-infinity)", description: "structural damping of plant and design of the H-infinity spacecraft cases (their own key, not spacecraft.damping_ratio)"}
          weights: *hinf_weights
          torque_limit: {type: number, exclusiveMinimum: 0, unit: "N m", source: "invented: the SMC case peaks at about 50 N m (Fig 6.15)", description: "torque limit per axis"}
          target_euler321_deg: {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: -20, maximum: 20}, unit: "deg", source: "invented: a small-angle maneuver, as 6.2.1.1 requires", description: "target roll, pitch, yaw (3-2-1)"}
          duration: {type: number, exclusiveMinimum: 0, unit: "s", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "simulated time"}
          output_step: {type: number, exclusiveMinimum: 0, unit: "s", source: "invented: numerical setting", description: "output step"}
          disturbance:
            type: object
            additionalProperties: false
            required: [torque, start, stop]
            properties:
              torque: {type: array, minItems: 3, maxItems: 3, items: {type: number}, unit: "N m", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "disturbance pulse of the time-varying case, body axes"}
              start: {type: number, minimum: 0, unit: "s", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "start of the pulse"}
              stop: {type: number, minimum: 0, unit: "s", source: "invented: the 6.2.2 scenario is lost (docs/attitude.md, H-infinity)", description: "end of the pulse"}
          uncertainty_radius: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", source: "invented: no radius is given; the certified one is tiny (docs/attitude.md, H-infinity)", description: "|delta_i| bound of the small-gain design (Eq 6.22; a fraction of the normalised box)"}
          frozen_grid_step_deg: {type: number, exclusiveMinimum: 0, maximum: 90, unit: "deg", source: "invented: the independent frozen-gamma check", description: "step of the frozen wing-angle grid over 0..360 deg"}
          hinfsyn_initial_level: {$ref: "#/$defs/positive_or_null", unit: "1", source: "invented: numerical setting (docs/attitude.md, H-infinity)", description: "as hub_plate.hinfsyn_initial_level (control.hinfsyn: 5-15 s for this plant)"}
  attitude_smc:
    type: object
    description: "Sliding-mode attitude control on MRPs (book 6.3, Eq 6.51-6.57; docs/attitude.md, Sliding mode on MRPs)"
    additionalProperties: false
    required: [error, settle_fraction, tip_window_s, metrics_cases, hub_plate, spacecraft]
    properties:
      error: {enum: [difference, composition], unit: "-", source: "invented: lost with the pages of 6.3.1 (docs/attitude.md, Sliding mode)", description: "MRP attitude error: difference: sigma_e = sigma - sigma_d, G at sigma (the printed G^-1(sigma) sigma_e suggests it); composition: MRP of R(sigma_d)^T R(sigma)"}
      settle_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.5, unit: "1", source: "invented: settling measure", description: "settling band: principal-angle error below this fraction of the slew"}
      tip_window_s: {type: number, exclusiveMinimum: 0, unit: "s", source: "6.3.2.1 ('at the beginning')", description: "window [0, t] of initial_tip_amplitude_mm"}
      metrics_cases:
        type: array
        minItems: 1
        items: {enum: [hinf_hub_plate, hinf_spacecraft, hinf_spacecraft_tv, smc_hub_plate, smc_spacecraft]}
        unit: "-"
        source: "invented: workflow setting"
        description: "per-case metric CSVs gathered into results/tables/attitude_metrics.csv (the hinf_* cases come from the H-infinity rules, attitude_hinf.smk; drop a case if its rules are not in the workflow)"
      hub_plate:
        type: object
        description: "6.3.2.1, single axis: plant results/system/hub_plate.h5"
        additionalProperties: false
        required: [n_modes, theta0_deg, theta_target_deg, rate0_dps, lam, k, phi, J_nom, torque_limit,
                   adaptive, duration, backend, solver]
        properties:
          backend: *hub_plate_backend
          n_modes: {type: integer, minimum: 0, maximum: 20, unit: "1", source: "6.3.2.1", description: "out-of-plane bending modes kept (their modal damping: hub_plate.damping_ratio)"}
          theta0_deg: {type: number, minimum: -180, maximum: 180, unit: "deg", source: "6.3.2.1", description: "initial hub angle (sigma = tan 15 deg = 0.2680)"}
          theta_target_deg: {type: number, minimum: -180, maximum: 180, unit: "deg", source: "6.3.2.1", description: "target hub angle"}
          rate0_dps: {type: number, minimum: -90, maximum: 90, unit: "deg/s", source: "invented: not stated in 6.3.2.1 (0)", description: "initial hub rate"}
          lam: &smc_lam {type: number, exclusiveMinimum: 0, maximum: 100, unit: "1/s", source: "6.3.2.1, 6.3.2.2", description: "sliding-surface gain lambda (Eq 6.53)"}
          k: &smc_k {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, unit: "N m", source: "6.3.2.1, 6.3.2.2", description: "switching gain (Eq 6.53)"}
          phi: &smc_phi {type: number, exclusiveMinimum: 0, maximum: 10, unit: "rad/s", source: "6.3.2.1, 6.3.2.2", description: "boundary layer Phi (Eq 6.51)"}
          J_nom: {$ref: "#/$defs/positive_or_null", unit: "kg m^2", source: "invented: 6.3.2.1 gives no nominal inertia", description: "nominal inertia of the law; null: the plant's J_total"}
          torque_limit: &smc_torque_limit
            anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
            unit: "N m"
            source: "invented: the book's law is unlimited"
            description: "actuator torque limit per axis, > 0, or null: unlimited"
          adaptive: &smc_adaptive
            type: object
            description: "optional adaptive switching gain (off in every printed case)"
            additionalProperties: false
            required: [enabled, gamma_k, k_max]
            properties:
              enabled: {type: boolean, unit: "-", source: "invented: lost with the pages of 6.3.1 (docs/attitude.md, Sliding mode)", description: "adapt the switching gain: k' = gamma_k |s| outside the boundary layer, 0 inside"}
              gamma_k: {type: number, exclusiveMinimum: 0, unit: "N m/rad", source: "invented: lost with the pages of 6.3.1 (docs/attitude.md, Sliding mode)", description: "adaptation rate"}
              k_max: {type: number, exclusiveMinimum: 0, unit: "N m", source: "invented: lost with the pages of 6.3.1 (docs/attitude.md, Sliding mode)", description: "cap of the adapted gain"}
          duration: &smc_duration {type: number, exclusiveMinimum: 0, maximum: 2000, unit: "s", source: "Figs 6.8-6.13 (50 s), Figs 6.16-6.18 (100 s)", description: "simulated time"}
          solver: &smc_solver
            type: object
            description: "scipy solve_ivp settings (docs/attitude.md, Invented parts)"
            additionalProperties: false
            required: [method, rtol, atol, max_step, output_step]
            properties:
              method: {enum: [DOP853, RK45, LSODA, Radau, BDF], unit: "-", source: "invented: numerical setting", description: "solve_ivp method"}
              rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "1", source: "invented: numerical setting", description: "relative tolerance"}
              atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "-", source: "invented: numerical setting", description: "absolute tolerance, in the units of each state component"}
              max_step: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "s", source: "invented: numerical setting", description: "largest step"}
              output_step: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "s", source: "invented: numerical setting", description: "output step"}
      spacecraft:
        type: object
        description: "6.3.2.2, three axes (Table 6.2): plant results/system/spacecraft_book.h5"
        additionalProperties: false
        required: [euler0_deg, euler_target_deg, euler_convention, target_mrp, rate0_dps, wing_rate_dps, gamma0_deg,
                   order, lam, k, phi, J_nom_gamma_deg, torque_limit, adaptive, duration, backend, solver]
        properties:
          euler0_deg: &smc_euler {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: -360, maximum: 360}, unit: "deg", source: "Table 6.2", description: "roll, pitch, yaw, in the sequence of euler_convention (euler0_deg: initial, euler_target_deg: target)"}
          euler_target_deg: *smc_euler
          euler_convention: {enum: ["321", "123"], unit: "-", source: "erratum: Table 6.2 mixes the 3-2-1 and 1-2-3 formulas, see docs/attitude.md", description: "321: R = Rz(yaw) Ry(pitch) Rx(roll) (the project's convention); 123: R = Rx Ry Rz"}
          target_mrp:
            anyOf:
              - {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: -1, maximum: 1}}
              - {type: "null"}
            unit: "1"
            source: "Table 6.2"
            description: "optional MRP target overriding euler_target_deg, 3 numbers in [-1, 1] (e.g. the printed [0.209, 0.255, 0.227]), or null"
          rate0_dps: {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: -90, maximum: 90}, unit: "deg/s", source: "Table 6.2", description: "initial rate, body axes"}
          wing_rate_dps: {type: number, minimum: -360, maximum: 360, unit: "deg/s", source: "6.3.2.2", description: "wings' rotation about x_s"}
          gamma0_deg: {type: number, minimum: -360, maximum: 360, unit: "deg", source: "6.3.2.2", description: "wing angle at t = 0"}
          order: {enum: [0, 1], unit: "-", source: "invented: 6.3.2.2 does not say; Eq 2.132 (first order), Eq 2.134 (zero order)", description: "1: first-order time-varying model (J', D' kept); 0: zero-order"}
          lam: *smc_lam
          k: *smc_k
          phi: *smc_phi
          J_nom_gamma_deg: {type: number, minimum: -360, maximum: 360, unit: "deg", source: "Eq 6.57", description: "J_nom = J(gamma) of the plant at this wing angle (Eq 6.57: 45 deg)"}
          torque_limit: *smc_torque_limit
          adaptive: *smc_adaptive
          duration: *smc_duration
          backend: {enum: [reference, fast], unit: "-", source: "invented: implementation switch", description: "fast: the compiled loop (plant, law 6.53 with the difference error, DOP853) of flexsc.control.spacecraft_smc_loop; reference: scipy solve_ivp on the Python plant and law (the two agree to the integration tolerance)"}
          solver: *smc_solver
  shaping:
    type: object
    description: "Rest-to-rest slews of the spacecraft with rotating wings by variable-amplitude input shaping (book 5.2-5.4). The plant is the spacecraft model of spacecraft.parameter_set (docs/shaping.md)"
    additionalProperties: false
    required: [maneuver, design, torque, shapers, robustness, sweep, tradeoff, solver]
    properties:
      maneuver:
        type: object
        additionalProperties: false
        required: [duration, target, wing_rate_dps, gamma0_deg, settle]
        properties:
          duration: {type: number, exclusiveMinimum: 0, maximum: 1000, unit: "s", source: "5.3.2", description: "slew time (bang-bang: accelerate duration/2, decelerate duration/2)"}
          target:
            type: object
            description: "attitude to reach from identity: a quaternion or Euler angles"
            additionalProperties: false
            required: [euler_deg, sequence]
            properties:
              quaternion:
                description: "target quaternion (w, x, y, z), scalar first, body -> inertial (normalised); null: euler_deg"
                unit: "1"
                source: "invented: an alternative to the Euler angles of 5.3.2"
                anyOf: [{type: "null"}, {type: array, items: {type: number}, minItems: 4, maxItems: 4}]
              euler_deg: {type: array, items: {type: number, minimum: -360, maximum: 360}, minItems: 3, maxItems: 3, unit: "deg", source: "5.3.2", description: "target roll, pitch, yaw"}
              sequence: {type: string, pattern: "^([xyz]{3}|[XYZ]{3})$", unit: "-", source: "invented: 5.3.2 does not state its convention", description: "scipy Euler sequence: xyz = extrinsic x-y-z = intrinsic 3-2-1 (R = Rz Ry Rx)"}
          wing_rate_dps: {type: number, minimum: -360, maximum: 360, unit: "deg/s", source: "5.3.2", description: "wings' rotation rate about x_s"}
          gamma0_deg: {type: number, minimum: -360, maximum: 360, unit: "deg", source: "5.3.2", description: "wing angle at t = 0"}
          settle: {type: number, exclusiveMinimum: 0, maximum: 1000, unit: "s", source: "invented: length of the residual measures", description: "free motion simulated after the slew (the residuals are taken over it)"}
      design:
        type: object
        additionalProperties: false
        required: [n_intervals, n_modes, formulation, zeta, tol, maxiter, max_constraint_residual]
        properties:
          n_intervals: {type: integer, minimum: 4, maximum: 2000, unit: "1", source: "Eq 5.18-5.19; invented: value", description: "piecewise-constant intervals of the slew (dt = duration / n)"}
          n_modes: {type: integer, minimum: 1, maximum: 50, unit: "1", source: "5.3.2", description: "designed modes: the first n of the model (book: 3)"}
          formulation: {type: string, enum: [exact, book], unit: "-", source: "Eq 5.17, 5.24 (book); invented: exact (docs/shaping.md, deviation 3)", description: "exact: zero-vibration integrals at each designed pole; book: the class conditions of Eq 5.17/5.24, periods rounded to dt"}
          zeta: {type: [number, "null"], minimum: 0, exclusiveMaximum: 1, unit: "1", source: "3.3.1 (zero damping); invented: null follows the plant", description: "damping ratio the design assumes; null: the plant's modal damping (spacecraft.damping_ratio)"}
          tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "1", source: "invented: numerical setting", description: "SLSQP ftol"}
          maxiter: {type: integer, minimum: 1, maximum: 100000, unit: "1", source: "invented: numerical setting", description: "SLSQP iterations"}
          max_constraint_residual: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2, unit: "1", source: "invented: numerical setting", description: "largest constraint residual of a design (a design that misses it fails its rule)"}
      torque: {type: string, enum: [flexible, rigid], unit: "-", source: "erratum: Eq 5.10's rigid-body torques cannot cancel the vibration, see docs/errata.md", description: "flexible: inverse dynamics of the nominal flexible model along the designed acceleration; rigid: Eq 5.10 rigid-body torque only"}
      shapers:
        type: array
        minItems: 1
        items: {type: string, enum: [unshaped, zv, zvd, zvdd]}
        unit: "-"
        source: "5.3, 5.4"
        description: "shapers designed and simulated"
      robustness:
        type: object
        additionalProperties: false
        required: [freq_error_pct, damping]
        properties:
          freq_error_pct: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: -100, maximum: 100}, unit: "%", source: "5.3.2, 5.4.2", description: "plant frequencies (1 + e) times the design's"}
          damping: {type: array, minItems: 1, items: {type: number, minimum: 0, exclusiveMaximum: 1}, unit: "1", source: "5.3.2, 5.4.2", description: "plant modal damping ratios"}
      sweep:
        type: object
        description: "beyond the book: residual vibration maps over frequency error x damping, one job per chunk"
        additionalProperties: false
        required: [freq_error_pct, damping, chunks]
        properties:
          freq_error_pct:
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, exclusiveMinimum: -100, maximum: 100, unit: "%", source: "invented: study beyond the book (docs/shaping.md)", description: "lowest frequency error"}
              max: {type: number, exclusiveMinimum: -100, maximum: 100, unit: "%", source: "invented: study beyond the book (docs/shaping.md)", description: "highest frequency error"}
              n: {type: integer, minimum: 1, maximum: 1000, unit: "1", source: "invented: study beyond the book (docs/shaping.md)", description: "points from min to max"}
          damping:
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, exclusiveMinimum: -100, maximum: 100, unit: "1", source: "invented: study beyond the book (docs/shaping.md)", description: "lowest plant damping ratio"}
              max: {type: number, exclusiveMinimum: -100, maximum: 100, unit: "1", source: "invented: study beyond the book (docs/shaping.md)", description: "highest plant damping ratio"}
              n: {type: integer, minimum: 1, maximum: 1000, unit: "1", source: "invented: study beyond the book (docs/shaping.md)", description: "points from min to max"}
          chunks: {type: integer, minimum: 1, maximum: 1000, unit: "1", source: "invented: numerical setting", description: "jobs of the sweep (15 points of 4 shapers: ~1 s of CPU each with the compiled backend; raise it for a finer grid or a cluster)"}
      tradeoff:
        type: object
        additionalProperties: false
        required: [durations, shaper]
        properties:
          durations: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1000}, unit: "s", source: "invented: study beyond the book (docs/shaping.md)", description: "slew times of the trade-off study"}
          shaper: {type: string, enum: [unshaped, zv, zvd, zvdd], unit: "-", source: "invented: study beyond the book (docs/shaping.md)", description: "shaper of the trade-off study"}
      solver:
        type: object
        additionalProperties: false
        required: [rtol, atol, output_step]
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "1", source: "invented: numerical setting", description: "DOP853 relative tolerance"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "-", source: "invented: numerical setting", description: "DOP853 absolute tolerance, in the units of each state component"}
          output_step: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "s", source: "invented: numerical setting", description: "output step"}
          backend: {enum: [reference, fast], default: fast, unit: "-", source: "invented: implementation switch", description: "fast: compiled plant and integrator (flexsc.spacecraft.fast); reference: solve_ivp"}
  solar_wing:
    type: object
    description: "Spinning solar wing of book 2.3.3 / 3.2.2: a yoke (two arms and a cross bar, aluminium tubes) and three honeycomb panels in a row along x_s, the span and spin axis. The book does not give the geometry (Fig 3.8 is missing): `geometry` holds the calibrated values, pinned; `calibration.mode: refit` re-fits them, `none` uses a wing of your own as it is (docs/solar_wing.md)"
    additionalProperties: false
    required: [materials, geometry, mesh, calibration, modal]
    properties:
      materials:
        type: object
        additionalProperties: false
        required: [yoke, panel]
        properties:
          yoke:
            type: object
            additionalProperties: false
            required: [E, nu, rho]
            properties:
              E: {type: number, exclusiveMinimum: 0, unit: "Pa", source: "Table 3.7", description: "Young's modulus of the yoke tubes (aluminium alloy)"}
              nu: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, unit: "1", source: "Table 3.7", description: "Poisson's ratio of the yoke tubes"}
              rho: {type: number, exclusiveMinimum: 0, unit: "kg/m^3", source: "Table 3.7", description: "density of the yoke tubes"}
          panel:
            type: object
            additionalProperties: false
            required: [E, nu, rho]
            properties:
              E: {type: number, exclusiveMinimum: 0, unit: "Pa", source: "Table 3.7", description: "Young's modulus of the panels (Al honeycomb sandwich as an equivalent homogeneous plate)"}
              nu: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, unit: "1", source: "Table 3.7", description: "Poisson's ratio of the panels"}
              rho: {type: number, exclusiveMinimum: 0, unit: "kg/m^3", source: "Table 3.7", description: "density of the panels"}
      geometry:
        type: object
        additionalProperties: false
        required: [panel_length, panel_width, panel_thickness, nonstructural_mass, yoke_length,
                   yoke_root_half_spacing, yoke_tip_fraction, yoke_tube_radius, yoke_tube_wall,
                   joint_gap, joint_thickness, joint_nonstructural_mass]
        properties:
          panel_length: {type: number, exclusiveMinimum: 0, maximum: 50, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "each panel along x_s"}
          panel_width: {type: number, exclusiveMinimum: 0, maximum: 50, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "each panel along y_s"}
          panel_thickness: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "thickness of the equivalent homogeneous plate"}
          nonstructural_mass: {type: number, exclusiveMinimum: 0, maximum: 1000, unit: "kg/m^2", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "areal mass of cells and harness (mass, no stiffness)"}
          yoke_length: {type: number, exclusiveMinimum: 0, maximum: 50, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "hinge to the panels' root edge"}
          yoke_root_half_spacing: {type: number, exclusiveMinimum: 0, maximum: 25, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "arm root points at y = +-this (clamped)"}
          yoke_tip_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", source: "invented: layout (docs/solar_wing.md, Model)", description: "arm tips at y = +-fraction x panel_width/2"}
          yoke_tube_radius: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "outer radius of the yoke tubes"}
          yoke_tube_wall: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "wall thickness of the yoke tubes (< the radius)"}
          joint_gap: {type: number, exclusiveMinimum: 0, maximum: 5, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "width of the panel-to-panel joint strips"}
          joint_thickness: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "m", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "equivalent plate thickness of the joint strips"}
          joint_nonstructural_mass: {type: number, exclusiveMinimum: 0, maximum: 10000, unit: "kg/m^2", source: "invented: calibrated to Table 3.8 and 3.3.1 (Fig 3.8 is missing; docs/solar_wing.md)", description: "hinge mass on the joint strips"}
      drilling_factor: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", source: "invented: element penalty (docs/solar_wing.md, Model)", description: "drilling penalty in units of G t per unit area"}
      mesh:
        type: object
        additionalProperties: false
        required: [n_span, n_width_inner, n_width_outer, n_arm]
        properties:
          n_span: {type: integer, minimum: 2, maximum: 200, unit: "1", source: "invented: mesh size (docs/solar_wing.md, mesh convergence)", description: "plate elements along x_s per panel (fewer than 2 cannot resolve six modes)"}
          n_width_inner: {type: integer, minimum: 2, maximum: 200, unit: "1", source: "invented: mesh size (docs/solar_wing.md, mesh convergence)", description: "plate elements across, between the arm tips (even)"}
          n_width_outer: {type: integer, minimum: 0, maximum: 100, unit: "1", source: "invented: mesh size (docs/solar_wing.md, mesh convergence)", description: "plate elements across each strip outside the arm tips (unused when yoke_tip_fraction = 1)"}
          n_arm: {type: integer, minimum: 1, maximum: 200, unit: "1", source: "invented: mesh size (docs/solar_wing.md, mesh convergence)", description: "beam elements per yoke arm"}
      calibration:
        type: object
        additionalProperties: false
        required: [mode, tolerance_frequency, tolerance_mass, max_evaluations, free, bounds, targets]
        properties:
          mode: {type: string, enum: [verify, refit, none], unit: "-", source: "invented: workflow switch (docs/solar_wing.md, Your own wing)", description: "verify: check the configured geometry against the targets (a miss fails wing_calibration); refit: re-fit the free parameters to the targets (least squares), then check; none: use the configured geometry as it is, not checked (your own wing)"}
          tolerance_frequency: {type: number, exclusiveMinimum: 0, maximum: 0.5, unit: "1", source: "invented: calibration acceptance", description: "relative tolerance of each target mode"}
          tolerance_mass: {type: number, exclusiveMinimum: 0, maximum: 0.5, unit: "1", source: "invented: calibration acceptance", description: "relative tolerance of the mass and of each hinge inertia"}
          max_evaluations: {type: integer, minimum: 1, maximum: 100000, unit: "1", source: "invented: optimiser budget", description: "least-squares steps (each Jacobian costs len(free) more)"}
          free:
            type: array
            minItems: 1
            items: {type: string, enum: [panel_length, panel_width, panel_thickness, nonstructural_mass,
                                         yoke_length, yoke_root_half_spacing, yoke_tip_fraction,
                                         yoke_tube_radius, yoke_tube_wall, joint_gap, joint_thickness,
                                         joint_nonstructural_mass]}
            unit: "-"
            source: "invented: the calibrated parameters (docs/solar_wing.md)"
            description: "geometry parameters the re-fit varies"
          bounds:
            type: object
            description: "[lower, upper] of each free parameter of the re-fit, in the parameter's unit"
            additionalProperties: &bound
              type: array
              minItems: 2
              maxItems: 2
              items: {type: number, exclusiveMinimum: 0}
            properties:
              panel_length: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.panel_length"}
              panel_width: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.panel_width"}
              panel_thickness: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.panel_thickness"}
              nonstructural_mass: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "kg/m^2", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.nonstructural_mass"}
              yoke_length: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.yoke_length"}
              yoke_root_half_spacing: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.yoke_root_half_spacing"}
              yoke_tip_fraction: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "1", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.yoke_tip_fraction"}
              yoke_tube_radius: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.yoke_tube_radius"}
              yoke_tube_wall: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.yoke_tube_wall"}
              joint_gap: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.joint_gap"}
              joint_thickness: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "m", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.joint_thickness"}
              joint_nonstructural_mass: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, unit: "kg/m^2", source: "invented: search box of the re-fit", description: "[lower, upper] of geometry.joint_nonstructural_mass"}
          targets:
            type: object
            additionalProperties: false
            required: [mass_kg, hinge_inertia_kg_m2, modes]
            properties:
              mass_kg: {type: number, exclusiveMinimum: 0, unit: "kg", source: "3.3.1", description: "wing mass"}
              hinge_inertia_kg_m2:
                type: array
                minItems: 3
                maxItems: 3
                items: {type: number, exclusiveMinimum: 0, description: "kg m^2, > 0"}
                unit: "kg m^2"
                source: "3.3.1"
                description: "wing inertia about its hinge, wing axes (xx, yy, zz)"
              modes:
                type: array
                minItems: 1
                items:
                  type: object
                  additionalProperties: false
                  required: [description, frequency_hz]
                  properties:
                    description: {type: string, pattern: "^[0-9]+(st|nd|rd|th) (out-of-plane bending|in-plane bending|in plane bending|torsion|in-plane extension)$", unit: "-", source: "Table 3.8", description: "mode type as the book names it (the order of the types is checked)"}
                    frequency_hz: {type: number, exclusiveMinimum: 0, unit: "Hz", source: "Table 3.8", description: "cantilever frequency"}
      modal:
        type: object
        additionalProperties: false
        required: [n_modes, spin]
        properties:
          n_modes: {type: integer, minimum: 6, maximum: 100, unit: "1", source: "Table 3.8 (ten modes)", description: "cantilever modes, and mode pairs per spin speed"}
          tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, unit: "1", source: "invented: numerical setting", description: "ARPACK tolerance of the sweep (overrides modal_solver.tol; the Rayleigh-quotient refinement brings f to ~1e-9)"}
          spin:
            type: object
            description: "the sweep over Omega* = Omega / omega_1,0 (Eq 3.3)"
            additionalProperties: false
            required: [omega_star_max, n_points]
            properties:
              omega_star_max: {type: number, minimum: 0, maximum: 5, unit: "1", source: "3.2.2.2, Eq 3.3", description: "largest Omega* of the sweep (from 0)"}
              n_points: {type: integer, minimum: 1, maximum: 10000, unit: "1", source: "invented: sweep resolution", description: "grid points of the sweep"}
              extra_points:
                type: array
                items: {type: number, minimum: 0, maximum: 5, description: "Omega*, 0..5"}
                unit: "1"
                source: "3.2.2.2"
                description: "the book's anchor speeds Omega*, added to the grid"
      figures:
        type: object
        additionalProperties: false
        properties:
          n_modes: {type: integer, minimum: 1, maximum: 100, unit: "1", source: "Figs 3.13-3.15", description: "modes drawn"}
  shaping_study:
    type: object
    description: "Study beyond the book: ZV against ZVD against ZVDD robustness (5.4.2) with one cause of the unreproduced ordering removed per variant (flexsc.stages.shaping.robustness_variant); its own section so that the shaping rules' params stay unchanged. book_setting is the default workflow's setting (three of six modes shaped, nominal torque), taken from results/sim/slew_<shaper>.h5 without a re-run (docs/shaping.md, Gaps closed)"
    additionalProperties: false
    required: [enabled, variants, shapers, freq_error_pct]
    properties:
      enabled: {type: boolean, unit: "-", source: "invented: workflow switch", description: "false: not built by `rule all`"}
      variants: {type: array, minItems: 1, items: {enum: [book_setting, three_modes, all_modes_shaped, tracking_torque, three_modes_tracking]}, unit: "-", source: "invented: study beyond the book (docs/shaping.md, Gaps closed)", description: "variants run (book_setting comes from the slews)"}
      shapers: {type: array, minItems: 1, items: {enum: [zv, zvd, zvdd]}, unit: "-", source: "5.4.2", description: "shapers compared"}
      freq_error_pct: {type: array, minItems: 1, items: {type: number, minimum: -50, maximum: 50}, unit: "%", source: "5.4.2", description: "plant frequencies (1 + e) times the design's (no damping)"}
  solar_wing_study:
    type: object
    description: "Study beyond the book: can the calibrated layout reach Table 3.8 modes 7-10? Its own section, so that the wing rules' params (the whole `solar_wing` section) stay unchanged (docs/solar_wing.md, Gaps closed)"
    additionalProperties: false
    required: [enabled, n_modes, step, trust, mesh, max_evaluations]
    properties:
      enabled: {type: boolean, unit: "-", source: "invented: workflow switch", description: "false: not built by `rule all`"}
      n_modes: {type: integer, minimum: 10, maximum: 60, unit: "1", source: "invented: study setting (docs/solar_wing.md, Gaps closed)", description: "cantilever modes computed for the type matching"}
      step: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: "1", source: "invented: numerical setting", description: "relative step of the sensitivities d r / d ln p"}
      trust: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 5}, unit: "1", source: "invented: study setting (docs/solar_wing.md, Gaps closed)", description: "|d ln p| limits of the linearised trade-off"}
      mesh:
        type: object
        additionalProperties: false
        required: [n_span, n_width_inner, n_arm]
        properties:
          n_span: {type: integer, minimum: 2, maximum: 48, unit: "1", source: "invented: coarse mesh of the 10-mode re-fit", description: "plate elements along x_s per panel"}
          n_width_inner: {type: integer, minimum: 2, maximum: 48, multipleOf: 2, unit: "1", source: "invented: coarse mesh of the 10-mode re-fit", description: "plate elements across, between the arm tips (even)"}
          n_arm: {type: integer, minimum: 1, maximum: 64, unit: "1", source: "invented: coarse mesh of the 10-mode re-fit", description: "beam elements per yoke arm"}
      max_evaluations: {type: integer, minimum: 1, maximum: 1000, unit: "1", source: "invented: optimiser budget", description: "least-squares steps of the 10-mode re-fit"}
  spacecraft:
    type: object
    description: "Spacecraft with two rotating wings (book 2.4, 3.3): a platform with two solar wings hinged at +r_os and -r_os, each turning about its x_s axis (parallel to the body x axis) by the prescribed angle gamma(t). Frames and signs: docs/spacecraft.md"
    additionalProperties: false
    required: [parameter_set, platform_inertia, wing, damping_ratio, book, fe, gamma_grid_deg,
               frequency_angles_deg, n_system_modes, bode, simulation]
    properties:
      parameter_set: {type: string, enum: [book, fe], unit: "-", source: "3.3.1; erratum (Eq 3.4's constant part): see docs/errata.md", description: "the set the simulations and later stages use: book (Eq 3.4, 3.5, Table 3.8 as printed) or fe (the FE wings of results/modal/solar_wing.h5)"}
      platform_inertia:
        type: array
        minItems: 3
        maxItems: 3
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7, description: "kg m^2, (0, 1e7]"}
        unit: "kg m^2"
        source: "3.3.1"
        description: "platform about o, body axes (diagonal)"
      wing:
        type: object
        additionalProperties: false
        required: [hinge_inertia, r_os]
        properties:
          hinge_inertia:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7, description: "kg m^2, (0, 1e7]"}
            unit: "kg m^2"
            source: "3.3.1"
            description: "each wing about its hinge, wing axes (diagonal)"
          r_os:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: number, minimum: -100, maximum: 100, description: "m, [-100, 100]"}
            unit: "m"
            source: "3.3.1"
            description: "hinge of wing 1 (wing 2 at -r_os, mirrored)"
      damping_ratio: {type: number, minimum: 0, maximum: 1, unit: "1", source: "3.3.1", description: "modal damping of the wing modes (book: zero)"}
      book:
        type: object
        description: "the printed parameter set (Eq 3.4, 3.5, Table 3.8)"
        additionalProperties: false
        required: [J_gamma0, D_gamma0, frequency_hz, mode_types, tip_modal_displacement]
        properties:
          J_gamma0:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: array, minItems: 3, maxItems: 3, items: {type: number}}
            unit: "kg m^2"
            source: "Eq 3.4"
            description: "inertia of the spacecraft at gamma = 0"
          D_gamma0:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: array, minItems: 1, maxItems: 50, items: {type: number}}
            unit: "kg^0.5 m"
            source: "Eq 3.5"
            description: "coupling matrix at gamma = 0 (rows x, y, z; one column per mode)"
          frequency_hz:
            type: array
            minItems: 1
            maxItems: 50
            items: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "Hz, (0, 1000]"}
            unit: "Hz"
            source: "Table 3.8"
            description: "cantilever frequencies of the modes"
          mode_types:
            type: array
            items: {type: string, enum: [out_of_plane, in_plane, torsion, other]}
            unit: "-"
            source: "Table 3.8"
            description: "type of each mode"
          tip_modal_displacement:
            type: array
            items: {type: number, minimum: -100, maximum: 100, description: "m kg^-0.5, [-100, 100]"}
            unit: "m kg^-0.5"
            source: "invented: the print has no mode shapes; a uniform cantilever has |phi(L)| = 2/sqrt(m) per wing, so 2/sqrt(2 m) for the two-wing out-of-plane coordinates (docs/spacecraft.md)"
            description: "z_s displacement of wing 1's tip per modal coordinate"
          tip_modal_displacement_y:
            type: array
            items: {type: number, minimum: -100, maximum: 100, description: "m kg^-0.5, [-100, 100]"}
            unit: "m kg^-0.5"
            source: "invented: as tip_modal_displacement, for the in-plane mode"
            description: "y_s displacement of wing 1's tip per modal coordinate"
      fe:
        type: object
        additionalProperties: false
        required: [enabled, n_modes]
        properties:
          enabled: {type: boolean, unit: "-", source: "invented: workflow switch", description: "build the fe set (needs results/modal/solar_wing.h5 of the solar-wing stage)"}
          n_modes: {type: integer, minimum: 1, maximum: 50, unit: "1", source: "Table 3.8 (six modes)", description: "cantilever modes per wing (2 n coordinates for the two wings)"}
      gamma_grid_deg:
        type: object
        description: "grid of wing angles of the system artefacts"
        additionalProperties: false
        required: [start, stop, step]
        properties:
          start: {type: number, minimum: -360, maximum: 360, unit: "deg", source: "invented: grid of the system artefacts (Figs 3.17, 3.18)", description: "first wing angle"}
          stop: {type: number, minimum: -360, maximum: 720, unit: "deg", source: "invented: grid of the system artefacts (Figs 3.17, 3.18)", description: "last wing angle"}
          step: {type: number, exclusiveMinimum: 0, maximum: 90, unit: "deg", source: "invented: grid of the system artefacts (Figs 3.17, 3.18)", description: "step of the grid"}
      frequency_angles_deg:
        type: array
        minItems: 1
        items: {type: number, minimum: -360, maximum: 360, description: "deg, [-360, 360]"}
        unit: "deg"
        source: "Table 3.9, Fig 3.20"
        description: "wing angles of the frequency table and of the frequency responses"
      n_system_modes: {type: integer, minimum: 1, maximum: 100, unit: "1", source: "Table 3.9", description: "elastic modes reported"}
      bode:
        type: object
        additionalProperties: false
        required: [f_min_hz, f_max_hz, n_points]
        properties:
          f_min_hz: {type: number, exclusiveMinimum: 0, maximum: 1000, unit: "Hz", source: "Fig 3.20", description: "lowest frequency of the responses"}
          f_max_hz: {type: number, exclusiveMinimum: 0, maximum: 10000, unit: "Hz", source: "Fig 3.20", description: "highest frequency of the responses"}
          n_points: {type: integer, minimum: 10, maximum: 100000, unit: "1", source: "invented: plot resolution", description: "frequencies (log-spaced)"}
      simulation:
        type: object
        description: "zero-input responses (3.3.4, Figs 3.21-3.28)"
        additionalProperties: false
        required: [wing_rates_dps, gamma0_deg, duration, output_step, method, rtol, atol,
                   momentum_rtols, initial]
        properties:
          wing_rates_dps:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 360, description: "deg/s, (0, 360]"}
            unit: "deg/s"
            source: "3.3.4"
            description: "constant wing rates, one run each"
          gamma0_deg: {type: number, minimum: -360, maximum: 360, unit: "deg", source: "3.3.4", description: "wing angle at t = 0"}
          duration: {type: number, exclusiveMinimum: 0, maximum: 100000, unit: "s", source: "3.3.4", description: "simulated time"}
          output_step: {type: number, exclusiveMinimum: 0, maximum: 1000, unit: "s", source: "invented: sampling of the stored histories", description: "output step"}
          method: {type: string, enum: [RK45, DOP853, Radau, BDF, LSODA], unit: "-", source: "invented: integrator", description: "scipy.integrate.solve_ivp method"}
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, unit: "1", source: "invented: numerical setting", description: "relative tolerance"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, unit: "-", source: "invented: numerical setting", description: "absolute tolerance, in the units of each state component"}
          backend: {enum: [reference, fast], default: fast, unit: "-", source: "invented: implementation switch", description: "fast: compiled right-hand side and DOP853 (flexsc.spacecraft.fast, DOP853 only); reference: scipy solve_ivp"}
          momentum_rtols:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, description: "1, (0, 1e-4]"}
            unit: "1"
            source: "invented: study of the momentum drift (docs/spacecraft.md)"
            description: "tolerances of the momentum-drift table"
          initial:
            type: object
            additionalProperties: false
            required: [tip_deflection, direction, wing_pattern, attitude_quaternion, angular_velocity]
            properties:
              tip_deflection: {type: number, minimum: -10, maximum: 10, unit: "m", source: "3.3.4", description: "quasi-static deflection of the panel's free end (point A)"}
              direction: {type: string, enum: [x, y, z], unit: "-", source: "3.3.4", description: "wing axis of the deflection (z: out of plane)"}
              wing_pattern: {type: string, enum: [antisymmetric, symmetric, single], unit: "-", source: "invented: 3.3.4 deflects 'the solar panel' without saying how the two wings move", description: "antisymmetric (the shape that couples with the attitude), symmetric, or single (fe set: the second wing undeflected)"}
              attitude_quaternion:
                type: array
                minItems: 4
                maxItems: 4
                items: {type: number, minimum: -1, maximum: 1, description: "unit quaternion, scalar first"}
                unit: "1"
                source: "3.3.4 (zero initial attitude)"
              angular_velocity:
                type: array
                minItems: 3
                maxItems: 3
                items: {type: number, minimum: -10, maximum: 10, description: "rad/s, [-10, 10]"}
                unit: "rad/s"
                source: "3.3.4"
                description: "initial angular velocity, body axes"
  smart_beam:
    type: object
    description: "Spinning smart beam and its vibration control (book 2.3.2, 4.2-4.4). The host beam is an entry of beams, the Example III beam of Table 3.1 (corrected mass) by default (docs/smart_beam.md)"
    additionalProperties: false
    required: [beam, n_elements, patch, voltage_limit, patches, modal, lqr, saturated, smc, ppf, ramp, sim]
    properties:
      beam: {type: string, unit: "-", source: "4.2.3 (Table 3.1, Example III)", description: "name of the host beam in beams (its section properties and length; torsion must be modelled: GJ and I_s given)"}
      n_elements: {type: integer, minimum: 2, maximum: 500, unit: "1", source: "4.2.3.1 (fifty elements)", description: "finite elements"}
      patch:
        type: object
        description: "the PZT patches (4.2.3.1, Table 4.1)"
        additionalProperties: false
        required: [length, width, thickness, E, rho, e31, eps33, surface_distance]
        properties:
          length: {type: number, exclusiveMinimum: 0, maximum: 10, unit: "m", source: "4.2.3.1", description: "patch length along the beam (54 mm)"}
          width: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "m", source: "4.2.3.1", description: "patch width (20 mm)"}
          thickness: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: "m", source: "4.2.3.1", description: "patch thickness (1 mm)"}
          E: {type: number, exclusiveMinimum: 0, unit: "Pa", source: "Table 4.1", description: "Young's modulus"}
          rho: {type: number, exclusiveMinimum: 0, unit: "kg/m^3", source: "Table 4.1", description: "density"}
          e31: {type: number, unit: "C/m^2", source: "Table 4.1", description: "piezoelectric stress constant"}
          d31: {type: number, unit: "m/V", source: "Table 4.1", description: "piezoelectric strain constant (not used by the model)"}
          eps33: {type: number, exclusiveMinimum: 0, unit: "F/m", source: "invented: not in Table 4.1; typical PZT, 1700 eps0 (docs/smart_beam.md, deviation 9)", description: "permittivity"}
          max_field: {type: number, exclusiveMinimum: 0, unit: "V/m", source: "Table 4.1", description: "largest electric field"}
          surface_distance: {type: number, minimum: 0, maximum: 1, unit: "m", source: "invented: e_y/2 of the slit tube (docs/smart_beam.md, deviation 9)", description: "neutral axis to the bonded surface"}
      voltage_limit: {type: number, unit: "V", source: "4.2.3.2; Eq 4.18-4.19", description: "actuator saturation +-voltage_limit (> 0, checked at parse time)"}
      patches:
        type: array
        minItems: 2
        items:
          type: object
          additionalProperties: false
          required: [name, role, face, x_start]
          properties:
            name: {type: string, unit: "-", source: "invented: the book prints no patch layout (docs/smart_beam.md, deviation 2)", description: "patch name (the controllers refer to it)"}
            role: {type: string, enum: [actuator, sensor], unit: "-", source: "invented: the book prints no patch layout (docs/smart_beam.md, deviation 2)", description: "actuator or sensor"}
            face: {type: string, enum: [y, z], unit: "-", source: "invented: the book prints no patch layout (docs/smart_beam.md, deviation 2)", description: "face the patch sits on: y or z"}
            side: {type: integer, enum: [-1, 1], default: 1, unit: "-", source: "invented: the book prints no patch layout (docs/smart_beam.md, deviation 2)", description: "side of that face: +1 or -1"}
            x_start: {type: number, unit: "m", source: "invented: the book prints no patch layout (docs/smart_beam.md, deviation 2)", description: "root-side edge of the patch from the root (the patch must fit on the beam)"}
      modal:
        type: object
        additionalProperties: false
        required: [Omega, n_pairs]
        properties:
          Omega: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 1000}, unit: "rad/s", source: "4.2.3, 4.3.2", description: "spin speeds of the stored reduced models (0, 0.6 pi, pi, 1.2 pi)"}
          n_pairs: {type: integer, minimum: 1, maximum: 50, unit: "1", source: "invented: model size", description: "complex mode pairs stored per speed"}
      lqr:
        type: object
        description: "complex-mode LQR (4.2.1, Theorem 4.1), the multi-input case of 4.2.3.2"
        additionalProperties: false
        required: [Omega, n_pairs, actuators, q_energy, r]
        properties:
          Omega: {type: number, minimum: 0, maximum: 1000, unit: "rad/s", source: "invented: 4.2.3 prints no spin speed", description: "design spin speed"}
          n_pairs: {type: integer, minimum: 1, maximum: 50, unit: "1", source: "4.2.3.2", description: "modes kept (the first two)"}
          actuators: {type: array, minItems: 1, items: {type: string}, unit: "-", source: "4.2.3.2", description: "actuator patches (the root y and z patches)"}
          q_energy: {type: number, exclusiveMinimum: 0, unit: "1/J", source: "invented: 4.2.1 gives the weights' form, not their values", description: "weight on 2 x the mechanical energy"}
          r: {type: number, exclusiveMinimum: 0, unit: "1/V^2", source: "invented: 4.2.1 gives the weights' form, not their values", description: "weight on the voltages"}
      saturated:
        type: object
        description: "low-gain, nested and gain-scheduled control under saturation (4.2.2-4.2.3.2, Figs 4.2-4.4)"
        additionalProperties: false
        required: [Omega, n_pairs, actuators, x0, x0_scale, N, eps_ratio, alpha_max, t_end, dt, rtol, atol,
                   settle_fraction]
        properties:
          Omega: {type: number, minimum: 0, maximum: 1000, unit: "rad/s", source: "invented: 4.2.3 prints no spin speed", description: "spin speed"}
          n_pairs: {type: integer, minimum: 1, maximum: 50, unit: "1", source: "4.2.3.2", description: "modes kept (the first two)"}
          actuators: {type: array, minItems: 1, items: {type: string}, unit: "-", source: "4.2.3.2", description: "actuator patches (the root y and z patches)"}
          x0: {type: array, minItems: 1, items: {type: array, minItems: 2, maxItems: 2, items: {type: number}}, unit: "1", source: "4.2.3.2", description: "initial modal coordinates (re, im): 1+i, 1-i"}
          x0_scale: {type: number, exclusiveMinimum: 0, unit: "1", source: "invented: the book's modal normalisation is unknown (docs/smart_beam.md, deviation 7)", description: "scale of x0 (modes normalised to max |q| = 1)"}
          N: {type: integer, minimum: 0, maximum: 10, unit: "1", source: "4.2.3.2 (Cases II, III)", description: "nested levels beyond the low-gain one"}
          eps_ratio: {type: number, exclusiveMinimum: 1, unit: "1", source: "invented: Lemma 4.2 leaves the spacing of the levels free", description: "eps_{i+1} / eps_i"}
          alpha_max: {type: number, minimum: 0, unit: "1", source: "invented: cap of the gain schedule (docs/smart_beam.md, deviation 7)", description: "upper end of the search for each level's alpha cap"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000, unit: "s", source: "Figs 4.2-4.4", description: "simulated time"}
          dt: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "s", source: "invented: output step", description: "output step and level-switch check"}
          rtol: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: "1", source: "invented: numerical setting", description: "solve_ivp relative tolerance (Case III)"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: "1", source: "invented: numerical setting", description: "solve_ivp absolute tolerance, relative to x0_scale"}
          settle_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, unit: "1", source: "invented: settling measure", description: "settling: tip envelope below this fraction of its peak"}
      smc:
        type: object
        description: "sliding-mode control against LQR, both saturated (4.4; 4.4.4 is missing from the text); model and x0 of `saturated`"
        additionalProperties: false
        required: [sliding_poles, k, Phi, lam, lqr_q_energy, lqr_r, t_end]
        properties:
          sliding_poles: {type: array, minItems: 1, items: {type: number, exclusiveMaximum: 0}, unit: "1/s", source: "invented: the 4.4.4 results are missing (docs/smart_beam.md)", description: "eigenvalues of the sliding dynamics"}
          k: {type: number, minimum: 0, unit: "-", source: "invented: the 4.4.4 results are missing", description: "reaching gain, in modal units per s"}
          Phi: {type: number, exclusiveMinimum: 0, unit: "-", source: "invented: the 4.4.4 results are missing", description: "boundary layer of sat(sigma / Phi), in modal units"}
          lam: {type: number, minimum: 0, unit: "1/s", source: "invented: the 4.4.4 results are missing", description: "linear reaching term"}
          lqr_q_energy: {type: number, exclusiveMinimum: 0, unit: "1/J", source: "invented: as lqr.q_energy", description: "LQR compared with: weight on 2 x the energy"}
          lqr_r: {type: number, exclusiveMinimum: 0, unit: "1/V^2", source: "invented: as lqr.r", description: "LQR compared with: weight on the voltages"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000, unit: "s", source: "invented: simulated time", description: "simulated time"}
      ppf:
        type: object
        description: "gain-scheduled PPF (4.3)"
        additionalProperties: false
        required: [Omega_book, Omega_if_divergent, n_filters, pairs, n_pairs, spillover_pairs, zeta_structure, zeta_c,
                   q_energy, r_rel, log10_gain_bounds, de]
        properties:
          Omega_book: {type: number, minimum: 0, maximum: 1000, unit: "rad/s", source: "4.3.2", description: "the book's spin speed, 1.2 pi"}
          Omega_if_divergent: {type: number, minimum: 0, maximum: 1000, unit: "rad/s", source: "erratum: 1.2 pi rad/s is past the critical speed, see docs/errata.md", description: "spin speed used when Omega_book is past the critical speed (below it)"}
          n_filters: {type: integer, minimum: 1, maximum: 20, unit: "1", source: "4.3.2", description: "controlled modes (one filter each)"}
          pairs:
            type: array
            minItems: 1
            items: {type: array, minItems: 2, maxItems: 2, items: {type: string}}
            unit: "-"
            source: "invented: the book prints no patch layout (docs/smart_beam.md, deviation 3)"
            description: "[actuator, sensor] patch names of filter j (tuned to mode j)"
          n_pairs: {type: integer, minimum: 1, maximum: 50, unit: "1", source: "invented: model size", description: "complex mode pairs of the design and simulation model (>= n_filters)"}
          spillover_pairs: {type: integer, minimum: 1, maximum: 50, unit: "1", source: "invented: spillover check", description: "mode pairs of the model of the spillover check"}
          zeta_structure: {type: number, minimum: 0, maximum: 1, unit: "1", source: "4.3.2", description: "structural modal damping"}
          zeta_c: {type: number, exclusiveMinimum: 0, maximum: 5, unit: "1", source: "4.3.2", description: "compensator damping ratio (the book's C_c = omega_i)"}
          q_energy: {type: number, exclusiveMinimum: 0, unit: "1/J", source: "Eq 4.60; invented: value", description: "state weight on 2 x the mechanical energy"}
          r_rel: {type: number, exclusiveMinimum: 0, unit: "1", source: "invented: sets the voltage level (docs/smart_beam.md, deviation 4)", description: "voltage weight r = r_rel / voltage_limit^2"}
          log10_gain_bounds: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: -10, maximum: 10}, unit: "1", source: "invented: search range", description: "search range of log10 G_i (G in V/V)"}
          tune_to:
            enum: [bare, patched]
            unit: "-"
            source: "4.3.2: the printed K_c at rest are omega_i^2 of the bare Example III beam (Table 3.4, Omega* = 0) to 0.03 %"
            description: "the modes the PPF filters are tuned to (K_c = omega_i^2, C_c = 2 zeta_c omega_i) at every speed: bare: the host beam without its patches (the book's reading); patched: the design model, beam with its patches (also what flexsc.stages.smart_beam uses when the key is absent)"
          damping_model:
            enum: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]
            unit: "-"
            source: "invented: the book does not say how its 0.005 enters (docs/smart_beam.md, Gaps closed, item 1)"
            description: "how zeta_structure enters: complex_rate: a decay rate of 0.005 1/s on every spinning mode; nonspinning: modal damping of the non-spinning modes (also what flexsc.stages.smart_beam uses when the key is absent); complex_reduced, complex_full, complex_rate_full: see flexsc.structures.smart_beam.DAMPING_MODELS"
          de:
            type: object
            description: "differential evolution of the gains"
            additionalProperties: false
            required: [seed, popsize, maxiter, tol]
            properties:
              seed: {type: integer, minimum: 0, unit: "-", source: "invented: seed", description: "seed of the differential evolution"}
              popsize: {type: integer, minimum: 2, maximum: 1000, unit: "1", source: "invented: optimiser setting", description: "population size"}
              maxiter: {type: integer, minimum: 1, maximum: 100000, unit: "1", source: "invented: optimiser setting", description: "generations"}
              tol: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "1", source: "invented: optimiser setting", description: "relative tolerance of the convergence test"}
              criterion: {enum: [auto, complex], default: auto, unit: "-", source: "invented: implementation switch (docs/smart_beam.md, Speed)", description: "auto: the cost on the balanced real closed loop (4x cheaper, exact to 1e-14); complex: the complex-mode cost"}
      ramp:
        type: object
        description: "spin ramp with invariable and scheduled PPF (4.3.2.3, Fig 4.7)"
        additionalProperties: false
        required: [Omega_end, t_ramp, t_end, dt_out, tip_w0, n_basis, schedule_Omega, settle_fraction, rtol, atol]
        properties:
          Omega_end: {type: number, minimum: 0, maximum: 1000, unit: "rad/s", source: "4.3.2.3", description: "spin speed at the end of the ramp (pi)"}
          t_ramp: {type: number, exclusiveMinimum: 0, unit: "s", source: "invented: 4.3.2.3 gives no ramp time; the time axis of Fig 4.7 (50 s)", description: "duration of the linear ramp 0 -> Omega_end"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000, unit: "s", source: "Fig 4.7", description: "simulated time"}
          dt_out: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "s", source: "invented: output step", description: "output step"}
          tip_w0: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "m", source: "invented: 4.3.2.3 gives no value; the z axis of Fig 4.7 (+-20 mm)", description: "initial static z tip displacement"}
          n_basis: {type: integer, minimum: 1, maximum: 200, unit: "1", source: "invented: model size", description: "real non-spinning modes of the fixed reduced basis"}
          schedule_Omega: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 1000}, unit: "rad/s", source: "invented: design grid of the scheduled PPF of 4.3.2.3", description: "spin speeds of the PPF designs"}
          settle_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, unit: "1", source: "invented: settling measure", description: "settling: |tip| below this fraction of its peak"}
          rtol: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: "1", source: "invented: numerical setting", description: "solve_ivp relative tolerance"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 0.1, unit: "1", source: "invented: numerical setting", description: "solve_ivp absolute tolerance, relative to tip_w0"}
          backend: {enum: [fast, reference], default: fast, unit: "-", source: "invented: implementation switch", description: "fast: compiled RK45 and exponential midpoint (flexsc.structures.spin_ramp_fast); reference: solve_ivp and scipy expm"}
      sim:
        type: object
        description: "4.3.2 simulations (exact discretisation)"
        additionalProperties: false
        required: [dt, t_end, envelope_window, impulse, random]
        properties:
          dt: {type: number, exclusiveMinimum: 0, maximum: 1, unit: "s", source: "invented: step", description: "step (zero-order hold of the load)"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000, unit: "s", source: "4.3.2.1", description: "simulated time (the book's 'after 50 s')"}
          envelope_window: {type: number, exclusiveMinimum: 0, unit: "s", source: "invented: measure of the envelope", description: "window of the envelope at t_end"}
          impulse:
            type: object
            additionalProperties: false
            required: [amplitude, duration]
            properties:
              amplitude: {type: number, unit: "N", source: "4.3.2.1", description: "impulse force at the tip, z direction"}
              duration: {type: number, exclusiveMinimum: 0, unit: "s", source: "4.3.2.1", description: "impulse duration"}
          random:
            type: object
            additionalProperties: false
            required: [amplitude, seed]
            properties:
              amplitude: {type: number, minimum: 0, unit: "N", source: "4.3.2.2; invented: read as the standard deviation (docs/smart_beam.md, deviation 6)", description: "standard deviation of the Gaussian tip load, held over dt"}
              seed: {type: integer, minimum: 0, unit: "-", source: "invented: seed", description: "seed of the random load"}
      studies:
        type: object
        description: "study beyond the book: evidence tables of the 4.3.2 gaps (new outputs only; the defaults above are untouched; docs/smart_beam.md, Gaps closed)"
        additionalProperties: false
        required: [enabled, damping_models, random, ramp, design_speed]
        properties:
          enabled: {type: boolean, unit: "-", source: "invented: workflow switch", description: "false: not built by `rule all` (e.g. a reduced test config)"}
          damping_models: {type: array, minItems: 1, items: {enum: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]}, unit: "-", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "damping models of the open-loop decay table (4.3.2.1)"}
          random:
            type: object
            description: "4.3.2.2 readings: load bandwidth, direction, measure"
            additionalProperties: false
            required: [damping_models, seeds, directions, band_limit_factor, transient]
            properties:
              damping_models: {type: array, minItems: 1, items: {enum: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]}, unit: "-", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "damping models compared"}
              seeds: {type: array, minItems: 1, items: {type: integer, minimum: 0}, unit: "-", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "seeds of the random loads (the tables give their mean)"}
              directions: {type: array, minItems: 1, items: {enum: [y, z, yz]}, unit: "-", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "tip load along z (the book's), y, or both (independent streams)"}
              band_limit_factor: {type: number, exclusiveMinimum: 0, maximum: 100, unit: "1", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "band-limited load: Butterworth low-pass at this x the highest filter frequency"}
              transient: {type: number, minimum: 0, unit: "s", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "start of the 'after the transient' measures (below sim.t_end)"}
          ramp:
            type: object
            description: "4.3.2.3: invariable against scheduled PPF over ramp durations and filter damping"
            additionalProperties: false
            required: [damping_models, zeta_c, t_ramp, substeps]
            properties:
              damping_models: {type: array, minItems: 1, items: {enum: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]}, unit: "-", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "damping models compared"}
              zeta_c: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 5}, unit: "1", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "compensator damping ratios"}
              t_ramp: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, unit: "s", source: "invented: study beyond the book (docs/smart_beam.md, Gaps closed)", description: "ramp durations 0 -> ramp.Omega_end"}
              substeps: {type: integer, minimum: 1, maximum: 100, unit: "1", source: "invented: numerical setting", description: "exponential-midpoint steps per ramp.dt_out"}
          design_speed:
            type: object
            description: "4.3.2: the readings of the beam tried against the book's 1.2 pi rad/s frequency vector, and the book's printed compensator run on this model"
            additionalProperties: false
            required: [readings, gain_scales]
            properties:
              readings: {type: array, minItems: 1, items: {enum: [bare, patched, printed_mass, patch_mass_only, patch_stiffness_only, patch_offset_2x, I_s_centroid, e_along_z, swapped_EI, mesh_10, mesh_20]}, unit: "-", source: "4.3.2, Table 3.1 Example III; invented: the readings tried (flexsc.stages.smart_beam_errata.READINGS)", description: "readings of the beam whose critical speed and frequencies at 1.2 pi rad/s are tabulated (must include the ppf.tune_to one)"}
              gain_scales: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1000}, unit: "1", source: "invented: the unprinted sensor/amplifier scaling of the book's G (4.3.2)", description: "common factors applied to the book's printed design-speed G when run on this model"}
  beams:
    type: object
    description: "Spinning beams of book 3.2.1, one entry per beam: Table 3.1's Examples I-III and the symmetric beam of Table 3.2 (Banerjee & Su 2004). The corrected values are the defaults; `printed` holds what the book prints, used instead with `values: printed` (docs/spinning_beam.md, Deviations; docs/errata.md)"
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/beam"}
  modal_cases:
    type: object
    description: "Modal cases of book 3.2.1: a beam, a warping model and a sweep over the spin speed (docs/spinning_beam.md)"
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [beam, warping, root_warping, n_pairs, spin]
      properties:
        beam: {type: string, unit: "-", source: "3.2.1", description: "name of a beam under `beams`"}
        warping: {type: boolean, unit: "-", source: "Table 3.3", description: "true: the warping rigidity EGamma in the stiffness; false: EGamma = 0 (Table 3.3 'without warping')"}
        root_warping: {type: string, enum: [clamped, free], unit: "-", source: "Table 3.3; erratum ('without warping' keeps the root warping restrained): see docs/errata.md", description: "clamped: warping DOF restrained at the root (the book's convention, also for its 'without warping' results); free: free Saint-Venant torsion"}
        n_pairs: {type: integer, minimum: 1, maximum: 100, unit: "1", source: "Eq 2.64-2.66", description: "conjugate mode pairs kept per spin speed"}
        spin_effects:
          type: object
          description: "optional: switch spin terms off to isolate them (default: both on)"
          additionalProperties: false
          properties:
            gyroscopic: {type: boolean, default: true, unit: "-", source: "invented: a switch to isolate the spin terms of 2.3.1", description: "keep the gyroscopic (Coriolis) term Omega G1"}
            softening: {type: boolean, default: true, unit: "-", source: "invented: a switch to isolate the spin terms of 2.3.1", description: "keep the spin-softening term Omega^2 K_Omega"}
        spin:
          type: object
          description: "the sweep over Omega* = Omega / omega0 (Eq 3.1-3.2); the tables' spin speeds are added to the grid"
          additionalProperties: false
          required: [omega_star_max, n_points]
          properties:
            omega_star_max: {type: number, minimum: 0, maximum: 100, unit: "1", source: "Eq 3.1-3.2; Tables 3.2-3.6", description: "largest Omega* of the sweep (from 0)"}
            n_points: {type: integer, minimum: 1, maximum: 10000, unit: "1", source: "invented: sweep resolution", description: "grid points of the sweep"}
  modal_solver:
    type: object
    description: "Eigen-solver of the spinning-beam sweeps: shift-invert Arnoldi, then Rayleigh-quotient refinement (docs/spinning_beam.md, Complex modes)"
    additionalProperties: false
    required: [tol, shift_fraction]
    properties:
      tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, unit: "1", source: "invented: numerical setting", description: "ARPACK relative tolerance (the eigenvalues are then refined)"}
      shift_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.95, unit: "1", source: "invented: numerical setting", description: "shift at -shift_fraction x the lowest non-spinning frequency"}
  beam_reports:
    type: object
    description: "Tables 3.2-3.6 and Figs 3.2-3.7 of book 3.2.1: spin speeds as Omega*, mode counts"
    additionalProperties: false
    required: [table_3_2, table_3_3, table_3_4, table_3_5, table_3_6, mode_shapes, spin_curves]
    properties:
      table_3_2:
        type: object
        additionalProperties: false
        required: [omega_star, n_modes]
        properties:
          omega_star: {$ref: "#/$defs/omega_star_list", source: "Table 3.2", description: "spin speeds Omega* of the table"}
          n_modes: {$ref: "#/$defs/n_modes", source: "Table 3.2", description: "lowest branches reported (the book's three and the 22.034 - Omega* branch it misses, docs/errata.md)"}
      table_3_3:
        type: object
        additionalProperties: false
        required: [n_modes]
        properties:
          n_modes: {$ref: "#/$defs/n_modes", source: "Table 3.3", description: "modes reported, Examples I and II at rest"}
      table_3_4:
        type: object
        additionalProperties: false
        required: [omega_star, n_modes]
        properties:
          omega_star: {$ref: "#/$defs/omega_star_list", source: "Table 3.4", description: "spin speeds Omega* of the table (Example III)"}
          n_modes: {$ref: "#/$defs/n_modes", source: "Table 3.4", description: "modes reported"}
      table_3_5:
        type: object
        additionalProperties: false
        required: [omega_star, n_modes]
        properties:
          omega_star: {$ref: "#/$defs/omega_star_list", source: "Table 3.5", description: "spin speeds Omega* of the table (Example I)"}
          n_modes: {$ref: "#/$defs/n_modes", source: "Table 3.5", description: "modes reported"}
      table_3_6:
        type: object
        additionalProperties: false
        required: [omega_star, n_modes]
        properties:
          omega_star: {$ref: "#/$defs/omega_star_list", source: "Table 3.6", description: "spin speeds Omega* of the table (Example II)"}
          n_modes: {$ref: "#/$defs/n_modes", source: "Table 3.6", description: "modes reported"}
      mode_shapes:
        type: object
        additionalProperties: false
        required: [omega_star, n_modes]
        properties:
          omega_star: {$ref: "#/$defs/omega_star_list", source: "Figs 3.2, 3.3", description: "spin speeds Omega* of the Example III mode shapes (Fig 3.2 the first, Fig 3.3 the second)"}
          n_modes: {$ref: "#/$defs/n_modes", source: "Figs 3.2, 3.3", description: "modes drawn"}
      spin_curves:
        type: object
        additionalProperties: false
        required: [n_modes]
        properties:
          n_modes: {$ref: "#/$defs/n_modes", source: "Figs 3.4-3.7", description: "branches drawn against Omega*"}
