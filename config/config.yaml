# flexsc workflow configuration.  SI units throughout (units in the comments).
# Validated against workflow/schemas/config.schema.yaml before any rule runs.
# Changing a value re-runs only the rules that use it (every value reaches its rules
# through `params:`).

# ---------------------------------------------------------------------------
# Named run: an overlay with `run: {name: my_study}` writes every output, log and benchmark
# under results/my_study/, logs/my_study/, benchmarks/my_study/; the default run (name "")
# is the book's tree results/ (README, "Your own study").
# ---------------------------------------------------------------------------
run:
  name: ""                     # -, letters, digits, '_' and '-'; "" is the default run

# ---------------------------------------------------------------------------
# Beams of book 3.2.1 (Table 3.1, and the symmetric beam of Table 3.2 from
# Banerjee & Su 2004).  Corrected values are the defaults; `printed:` holds what the
# book prints, used instead when `values: printed` (see docs/errata.md and docs/spinning_beam.md, Deviations).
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
    EI_z: 2.702e+4          # printed 2702: erratum, see docs/errata.md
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
    m: 0.1134              # printed 0.133: erratum, see docs/errata.md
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
#   spin_effects  optional {gyroscopic: bool, softening: bool} to switch spin terms off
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
  table_3_5: {omega_star: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0], n_modes: 6}
  table_3_6: {omega_star: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0], n_modes: 6}
  mode_shapes: {omega_star: [0.0, 1.0], n_modes: 4}   # Figs 3.2, 3.3 (Example III)
  spin_curves: {n_modes: 4}                          # Figs 3.4-3.7

# === solar wing (book 2.3.3, 3.2.2; docs/solar_wing.md) ===
# Spinning solar wing of book 2.3.3 / 3.2.2: yoke (two arms + cross bar, aluminium tubes)
# and three honeycomb panels in a row along x_s (the span and spin axis), rigidly connected.
# The book does not give the geometry (Fig 3.8 missing): `geometry` holds the CALIBRATED
# values (pinned; `calibration.mode: refit` re-fits them, `none` uses your own wing as it is;
# see docs/solar_wing.md).
solar_wing:
  materials:                       # Table 3.7
    yoke:  {E: 70.0e+9, nu: 0.3, rho: 2700.0}    # Pa, 1, kg/m^3 (aluminium alloy)
    panel: {E: 28.0e+9, nu: 0.3, rho: 150.0}     # Pa, 1, kg/m^3 (Al honeycomb sandwich)
  geometry:
    panel_length: 1.349                # m, each panel along x_s
    panel_width: 2.33032                # m, along y_s
    panel_thickness: 0.0124981          # m, equivalent homogeneous plate
    nonstructural_mass: 4.93242          # kg/m^2, cells and harness (mass, no stiffness)
    yoke_length: 1.16749                 # m, hinge to the panels' root edge
    yoke_root_half_spacing: 0.02     # m, arm root points at y = +-this (clamped)
    yoke_tip_fraction: 1.0          # 1, arm tips at y = +-fraction * panel_width/2
    yoke_tube_radius: 0.0209579          # m, outer radius of the yoke tubes
    yoke_tube_wall: 0.01           # m, wall thickness of the yoke tubes
    joint_gap: 0.497593                  # m, width of the panel-to-panel joint strips
    joint_thickness: 0.00818979          # m, equivalent plate thickness of the joint strips
    joint_nonstructural_mass: 15.6218   # kg/m^2, hinge mass on the joint strips
  drilling_factor: 1.0e-3            # 1, drilling penalty in units of G t per unit area
  mesh:
    n_span: 12                       # plate elements along x_s per panel
    n_width_inner: 12                # plate elements across, between the arm tips (even)
    n_width_outer: 1                 # plate elements across each strip outside the arm tips
                                     # (unused when yoke_tip_fraction = 1)
    n_arm: 16                        # beam elements per yoke arm
  calibration:
    mode: verify                     # verify: check the geometry against the targets; refit: re-fit it;
                                     # none: use the geometry as it is (your own wing, not checked)
    tolerance_frequency: 0.03        # 1, relative, each target mode
    tolerance_mass: 0.03             # 1, relative, mass and each hinge inertia
    max_evaluations: 60              # least-squares steps (each Jacobian costs len(free) more)
    free: [panel_length, panel_width, panel_thickness, nonstructural_mass, yoke_length,
           yoke_root_half_spacing, yoke_tube_radius, yoke_tube_wall, joint_gap,
           joint_thickness, joint_nonstructural_mass]
    bounds:                          # [lower, upper] of each free parameter (SI)
      panel_length: [0.5, 3.0]
      panel_width: [1.0, 4.0]
      panel_thickness: [0.003, 0.1]
      nonstructural_mass: [0.1, 30.0]
      yoke_length: [0.2, 3.0]
      yoke_root_half_spacing: [0.02, 1.5]
      yoke_tip_fraction: [0.1, 1.0]
      yoke_tube_radius: [0.005, 0.15]
      yoke_tube_wall: [0.0005, 0.01]
      joint_thickness: [0.0005, 0.1]
      joint_nonstructural_mass: [0.01, 400.0]
      joint_gap: [0.01, 0.5]
    targets:                         # Table 3.8 (first six) and 3.3.1
      mass_kg: 118.6
      hinge_inertia_kg_m2: [53.6, 1607.9, 1661.6]
      modes:
        - {description: "1st out-of-plane bending", frequency_hz: 0.318}
        - {description: "1st in-plane bending", frequency_hz: 0.857}
        - {description: "1st torsion", frequency_hz: 1.774}
        - {description: "2nd out-of-plane bending", frequency_hz: 1.797}
        - {description: "3rd out-of-plane bending", frequency_hz: 4.514}
        - {description: "2nd torsion", frequency_hz: 5.185}
  modal:
    n_modes: 10                      # cantilever modes and mode pairs per spin speed
    tol: 1.0e-6                      # ARPACK tolerance of the sweep (overrides modal_solver.tol;
                                     # the Rayleigh-quotient refinement brings f to ~1e-9)
    spin:                            # Omega* = Omega / omega_1,0 (Eq 3.3)
      omega_star_max: 0.5
      n_points: 21
      extra_points: [0.1, 0.5]       # the book's anchors (3.2.2.2)
  figures:
    n_modes: 10                      # modes drawn in Figs 3.13-3.15

# Study beyond the book (docs/solar_wing.md, Gaps closed): can the calibrated layout reach
# Table 3.8 modes 7-10?  Its own top-level section so that the wing rules' params (the whole
# solar_wing section) stay unchanged.
solar_wing_study:
  enabled: true                      # false: not built by `rule all`
  n_modes: 16                        # cantilever modes computed for the type matching
  step: 1.0e-3                       # relative step of the sensitivities d r / d ln p
  trust: [0.1, 0.3, 1.0]             # |d ln p| limits of the linearised trade-off
  mesh: {n_span: 6, n_width_inner: 6, n_arm: 8}   # coarse mesh of the 10-mode re-fit
  max_evaluations: 20                # least-squares steps of the 10-mode re-fit

