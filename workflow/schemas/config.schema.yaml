$schema: "https://json-schema.org/draft/2020-12/schema"
description: flexsc workflow configuration (SI units)
type: object
additionalProperties: false
required: [beams, modal_cases, modal_solver, beam_reports]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  positive_or_null:
    anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
  omega_star_list:
    type: array
    minItems: 1
    items: {type: number, minimum: 0, maximum: 100, description: "Omega* = Omega/omega0"}
  n_modes: {type: integer, minimum: 1, maximum: 50, description: "number of modes reported"}
  beam:
    type: object
    additionalProperties: false
    required: [EI_y, EI_z, m, L, n_elements]
    properties:
      description: {type: string}
      EI_y: {type: number, exclusiveMinimum: 0, description: "bending stiffness for w [N m^2], > 0"}
      EI_z: {type: number, exclusiveMinimum: 0, description: "bending stiffness for v [N m^2], > 0"}
      GJ:
        anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
        description: "Saint-Venant torsional stiffness [N m^2], > 0, or null (no torsion)"
      EGamma: {type: number, minimum: 0, default: 0.0, description: "warping rigidity [N m^4], >= 0"}
      I_s:
        anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
        description: "polar mass moment per length about the shear centre [kg m], > 0, or null"
      m: {type: number, exclusiveMinimum: 0, description: "mass per length [kg/m], > 0"}
      L: {type: number, exclusiveMinimum: 0, description: "length [m], > 0"}
      e_y: {type: number, minimum: -10, maximum: 10, default: 0.0, description: "centroid offset along y [m]"}
      e_z: {type: number, minimum: -10, maximum: 10, default: 0.0, description: "centroid offset along z [m]"}
      EA:
        anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
        default: null
        description: "axial stiffness [N], > 0, or null (axial motion not modelled)"
      n_elements: {type: integer, minimum: 1, maximum: 2000, description: "finite elements, 1..2000"}
      values: {type: string, enum: [corrected, printed], default: corrected}
      printed: {type: object, additionalProperties: {type: number}}

