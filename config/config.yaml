# flexsc workflow configuration.  SI units throughout (units in the comments).
# Validated against workflow/schemas/config.schema.yaml before any rule runs.
# Changing a value re-runs only the rules that use it (every value reaches its rules
# through `params:`).

# ---------------------------------------------------------------------------
# Beams of book 3.2.1 (Table 3.1, and the symmetric beam of Table 3.2 from
# Banerjee & Su 2004).  Corrected values are the defaults; `printed:` holds what the
# book prints, used instead when `values: printed` (see README, deviations).
#   EI_y   N m^2  bending stiffness for w (deflection along z)
#   EI_z   N m^2  bending stiffness for v (deflection along y)
#   GJ     N m^2  Saint-Venant torsional stiffness (null: torsion not modelled)
#   EGamma N m^4  warping rigidity (used when a modal case has warping: true)
#   I_s    kg m   polar mass moment per length about the shear centre
#   m      kg/m   mass per length
#   L      m      length
#   e_y    m      centroid offset from the shear centre along the symmetry axis y
#   e_z    m      centroid offset along z (0 for the book's mono-symmetric sections)
#   EA     N      axial stiffness (null: the decoupled axial motion is not modelled)
#   n_elements    finite elements along the span
# ---------------------------------------------------------------------------
beams:
  symmetric:
    description: "Rectangular-section spinning beam of Table 3.2 (Banerjee & Su 2004)"
    EI_y: 582.996
    EI_z: 582.996
    GJ: null
    EGamma: 0.0
    I_s: null
    m: 2.87
    L: 1.29
    e_y: 0.0
    e_z: 0.0
    EA: null
    n_elements: 50
  example_1:
    description: "Table 3.1 Example I: semicircular open thin-walled section"
    EI_y: 6380.0
    EI_z: 2.702e+4          # printed 2702: erratum, see README
    GJ: 43.46
    EGamma: 0.10473
    I_s: 0.501e-3
    m: 0.835
    L: 0.82
    e_y: 0.0155
    e_z: 0.0
    EA: null
    n_elements: 50
    values: corrected      # corrected | printed
    printed:
      EI_z: 2702.0
  example_2:
    description: "Table 3.1 Example II: channel (square open) thin-walled section"
    EI_y: 1.436e+5
    EI_z: 2.367e+5
    GJ: 346.71
    EGamma: 536.51
    I_s: 3.17e-2
    m: 4.256
    L: 2.7
    e_y: 0.0735
    e_z: 0.0
    EA: null
    n_elements: 50
  example_3:
    description: "Table 3.1 Example III: slit circular thin-walled tube"
    EI_y: 185.5
    EI_z: 1670.0
    GJ: 0.022
    EGamma: 0.057
    I_s: 6.739e-5
    m: 0.1134              # printed 0.133: erratum, see README
    L: 5.91
    e_y: 0.0218
    e_z: 0.0
    EA: null
    n_elements: 50
    values: corrected
    printed:
      m: 0.133

# ---------------------------------------------------------------------------
# Modal cases: a beam, a warping model and a spin-speed sweep.
#   warping       true: warping rigidity EGamma in the stiffness; false: EGamma = 0
#   root_warping  clamped: warping DOF restrained at the root (the book's convention,
#                 also for its "without warping" results); free: free Saint-Venant torsion
#   n_pairs       conjugate mode pairs kept per spin speed (Eq 2.64-2.66)
#   spin          Omega* = Omega / omega0 (Eq 3.1-3.2) from 0 to omega_star_max in
#                 n_points steps; the tables' spin speeds are added to the grid
# ---------------------------------------------------------------------------
modal_cases:
  symmetric:              {beam: symmetric, warping: false, root_warping: clamped, n_pairs: 6, spin: {omega_star_max: 4.5, n_points: 91}}
  example_1:              {beam: example_1, warping: true,  root_warping: clamped, n_pairs: 8, spin: {omega_star_max: 4.0, n_points: 81}}
  example_1_nowarp:       {beam: example_1, warping: false, root_warping: clamped, n_pairs: 8, spin: {omega_star_max: 4.0, n_points: 81}}
  example_1_saint_venant: {beam: example_1, warping: false, root_warping: free,    n_pairs: 8, spin: {omega_star_max: 0.0, n_points: 1}}
  example_2:              {beam: example_2, warping: true,  root_warping: clamped, n_pairs: 8, spin: {omega_star_max: 4.0, n_points: 81}}
  example_2_nowarp:       {beam: example_2, warping: false, root_warping: clamped, n_pairs: 8, spin: {omega_star_max: 4.0, n_points: 81}}
  example_2_saint_venant: {beam: example_2, warping: false, root_warping: free,    n_pairs: 8, spin: {omega_star_max: 0.0, n_points: 1}}
  example_3:              {beam: example_3, warping: true,  root_warping: clamped, n_pairs: 8, spin: {omega_star_max: 1.5, n_points: 76}}

# Eigen-solver settings (shift-invert Arnoldi, Rayleigh-quotient refinement)
modal_solver:
  tol: 1.0e-8             # ARPACK relative tolerance (eigenvalues are then refined)
  shift_fraction: 0.5     # shift at -shift_fraction * lowest non-spinning frequency

# ---------------------------------------------------------------------------
# Tables and figures of book 3.2.1 (spin speeds as Omega*, mode counts)
# ---------------------------------------------------------------------------
beam_reports:
  table_3_2: {omega_star: [0.0, 2.0, 3.5, 4.0], n_modes: 4}
  table_3_3: {n_modes: 7}
  table_3_4: {omega_star: [0.0, 0.2, 0.4, 0.6, 0.8, 1.0], n_modes: 5}
  table_3_5: {omega_star: [0.0, 1.0, 2.0, 3.0, 4.0], n_modes: 6}
  table_3_6: {omega_star: [0.0, 1.0, 2.0, 3.0, 4.0], n_modes: 6}
  mode_shapes: {omega_star: [0.0, 1.0], n_modes: 4}   # Figs 3.2, 3.3 (Example III)
  spin_curves: {n_modes: 4}                          # Figs 3.4-3.7

# === solar wing (issue 4) ===

# === spacecraft with rotating wings (issue 4) ===

# === smart beam and vibration control (issue 3) ===