# === spacecraft with rotating wings (book 2.4, 3.3; docs/spacecraft.md) ===
# Platform with two solar wings hinged at +r_os and -r_os, each rotating about its x_s axis
# (parallel to the body x axis) by the prescribed angle gamma(t) (book 2.4, 3.3.1).
# Frames and signs: see workflow/flexsc/spacecraft/ and docs/spacecraft.md.
spacecraft:
  parameter_set: book        # book | fe: the set the simulations and later stages use
  platform_inertia: [2666.7, 2666.7, 1666.7]   # kg m^2, platform about o, body axes (3.3.1)
  wing:
    hinge_inertia: [53.6, 1607.9, 1661.6]      # kg m^2, each wing about its hinge, wing axes
    r_os: [1.0, 0.0, 0.0]                      # m, hinge of wing 1 (wing 2 at -r_os, mirrored)
  damping_ratio: 0.0         # 1, modal damping of the wing modes (book: zero)
  book:                      # the printed parameter set (Eq 3.4, 3.5, Table 3.8)
    J_gamma0: [[2774.0, 0.0, 0.0], [0.0, 7187.7, 0.0], [0.0, 0.0, 5695.0]]   # kg m^2, Eq 3.4 at gamma = 0
    D_gamma0:                # kg^0.5 m, Eq 3.5 at gamma = 0 (rows x, y, z; six modes)
      - [0.0, 0.0, 8.433, 0.0, 0.0, -3.4535]
      - [63.5, 0.0, 0.0, 19.26, 8.99, 0.0]
      - [0.0, 67.3, 0.0, 0.0, 0.0, 0.0]
    frequency_hz: [0.318, 0.857, 1.774, 1.797, 4.514, 5.185]   # Hz, Table 3.8
    mode_types: [out_of_plane, in_plane, torsion, out_of_plane, out_of_plane, torsion]
    # m kg^-0.5: z_s displacement of wing 1's tip per modal coordinate (assumption: the print
    # has no mode shapes; a uniform cantilever has |phi(L)| = 2/sqrt(m) per wing and the six
    # coordinates are two-wing combinations, so 2/sqrt(2 m) for the out-of-plane modes)
    tip_modal_displacement: [0.12986, 0.0, 0.0, 0.12986, 0.12986, 0.0]
    # m kg^-0.5: y_s displacement of wing 1's tip per modal coordinate (same assumption, in-plane mode)
    tip_modal_displacement_y: [0.0, 0.12986, 0.0, 0.0, 0.0, 0.0]
  fe:
    enabled: true            # needs results/modal/solar_wing.h5 (the solar-wing stage)
    n_modes: 6               # cantilever modes per wing (2 n coordinates for the two wings)
  gamma_grid_deg: {start: 0.0, stop: 360.0, step: 2.5}   # deg, grid of the system artefacts
  frequency_angles_deg: [0.0, 45.0, 90.0]   # deg, Table 3.9 and Fig 3.20
  n_system_modes: 6          # elastic modes reported in Table 3.9
  bode: {f_min_hz: 0.01, f_max_hz: 10.0, n_points: 1500}   # Hz, Fig 3.20
  simulation:                # zero-input responses (3.3.4, Figs 3.21-3.28)
    wing_rates_dps: [5.0, 20.0]   # deg/s, constant wing rates
    gamma0_deg: 0.0          # deg, wing angle at t = 0
    duration: 30.0           # s
    output_step: 0.02        # s, sampling of the stored histories
    method: DOP853           # scipy.integrate.solve_ivp method
    rtol: 1.0e-10            # 1, relative tolerance
    atol: 1.0e-12            # state units, absolute tolerance
    backend: fast            # fast: compiled RHS + DOP853 (flexsc.spacecraft.fast); reference: scipy solve_ivp
    momentum_rtols: [1.0e-7, 1.0e-9, 1.0e-11]   # 1, tolerances of the momentum-drift study
    initial:
      tip_deflection: 0.1    # m, quasi-static deflection of the panel's free end (point A)
      direction: z           # x | y | z: wing axis of the deflection (z: out of plane)
      wing_pattern: antisymmetric   # antisymmetric | symmetric | single (fe set: second wing)
      attitude_quaternion: [1.0, 0.0, 0.0, 0.0]   # 1, scalar first, body -> inertial
      angular_velocity: [0.0, 0.0, 0.0]           # rad/s, body axes

