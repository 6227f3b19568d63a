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
  # --- solar wing (issue 4) ---
  # --- spacecraft with rotating wings (issue 4) ---
  # --- smart beam and vibration control (issue 3) ---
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
