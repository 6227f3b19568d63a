# The validation report's reference: for every number the book publishes that the workflow
# computes, where the computed value is (a table of results/tables, a pandas query selecting its
# rows, a column), where the book value is (a column of that table, which the table took from
# book_values_*.yaml, or `book_ref: <file stem>:<key path>` into those files), the tolerance
# (relative, |computed - book| / |book|), and, where the book is wrong or not reproduced, the
# status with its evidence.  Numbers printed in the text but not computed yet are entries without
# a table (status missing).  Read by rule validation_report (flexsc.reports.validation).
#
# Coverage (how no published number is left out): every row of every result table that has a
# `book` column is selected by its table's entry; the tables whose book values are held out of
# our copy (3.5, 3.6, 3.9) row by row; every claim of CH6_7_GUIDE section 5 that a rule computes;
# and an audit of the prose of chapters 3-5 line by line (2026-12-15): of its 54 result numbers
# (inputs and the numbered tables aside) 41 had rows; the others are the 3.2.2.2 spin rate and
# reductions, the 3.3.2.1 inertia changes (computed since), f2-f5 at 1.2 pi rad/s (errata), the
# 5.3.2 ZV residual, the 0.1 m deflection of 3.3.4 (zero_input_deflection) and the 90 deg phase of
# 3.2.1.3 (mode_phases_example_3), both computed since. The SMC-only "nearly 40 s" of 7.4 was added with them.
tolerance: 0.01

# The config that sets the book's setting of the numbers of each section (prefixes of dotted config
# keys; an entry may list its own under `depends`).  A run whose config differs from the default
# config (the book's setting) under one of them reports the section's numbers as `not_comparable`,
# naming the keys, with the values it computed.
depends_by_section:
  "3.2.1": [beams, modal_cases, modal_solver, beam_reports]
  "3.2.2": [solar_wing]
  "3.3": [solar_wing, spacecraft]
  "4": [smart_beam]
  "5": [shaping, spacecraft, solar_wing]
  "6.2": [attitude_hinf, hub_plate, spacecraft, solar_wing]
  "6.3": [attitude_smc, hub_plate, spacecraft, solar_wing]
  "6.4": [coupling, hub_plate]
  "7": [testbed, hub_plate]