# === smart beam and vibration control (book 2.3.2, 4.2-4.4; docs/smart_beam.md) ===
# Spinning smart beam (book 2.3.2, 4.2-4.4).  The host beam is an entry of `beams`: the
# Example III beam of Table 3.1 (corrected mass), the beam of the spinning-beam tables too.
smart_beam:
  beam: example_3          # -, name of the host beam in `beams` (its section properties and length)
  n_elements: 50           # 1, finite elements of the smart beam's mesh (4.2.3.1: fifty)
  patch:                   # PZT, 4.2.3.1 and Table 4.1
    length: 0.054          # m
    width: 0.020           # m
    thickness: 0.001       # m
    E: 5.0e+10             # Pa
    rho: 7600.0            # kg/m^3
    e31: -7.5              # C/m^2
    d31: -1.5e-10          # m/V (not used by the model)
    eps33: 1.5e-8          # F/m, permittivity (not in the book: typical PZT, 1700 eps0)
    max_field: 2.0e+6      # V/m
    surface_distance: 0.0109   # m, neutral axis to bonded surface (slit tube radius e_y/2)
  voltage_limit: 1000.0    # V, actuator saturation (Eq 4.18-4.19)
  patches:                 # actuator/sensor patches: face y|z, side +1|-1, x_start m from root
    - {name: a_root_z, role: actuator, face: z, side: 1, x_start: 0.0}
    - {name: a_root_y, role: actuator, face: y, side: 1, x_start: 0.0}
    - {name: a_1_z, role: actuator, face: z, side: 1, x_start: 1.0}
    - {name: a_2_z, role: actuator, face: z, side: 1, x_start: 2.2}
    - {name: a_3_z, role: actuator, face: z, side: 1, x_start: 3.5}
    - {name: s_root_z, role: sensor, face: z, side: -1, x_start: 0.0}
    - {name: s_root_y, role: sensor, face: y, side: -1, x_start: 0.0}
    - {name: s_1_z, role: sensor, face: z, side: -1, x_start: 1.0}
    - {name: s_2_z, role: sensor, face: z, side: -1, x_start: 2.2}
    - {name: s_3_z, role: sensor, face: z, side: -1, x_start: 3.5}
  modal:
    Omega: [0.0, 1.8849556, 3.1415927, 3.7699112]   # rad/s: 0, 0.6pi, 1.0pi, 1.2pi
    n_pairs: 8
  lqr:                     # complex-mode LQR (4.2.1), multi-input case of 4.2.3.2
    Omega: 3.0             # rad/s, design spin speed
    n_pairs: 2             # first two modes
    actuators: [a_root_z, a_root_y]
    q_energy: 1.0e+4       # weight on 2 x mechanical energy [1/J]
    r: 1.0e-6              # weight on voltages [1/V^2]
  saturated:               # low-gain / nested / gain-scheduled control under saturation (4.2.2-4.2.3.2)
    Omega: 3.0             # rad/s, spin speed (not printed in 4.2.3)
    n_pairs: 2             # first two modes
    actuators: [a_root_z, a_root_y]
    x0: [[1.0, 1.0], [1.0, -1.0]]   # initial modal coordinates (re, im): 1+i, 1-i (book)
    x0_scale: 0.01         # scale of x0 (modes normalised to max |q| = 1; book's scaling unknown)
    N: 2                   # nested levels beyond the low-gain one (Case II, III)
    eps_ratio: 10.0        # eps_{i+1} / eps_i
    alpha_max: 100.0       # upper end of the search for each level's alpha cap
    t_end: 50.0            # s
    dt: 0.01               # s, output step (and switch check)
    rtol: 1.0e-8           # solve_ivp (Case III)
    atol: 1.0e-10          # solve_ivp, relative to x0_scale
    settle_fraction: 0.02  # settling: tip envelope below this fraction of its peak
  smc:                     # sliding-mode control vs LQR, both saturated (4.4); model, x0: saturated
    sliding_poles: [-1.0, -1.5]   # 1/s, eigenvalues of the sliding dynamics
    k: 0.01                # reaching gain [modal units/s]
    Phi: 0.01              # boundary layer of sat(sigma / Phi) [modal units]
    lam: 0.5               # 1/s, linear reaching term
    lqr_q_energy: 1.0e+4   # LQR compared with: weight on 2 x energy
    lqr_r: 1.0e-6          # 1/V^2
    t_end: 20.0            # s
  ppf:                     # gain-scheduled PPF (4.3)
    Omega_book: 3.7699112  # rad/s, 1.2 pi, the book's case
    Omega_if_divergent: 3.4  # rad/s, used instead of the printed 1.2 pi (past the critical speed: erratum); any other speed past it is refused
    n_filters: 5           # controlled modes (one filter each)
    pairs:                 # [actuator, sensor] of filter j (tuned to mode j)
      - [a_root_z, s_root_z]
      - [a_root_y, s_root_y]
      - [a_1_z, s_1_z]
      - [a_2_z, s_2_z]
      - [a_3_z, s_3_z]
    n_pairs: 5             # retained complex mode pairs of the design/simulation model
    spillover_pairs: 8     # pairs of the model used for the spillover check
    zeta_structure: 0.005  # structural modal damping ratio
    damping_model: complex_rate   # how zeta_structure enters: decay rate 0.005 1/s on every spinning mode
                           # (evidence: results/tables/ppf_damping_models.csv, docs/smart_beam.md, Gaps
                           # closed); nonspinning: modal damping of the non-spinning modes
    tune_to: bare          # filters K_c = omega_i^2, C_c = 2 zeta_c omega_i from the bare host beam's modes (the
                           # book's printed K_c at rest are its Table 3.4 row); patched: the beam with its patches
    zeta_c: 0.5            # compensator damping ratio (book: C_c = omega_i)
    q_energy: 1.0          # state weight on 2 x mechanical energy [1/J]
    r_rel: 1.0e-2          # voltage weight r = r_rel / voltage_limit^2 [1/V^2]
    log10_gain_bounds: [-2.0, 4.0]   # search range of log10 G_i (G in V/V)
    de: {seed: 1, popsize: 10, maxiter: 300, tol: 1.0e-6, criterion: auto}   # differential evolution of the gains; criterion auto: the cost on the balanced real closed loop (4x cheaper, exact to 1e-14), complex: the complex-mode cost
  ramp:                    # spin ramp with invariable / scheduled PPF (4.3.2.3, Fig 4.7)
    Omega_end: 3.1415927   # rad/s, 1.0 pi
    t_ramp: 50.0           # s, linear ramp 0 -> Omega_end
    t_end: 50.0            # s
    dt_out: 0.02           # s, output step
    tip_w0: 0.02           # m, initial static z tip displacement
    n_basis: 10            # real non-spinning modes of the fixed reduced basis
    schedule_Omega: [0.0, 0.7853982, 1.5707963, 2.3561945, 3.1415927]   # rad/s, PPF design grid
    settle_fraction: 0.05  # settling: |tip| below this fraction of its peak
    rtol: 1.0e-7           # solve_ivp
    atol: 1.0e-9           # solve_ivp, relative to tip_w0
    backend: fast          # fast: compiled RK45 / exponential midpoint (flexsc.structures.spin_ramp_fast), reference: solve_ivp / scipy expm
  sim:                     # 4.3.2 simulations (exact discretisation)
    dt: 0.01               # s, step (zero-order hold of the load)
    t_end: 50.0            # s
    envelope_window: 5.0   # s, window of the envelope at t_end
    impulse: {amplitude: 0.1, duration: 0.1}   # N, s; tip, z direction
    random: {amplitude: 0.01, seed: 7}         # N (std of a Gaussian, held over dt), seed
  # ppf.damping_model (default complex_rate, above): how zeta_structure enters, one of
  #   nonspinning | complex_reduced | complex_full | complex_rate | complex_rate_full
  #   (structures.smart_beam.DAMPING_MODELS; evidence: results/tables/ppf_damping_models.csv);
  #   flexsc.stages.smart_beam uses nonspinning only when it is called without the key
  studies:                 # studies beyond the book of 4.3.2 (docs/smart_beam.md, Gaps closed): new outputs only
    enabled: true          # false: not built by `rule all` (e.g. a reduced test config)
    damping_models: [nonspinning, complex_reduced, complex_full, complex_rate, complex_rate_full]
    random:                # 4.3.2.2 readings: load bandwidth, direction, measure
      damping_models: [nonspinning, complex_rate]
      seeds: [7, 8, 9]
      directions: [z, y, yz]   # tip load along z (book), y, both (independent streams)
      band_limit_factor: 1.25  # band-limited load: Butterworth low-pass at this x the highest filter frequency
      transient: 10.0      # s, start of the "after the transient" measures
    ramp:                  # 4.3.2.3: invariable vs scheduled PPF over ramp durations and filter damping
      damping_models: [nonspinning, complex_rate]
      zeta_c: [0.5, 0.2]
      t_ramp: [10.0, 25.0, 50.0]   # s, ramp 0 -> ramp.Omega_end
      substeps: 2          # exponential-midpoint steps per ramp.dt_out
    design_speed:          # 4.3.2: the readings of the beam behind the 1.2 pi rad/s vector, the book's G as a case
      readings: [bare, patched, printed_mass, patch_mass_only, patch_stiffness_only, patch_offset_2x, I_s_centroid,
                 e_along_z, swapped_EI, mesh_10, mesh_20]   # flexsc.stages.smart_beam_errata.READINGS
      gain_scales: [0.001, 0.003, 0.01, 0.03, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]   # common factors on the book's printed G

# === input shaping (book 5.2-5.4; docs/shaping.md) ===
# Rest-to-rest slews of the spacecraft with rotating wings by variable-amplitude input
# shaping (book 5.2-5.4).  The plant is the spacecraft model of spacecraft.parameter_set.
shaping:
  maneuver:
    duration: 20.0             # s, slew time (bang-bang: accelerate duration/2, decelerate duration/2)
    target:                    # attitude to reach from identity; quaternion (w, x, y, z) or Euler
      quaternion: null         # 1, scalar first, body -> inertial; when given it overrides euler_deg
      euler_deg: [60.0, 45.0, 30.0]   # deg, roll, pitch, yaw (book 5.3.2)
      sequence: xyz            # scipy sequence: extrinsic x-y-z = intrinsic 3-2-1 (R = Rz Ry Rx)
    wing_rate_dps: 3.0         # deg/s, wings' rotation rate about x_s
    gamma0_deg: 0.0            # deg, wing angle at t = 0
    settle: 20.0               # s, free motion simulated after the slew (residuals over it)
  design:
    n_intervals: 100           # piecewise-constant intervals of the slew (dt = duration / n)
    n_modes: 3                 # designed modes: the first n of the model (book: 3)
    formulation: exact         # exact | book (Eq 5.17/5.24 class conditions, periods rounded to dt)
    zeta: null                 # 1, damping ratio assumed by the design; null: the plant's (spacecraft.damping_ratio)
    tol: 1.0e-10               # SLSQP ftol
    maxiter: 300               # SLSQP iterations
    max_constraint_residual: 1.0e-8   # a design whose constraints miss this fails its rule
  torque: flexible             # flexible: inverse dynamics of the nominal flexible model along the
                               # designed acceleration; rigid: Eq 5.10 rigid-body torque only
  shapers: [unshaped, zv, zvd, zvdd]
  robustness:
    freq_error_pct: [0.0, 5.0, 10.0]   # %, plant frequencies (1 + e) times the design's
    damping: [0.0, 0.01]               # 1, plant modal damping ratio
  sweep:                       # beyond the book: residual vibration maps, one job per chunk
    freq_error_pct: {min: -20.0, max: 20.0, n: 5}
    damping: {min: 0.0, max: 0.05, n: 3}
    chunks: 2                  # 1, jobs of the sweep (15 points of 4 shapers: ~1 s of CPU each with the compiled backend; raise it for a finer grid or a cluster)
  tradeoff:
    durations: [10.0, 20.0, 30.0, 40.0]   # s, slew times of the trade-off study
    shaper: zv
  solver: {rtol: 1.0e-8, atol: 1.0e-10, output_step: 0.05, backend: fast}   # DOP853; s; backend fast: compiled plant + integrator (flexsc.spacecraft.fast), reference: solve_ivp