properties:
  coupling:
    type: object
    additionalProperties: false
    required: [n_modes, zeta, patches, ppf, voltage_limits, solver, metrics, cases]
    properties:
      n_modes: {type: integer, minimum: 1, maximum: 20, description: "plate bending modes kept, 1..20"}
      zeta: {type: number, minimum: 0, maximum: 1, description: "modal damping ratio, [0, 1]"}
      patches:
        type: object
        additionalProperties: false
        required: [n_basis, mfc, sites]
        properties:
          n_basis: {type: integer, minimum: 1, maximum: 50, description: "bare-plate modes in the Ritz basis"}
          mfc: &mfc
            type: object
            additionalProperties: false
            required: [length, width, thickness, E, nu, rho, d33, d31, pitch]
            properties:
              length: {type: number, exclusiveMinimum: 0, maximum: 1, description: "m along the fibres, (0, 1]"}
              width: {type: number, exclusiveMinimum: 0, maximum: 1, description: "m, (0, 1]"}
              thickness: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: "m, (0, 0.01]"}
              E: {type: number, exclusiveMinimum: 0, description: "Pa, > 0"}
              nu: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: "[0, 0.5)"}
              rho: {type: number, exclusiveMinimum: 0, description: "kg/m^3, > 0"}
              d33: {type: number, exclusiveMinimum: 0, description: "m/V (C/N), > 0"}
              d31: {type: number, description: "m/V (C/N), recorded only"}
              pitch: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: "m, IDE electrode pitch, (0, 0.01]"}
          sites: &sites
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [x0, y_c]
              properties:
                x0: {type: number, minimum: 0, description: "m, root-side patch edge from the clamped root, >= 0"}
                y_c: {type: number, description: "m, patch centre from the plate mid-line"}
                face: {enum: [1, -1], description: "+1: +z face, -1: -z face"}
                channel: {enum: [0], description: "voltage channel (one)"}
      ppf:
        type: object
        additionalProperties: false
        required: [xi_c, rule, kappa, kappa_grid, kappa_max, voltage_margin, n_steps, design_case, design_t_end]
        properties:
          xi_c: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "compensator damping, (0, 1)"}
          rule: {enum: [designed, equal_share], description: "designed: per-filter gains maximising the slowest 6.61 decay rate under the softening and voltage bounds; equal_share: kappa / n_c per filter"}
          kappa: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "equal_share rule: static softening kappa_s (fraction of the 6.62 limit), (0, 1)"}
          kappa_grid: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}, description: "designed rule: static softening values scanned, each in (0, 1)"}
          kappa_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "designed rule: bound on the static softening kappa_s, (0, 1)"}
          voltage_margin: {type: number, exclusiveMinimum: 0, maximum: 1, description: "designed rule: the design slew's voltage inside this fraction of each limit, (0, 1]"}
          n_steps: {type: integer, minimum: 1, maximum: 40, description: "designed rule: simplex grid of the per-filter split, step kappa_s / n_steps, 1..40"}
          design_case: {type: string, description: "designed rule: the coupling case (with ppf) whose slew bounds the voltage"}
          design_t_end: {type: number, exclusiveMinimum: 0, maximum: 600, description: "s, designed rule: simulated length of the design slew, (0, 600]"}
          n_c: {type: integer, minimum: 1, maximum: 20, description: "compensators (first n_c modes), 1..20; default all retained modes"}
      voltage_limits: &vlim
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: -2000, maximum: 2000}
        description: "V, [lo, hi], lo < 0 < hi"
      solver:
        type: object
        additionalProperties: false
        required: [rtol, atol, max_step, output_step]
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          max_step: {type: number, exclusiveMinimum: 0, maximum: 1}
          output_step: {type: number, exclusiveMinimum: 0, maximum: 1}
      metrics:
        type: object
        additionalProperties: false
        required: [trend_window, reached_frac]
        properties:
          trend_window: {type: number, exclusiveMinimum: 0, maximum: 60, description: "s"}
          reached_frac: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      attitude_law_study:
        type: object
        minProperties: 1
        description: "6.4.3 attitude-law readings: name -> [case without PPF, case with PPF] (coupling case names)"
        additionalProperties: {type: array, minItems: 2, maxItems: 2, items: {type: string}}
      cases:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [theta0_deg, lam, k, phi, ppf, t_end, during, after]
          properties:
            theta0_deg: {type: number, minimum: -180, maximum: 180, description: "deg, initial attitude error"}
            lam: {type: number, exclusiveMinimum: 0, maximum: 100, description: "1/s"}
            k: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "N m"}
            phi: {type: number, exclusiveMinimum: 0, maximum: 10, description: "rad/s"}
            ppf: {type: boolean}
            torque_limit: {anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}], description: "N m or null"}
            t_end: {type: number, exclusiveMinimum: 0, maximum: 600, description: "s"}
            during: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}, description: "s, window"}
            after: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}, description: "s, window"}
  testbed:
    type: object
    additionalProperties: false
    required: [sample_rate_hz, record_step, seed, zeta, drag, instruments, bang_bang, shaped, sensitivity,
               oscillation_windows, ideal_solver, trend_window, reached_frac, cases]
    properties:
      sample_rate_hz: {type: number, minimum: 10, maximum: 20000, description: "Hz, controller rate, [10, 20000]"}
      record_step: {type: number, exclusiveMinimum: 0, maximum: 1, description: "s, stored history step"}
      seed: {type: integer, minimum: 0, description: "noise seed (numpy default_rng)"}
      zeta: {type: number, minimum: 0, maximum: 1}
      drag:
        type: object
        additionalProperties: false
        required: [viscous, quadratic]
        properties:
          viscous: {type: number, minimum: 0, maximum: 10, description: "N m s/rad, [0, 10]"}
          quadratic: {type: number, minimum: 0, maximum: 100, description: "N m s^2/rad^2, [0, 100]"}
      instruments:
        type: object
        additionalProperties: false
        required: [fog, strain, adc, lpf_rate, lpf_strain, wheel, amplifier]
        properties:
          fog:
            type: object
            additionalProperties: false
            properties:
              scale_factor_mV_per_dps: {type: number, exclusiveMinimum: 0}
              scale_factor_error: {type: number, minimum: -0.1, maximum: 0.1}
              bias_dps: {type: number, minimum: -10, maximum: 10}
              noise_dps: {type: number, minimum: 0, maximum: 10}
              enabled: {type: boolean}
          strain:
            type: object
            additionalProperties: false
            properties:
              gauge_factor: {type: number, exclusiveMinimum: 0}
              gauge_factor_error: {type: number, minimum: -0.1, maximum: 0.1}
              excitation_V: {type: number, exclusiveMinimum: 0, maximum: 30}
              amplifier_gain: {type: number, exclusiveMinimum: 0}
              noise_V: {type: number, minimum: 0, maximum: 1}
              enabled: {type: boolean}
          adc:
            type: object
            additionalProperties: false
            properties:
              bits: {type: integer, minimum: 4, maximum: 32}
              full_scale_V: {type: number, exclusiveMinimum: 0, maximum: 100}
              enabled: {type: boolean}
          lpf_rate: &lpf
            type: object
            additionalProperties: false
            properties:
              order: {type: integer, minimum: 1, maximum: 8}
              cutoff_hz: {type: number, exclusiveMinimum: 0, description: "Hz, < sample_rate_hz / 2"}
              enabled: {type: boolean}
          lpf_strain: *lpf
          wheel:
            type: object
            additionalProperties: false
            properties:
              torque_limit: {type: number, exclusiveMinimum: 0, maximum: 10, description: "N m"}
              h_max: {type: number, exclusiveMinimum: 0, maximum: 100, description: "N m s"}
              time_constant: {type: number, minimum: 0, maximum: 5, description: "s"}
              delay_steps: {type: integer, minimum: 0, maximum: 1000, description: "samples"}
              enabled: {type: boolean}
          amplifier:
            type: object
            additionalProperties: false
            properties:
              gain: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "V/V"}
              v_limits: *vlim
              dac_bits: {type: integer, minimum: 4, maximum: 32}
              dac_full_scale_V: {type: number, exclusiveMinimum: 0, maximum: 100}
              enabled: {type: boolean}
      bang_bang:
        type: object
        additionalProperties: false
        required: [t0, t_switch, t_end, level]
        properties:
          t0: {type: number, minimum: 0}
          t_switch: {type: number, minimum: 0}
          t_end: {type: number, minimum: 0}
          level: {type: number, minimum: -10, maximum: 10, description: "N m"}
      shaped:
        type: object
        additionalProperties: false
        required: [t0, duration, n_intervals, n_modes, order, formulation, tol, maxiter, max_residual, robust_order,
                   robust_mode]
        properties:
          t0: {type: number, minimum: 0}
          duration: {type: number, exclusiveMinimum: 0, maximum: 300}
          n_intervals: {type: integer, minimum: 2, maximum: 1000}
          n_modes: {type: integer, minimum: 1, maximum: 20}
          order: {enum: [1, 2, 3], description: "1 ZV, 2 ZVD, 3 ZVDD"}
          formulation: {enum: [exact, book]}
          tol: {type: number, exclusiveMinimum: 0}
          maxiter: {type: integer, minimum: 1}
          max_residual: {type: number, exclusiveMinimum: 0}
          robust_order: {enum: [0, 1, 2, 3], description: "classic shaper convolved with the VA torque: 0 none, 1 ZV, 2 ZVD, 3 ZVDD"}
          robust_mode: {type: integer, minimum: 1, maximum: 20, description: "1-based free-hub mode of the robust shaper"}
      sensitivity:
        type: object
        additionalProperties: false
        required: [cases, frequency_scale, damping]
        properties:
          cases: {type: array, minItems: 1, items: {type: string}, description: "open-loop cases of testbed.cases"}
          frequency_scale:
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, minimum: 0.5, maximum: 1, description: "1, lowest plate-frequency scale, [0.5, 1]"}
              max: {type: number, minimum: 1, maximum: 2, description: "1, highest plate-frequency scale, [1, 2]"}
              n: {type: integer, minimum: 3, maximum: 101, description: "number of scales, [3, 101]"}
          damping: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 0.2},
                    description: "1, plate modal damping ratios of the simulated plate, [0, 0.2]"}
      oscillation_windows:
        type: object
        additionalProperties: false
        required: [cases, window, t_end]
        properties:
          cases: {type: array, minItems: 1, maxItems: 2, items: {type: string}, description: "twin cases (reference first)"}
          window: {type: number, exclusiveMinimum: 0, maximum: 60, description: "s, window length, (0, 60]"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 600, description: "s, end of the last window, (0, 600]"}
      ideal_solver:
        type: object
        additionalProperties: false
        required: [rtol, atol, max_step]
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          max_step: {type: number, exclusiveMinimum: 0, maximum: 1}
      trend_window: {type: number, exclusiveMinimum: 0, maximum: 60}
      reached_frac: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      cases:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [kind, t_end, during, after]
          properties:
            kind: {enum: [bang_bang, shaped, smc]}
            theta0_deg: {type: number, minimum: -180, maximum: 180}
            lam: {type: number, exclusiveMinimum: 0, maximum: 100}
            k: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5}
            phi: {type: number, exclusiveMinimum: 0, maximum: 10}
            ppf: {type: boolean}
            ideal: {type: boolean}
            seed_offset: {type: integer, minimum: 0}
            robust_order: {enum: [0, 1, 2, 3], description: "shaped cases: overrides shaped.robust_order"}
            t_end: {type: number, exclusiveMinimum: 0, maximum: 600}
            during: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}}
            after: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}}
  hub_plate:
    type: object
    description: hub-plate system (issue 9 part 1; testbed 7.2)
    additionalProperties: false
    required: [hub_inertia, yoke_inertia, target_total_inertia, r0_bracket, calibration_tol, plate, mesh,
               drilling_factor, n_modes, n_eig, eig_residual_tol, damping_ratio, gauge_x, convergence_meshes]
    properties:
      hub_inertia: {type: number, exclusiveMinimum: 0, description: "kg m^2, hub about y, > 0"}
      yoke_inertia: {type: number, minimum: 0, description: "kg m^2, >= 0"}
      target_total_inertia: {type: number, exclusiveMinimum: 0, description: "kg m^2, > hub + yoke"}
      r0_bracket: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}, description: "m, [lo, hi], 0 <= lo < hi"}
      calibration_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "kg m^2, (0, 1e-3]"}
      plate:
        type: object
        additionalProperties: false
        required: [length, width, thickness, E, nu, rho]
        properties:
          length: {type: number, exclusiveMinimum: 0, description: "m, > 0"}
          width: {type: number, exclusiveMinimum: 0, description: "m, > 0"}
          thickness: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "m, (0, 0.1]"}
          E: {type: number, exclusiveMinimum: 0, description: "Pa, > 0"}
          nu: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: "1, [0, 0.5)"}
          rho: {type: number, exclusiveMinimum: 0, description: "kg/m^3, > 0"}
      mesh:
        type: object
        additionalProperties: false
        required: [n_length, n_width]
        properties:
          n_length: {type: integer, minimum: 2, maximum: 200, description: "elements along the length, 2..200"}
          n_width: {type: integer, minimum: 2, maximum: 40, multipleOf: 2, description: "elements across the width, even, 2..40"}
      drilling_factor: {type: number, exclusiveMinimum: 0, maximum: 1, description: "1, (0, 1]"}
      n_modes: {type: integer, minimum: 1, maximum: 8, description: "bending modes kept, 1..8"}
      n_eig: {type: integer, minimum: 2, maximum: 60, description: "eigenpairs computed, >= 2 n_modes"}
      eig_residual_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "1, (0, 1e-3]"}
      damping_ratio: {type: number, minimum: 0, exclusiveMaximum: 1, description: "1, [0, 1)"}
      gauge_x: {type: number, minimum: 0, description: "m, [0, plate.length)"}
      convergence_meshes:
        type: array
        minItems: 2
        items: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 2}}
        description: "(n_length, n_width) pairs of the mesh-convergence table"
  attitude_hinf:
    type: object
    description: robust H-infinity attitude control (issue 9 part 2; book 6.2)
    additionalProperties: false
    required: [epsilon, level_factor, gamma_bracket, gamma_rtol, agreement_rtol, tolerances, hub_plate, spacecraft]
    properties:
      epsilon: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.01, description: "1, (0, 0.01)"}
      level_factor: {type: number, exclusiveMinimum: 1, maximum: 100, description: "1, (1, 100]"}
      gamma_bracket: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, description: "1, [lo, hi], 0 < lo < hi"}
      gamma_rtol: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "1, (0, 0.1]"}
      agreement_rtol: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: "1, (0, 0.01]"}
      tolerances:
        type: object
        additionalProperties: false
        required: [rtol, atol]
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "(0, 1e-3]"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "(0, 1e-3]"}
      hub_plate:
        type: object
        additionalProperties: false
        required: [n_modes, damping_ratio, weights, torque_limit, slew_deg, duration, output_step, disturbance,
                   hinfsyn_initial_level]
        properties:
          n_modes: {type: integer, minimum: 1, maximum: 8, description: "1..8"}
          damping_ratio: {type: number, minimum: 0, exclusiveMaximum: 1, description: "1, [0, 1)"}
          weights: &hinf_weights
            type: object
            additionalProperties: false
            required: [theta, rate, tip, torque, disturbance, noise_theta, noise_rate]
            properties:
              theta: {type: number, exclusiveMinimum: 0, description: "1/rad, > 0"}
              rate: {type: number, minimum: 0, description: "s/rad, >= 0"}
              tip: {type: number, minimum: 0, description: "1/m, >= 0"}
              torque: {type: number, exclusiveMinimum: 0, description: "1/(N m), > 0"}
              disturbance: {type: number, exclusiveMinimum: 0, description: "N m, > 0"}
              noise_theta: {type: number, exclusiveMinimum: 0, description: "rad, > 0"}
              noise_rate: {type: number, exclusiveMinimum: 0, description: "rad/s, > 0"}
          torque_limit: {type: number, exclusiveMinimum: 0, description: "N m, > 0"}
          slew_deg: {type: number, minimum: -20, maximum: 20, description: "deg, 0 < |slew| <= 20"}
          duration: {type: number, exclusiveMinimum: 0, description: "s, > 0"}
          output_step: {type: number, exclusiveMinimum: 0, description: "s, (0, duration]"}
          disturbance:
            type: object
            additionalProperties: false
            required: [torque, start, stop, duration]
            properties:
              torque: {type: number, description: "N m"}
              start: {type: number, minimum: 0, description: "s"}
              stop: {type: number, minimum: 0, description: "s, > start"}
              duration: {type: number, exclusiveMinimum: 0, description: "s"}
          hinfsyn_initial_level: {$ref: "#/$defs/positive_or_null"}
      spacecraft:
        type: object
        additionalProperties: false
        required: [gamma_nominal_deg, wing_rate_deg_s, gamma0_deg, damping_ratio, weights, torque_limit,
                   target_euler321_deg, duration, output_step, disturbance, uncertainty_radius,
                   frozen_grid_step_deg, hinfsyn_initial_level]
        properties:
          gamma_nominal_deg: {type: number, minimum: 0, maximum: 360, description: "deg, [0, 360]"}
          wing_rate_deg_s: {type: number, minimum: -20, maximum: 20, description: "deg/s"}
          gamma0_deg: {type: number, minimum: 0, maximum: 360, description: "deg"}
          damping_ratio: {type: number, minimum: 0, exclusiveMaximum: 1, description: "1, [0, 1)"}
          weights: *hinf_weights
          torque_limit: {type: number, exclusiveMinimum: 0, description: "N m, > 0"}
          target_euler321_deg: {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: -20, maximum: 20}, description: "deg, |angle| <= 20"}
          duration: {type: number, exclusiveMinimum: 0, description: "s, > 0"}
          output_step: {type: number, exclusiveMinimum: 0, description: "s"}
          disturbance:
            type: object
            additionalProperties: false
            required: [torque, start, stop]
            properties:
              torque: {type: array, minItems: 3, maxItems: 3, items: {type: number}, description: "N m, body axes"}
              start: {type: number, minimum: 0, description: "s"}
              stop: {type: number, minimum: 0, description: "s"}
          uncertainty_radius: {type: number, exclusiveMinimum: 0, maximum: 1, description: "1, (0, 1]"}
          frozen_grid_step_deg: {type: number, exclusiveMinimum: 0, maximum: 90, description: "deg, (0, 90]"}
          hinfsyn_initial_level: {$ref: "#/$defs/positive_or_null"}
  attitude_smc:
    type: object
    additionalProperties: false
    required: [error, settle_fraction, tip_window_s, metrics_cases, hub_plate, spacecraft]
    properties:
      error: {enum: [difference, composition], description: "MRP attitude error definition"}
      settle_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "settling band / slew, (0, 0.5]"}
      tip_window_s: {type: number, exclusiveMinimum: 0, description: "s, > 0"}
      metrics_cases:
        type: array
        minItems: 1
        items: {enum: [hinf_hub_plate, hinf_spacecraft, hinf_spacecraft_tv, smc_hub_plate, smc_spacecraft]}
      hub_plate:
        type: object
        additionalProperties: false
        required: [n_modes, zeta, theta0_deg, theta_target_deg, rate0_dps, lam, k, phi, J_nom, torque_limit,
                   adaptive, duration, solver]
        properties:
          n_modes: {type: integer, minimum: 0, maximum: 20, description: "plate modes kept, 0..20"}
          zeta: {type: number, minimum: 0, maximum: 1, description: "modal damping, [0, 1]"}
          theta0_deg: {type: number, minimum: -180, maximum: 180, description: "deg, [-180, 180]"}
          theta_target_deg: {type: number, minimum: -180, maximum: 180, description: "deg, [-180, 180]"}
          rate0_dps: {type: number, minimum: -90, maximum: 90, description: "deg/s, [-90, 90]"}
          lam: &smc_lam {type: number, exclusiveMinimum: 0, maximum: 100, description: "lambda 1/s, (0, 100]"}
          k: &smc_k {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "switching gain N m, (0, 1e5]"}
          phi: &smc_phi {type: number, exclusiveMinimum: 0, maximum: 10, description: "boundary layer rad/s, (0, 10]"}
          J_nom: {$ref: "#/$defs/positive_or_null"}
          torque_limit: &smc_torque_limit
            anyOf: [{type: number, exclusiveMinimum: 0}, {type: "null"}]
            description: "actuator torque limit N m, > 0 or null"
          adaptive: &smc_adaptive
            type: object
            additionalProperties: false
            required: [enabled, gamma_k, k_max]
            properties:
              enabled: {type: boolean}
              gamma_k: {type: number, exclusiveMinimum: 0, description: "adaptation rate, > 0"}
              k_max: {type: number, exclusiveMinimum: 0, description: "gain cap N m, > 0"}
          duration: &smc_duration {type: number, exclusiveMinimum: 0, maximum: 2000, description: "s, (0, 2000]"}
          solver: &smc_solver
            type: object
            additionalProperties: false
            required: [method, rtol, atol, max_step, output_step]
            properties:
              method: {enum: [DOP853, RK45, LSODA, Radau, BDF]}
              rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "(0, 1e-3]"}
              atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "(0, 1e-3]"}
              max_step: {type: number, exclusiveMinimum: 0, maximum: 10, description: "s, (0, 10]"}
              output_step: {type: number, exclusiveMinimum: 0, maximum: 10, description: "s, (0, 10]"}
      spacecraft:
        type: object
        additionalProperties: false
        required: [euler0_deg, euler_target_deg, euler_convention, target_mrp, rate0_dps, wing_rate_dps, gamma0_deg,
                   order, lam, k, phi, J_nom_gamma_deg, torque_limit, adaptive, duration, backend, solver]
        properties:
          euler0_deg: &smc_euler {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: -360, maximum: 360}}
          euler_target_deg: *smc_euler
          euler_convention: {enum: ["321", "123"]}
          target_mrp:
            anyOf:
              - {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: -1, maximum: 1}}
              - {type: "null"}
          rate0_dps: {type: array, minItems: 3, maxItems: 3, items: {type: number, minimum: -90, maximum: 90}}
          wing_rate_dps: {type: number, minimum: -360, maximum: 360, description: "deg/s, [-360, 360]"}
          gamma0_deg: {type: number, minimum: -360, maximum: 360}
          order: {enum: [0, 1]}
          lam: *smc_lam
          k: *smc_k
          phi: *smc_phi
          J_nom_gamma_deg: {type: number, minimum: -360, maximum: 360}
          torque_limit: *smc_torque_limit
          adaptive: *smc_adaptive
          duration: *smc_duration
          backend: {enum: [reference, fast]}
          solver: *smc_solver
  # --- input shaping (issue 5) ---
  shaping:
    type: object
    additionalProperties: false
    required: [maneuver, design, torque, shapers, robustness, sweep, tradeoff, solver]
    properties:
      maneuver:
        type: object
        additionalProperties: false
        required: [duration, target, wing_rate_dps, gamma0_deg, settle]
        properties:
          duration: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "slew time [s], (0, 1000]"}
          target:
            type: object
            additionalProperties: false
            required: [euler_deg, sequence]
            properties:
              quaternion:
                anyOf: [{type: "null"}, {type: array, items: {type: number}, minItems: 4, maxItems: 4}]
              euler_deg: {type: array, items: {type: number, minimum: -360, maximum: 360}, minItems: 3, maxItems: 3}
              sequence: {type: string, pattern: "^([xyz]{3}|[XYZ]{3})$", description: "scipy Euler sequence"}
          wing_rate_dps: {type: number, minimum: -360, maximum: 360, description: "deg/s, [-360, 360]"}
          gamma0_deg: {type: number, minimum: -360, maximum: 360}
          settle: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "s, (0, 1000]"}
      design:
        type: object
        additionalProperties: false
        required: [n_intervals, n_modes, formulation, zeta, tol, maxiter, max_constraint_residual]
        properties:
          n_intervals: {type: integer, minimum: 4, maximum: 2000, description: "4..2000"}
          n_modes: {type: integer, minimum: 1, maximum: 50, description: "designed modes, 1..50"}
          formulation: {type: string, enum: [exact, book]}
          zeta: {type: number, minimum: 0, exclusiveMaximum: 1, description: "[0, 1)"}
          tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          maxiter: {type: integer, minimum: 1, maximum: 100000}
          max_constraint_residual: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}
      torque: {type: string, enum: [flexible, rigid]}
      shapers:
        type: array
        minItems: 1
        items: {type: string, enum: [unshaped, zv, zvd, zvdd]}
      robustness:
        type: object
        additionalProperties: false
        required: [freq_error_pct, damping]
        properties:
          freq_error_pct: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: -100, maximum: 100}}
          damping: {type: array, minItems: 1, items: {type: number, minimum: 0, exclusiveMaximum: 1}}
      sweep:
        type: object
        additionalProperties: false
        required: [freq_error_pct, damping, chunks]
        properties:
          freq_error_pct: &sweep_axis
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, exclusiveMinimum: -100, maximum: 100}
              max: {type: number, exclusiveMinimum: -100, maximum: 100}
              n: {type: integer, minimum: 1, maximum: 1000}
          damping: *sweep_axis
          chunks: {type: integer, minimum: 1, maximum: 1000}
      tradeoff:
        type: object
        additionalProperties: false
        required: [durations, shaper]
        properties:
          durations: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1000}}
          shaper: {type: string, enum: [unshaped, zv, zvd, zvdd]}
      solver:
        type: object
        additionalProperties: false
        required: [rtol, atol, output_step]
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          output_step: {type: number, exclusiveMinimum: 0, maximum: 10}
          backend: {enum: [reference, fast], default: fast, description: "reference (solve_ivp) | fast (compiled)"}
  # --- solar wing (issue 4) ---
  solar_wing:
    type: object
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
              E: {type: number, exclusiveMinimum: 0, description: "Young's modulus [Pa], > 0"}
              nu: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, description: "Poisson's ratio, (-1, 0.5)"}
              rho: {type: number, exclusiveMinimum: 0, description: "density [kg/m^3], > 0"}
          panel:
            type: object
            additionalProperties: false
            required: [E, nu, rho]
            properties:
              E: {type: number, exclusiveMinimum: 0, description: "Young's modulus [Pa], > 0"}
              nu: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, description: "Poisson's ratio, (-1, 0.5)"}
              rho: {type: number, exclusiveMinimum: 0, description: "density [kg/m^3], > 0"}
      geometry:
        type: object
        additionalProperties: false
        required: [panel_length, panel_width, panel_thickness, nonstructural_mass, yoke_length,
                   yoke_root_half_spacing, yoke_tip_fraction, yoke_tube_radius, yoke_tube_wall,
                   joint_gap, joint_thickness, joint_nonstructural_mass]
        properties:
          panel_length: {type: number, exclusiveMinimum: 0, maximum: 50, description: "m, (0, 50]"}
          panel_width: {type: number, exclusiveMinimum: 0, maximum: 50, description: "m, (0, 50]"}
          panel_thickness: {type: number, exclusiveMinimum: 0, maximum: 1, description: "m, (0, 1]"}
          nonstructural_mass: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "kg/m^2, (0, 1000]"}
          yoke_length: {type: number, exclusiveMinimum: 0, maximum: 50, description: "m, (0, 50]"}
          yoke_root_half_spacing: {type: number, exclusiveMinimum: 0, maximum: 25, description: "m, (0, 25]"}
          yoke_tip_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, description: "1, (0, 1]"}
          yoke_tube_radius: {type: number, exclusiveMinimum: 0, maximum: 1, description: "m, (0, 1]"}
          yoke_tube_wall: {type: number, exclusiveMinimum: 0, maximum: 1, description: "m, (0, 1], < radius"}
          joint_gap: {type: number, exclusiveMinimum: 0, maximum: 5, description: "m, (0, 5]"}
          joint_thickness: {type: number, exclusiveMinimum: 0, maximum: 1, description: "m, (0, 1]"}
          joint_nonstructural_mass: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "kg/m^2, (0, 1e4]"}
      drilling_factor: {type: number, exclusiveMinimum: 0, maximum: 1, description: "drilling penalty / (G t), (0, 1]"}
      mesh:
        type: object
        additionalProperties: false
        required: [n_span, n_width_inner, n_width_outer, n_arm]
        properties:
          n_span: {type: integer, minimum: 2, maximum: 200, description: "plate elements along the span per panel, 2..200 (fewer cannot resolve six modes)"}
          n_width_inner: {type: integer, minimum: 2, maximum: 200, description: "even, 2..200"}
          n_width_outer: {type: integer, minimum: 0, maximum: 100, description: "0..100"}
          n_arm: {type: integer, minimum: 1, maximum: 200, description: "beam elements per yoke arm, 1..200"}
      calibration:
        type: object
        additionalProperties: false
        required: [refit, tolerance_frequency, tolerance_mass, max_evaluations, free, bounds, targets]
        properties:
          refit: {type: boolean}
          tolerance_frequency: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "relative, (0, 0.5]"}
          tolerance_mass: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "relative, (0, 0.5]"}
          max_evaluations: {type: integer, minimum: 1, maximum: 100000, description: "1..1e5"}
          free:
            type: array
            minItems: 1
            items: {type: string, enum: [panel_length, panel_width, panel_thickness, nonstructural_mass,
                                         yoke_length, yoke_root_half_spacing, yoke_tip_fraction,
                                         yoke_tube_radius, yoke_tube_wall, joint_gap, joint_thickness,
                                         joint_nonstructural_mass]}
          bounds:
            type: object
            additionalProperties:
              type: array
              minItems: 2
              maxItems: 2
              items: {type: number, exclusiveMinimum: 0, description: "[lower, upper] > 0"}
          targets:
            type: object
            additionalProperties: false
            required: [mass_kg, hinge_inertia_kg_m2, modes]
            properties:
              mass_kg: {type: number, exclusiveMinimum: 0, description: "kg, > 0"}
              hinge_inertia_kg_m2:
                type: array
                minItems: 3
                maxItems: 3
                items: {type: number, exclusiveMinimum: 0, description: "kg m^2, > 0"}
              modes:
                type: array
                minItems: 1
                items:
                  type: object
                  additionalProperties: false
                  required: [description, frequency_hz]
                  properties:
                    description: {type: string, pattern: "^[0-9]+(st|nd|rd|th) (out-of-plane bending|in-plane bending|in plane bending|torsion|in-plane extension)$"}
                    frequency_hz: {type: number, exclusiveMinimum: 0, description: "Hz, > 0"}
      modal:
        type: object
        additionalProperties: false
        required: [n_modes, spin]
        properties:
          n_modes: {type: integer, minimum: 6, maximum: 100, description: "6..100"}
          tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, description: "ARPACK tolerance, (0, 1e-4]"}
          spin:
            type: object
            additionalProperties: false
            required: [omega_star_max, n_points]
            properties:
              omega_star_max: {type: number, minimum: 0, maximum: 5, description: "Omega/omega_1,0, 0..5"}
              n_points: {type: integer, minimum: 1, maximum: 10000, description: "1..10000"}
              extra_points:
                type: array
                items: {type: number, minimum: 0, maximum: 5, description: "Omega*, 0..5"}
      figures:
        type: object
        additionalProperties: false
        properties:
          n_modes: {type: integer, minimum: 1, maximum: 100, description: "1..100"}
  # --- spacecraft with rotating wings (issue 4) ---
  shaping_study:                     # issue 12, item 4
    type: object
    additionalProperties: false
    required: [enabled, variants, shapers, freq_error_pct]
    properties:
      enabled: {type: boolean, description: "build the issue-12 tables with rule all"}
      variants: {type: array, minItems: 1, items: {enum: [book_setting, three_modes, all_modes_shaped, tracking_torque, three_modes_tracking]}}
      shapers: {type: array, minItems: 1, items: {enum: [zv, zvd, zvdd]}}
      freq_error_pct: {type: array, minItems: 1, items: {type: number, minimum: -50, maximum: 50}}
  solar_wing_study:                  # issue 12, item 5
    type: object
    additionalProperties: false
    required: [enabled, n_modes, step, trust, mesh, max_evaluations]
    properties:
      enabled: {type: boolean, description: "build the issue-12 tables with rule all"}
      n_modes: {type: integer, minimum: 10, maximum: 60, description: "10..60"}
      step: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "0..0.1"}
      trust: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 5}}
      mesh:
        type: object
        additionalProperties: false
        required: [n_span, n_width_inner, n_arm]
        properties:
          n_span: {type: integer, minimum: 2, maximum: 48}
          n_width_inner: {type: integer, minimum: 2, maximum: 48, multipleOf: 2}
          n_arm: {type: integer, minimum: 1, maximum: 64}
      max_evaluations: {type: integer, minimum: 1, maximum: 1000, description: "1..1000"}
  spacecraft:
    type: object
    additionalProperties: false
    description: "spacecraft with two rotating wings (book 2.4, 3.3)"
    required: [parameter_set, platform_inertia, wing, damping_ratio, book, fe, gamma_grid_deg,
               frequency_angles_deg, n_system_modes, bode, simulation]
    properties:
      parameter_set: {type: string, enum: [book, fe], description: "book or fe"}
      platform_inertia:
        type: array
        minItems: 3
        maxItems: 3
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7, description: "kg m^2, (0, 1e7]"}
      wing:
        type: object
        additionalProperties: false
        required: [mass, hinge_inertia, r_os]
        properties:
          mass: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "kg, (0, 1e5]"}
          hinge_inertia:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7, description: "kg m^2, (0, 1e7]"}
          r_os:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: number, minimum: -100, maximum: 100, description: "m, [-100, 100]"}
      damping_ratio: {type: number, minimum: 0, maximum: 1, description: "1, [0, 1]"}
      book:
        type: object
        additionalProperties: false
        required: [J_gamma0, D_gamma0, frequency_hz, mode_types, tip_modal_displacement]
        properties:
          J_gamma0:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: array, minItems: 3, maxItems: 3, items: {type: number}}
          D_gamma0:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: array, minItems: 1, maxItems: 50, items: {type: number}}
          frequency_hz:
            type: array
            minItems: 1
            maxItems: 50
            items: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "Hz, (0, 1000]"}
          mode_types:
            type: array
            items: {type: string, enum: [out_of_plane, in_plane, torsion, other]}
          tip_modal_displacement:
            type: array
            items: {type: number, minimum: -100, maximum: 100, description: "m kg^-0.5, [-100, 100]"}
          tip_modal_displacement_y:
            type: array
            items: {type: number, minimum: -100, maximum: 100, description: "m kg^-0.5, [-100, 100]"}
      fe:
        type: object
        additionalProperties: false
        required: [enabled, n_modes]
        properties:
          enabled: {type: boolean}
          n_modes: {type: integer, minimum: 1, maximum: 50, description: "modes per wing, 1..50"}
      gamma_grid_deg:
        type: object
        additionalProperties: false
        required: [start, stop, step]
        properties:
          start: {type: number, minimum: -360, maximum: 360, description: "deg, [-360, 360]"}
          stop: {type: number, minimum: -360, maximum: 720, description: "deg, [-360, 720]"}
          step: {type: number, exclusiveMinimum: 0, maximum: 90, description: "deg, (0, 90]"}
      frequency_angles_deg:
        type: array
        minItems: 1
        items: {type: number, minimum: -360, maximum: 360, description: "deg, [-360, 360]"}
      n_system_modes: {type: integer, minimum: 1, maximum: 100, description: "1..100"}
      bode:
        type: object
        additionalProperties: false
        required: [f_min_hz, f_max_hz, n_points]
        properties:
          f_min_hz: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "Hz, (0, 1000]"}
          f_max_hz: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "Hz, (0, 1e4]"}
          n_points: {type: integer, minimum: 10, maximum: 100000, description: "10..1e5"}
      simulation:
        type: object
        additionalProperties: false
        required: [wing_rates_dps, gamma0_deg, duration, output_step, method, rtol, atol,
                   momentum_rtols, initial]
        properties:
          wing_rates_dps:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 360, description: "deg/s, (0, 360]"}
          gamma0_deg: {type: number, minimum: -360, maximum: 360, description: "deg, [-360, 360]"}
          duration: {type: number, exclusiveMinimum: 0, maximum: 100000, description: "s, (0, 1e5]"}
          output_step: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "s, (0, 1000]"}
          method: {type: string, enum: [RK45, DOP853, Radau, BDF, LSODA]}
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, description: "1, (0, 1e-4]"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "(0, 1e-3]"}
          backend: {enum: [reference, fast], default: fast, description: "reference (solve_ivp) | fast (compiled, DOP853 only)"}
          momentum_rtols:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, description: "1, (0, 1e-4]"}
          initial:
            type: object
            additionalProperties: false
            required: [tip_deflection, direction, wing_pattern, attitude_quaternion, angular_velocity]
            properties:
              tip_deflection: {type: number, minimum: -10, maximum: 10, description: "m, [-10, 10]"}
              direction: {type: string, enum: [x, y, z]}
              wing_pattern: {type: string, enum: [antisymmetric, symmetric, single]}
              attitude_quaternion:
                type: array
                minItems: 4
                maxItems: 4
                items: {type: number, minimum: -1, maximum: 1, description: "unit quaternion, scalar first"}
              angular_velocity:
                type: array
                minItems: 3
                maxItems: 3
                items: {type: number, minimum: -10, maximum: 10, description: "rad/s, [-10, 10]"}
  # --- smart beam and vibration control (issue 3) ---
  smart_beam:
    type: object
    description: "spinning smart beam and its vibration control (book 2.3.2, 4.2-4.4)"
    additionalProperties: false
    required: [beam, n_elements, patch, voltage_limit, patches, modal, lqr, saturated, smc, ppf, ramp, sim]
    properties:
      beam:
        type: object
        additionalProperties: false
        required: [EI_y, EI_z, GJ, EGamma, I_s, m, L, e_y, e_z]
        properties:
          EI_y: {type: number, exclusiveMinimum: 0, description: "N m^2, > 0"}
          EI_z: {type: number, exclusiveMinimum: 0, description: "N m^2, > 0"}
          GJ: {type: number, exclusiveMinimum: 0, description: "N m^2, > 0"}
          EGamma: {type: number, minimum: 0, description: "N m^4, >= 0"}
          I_s: {type: number, exclusiveMinimum: 0, description: "kg m, > 0"}
          m: {type: number, exclusiveMinimum: 0, description: "kg/m, > 0"}
          L: {type: number, exclusiveMinimum: 0, description: "m, > 0"}
          e_y: {type: number, minimum: -10, maximum: 10, description: "m, -10..10"}
          e_z: {type: number, minimum: -10, maximum: 10, description: "m, -10..10"}
      n_elements: {type: integer, minimum: 2, maximum: 500, description: "finite elements, 2..500"}
      patch:
        type: object
        additionalProperties: false
        required: [length, width, thickness, E, rho, e31, eps33, surface_distance]
        properties:
          length: {type: number, exclusiveMinimum: 0, maximum: 10, description: "m, 0..10"}
          width: {type: number, exclusiveMinimum: 0, maximum: 1, description: "m, 0..1"}
          thickness: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "m, 0..0.1"}
          E: {type: number, exclusiveMinimum: 0, description: "Pa, > 0"}
          rho: {type: number, exclusiveMinimum: 0, description: "kg/m^3, > 0"}
          e31: {type: number, description: "C/m^2"}
          d31: {type: number, description: "m/V (not used)"}
          eps33: {type: number, exclusiveMinimum: 0, description: "F/m, > 0"}
          max_field: {type: number, exclusiveMinimum: 0, description: "V/m, > 0"}
          surface_distance: {type: number, minimum: 0, maximum: 1, description: "m, 0..1"}
      voltage_limit: {type: number, description: "V, > 0 (checked with a message naming the key)"}
      patches:
        type: array
        minItems: 2
        items:
          type: object
          additionalProperties: false
          required: [name, role, face, x_start]
          properties:
            name: {type: string}
            role: {type: string, enum: [actuator, sensor]}
            face: {type: string, enum: [y, z]}
            side: {type: integer, enum: [-1, 1], default: 1}
            x_start: {type: number, description: "m from the root, 0..L - patch length (checked)"}
      modal:
        type: object
        additionalProperties: false
        required: [Omega, n_pairs]
        properties:
          Omega: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 1000}, description: "rad/s, 0..1000"}
          n_pairs: {type: integer, minimum: 1, maximum: 50, description: "1..50"}
      lqr:
        type: object
        additionalProperties: false
        required: [Omega, n_pairs, actuators, q_energy, r]
        properties:
          Omega: {type: number, minimum: 0, maximum: 1000, description: "rad/s, 0..1000"}
          n_pairs: {type: integer, minimum: 1, maximum: 50, description: "1..50"}
          actuators: {type: array, minItems: 1, items: {type: string}}
          q_energy: {type: number, exclusiveMinimum: 0, description: "> 0"}
          r: {type: number, exclusiveMinimum: 0, description: "1/V^2, > 0"}
      saturated:
        type: object
        additionalProperties: false
        required: [Omega, n_pairs, actuators, x0, x0_scale, N, eps_ratio, alpha_max, t_end, dt, rtol, atol,
                   settle_fraction]
        properties:
          Omega: {type: number, minimum: 0, maximum: 1000, description: "rad/s, 0..1000"}
          n_pairs: {type: integer, minimum: 1, maximum: 50, description: "1..50"}
          actuators: {type: array, minItems: 1, items: {type: string}}
          x0: {type: array, minItems: 1, items: {type: array, minItems: 2, maxItems: 2, items: {type: number}}}
          x0_scale: {type: number, exclusiveMinimum: 0, description: "> 0"}
          N: {type: integer, minimum: 0, maximum: 10, description: "0..10"}
          eps_ratio: {type: number, exclusiveMinimum: 1, description: "> 1"}
          alpha_max: {type: number, minimum: 0, description: ">= 0"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "s, 0..10000"}
          dt: {type: number, exclusiveMinimum: 0, maximum: 1, description: "s, 0..1"}
          rtol: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "0..0.1"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "0..0.1"}
          settle_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "0..1"}
      smc:
        type: object
        additionalProperties: false
        required: [sliding_poles, k, Phi, lam, lqr_q_energy, lqr_r, t_end]
        properties:
          sliding_poles: {type: array, minItems: 1, items: {type: number, exclusiveMaximum: 0}, description: "1/s, < 0"}
          k: {type: number, minimum: 0, description: ">= 0"}
          Phi: {type: number, exclusiveMinimum: 0, description: "> 0"}
          lam: {type: number, minimum: 0, description: "1/s, >= 0"}
          lqr_q_energy: {type: number, exclusiveMinimum: 0, description: "> 0"}
          lqr_r: {type: number, exclusiveMinimum: 0, description: "> 0"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "s, 0..10000"}
      ppf:
        type: object
        additionalProperties: false
        required: [Omega_book, Omega_if_divergent, n_filters, pairs, n_pairs, spillover_pairs, zeta_structure, zeta_c,
                   q_energy, r_rel, log10_gain_bounds, de]
        properties:
          Omega_book: {type: number, minimum: 0, maximum: 1000, description: "rad/s, 0..1000"}
          Omega_if_divergent: {type: number, minimum: 0, maximum: 1000, description: "rad/s, below critical"}
          n_filters: {type: integer, minimum: 1, maximum: 20, description: "1..20"}
          pairs:
            type: array
            minItems: 1
            items: {type: array, minItems: 2, maxItems: 2, items: {type: string}}
            description: "[actuator, sensor] patch names of each filter"
          n_pairs: {type: integer, minimum: 1, maximum: 50, description: "1..50, >= n_filters"}
          spillover_pairs: {type: integer, minimum: 1, maximum: 50, description: "1..50"}
          zeta_structure: {type: number, minimum: 0, maximum: 1, description: "0..1"}
          zeta_c: {type: number, exclusiveMinimum: 0, maximum: 5, description: "0..5"}
          q_energy: {type: number, exclusiveMinimum: 0, description: "> 0"}
          r_rel: {type: number, exclusiveMinimum: 0, description: "> 0"}
          log10_gain_bounds: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: -10, maximum: 10}}
          damping_model:
            enum: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]
            description: "how zeta_structure enters (absent: nonspinning); issue 12"
          de:
            type: object
            additionalProperties: false
            required: [seed, popsize, maxiter, tol]
            properties:
              seed: {type: integer, minimum: 0}
              popsize: {type: integer, minimum: 2, maximum: 1000, description: "2..1000"}
              maxiter: {type: integer, minimum: 1, maximum: 100000, description: "1..100000"}
              tol: {type: number, exclusiveMinimum: 0, maximum: 1, description: "0..1"}
              criterion: {enum: [auto, complex], default: auto, description: "auto (real balanced form) | complex (the reference)"}
      ramp:
        type: object
        additionalProperties: false
        required: [Omega_end, t_ramp, t_end, dt_out, tip_w0, n_basis, schedule_Omega, settle_fraction, rtol, atol]
        properties:
          Omega_end: {type: number, minimum: 0, maximum: 1000, description: "rad/s, 0..1000"}
          t_ramp: {type: number, exclusiveMinimum: 0, description: "s, > 0"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "s, 0..10000"}
          dt_out: {type: number, exclusiveMinimum: 0, maximum: 1, description: "s, 0..1"}
          tip_w0: {type: number, exclusiveMinimum: 0, maximum: 1, description: "m, 0..1"}
          n_basis: {type: integer, minimum: 1, maximum: 200, description: "1..200"}
          schedule_Omega: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 1000}}
          settle_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "0..1"}
          rtol: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "0..0.1"}
          atol: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "0..0.1"}
          backend: {enum: [fast, reference], default: fast, description: "fast (compiled) | reference (solve_ivp / scipy expm)"}
      sim:
        type: object
        additionalProperties: false
        required: [dt, t_end, envelope_window, impulse, random]
        properties:
          dt: {type: number, exclusiveMinimum: 0, maximum: 1, description: "s, 0..1"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10000, description: "s, 0..10000"}
          envelope_window: {type: number, exclusiveMinimum: 0, description: "s, > 0"}
          impulse:
            type: object
            additionalProperties: false
            required: [amplitude, duration]
            properties:
              amplitude: {type: number, description: "N"}
              duration: {type: number, exclusiveMinimum: 0, description: "s, > 0"}
          random:
            type: object
            additionalProperties: false
            required: [amplitude, seed]
            properties:
              amplitude: {type: number, minimum: 0, description: "N, >= 0"}
              seed: {type: integer, minimum: 0}
      studies:             # issue 12 evidence tables
        type: object
        additionalProperties: false
        required: [enabled, damping_models, random, ramp]
        properties:
          enabled: {type: boolean, description: "build the issue-12 tables with rule all"}
          damping_models: {type: array, minItems: 1, items: {enum: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]}}
          random:
            type: object
            additionalProperties: false
            required: [damping_models, seeds, directions, band_limit_factor, transient]
            properties:
              damping_models: {type: array, minItems: 1, items: {enum: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]}}
              seeds: {type: array, minItems: 1, items: {type: integer, minimum: 0}}
              directions: {type: array, minItems: 1, items: {enum: [y, z, yz]}}
              band_limit_factor: {type: number, exclusiveMinimum: 0, maximum: 100, description: "0..100"}
              transient: {type: number, minimum: 0, description: "s, >= 0, below sim.t_end"}
          ramp:
            type: object
            additionalProperties: false
            required: [damping_models, zeta_c, t_ramp, substeps]
            properties:
              damping_models: {type: array, minItems: 1, items: {enum: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]}}
              zeta_c: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 5}}
              t_ramp: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
              substeps: {type: integer, minimum: 1, maximum: 100, description: "1..100"}
  beams:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/beam"}
  modal_cases:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [beam, warping, root_warping, n_pairs, spin]
      properties:
        beam: {type: string, description: "name of a beam under 'beams'"}
        warping: {type: boolean}
        root_warping: {type: string, enum: [clamped, free]}
        n_pairs: {type: integer, minimum: 1, maximum: 100, description: "conjugate mode pairs kept, 1..100"}
        spin_effects:
          type: object
          additionalProperties: false
          description: "switch spin terms off to isolate them (default: both on)"
          properties:
            gyroscopic: {type: boolean, default: true}
            softening: {type: boolean, default: true}
        spin:
          type: object
          additionalProperties: false
          required: [omega_star_max, n_points]
          properties:
            omega_star_max: {type: number, minimum: 0, maximum: 100, description: "largest Omega*, 0..100"}
            n_points: {type: integer, minimum: 1, maximum: 10000, description: "grid points, 1..10000"}
  modal_solver:
    type: object
    additionalProperties: false
    required: [tol, shift_fraction]
    properties:
      tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, description: "ARPACK tolerance, (0, 1e-4]"}
      shift_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.95, description: "(0, 0.95]"}
  beam_reports:
    type: object
    additionalProperties: false
    required: [table_3_2, table_3_3, table_3_4, table_3_5, table_3_6, mode_shapes, spin_curves]
    properties:
      table_3_2: &points_and_modes
        type: object
        additionalProperties: false
        required: [omega_star, n_modes]
        properties:
          omega_star: {$ref: "#/$defs/omega_star_list"}
          n_modes: {$ref: "#/$defs/n_modes"}
      table_3_3:
        type: object
        additionalProperties: false
        required: [n_modes]
        properties:
          n_modes: {$ref: "#/$defs/n_modes"}
      table_3_4: *points_and_modes
      table_3_5: *points_and_modes
      table_3_6: *points_and_modes
      mode_shapes: *points_and_modes
      spin_curves:
        type: object
        additionalProperties: false
        required: [n_modes]
        properties:
          n_modes: {$ref: "#/$defs/n_modes"}