entries:
  # ---------------------------------------------------------------- chapter 3.2.1: spinning beams
  - section: "3.2.1 Table 3.2"
    table: table_3_2
    where: "book == book"
    label: "symmetric beam, Omega* = {omega_star}, mode {mode}"
    quantity: "omega*"
    unit: "1"
    computed: value
    book: book
    tolerance: 1.0e-3
    overrides:
      - where: "omega_star == 3.5 and mode == 1"
        status: erratum
        evidence: "book prints 0; |3.516 - Omega*| = 0.016 exactly (docs/spinning_beam.md, Deviations 7)"
  - section: "3.2.1 Table 3.3"
    table: table_3_3
    where: "book == book"
    label: "{example}, mode {mode}, warping {warping}"
    quantity: "f"
    unit: "Hz"
    computed: value_hz
    book: book
    tolerance: 1.0e-3
  - section: "3.2.1 Table 3.4"
    table: table_3_4
    where: "book == book"
    label: "Example III (m = 0.1134 kg/m, erratum of Table 3.1), Omega* = {omega_star}, mode {mode}"
    quantity: "f"
    unit: "Hz"
    computed: value_hz
    book: book
    tolerance: 5.0e-3
  - section: "3.2.1 Table 3.5"
    table: table_3_5
    where: "stable == True"
    label: "Example I, Omega* = {omega_star}, mode {mode}"
    quantity: "omega*"
    unit: "1"
    computed: value
  - section: "3.2.1 Table 3.6"
    table: table_3_6
    where: "stable == True"
    label: "Example II, Omega* = {omega_star}, mode {mode}"
    quantity: "omega*"
    unit: "1"
    computed: value
  - section: "3.2.1.3"
    table: mode_phases_example_3
    where: "book == book"
    label: "Example III, Omega* = {omega_star:g}, mode {mode}: phase between the y and z bending parts"
    quantity: "|arg(v / w)|"
    unit: "deg"
    computed: abs_phase_v_w_deg
    book: book
    tolerance: 1.0e-3
  # ---------------------------------------------------------------- chapter 3.2.2: solar wing
  - section: "3.2.2 Table 3.8"
    table: table_3_8
    label: "cantilever mode {mode} ({book_description})"
    quantity: "f"
    unit: "Hz"
    computed: value_hz
    book: book_hz
    tolerance: 0.025
    evidence: "modes 7-10 are not calibrated (docs/solar_wing.md, Deviations 3)"
  - section: "3.2.2.2"
    table: wing_spin_sweep
    where: "book_hz == book_hz and omega_star > 0"
    label: "first frequency at Omega* = {omega_star}"
    quantity: "f1"
    unit: "Hz"
    computed: value_hz
    book: book_hz
    tolerance: 0.01
  - section: "3.2.2.2"
    table: wing_spin_sweep
    where: "omega_star == 0 and mode == 1"
    label: "spin rate at Omega* = 0.1 (0.1 omega_1,0 in deg/s = 36 f_1,0)"
    quantity: "Omega"
    unit: "deg/s"
    computed: value_hz
    scale: 36.0
    book_ref: "book_values_solar_wing:spin_prose.spin_rate_deg_s_at_omega_star_0_1"
    tolerance: 0.01
  - section: "3.2.2.2"
    table: wing_spin_sweep
    where: "omega_star == 0.1 and mode == 1"
    label: "reduction of f_1 at Omega* = 0.1"
    quantity: "reduction"
    unit: "%"
    computed: omega_star_frequency
    scale: -100.0
    offset: 100.0
    book_ref: "book_values_solar_wing:spin_prose.reduction_pct_at_omega_star_0_1"
    tolerance: 0.1       # printed to one digit: 0.8
  - section: "3.2.2.2"
    table: wing_spin_sweep
    where: "omega_star == 0.5 and mode == 1"
    label: "reduction of f_1 at Omega* = 0.5"
    quantity: "reduction"
    unit: "%"
    computed: omega_star_frequency
    scale: -100.0
    offset: 100.0
    book_ref: "book_values_solar_wing:spin_prose.reduction_pct_at_omega_star_0_5"
    tolerance: 0.01
  # ---------------------------------------------------------------- chapter 3.3: spacecraft
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_xx' and gamma_deg == 0"
    label: "J_xx at gamma = 0 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.0.xx"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_yy' and gamma_deg == 0"
    label: "J_yy at gamma = 0 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.0.yy"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_zz' and gamma_deg == 0"
    label: "J_zz at gamma = 0 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.0.zz"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_xx' and gamma_deg == 45"
    label: "J_xx at gamma = 45 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.45.xx"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_yy' and gamma_deg == 45"
    label: "J_yy at gamma = 45 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.45.yy"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_zz' and gamma_deg == 45"
    label: "J_zz at gamma = 45 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.45.zz"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_yz' and gamma_deg == 45"
    label: "J_yz at gamma = 45 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.45.yz"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_xx' and gamma_deg == 90"
    label: "J_xx at gamma = 90 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.90.xx"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_yy' and gamma_deg == 90"
    label: "J_yy at gamma = 90 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.90.yy"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.4"
    table: spacecraft_parameters
    where: "quantity == 'J_zz' and gamma_deg == 90"
    label: "J_zz at gamma = 90 deg, fe set (FE wing)"
    quantity: "J"
    unit: "kg m^2"
    computed: fe_set
    book_ref: "book_values_spacecraft:eq_3_4.90.zz"
    tolerance: 0.01
    evidence: >-
      Eq 3.4's constant part contradicts the platform and wing data: J_yy(0) - J_zz(0) must be
      892.6 kg m^2 with r_os along x, the print has 1492.7 (docs/spacecraft.md, Deviations 1-2)
  - section: "3.3.1 Eq 3.5"
    table: spacecraft_parameters
    where: "book_set > 0 and quantity.str.startswith('|D')"
    label: "{quantity} at gamma = 0, fe set (FE wing)"
    quantity: "|D|"
    unit: "kg^0.5 m"
    computed: fe_set
    book: book_set
    tolerance: 0.05
    evidence: "couplings depend on mode shapes the calibration does not constrain (docs/spacecraft.md, Deviations 2)"
  - section: "3.3.2 Table 3.9"
    table: table_3_9
    where: "parameter_set == 'book'"
    label: "book set, gamma = {gamma_deg} deg, system mode {mode}"
    quantity: "f"
    unit: "Hz"
    computed: value_hz
  - section: "3.3.4"
    table: first_vs_zero_order
    where: "book == book"
    label: "yaw deviation first- vs zero-order model at {wing_rate_dps} deg/s"
    quantity: "max Euler deviation"
    unit: "deg"
    computed: max_euler_deviation_deg
    book: book
    tolerance: 0.5     # the book says "of the order of magnitude of 2 deg"
  # ---------------------------------------------------------------- chapter 4: smart beam
  - section: "3.3.4"
    table: zero_input_deflection
    where: "book == book"
    label: "zero input at {wing_rate_dps:g} deg/s, {model} model: largest elastic tip deflection of the wing"
    quantity: "tip deflection"
    unit: "m"
    computed: max_tip_deflection_m
    book: book
    tolerance: 0.1       # "0.1 m approximately"
  - section: "4.3.2 PPF gains"
    table: ppf_gains
    label: "{quantity} of filter {mode}, {speed} (Omega = {Omega} rad/s)"
    quantity: "PPF parameter"
    unit: "1"
    computed: value
    book: book
    tolerance: 0.05
    evidence: >-
      filters tuned to the bare host beam (ppf.tune_to: bare, the book's reading: its rest K_c are the
      Table 3.4 row of Example III); tuned_to, value_bare, value_patched in ppf_gains.csv (docs/smart_beam.md, Deviations 3)
    overrides:
      - where: "speed == 'design' and quantity in ['Kc', 'Cc']"
        status: erratum
        evidence: >-
          the book's design-speed K_c, C_c follow its own 1.2 pi rad/s vector (sec_4_3_2_book_rule.csv, within rounding), which
          is no spectrum of this beam: every reading of sec_4_3_2_readings.csv diverges before 1.2 pi or misses the vector,
          the critical speed depends only on K0 and K_Omega (docs/smart_beam.md, Deviations 1; docs/errata.md)
      - where: "quantity == 'G'"
        status: not_comparable
        evidence: >-
          the book's G carry its unprinted sensor/amplifier scaling and layout: G_book / G_model spreads over the filters
          by 11.8 (design) and 83 (rest), so no common scaling maps one onto the other; the book's printed design-speed
          compensator run on this model (sec_4_3_2_book_gains.csv) is unstable at its printed G and reaches the book's
          closed-loop reductions within 5 % only at 0.3-0.5 x G, with 1.3-2.6 kV, over the 1000 V limit (docs/smart_beam.md, Deviations 3)
  - section: "4.3.2 PPF gains, book rule"
    table: sec_4_3_2_book_rule
    label: "the book's rule on its 1.2 pi frequencies: {quantity} of filter {mode} from f = {frequency_hz} Hz"
    quantity: "PPF parameter"
    unit: "1"
    computed: value
    book: book
    tolerance: 0.05     # f printed to 0.01 Hz: K_c of filter 1 moves by 3.1 % over the rounding (column rounding)
  - section: "4.3.2.1"
    table: ppf_impulse
    where: "loop == 'open'"
    label: "open loop, peak tip deflection {direction}"
    quantity: "max deflection"
    unit: "mm"
    computed: max_deflection_mm
    book: book_max_deflection_mm
    tolerance: 0.05
    evidence: >-
      run at 3.4 rad/s (1.2 pi is past critical); at the speed of the book's first filter (2.87 rad/s, sec_4_3_2_speed_cases.csv)
      the peaks are lower still (2.6 / 25.5 mm): they grow as mode 1 softens toward the critical speed, so the peak at the
      book's speed (past it) has no counterpart; the impulse normalisation is not printed (docs/smart_beam.md, Deviations 5)
  - section: "4.3.2.1"
    table: ppf_impulse
    label: "{loop} loop, fall of the tip envelope in 50 s, {direction}"
    quantity: "reduction"
    unit: "%"
    computed: reduction_50s_pct
    book: book_reduction_50s_pct
    tolerance: 0.05
    evidence: >-
      the open-loop fall is set by how the 0.005 enters (ppf_damping_models.csv: 62.9-67.2 % nonspinning, 23.5-23.9 % as a
      decay rate, the default) and by the speed (18.6 / 23.8 % at 2.87 rad/s, sec_4_3_2_speed_cases.csv) (docs/smart_beam.md, Deviations 5)
  - section: "4.3.2.2"
    table: ppf_random
    label: "random load, reduction of the peak tip {quantity}"
    quantity: "reduction"
    unit: "%"
    computed: reduction_pct
    book: book_reduction_pct
    tolerance: 0.1
    evidence: >-
      no reading of the text reaches "almost 80 %" (ppf_random_readings.csv, filters tuned to the bare beam, default damping:
      peak reductions for the book's z tip load 49-56 % as mean of seeds 7-9, 38-62 % for single seeds; the bandwidth moves
      them by < 0.3 points, a y or y+z load gives 40-56 %, the largest of any reading and measure is 58 %); the amplitude
      reading (peak or standard deviation) cannot enter: the loop is linear, so the reduction is independent of the load scale
      (docs/smart_beam.md, Deviations 6)
  - section: "4.3.2"
    item: "frequencies at Omega = 1.2 pi rad/s (0.32, 1.78, 1.78, 3.04, 7.32 Hz)"
    quantity: "f1"
    unit: "Hz"
    book_ref: "book_values_smart_beam:ppf.frequencies_hz_at_1_2pi[0]"
    status: erratum
    evidence: "erratum: 1.2 pi rad/s is past the critical speed of every reading of the beam that keeps Table 3.4 (3.654 rad/s bare, 3.681 patched), the readings that do not diverge miss the vector (sec_4_3_2_readings.csv; docs/smart_beam.md, Deviations 1)"
  - section: "4.3.2"
    item: "frequencies at Omega = 1.2 pi rad/s, f2 .. f5 (1.78, 1.78, 3.04, 7.32 Hz)"
    quantity: "f2"
    unit: "Hz"
    book_ref: "book_values_smart_beam:ppf.frequencies_hz_at_1_2pi[1]"
    status: erratum
    evidence: "erratum: 1.2 pi rad/s is past the critical speed of every reading of the beam that keeps Table 3.4 (3.654 rad/s bare, 3.681 patched), the readings that do not diverge miss the vector (sec_4_3_2_readings.csv; docs/smart_beam.md, Deviations 1)"
  - section: "4.3.2"
    item: "frequencies at Omega = 1.2 pi rad/s, f2 .. f5 (1.78, 1.78, 3.04, 7.32 Hz)"
    quantity: "f3"
    unit: "Hz"
    book_ref: "book_values_smart_beam:ppf.frequencies_hz_at_1_2pi[2]"
    status: erratum
    evidence: "erratum: 1.2 pi rad/s is past the critical speed of every reading of the beam that keeps Table 3.4 (3.654 rad/s bare, 3.681 patched), the readings that do not diverge miss the vector (sec_4_3_2_readings.csv; docs/smart_beam.md, Deviations 1)"
  - section: "4.3.2"
    item: "frequencies at Omega = 1.2 pi rad/s, f2 .. f5 (1.78, 1.78, 3.04, 7.32 Hz)"
    quantity: "f4"
    unit: "Hz"
    book_ref: "book_values_smart_beam:ppf.frequencies_hz_at_1_2pi[3]"
    status: erratum
    evidence: "erratum: 1.2 pi rad/s is past the critical speed of every reading of the beam that keeps Table 3.4 (3.654 rad/s bare, 3.681 patched), the readings that do not diverge miss the vector (sec_4_3_2_readings.csv; docs/smart_beam.md, Deviations 1)"
  - section: "4.3.2"
    item: "frequencies at Omega = 1.2 pi rad/s, f2 .. f5 (1.78, 1.78, 3.04, 7.32 Hz)"
    quantity: "f5"
    unit: "Hz"
    book_ref: "book_values_smart_beam:ppf.frequencies_hz_at_1_2pi[4]"
    status: erratum
    evidence: "erratum: 1.2 pi rad/s is past the critical speed of every reading of the beam that keeps Table 3.4 (3.654 rad/s bare, 3.681 patched), the readings that do not diverge miss the vector (sec_4_3_2_readings.csv; docs/smart_beam.md, Deviations 1)"
  # ---------------------------------------------------------------- chapter 5: input shaping
  - section: "5.3.2"
    table: shaping_residuals
    where: "shaper == 'zv' and freq_error_pct == 0 and damping_ratio == 0.01 and quantity == 'eta1'"
    label: "VA-ZV on the plant with damping 0.01: peak residual of the first modal coordinate"
    quantity: "residual amplitude"
    unit: "kg^0.5 m"
    computed: peak
    book_ref: "book_values_shaping:zv_residual_eta1_at_damping_0_01"
    needs: "0.01 in shaping.robustness.damping"
    tolerance: 0.25      # "about 0.02"
    evidence: >-
      the book's "about 0.02" is read off Fig 5.20 (its zoomed axis spans about +-0.02); here the
      residual at damping 0.01 is well below it, though still above the nominal one (damping 0,
      the same table): the growth with the damping error is reproduced, not its size
  # ---------------------------------------------------------------- chapter 6.3: sliding mode on MRPs
  - section: "6.3.2.2 Table 6.2"
    table: table_6_2
    where: "convention.str.startswith('3-2-1') and quantity in ['target_quaternion', 'target_mrp']"
    label: "{quantity} {component} of Euler (60, 45, 30) deg, 3-2-1"
    quantity: "attitude parameter"
    unit: "1"
    computed: value
    book: book
    tolerance: 0.005
    overrides:
      - where: "(quantity == 'target_quaternion' and component in ['q3', 'q4']) or quantity == 'target_mrp'"
        status: erratum
        evidence: >-
          the printed quaternion takes (q1, q2) from the 3-2-1 and (q3, q4) from the 1-2-3 formula
          (norm 1.0009), and the printed MRP is q_v / (1 + q4) of it (docs/attitude.md, Table 6.2; table_6_2.csv
          lists both conventions)
  - section: "6.3.2.1"
    table: attitude_metrics
    where: "case == 'smc_hub_plate' and metric == 'boundary_layer_entry_s'"
    label: "hub-plate 60 deg slew: entry into the boundary layer"
    quantity: "time"
    unit: "s"
    computed: value
    book: book
    tolerance: 0.02     # "about 19.8 s"
  - section: "6.3.2.1"
    table: attitude_metrics
    where: "case == 'smc_hub_plate' and metric == 'settling_time_s'"
    label: "hub-plate 60 deg slew: rate near zero and hub at the target"
    quantity: "time"
    unit: "s"
    computed: value
    book: book
    tolerance: 0.15     # "about 40 s"
  - section: "6.3.2.1"
    table: attitude_metrics
    where: "case == 'smc_hub_plate' and metric == 'tip_vibration_amplitude_mm'"
    label: "hub-plate 60 deg slew: plate-tip vibration amplitude at the beginning (peak-to-peak, tip_vibration_amplitude_mm)"
    quantity: "amplitude"
    unit: "mm"
    computed: value
    book: book
    tolerance: 0.1
    evidence: >-
      the one reading of "vibration amplitude" used for 6.3, 6.4 and 7 (flexsc.control.metrics.vibration_amplitude:
      the largest peak-to-peak, over any one-period window, of the tip minus its one-period moving average);
      the 60 deg slew's largest swing is its first one, so it is the amplitude "at the beginning"
      (docs/coupling_testbed.md, Amplitude reading)
  - section: "6.3.2.2"
    table: attitude_metrics
    where: "case == 'smc_spacecraft' and metric == 'settling_time_s'"
    label: "spacecraft 3-axis slew: rate near zero, MRP and Euler angles at the target"
    quantity: "time"
    unit: "s"
    computed: value
    book: book
    tolerance: 0.15     # "about 100 s"
  # ---------------------------------------------------------------- chapter 6.4: coupling control
  - section: "6.4.3"
    table: coupling_metrics
    where: "case == 'slew_10deg_ppf' and metric in ['voltage_min_V', 'voltage_max_V']"
    label: "10 deg slew with PPF: piezo voltage range ({metric})"
    quantity: "voltage"
    unit: "V"
    computed: value
    book: book
  - section: "6.4.3"
    table: coupling_metrics
    where: "case in ['slew_10deg', 'slew_10deg_ppf'] and metric == 'tip_vibration_amplitude_mm'"
    label: "10 deg slew, {case}: vibration amplitude excited by the maneuver (largest peak-to-peak of the tip oscillation over one mode-1 period)"
    quantity: "amplitude"
    unit: "mm"
    computed: value
    book: book
  - section: "6.4.3"
    table: coupling_metrics
    where: "case == 'slew_10deg_ppf' and metric == 'tip_p2p_at_15s_mm'"
    label: "10 deg slew with PPF: vibration amplitude 15 s after the start (peak-to-peak over one mode-1 period)"
    quantity: "amplitude"
    unit: "mm"
    computed: value
    book: book
  - section: "6.4.3"
    table: coupling_metrics
    where: "case == 'slew_10deg_ppf' and metric == 'attitude_reached_s'"
    label: "10 deg slew with PPF: time at which the attitude reaches the target (1 % band)"
    quantity: "time"
    unit: "s"
    computed: value
    book: book
  - section: "6.4.4"
    table: coupling_metrics
    where: "case in ['slew_60deg', 'slew_60deg_ppf'] and metric == 'tip_p2p_at_10s_mm'"
    label: "60 deg slew, {case}: plate-tip vibration amplitude at t = 10 s (peak-to-peak over one mode-1 period)"
    quantity: "amplitude"
    unit: "mm"
    computed: value
    book: book
    tolerance: 0.05
    evidence: >-
      amplitude read as peak-to-peak, as 6.3.2.1's 4.2 mm (4.17 mm peak-to-peak) supports; without PPF
      the amplitude depends only on the hub-plate (Table 6.1 lost; plate and root offset reconstructed
      from chapter 7, docs/attitude.md Hub-plate); with PPF it depends on the designed gain
      (docs/coupling_testbed.md, PPF design)
  # ---------------------------------------------------------------- chapter 7: testbed twin
  - section: "7.3"
    table: testbed_metrics
    where: "case in ['bang_bang', 'shaped'] and metric == 'rate_jitter_p2p_after_dps'"
    label: "{case} torque: jitter of the measured rate after the maneuver"
    quantity: "rate jitter"
    unit: "deg/s"
    computed: value
    book: book
  - section: "7.3"
    table: testbed_metrics
    where: "case == 'bang_bang' and metric == 'final_attitude_deg'"
    label: "hub attitude after the maneuver (bang-bang; the shaped run ends within 0.3 deg of it)"
    quantity: "angle"
    unit: "deg"
    computed: value
    book: book
  - section: "7.3"
    table: testbed_metrics
    where: "case in ['bang_bang', 'shaped'] and metric == 'root_strain_p2p_after_microstrain'"
    label: "{case} torque: root-strain vibration amplitude after the maneuver"
    quantity: "strain amplitude"
    unit: "1e-6"
    computed: value
    book: book
  - section: "7.4"
    table: testbed_metrics
    where: "case in ['smc', 'smc_ppf'] and metric == 'attitude_reached_s'"
    label: "60 deg slew on the twin ({case}): steady 60 deg reached"
    quantity: "time"
    unit: "s"
    computed: value
    book: book
    tolerance: 0.1      # "nearly 40 s"
  # ---------------------------------------------------------------- printed, not computed (yet)

  - section: "3.3.2.1"
    table: spacecraft_parameters
    where: "quantity == 'J_yy change 0-90 deg'"
    label: "change of J_yy from gamma = 0 to 90 deg, fe set (FE wing)"
    quantity: "relative change"
    unit: "%"
    computed: fe_set
    book_ref: "book_values_spacecraft:inertia_change_percent.yy"
    tolerance: 0.01
    evidence: >-
      the FE wing gives the printed change of J_yy (107.3 kg m^2) but J_yy(0) is larger than
      Eq 3.4's, whose constant part contradicts the platform and wing data (docs/spacecraft.md,
      Deviations 1-2); the book set (Eq 3.4 as printed) gives 1.494 %
  - section: "3.3.2.1"
    table: spacecraft_parameters
    where: "quantity == 'J_zz change 0-90 deg'"
    label: "change of J_zz from gamma = 0 to 90 deg, fe set (FE wing)"
    quantity: "relative change"
    unit: "%"
    computed: fe_set
    book_ref: "book_values_spacecraft:inertia_change_percent.zz"
    tolerance: 0.01
    evidence: >-
      same change of J_zz (107.3 kg m^2) on the larger J_zz(0) of the FE wing: Eq 3.4's constant
      part is an erratum (docs/spacecraft.md, Deviations 1-2); the book set gives 1.886 %