# Study beyond the book (5.4.2; docs/shaping.md, Gaps closed): ZV vs ZVD vs ZVDD robustness with
# one cause of the unreproduced ordering removed per variant (stages.shaping.robustness_variant);
# own section so that the shaping rules' params stay unchanged.  book_setting = the default
# workflow's setting (three of six modes shaped, nominal torque), taken from
# results/sim/slew_<shaper>.h5 (no re-run).
shaping_study:
  enabled: true                      # false: not built by `rule all`
  variants: [three_modes, all_modes_shaped, tracking_torque, three_modes_tracking]   # + book_setting from the slews
  shapers: [zv, zvd, zvdd]
  freq_error_pct: [5.0, 10.0]        # %, plant frequencies (1 + e) times the design's (no damping)

# === sliding-mode attitude control on MRPs (book 6.3, Eq 6.51-6.57; docs/attitude.md) ===
attitude_smc:
  error: difference            # difference: sigma_e = sigma - sigma_d, G at sigma (Eq 6.53's G^-1(sigma) sigma_e) | composition
  settle_fraction: 0.01        # 1, settling band: principal-angle error below this fraction of the slew
  tip_window_s: 10.0           # s, window [0, t] of initial_tip_amplitude_mm ("at the beginning")
  # per-case metric CSVs gathered into results/tables/attitude_metrics.csv (the hinf_* cases come
  # from the H-infinity rules, attitude_hinf.smk; drop a case here if its rules are not in the workflow)
  metrics_cases: [hinf_hub_plate, hinf_spacecraft, hinf_spacecraft_tv, smc_hub_plate, smc_spacecraft]
  hub_plate:                   # 6.3.2.1: plant results/system/hub_plate.h5
    n_modes: 4                 # out-of-plane bending modes kept (damping: hub_plate.damping_ratio)
    theta0_deg: 60.0           # deg, initial hub angle (sigma = tan 15 deg = 0.2680)
    theta_target_deg: 0.0      # deg
    rate0_dps: 0.0             # deg/s, initial hub rate (not stated; 0)
    lam: 0.2                   # 1/s, sliding-surface gain lambda
    k: 0.1                     # N m, switching gain
    phi: 0.002                 # rad/s, boundary layer Phi (Eq 6.51)
    J_nom: null                # kg m^2, nominal inertia of the law; null: the plant's J_total
    torque_limit: null         # N m, actuator limit (null: unlimited, as the book's law)
    adaptive: {enabled: false, gamma_k: 1.0, k_max: 0.2}   # invented: k' = gamma_k |s| outside the layer (N m s/rad /s), cap N m
    duration: 50.0             # s
    backend: fast              # fast: the compiled loop (flexsc.control.hub_plate_loop, DOP853 only) | reference: solve_ivp with solver.method
    solver: {method: DOP853, rtol: 1.0e-8, atol: 1.0e-10, max_step: 0.05, output_step: 0.01}
  spacecraft:                  # 6.3.2.2, Table 6.2: plant results/system/spacecraft_<spacecraft.parameter_set>.h5
    euler0_deg: [0.0, 0.0, 0.0]          # deg, roll, pitch, yaw
    euler_target_deg: [60.0, 45.0, 30.0] # deg, roll, pitch, yaw
    euler_convention: "321"    # 321: R = Rz(yaw) Ry(pitch) Rx(roll) (project convention) | 123: R = Rx Ry Rz
    target_mrp: null           # optional MRP target overriding euler_target_deg (e.g. the printed [0.209, 0.255, 0.227])
    rate0_dps: [0.05, -0.2, 0.05]        # deg/s, body axes (Table 6.2)
    wing_rate_dps: 2.0         # deg/s, wings' rotation about x_s
    gamma0_deg: 0.0            # deg
    order: 1                   # 1: first-order time-varying model (J', D' kept) | 0: zero-order
    lam: 0.05                  # 1/s
    k: 50.0                    # N m
    phi: 0.002                 # rad/s
    J_nom_gamma_deg: 45.0      # deg, J_nom = J(gamma) of the plant (Eq 6.57: 45 deg)
    torque_limit: null         # N m per axis (null: unlimited)
    adaptive: {enabled: false, gamma_k: 1000.0, k_max: 100.0}   # invented, see hub_plate.adaptive
    duration: 120.0            # s
    backend: fast              # fast: the compiled loop (flexsc.control.spacecraft_smc_loop; DOP853, error difference) | reference: solve_ivp, the law in Python
    solver: {method: DOP853, rtol: 1.0e-6, atol: 1.0e-9, max_step: 0.1, output_step: 0.05}

# === hub-plate system (book 6.2.2.1 / 6.3.2.1, testbed 7.2; docs/attitude.md, Hub-plate) ===
hub_plate:
  hub_inertia: 7.33            # kg m^2, platform about the vertical axis y (7.2)
  yoke_inertia: 0.0            # kg m^2, yoke (not given; 0: r0 absorbs it)
  target_total_inertia: 10.00  # kg m^2, hub + yoke + plate (7.2; it also gives the 19.8 s of 6.3.2.1): the plate-root
                               # offset r0 is calibrated to it, so a heavier or thicker plate moves its root inward
  r0: null                     # m, plate-root offset from the hub axis; null: calibrated to target_total_inertia; a
                               # number: the root there and J_total follows (then target_total_inertia: null)
  r0_bracket: [0.0, 1.0]       # m, brentq bracket of the plate-root offset from the hub axis
  calibration_tol: 1.0e-9      # kg m^2, |J_total - target| after calibration
  plate:                       # aluminium plate "1.5 x 0.4 x 1.4 mm" read as m x m x mm (erratum 10)
    length: 1.5                # m, radial
    width: 0.4                 # m, vertical (along the hub axis)
    thickness: 1.4e-3          # m
    E: 70.0e+9                 # Pa (Table 3.7 Al; not given in 7.2)
    nu: 0.3                    # 1
    rho: 2700.0                # kg/m^3
  mesh: {n_length: 30, n_width: 8}   # ACM plate elements along the length and (even) across the width
  drilling_factor: 1.0e-3      # 1, drilling penalty (times G t) of the plate element
  n_modes: 4                   # out-of-plane bending modes kept (6.3.2.1: four modes)
  n_eig: 14                    # eigenpairs computed (torsion modes interleave; >= 2 n_modes)
  eig_residual_tol: 1.0e-6     # 1, max relative eigen-residual ||K phi - lam M phi|| / ||K phi||
  damping_ratio: 0.01          # 1, the plate's modal damping (6.3.2.1, 6.4.3): the one key of every stage that simulates the plate (attitude_smc, attitude_hinf, coupling; testbed.zeta: null)
  gauge_x: 0.03                # m, root strain-gauge position from the root, mid-width (7.2: "at the root")
  convergence_meshes: [[10, 4], [20, 4], [30, 8], [60, 8]]   # (n_length, n_width) of the mesh-convergence table

# === robust H-infinity attitude control (book 6.2, Eq 6.1-6.22; docs/attitude.md, H-infinity) ===
attitude_hinf:
  epsilon: 1.0e-6              # 1, regularisation of the aided system (6.11-6.14)
  level_factor: 2.0            # 1, design level = factor x bisected optimal level (central controller away from the optimum)
  gamma_bracket: [1.0e-4, 1.0e+4]   # 1, bisection bracket of the level (an unreachable upper level is refused)
  gamma_rtol: 1.0e-4           # 1, relative tolerance of the level bisection
  agreement_rtol: 1.0e-6       # 1, own DGKF vs SLICOT SB10FD closed-loop norm at the same level
  tolerances: {rtol: 1.0e-5, atol: 1.0e-8}   # solve_ivp (DOP853) tolerances of the closed-loop simulations (metrics unchanged to 5 digits at 1e-6)
  hub_plate:                   # plant results/system/hub_plate.h5
    n_modes: 4                 # bending modes in design and plant (damping: hub_plate.damping_ratio)
    weights:                   # z = [theta theta; rate theta'; tip tip; torque tau], w = [disturbance tau_d; noise]
      theta: 2.5               # 1/rad
      rate: 0.0                # s/rad
      tip: 0.0                 # 1/m
      torque: 10.0             # 1/(N m): 1/torque_limit
      disturbance: 0.01        # N m per unit w
      noise_theta: 1.0e-3      # rad per unit w
      noise_rate: 1.0e-3       # rad/s per unit w
    torque_limit: 0.1          # N m, the testbed wheel (7.2, Table 7.1)
    slew_deg: 10.0             # deg, rest-to-rest slew (6.4.3's 10 deg case)
    duration: 60.0             # s
    output_step: 0.05          # s
    disturbance: {torque: 0.01, start: 5.0, stop: 10.0, duration: 60.0}   # N m pulse on [start, stop) s at rest
    backend: fast              # fast: the compiled loop (flexsc.control.hub_plate_loop) | reference: solve_ivp (flexsc.control.hinf.simulate_loop)
    hinfsyn_initial_level: 1.0e+4   # SLICOT check of the optimal level: SB10FD level search below this (null: control.hinfsyn as shipped, 4-20 s)
  spacecraft:                  # plant: results/system/spacecraft_<spacecraft.parameter_set>.h5
    gamma_nominal_deg: 45.0    # deg, nominal wing angle (as J_nom of Eq 6.57)
    wing_rate_dps: 2.0         # deg/s (6.3.2.2)
    gamma0_deg: 0.0            # deg, wing angle at t = 0 of the time-varying case
    damping_ratio: 0.005       # 1, structural damping of plant and design, its own key (not spacecraft.damping_ratio: the book's 6.2.2 is lost, its set 0 fails the frozen-gamma check; docs/attitude.md)
    weights:
      theta: 11.46             # 1/rad: 1/(5 deg)
      rate: 0.0                # s/rad
      tip: 0.0                 # 1/m
      torque: 0.02             # 1/(N m): 1/torque_limit
      disturbance: 0.02        # N m per unit w
      noise_theta: 1.0e-2      # rad per unit w
      noise_rate: 1.0e-2       # rad/s per unit w
    torque_limit: 50.0         # N m per axis (chosen; the SMC case peaks at about 50 N m, Fig 6.15)
    target_euler321_deg: [5.0, 4.0, 3.0]   # deg, roll, pitch, yaw (small-angle maneuver)
    duration: 90.0             # s
    output_step: 0.1           # s
    disturbance: {torque: [5.0, 5.0, 5.0], start: 40.0, stop: 45.0}   # N m pulse in the time-varying case
    uncertainty_radius: 1.0e-4 # 1, |delta_i| bound used in the small-gain design (fraction of the normalised box)
    frozen_grid_step_deg: 5.0  # deg, frozen wing-angle grid 0..360 of the independent check
    hinfsyn_initial_level: 1.0e+4   # as hub_plate.hinfsyn_initial_level (control.hinfsyn: 5-15 s for this plant)

# === coupling control with piezo patches (book 6.4; docs/coupling_testbed.md) ===
coupling:
  n_modes: 4                   # plate bending modes kept (6.4.3); damping: hub_plate.damping_ratio (6.4.3 also says damping is "ignored": contradiction, 0.01 kept)
  patches:                     # MFC M-8514-P1 (Table 6.3) bonded at the plate root (6.4.3)
    n_basis: 4                 # bare-plate modes of results/system/hub_plate.h5 in the Rayleigh-Ritz basis
    mfc: {length: 0.085, width: 0.014, thickness: 3.0e-4, E: 30.336e+9, nu: 0.31, rho: 5440.0,
          d33: 460.0e-12, d31: -210.0e-12,
          pitch: 5.0e-4}       # m, interdigitated-electrode pitch: not in the book; Smart Material's P1 IDE pitch (0.5 mm)
    sites:                     # invented layout: 4 patches side by side on the +z face, 5 mm from the root, one channel
      - {x0: 0.005, y_c: -0.15, face: 1}
      - {x0: 0.005, y_c: -0.05, face: 1}
      - {x0: 0.005, y_c: 0.05, face: 1}
      - {x0: 0.005, y_c: 0.15, face: 1}
  ppf:                         # PPF of Eq 6.59-6.60, Omega_c = Omega (6.4.3); gains designed (docs/coupling_testbed.md, PPF design)
    zeta_c: 0.4                # 1, compensator damping ratio (the book's xi_c, Eq 6.59; 6.4.3)
    rule: designed             # designed: per-filter gains by the criterion below; equal_share: kappa / n_c each
    criterion: free_hub_energy # designed rule: free_hub_energy, the least plate energy under a hub torque (H2 norm of 6.65, hub free); clamped_decay, the largest slowest 6.61 decay rate
    kappa: 0.8                 # 1, equal_share rule only: static softening kappa_s (fraction of the 6.62 limit)
    kappa_grid: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]   # 1, designed rule: static softening kappa_s scanned (trade-off figure)
    kappa_max: 0.5             # 1, bound on kappa_s: a quasi-static load along B_a deflects the plate at most 1/(1-0.5) = 2x more
    voltage_margin: 0.95       # 1, the design slew's voltage must stay inside 0.95 x each voltage limit (never touching it)
    n_steps: 10                # simplex grid of the per-filter split: step kappa_s / n_steps
    design_case: slew_10deg_ppf   # case whose slew sets the voltage bound (the largest voltages of the 6.4 cases)
    design_t_end: 15.0         # s, length of the design slew simulated for the voltage bound (the reaching phase and first swings)
  voltage_limits: [-500.0, 1500.0]   # V, 6.4.3 (Table 6.3's [-1000, 1000] selectable)
  solver: {rtol: 1.0e-8, atol: 1.0e-10, max_step: 0.05, output_step: 0.01, backend: fast}   # DOP853; s; fast: the compiled loop (flexsc.control.hub_plate_loop), reference: solve_ivp
  metrics: {trend_window: 2.0, reached_frac: 0.01}   # s, moving-average trend of rate_jitter; 1 % band of attitude_reached_s
  attitude_law_study:          # 6.4.3 readings of the attitude law: name -> [case without PPF, case with PPF]
    lambda_0.2_k1_phi0.001: [slew_10deg, slew_10deg_ppf]                 # the default (docs: 6.4.3 attitude law)
    printed_lambda_1: [slew_10deg_printed, slew_10deg_printed_ppf]       # lambda = 1, k = 1, Phi = 0.001 as printed (6.4.3)
    hinf_robust: [slew_10deg_hinf, slew_10deg_hinf_ppf]                  # the 6.2 hub-plate H-infinity controller as the "robust control" (6.4.3 title)
  cases:                       # theta0: initial attitude error (deg), slewed to 0
    # 6.4.3: lambda = 0.2 with the printed k = 1, Phi = 0.001 (the reading the section's statements support,
    # docs/coupling_testbed.md, 6.4.3 attitude law); the printed lambda = 1 stays as the *_printed study cases
    slew_10deg:     {theta0_deg: 10.0, lam: 0.2, k: 1.0, phi: 0.001, ppf: false, t_end: 40.0, during: [0.0, 25.0], after: [26.0, 40.0]}
    slew_10deg_ppf: {theta0_deg: 10.0, lam: 0.2, k: 1.0, phi: 0.001, ppf: true, t_end: 40.0, during: [0.0, 25.0], after: [26.0, 40.0]}
    slew_10deg_printed:     {theta0_deg: 10.0, lam: 1.0, k: 1.0, phi: 0.001, ppf: false, t_end: 30.0, during: [0.0, 10.0], after: [15.0, 30.0]}
    slew_10deg_printed_ppf: {theta0_deg: 10.0, lam: 1.0, k: 1.0, phi: 0.001, ppf: true, t_end: 30.0, during: [0.0, 10.0], after: [15.0, 30.0]}
    # law hinf: the hub-plate H-infinity controller of 6.2 (results/control/hinf_hub_plate.h5, designed on the bare
    # plate for the 0.1 N m wheel: attitude_hinf.hub_plate.torque_limit), here on the plate with the patches
    slew_10deg_hinf:     {theta0_deg: 10.0, law: hinf, torque_limit: 0.1, ppf: false, t_end: 60.0, during: [0.0, 40.0], after: [41.0, 60.0]}
    slew_10deg_hinf_ppf: {theta0_deg: 10.0, law: hinf, torque_limit: 0.1, ppf: true, t_end: 60.0, during: [0.0, 40.0], after: [41.0, 60.0]}
    slew_60deg:     {theta0_deg: 60.0, lam: 0.2, k: 0.1, phi: 0.002, ppf: false, t_end: 50.0, during: [0.0, 40.0], after: [40.0, 50.0]}
    slew_60deg_ppf: {theta0_deg: 60.0, lam: 0.2, k: 0.1, phi: 0.002, ppf: true, t_end: 50.0, during: [0.0, 40.0], after: [40.0, 50.0]}

# === digital twin of the air-bearing testbed (book chapter 7, Table 7.1; docs/coupling_testbed.md) ===
testbed:
  sample_rate_hz: 1000.0       # Hz, controller rate (dSPACE; not in the book)
  record_step: 0.01            # s, stored history step
  backend: fast                # fast: the compiled sample loop (flexsc.testbed.twin_fast, ~100x faster); reference: the Python loop
  seed: 20180393               # numpy default_rng seed of the sensor noise (per case + seed_offset)
  zeta: null                   # 1, plate modal damping of the twin's plant; null: the plate's (hub_plate.damping_ratio). Own key: 7.4.3 finds the experiment decaying more slowly than the simulation
  drag: {viscous: 0.03,        # N m s/rad, air drag on the hub (invented: gives the negative rate after the 7.3 slew)
         quadratic: 0.0}       # N m s^2/rad^2 (off)
  instruments:
    fog: {scale_factor_mV_per_dps: 46.9, scale_factor_error: 0.001, bias_dps: 0.005, noise_dps: 0.02, enabled: true}
    strain: {gauge_factor: 2.15, gauge_factor_error: 0.0, excitation_V: 5.0, amplifier_gain: 1000.0, noise_V: 0.0005,
             enabled: true}
    adc: {bits: 16, full_scale_V: 10.0, enabled: true}
    lpf_rate: {order: 2, cutoff_hz: 5.0, enabled: true}
    lpf_strain: {order: 2, cutoff_hz: 20.0, enabled: true}
    wheel: {torque_limit: 0.1, h_max: 4.0, time_constant: 0.05, delay_steps: 10, enabled: true}   # lag s, delay samples (10 ms serial port)
    amplifier: {gain: 200.0, v_limits: [-500.0, 1500.0], dac_bits: 16, dac_full_scale_V: 10.0, enabled: true}
  bang_bang: {t0: 5.0, t_switch: 14.5, t_end: 24.0, level: 0.08}   # s, s, s, N m (7.3.1)
  shaped: {t0: 5.0, duration: 22.0, n_intervals: 88, n_modes: 2, order: 1, formulation: exact, tol: 1.0e-12,
           maxiter: 300, max_residual: 1.0e-8,   # invented VA design (chapter 5 solver), |tau| <= the wheel limit
           robust_order: 2, robust_mode: 1}      # VA torque convolved with a ZVD (order 2; 0 none, 1 ZV, 3 ZVDD) on free-hub mode 1
  sensitivity:                 # 7.3 comparison on off-design plates (torques designed on the nominal plate)
    cases: [bang_bang, shaped, shaped_nominal]
    frequency_scale: {min: 0.95, max: 1.05, n: 11}   # 1, every plate frequency times the scale
    damping: [0.002, 0.005, 0.01]                    # 1, plate modal damping of the simulated plate
  oscillation_windows: {cases: [smc, smc_ppf], window: 5.0, t_end: 40.0}   # s, s: 7.4 strain oscillation per window
  ppf_first_swing:             # 7.4 evidence: the in-slew strain oscillation under every PPF of two families (linear loop 6.65, hub free,
                               # the torque of the SMC-only twin run, voltage unsaturated): table testbed_7_4_ppf_first_swing.csv
    torque_case: smc           # the twin case (kind smc, no PPF) whose actual wheel torque drives every loop
    first_window: 5.0          # s, the first window [0, first_window] (the reaching torque's first swing), then the second
    kappa: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95]   # 1, static softening kappa_s of each PPF (< 1, Eq 6.62)
    mode1_share: 11            # 1, family book (Omega_c = Omega, zeta_c of the design): shares 0..1 of kappa_s on the mode-1 filter, the rest on mode 2
    omega_c_scale: [0.8, 1.0, 1.15, 1.3, 1.6, 2.0]   # 1, family single (one filter): Omega_c / Omega_1
    zeta_c: [0.1, 0.2, 0.4, 0.7, 1.0]                # 1, family single: the filter's damping ratio
    optimised:                 # the PPF of a family with the least oscillation during the slew, by differential evolution (rows <family>_optimised)
      families: [book, single] # book: Omega_c = Omega, zeta_c of the design, a kappa_j >= 0 per filter; single: one filter, kappa_s, Omega_c, zeta_c free
      strain_bounds: [1.5, null]   # 1, strain during the slew at most this times the loop without PPF (1.5: the 7.4 requirement); null: unbounded
      kappa_max: 0.95          # 1, largest static softening kappa_s searched (< 1, Eq 6.62)
      omega_c_scale: [0.2, 5.0]   # 1, family single: search range of Omega_c / Omega_1 (searched in log)
      zeta_c: [0.02, 2.0]      # 1, family single: search range of the filter's damping ratio
      de: {seed: 7402, popsize: 12, maxiter: 300, tol: 1.0e-4}   # -, 1, 1, 1: scipy differential_evolution; not converged fails the rule
  wheel_lag_study:             # 7.4 evidence: the in-slew strain against the wheel's torque lag (table testbed_7_4_wheel_lag.csv)
    cases: [smc, smc_ppf]      # -, twin cases of kind smc: without PPF (the reference of the ratios), then with PPF
    time_constant: [0.05, 0.2, 0.5, 1.0, 2.0]   # s, wheel torque lags (instruments.wheel.time_constant, 0.05 nominal), (0, 5]
  voltage_bound:               # 7.4 evidence: the least in-slew strain oscillation any patch voltage leaves under the torque of
                               # ppf_first_swing.torque_case (a linear programme, torque known in advance): testbed_7_4_voltage_bound.csv
    hold: [0.5, 0.2, 0.1, 0.05]   # s, voltage held over each step (multiples of the twin's record step), one row each, (0, 5]
    strain_bound: 1.5          # 1, strain during the slew at most this times the value without voltage (the 7.4 requirement), >= 1 or null
  ideal_solver: {rtol: 1.0e-8, atol: 1.0e-10, max_step: 0.05}
  trend_window: 2.0            # s
  reached_frac: 0.01           # 1
  cases:
    bang_bang:     {kind: bang_bang, t_end: 35.0, during: [5.0, 24.0], after: [25.0, 35.0]}   # after: from trend_window/2 past the maneuver
    shaped:        {kind: shaped, t_end: 35.0, during: [5.0, 28.7], after: [29.7, 35.0]}   # VA 22 s + ZVD 1.66 s
    shaped_nominal: {kind: shaped, robust_order: 0, t_end: 35.0, during: [5.0, 27.0], after: [28.0, 35.0]}   # VA alone
    smc:           {kind: smc, theta0_deg: 60.0, lam: 0.2, k: 0.1, phi: 0.05, ppf: false, t_end: 60.0, during: [0.0, 40.0], after: [41.0, 60.0]}
    smc_ppf:       {kind: smc, theta0_deg: 60.0, lam: 0.2, k: 0.1, phi: 0.05, ppf: true, t_end: 60.0, during: [0.0, 40.0], after: [41.0, 60.0]}
    lambda_0.2:    {kind: smc, theta0_deg: 60.0, lam: 0.2, k: 0.1, phi: 0.05, ppf: true, t_end: 60.0, during: [0.0, 40.0], after: [41.0, 60.0], seed_offset: 1}
    lambda_0.1:    {kind: smc, theta0_deg: 60.0, lam: 0.1, k: 0.1, phi: 0.05, ppf: true, t_end: 60.0, during: [0.0, 40.0], after: [41.0, 60.0], seed_offset: 2}
    lambda_0.05:   {kind: smc, theta0_deg: 60.0, lam: 0.05, k: 0.1, phi: 0.05, ppf: true, t_end: 60.0, during: [0.0, 40.0], after: [41.0, 60.0], seed_offset: 3}
    ideal_smc_ppf: {kind: smc, theta0_deg: 60.0, lam: 0.2, k: 0.1, phi: 0.05, ppf: true, ideal: true, t_end: 60.0, during: [0.0, 40.0], after: [41.0, 60.0]}

# Monte Carlo campaigns beyond the book (docs/montecarlo.md): a twin case of chapter 7 with the
# plate, the rigid inertia, the instruments and the initial state dispersed (SI units), the
# controller or torque the nominal design.  Sample i of a campaign draws from numpy
# default_rng([seed, i]) only: the chunk size does not change any sample.
montecarlo:
  confidence: 0.95             # 1, level of the binomial interval on each requirement's share
  interval: wilson             # wilson or exact (Clopper-Pearson)
  campaigns:
    twin_smc:
      subsystem: testbed
      case: smc
      samples: 200               # within the build budget with the compiled twin (~25 ms CPU per sample; docs/montecarlo.md: 100 000 on a cluster)
      chunk: 100
      seed: 2021071
      dispersions: &twin_closed_loop
        plate_frequency_scale: {distribution: uniform, min: 0.95, max: 1.05}          # 1 (the 7.3 study's range)
        plate_damping: {distribution: uniform, min: 0.002, max: 0.02}                 # 1
        rigid_inertia_offset: {distribution: normal, mean: 0.0, std: 0.2, min: -0.5, max: 0.5}   # kg m^2 (J = 10 kg m^2)
        fog_bias: {distribution: normal, mean: 8.73e-5, std: 4.4e-5, min: -4.4e-5, max: 2.2e-4}  # rad/s (0.005 deg/s nominal)
        fog_scale_factor_error: {distribution: normal, mean: 0.001, std: 0.001, min: -0.002, max: 0.004}   # 1 (Table 7.1: 0.1 %)
        gauge_factor_error: {distribution: uniform, min: -0.01, max: 0.01}           # 1 (Table 7.1: +-1 %)
        wheel_torque_limit: {distribution: uniform, min: 0.09, max: 0.11}            # N m (0.1 nominal)
        wheel_time_constant: {distribution: uniform, min: 0.03, max: 0.08}           # s (0.05 nominal)
        initial_attitude_offset: {distribution: normal, mean: 0.0, std: 0.0087, min: -0.026, max: 0.026}  # rad (0.5 deg std)
        initial_rate: {distribution: normal, mean: 0.0, std: 1.0e-3, min: -3.0e-3, max: 3.0e-3}           # rad/s
      requirements:
        - {metric: attitude_reached_s, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: root_strain_p2p_after_microstrain, comparison: "<=", threshold: 2.0, relative: true}
        - {metric: rate_jitter_p2p_after_dps, comparison: "<=", threshold: 1.5, relative: true}
    twin_smc_ppf:
      subsystem: testbed
      case: smc_ppf
      samples: 200
      chunk: 100
      seed: 2021072
      dispersions: *twin_closed_loop
      requirements:
        - {metric: attitude_reached_s, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: root_strain_p2p_after_microstrain, comparison: "<=", threshold: 2.0, relative: true}
        - {metric: rate_jitter_p2p_after_dps, comparison: "<=", threshold: 1.5, relative: true}
    twin_bang_bang:
      subsystem: testbed
      case: bang_bang
      samples: 200
      chunk: 100
      seed: 2021073
      dispersions: &twin_open_loop
        plate_frequency_scale: {distribution: uniform, min: 0.95, max: 1.05}          # 1
        plate_damping: {distribution: uniform, min: 0.002, max: 0.02}                 # 1
        rigid_inertia_offset: {distribution: normal, mean: 0.0, std: 0.2, min: -0.5, max: 0.5}   # kg m^2
        fog_bias: {distribution: normal, mean: 8.73e-5, std: 4.4e-5, min: -4.4e-5, max: 2.2e-4}  # rad/s
        gauge_factor_error: {distribution: uniform, min: -0.01, max: 0.01}           # 1
        wheel_time_constant: {distribution: uniform, min: 0.03, max: 0.08}           # s
        initial_rate: {distribution: normal, mean: 0.0, std: 1.0e-4, min: -3.0e-4, max: 3.0e-4}           # rad/s
      requirements:
        - {metric: root_strain_p2p_after_microstrain, comparison: "<=", threshold: 2.0, relative: true}
        - {metric: final_attitude_deg, comparison: ">=", threshold: 0.98, relative: true}
    twin_shaped:
      subsystem: testbed
      case: shaped
      samples: 200
      chunk: 100
      seed: 2021074
      dispersions: *twin_open_loop
      requirements:
        - {metric: root_strain_p2p_after_microstrain, comparison: "<=", threshold: 2.0, relative: true}
        - {metric: final_attitude_deg, comparison: ">=", threshold: 0.98, relative: true}
    coupling_slew_10deg:       # 6.4.3 10 deg slew, SMC alone (continuous simulation on the compiled loop)
      subsystem: coupling
      case: slew_10deg
      samples: 200              # ~0.05 s of CPU per sample on the compiled loop (tests/benchmarks/bench_hub_plate_loop.py)
      chunk: 100
      seed: 2021075
      dispersions: &coupling_plate
        plate_frequency_scale: {distribution: uniform, min: 0.95, max: 1.05}          # 1
        plate_damping: {distribution: uniform, min: 0.002, max: 0.02}                 # 1
        rigid_inertia_offset: {distribution: normal, mean: 0.0, std: 0.2, min: -0.5, max: 0.5}   # kg m^2
        initial_attitude_offset: {distribution: normal, mean: 0.0, std: 0.0087, min: -0.026, max: 0.026}  # rad
      requirements:
        - {metric: attitude_reached_s, comparison: "<=", threshold: 1.05, relative: true}
        - {metric: tip_vibration_amplitude_mm, comparison: "<=", threshold: 1.2, relative: true}
    coupling_slew_10deg_ppf:   # the same with the PPF designed on the nominal plate (6.4.3)
      subsystem: coupling
      case: slew_10deg_ppf
      samples: 200              # ~0.05 s of CPU per sample on the compiled loop (tests/benchmarks/bench_hub_plate_loop.py)
      chunk: 100
      seed: 2021076
      dispersions: *coupling_plate
      requirements:
        - {metric: attitude_reached_s, comparison: "<=", threshold: 1.05, relative: true}
        - {metric: tip_vibration_amplitude_mm, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: voltage_max_V, comparison: "<", threshold: 1500.0}                 # V, the MFC limit (6.4.3), not touched
        - {metric: voltage_min_V, comparison: ">", threshold: -500.0}                 # V, a sample at the limit has saturated
    coupling_slew_10deg_hinf:  # 6.4.3 10 deg slew closed by the 6.2 H-infinity controller (law hinf), PPF off
      subsystem: coupling
      case: slew_10deg_hinf
      samples: 200              # ~0.05 s of CPU per sample on the compiled loop (tests/benchmarks/bench_hub_plate_loop.py)
      chunk: 100
      seed: 2021077
      dispersions: *coupling_plate
      requirements:
        - {metric: attitude_reached_s, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: tip_vibration_amplitude_mm, comparison: "<=", threshold: 1.2, relative: true}
    smc_hub_plate:             # 6.3.2.1: the 60 deg SMC slew of the bare hub-plate (results/system/hub_plate.h5)
      subsystem: attitude_smc
      case: hub_plate
      samples: 200              # ~0.05 s of CPU per sample on the compiled loop (tests/benchmarks/bench_hub_plate_loop.py)
      chunk: 100
      seed: 2021078
      dispersions: &hub_plate_run
        plate_frequency_scale: {distribution: uniform, min: 0.95, max: 1.05}          # 1
        plate_damping: {distribution: uniform, min: 0.002, max: 0.02}                 # 1
        rigid_inertia_offset: {distribution: normal, mean: 0.0, std: 0.2, min: -0.5, max: 0.5}   # kg m^2 (J = 10 kg m^2)
        initial_attitude_offset: {distribution: normal, mean: 0.0, std: 0.0087, min: -0.026, max: 0.026}  # rad
        initial_rate: {distribution: normal, mean: 0.0, std: 1.0e-3, min: -3.0e-3, max: 3.0e-3}           # rad/s
      requirements:
        - {metric: settling_time_s, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: tip_vibration_amplitude_mm, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: robustness_margin_Nm, comparison: ">=", threshold: 0.0}            # N m, Eq 6.56: k >= tau_d + delta
    hinf_hub_plate:            # 6.2: the 10 deg H-infinity slew and disturbance pulse of the bare hub-plate
      subsystem: attitude_hinf
      case: hub_plate
      samples: 200              # ~0.05 s of CPU per sample on the compiled loop (tests/benchmarks/bench_hub_plate_loop.py)
      chunk: 100
      seed: 2021079
      dispersions: *hub_plate_run
      requirements:
        - {metric: settling_time_s, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: max_tip_displacement_mm, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: disturbance_peak_error_deg, comparison: "<=", threshold: 1.2, relative: true}
    smc_spacecraft:            # 6.3.2.2: the three-axis SMC slew of the spacecraft with wings turning at 2 deg/s
      subsystem: attitude_smc
      case: spacecraft
      samples: 200              # ~0.15 s of CPU per sample on the compiled loop (tests/benchmarks/bench_hub_plate_loop.py)
      chunk: 100
      seed: 2021080
      dispersions:
        platform_inertia_scale: {distribution: uniform, min: 0.95, max: 1.05}        # 1
        wing_frequency_scale: {distribution: uniform, min: 0.95, max: 1.05}          # 1
        wing_damping: {distribution: uniform, min: 0.0, max: 0.01}                   # 1 (nominal 0: spacecraft.damping_ratio)
        wing_rate_scale: {distribution: uniform, min: 0.8, max: 1.2}                 # 1 (2 deg/s nominal)
        initial_rate_x: {distribution: normal, mean: 0.0, std: 1.75e-4, min: -5.2e-4, max: 5.2e-4}   # rad/s (0.01 deg/s std)
        initial_rate_y: {distribution: normal, mean: 0.0, std: 1.75e-4, min: -5.2e-4, max: 5.2e-4}   # rad/s
        initial_rate_z: {distribution: normal, mean: 0.0, std: 1.75e-4, min: -5.2e-4, max: 5.2e-4}   # rad/s
      requirements:
        - {metric: settling_time_s, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: max_tip_displacement_mm, comparison: "<=", threshold: 1.2, relative: true}
        - {metric: robustness_margin_Nm, comparison: ">=", threshold: 0.0}            # N m, Eq 6.56
    shaping_zv:                # chapter 5 (5.3.2): the VA-ZV slew of the spacecraft, its torque designed on the nominal model
      subsystem: shaping
      case: zv
      samples: 16
      chunk: 8
      seed: 2021081
      dispersions:
        platform_inertia_scale: {distribution: uniform, min: 0.95, max: 1.05}        # 1
        wing_frequency_scale: {distribution: uniform, min: 0.95, max: 1.05}          # 1 (5.3.3 tries +5 and +10 %)
        wing_damping: {distribution: uniform, min: 0.0, max: 0.01}                   # 1 (nominal: spacecraft.damping_ratio)
      requirements:
        - {metric: residual_tip_z_peak_mm, comparison: "<=", threshold: 2.0, relative: true}
        - {metric: residual_attitude_error_peak_deg, comparison: "<=", threshold: 1.0}   # deg
