# Reduced config for the integration test: same cases, coarse meshes and sweeps.
# Passed with --configfile, it is merged over config/config.yaml.  Every stage and every study beyond
# the book stays enabled (142 jobs; about 2 min on 2 quiet cores: 233 s of CPU, most of it the ~1.5 s
# start-up of each job).  Chapters 6-7 keep every case of the book's sections (the metrics tables check them).
shaping:
  maneuver: {duration: 8.0, settle: 3.0}
  design: {n_intervals: 20}
  robustness: {freq_error_pct: [0.0, 10.0], damping: [0.0]}
  sweep: {freq_error_pct: {min: -10.0, max: 10.0, n: 2}, damping: {min: 0.0, max: 0.0, n: 1}, chunks: 1}
  tradeoff: {durations: [6.0]}
  solver: {rtol: 1.0e-7, atol: 1.0e-9, output_step: 0.1}
shaping_study:                       # 5.3 robustness study: two of the four variants, one frequency error
  variants: [three_modes, tracking_torque]
  freq_error_pct: [10.0]
beams:
  symmetric: {n_elements: 12}
  example_1: {n_elements: 12}
  example_2: {n_elements: 12}
  example_3: {n_elements: 12}
modal_cases:
  symmetric:        {n_pairs: 4, spin: {omega_star_max: 4.0, n_points: 3}}
  example_1:        {n_pairs: 7, spin: {omega_star_max: 4.0, n_points: 5}}
  example_1_nowarp: {n_pairs: 7, spin: {omega_star_max: 4.0, n_points: 5}}
  example_2:        {n_pairs: 7, spin: {omega_star_max: 4.0, n_points: 5}}
  example_2_nowarp: {n_pairs: 7, spin: {omega_star_max: 4.0, n_points: 5}}
  example_1_saint_venant: {n_pairs: 7}
  example_2_saint_venant: {n_pairs: 7}
  example_3:        {n_pairs: 5, spin: {omega_star_max: 1.0, n_points: 6}}
smart_beam:
  n_elements: 16
  modal: {Omega: [0.0, 3.0], n_pairs: 5}
  ppf: {de: {seed: 1, popsize: 6, maxiter: 200, tol: 1.0e-4}}
  sim: {t_end: 20.0, dt: 0.02}
  saturated: {t_end: 20.0, dt: 0.02}
  ramp: {t_end: 10.0, t_ramp: 10.0, dt_out: 0.05, n_basis: 8, schedule_Omega: [0.0, 3.1415927]}
  smc: {t_end: 10.0}
  studies:                           # 4.3.2 studies: two damping models, two seeds, one direction, one ramp
    damping_models: [nonspinning, complex_rate]
    random: {seeds: [7, 8], directions: [z, yz]}
    ramp: {zeta_c: [0.5], t_ramp: [10.0]}
    design_speed: {readings: [bare, patched, printed_mass], gain_scales: [0.1, 1.0]}
spacecraft:
  gamma_grid_deg: {start: 0.0, stop: 180.0, step: 15.0}
  bode: {f_min_hz: 0.05, f_max_hz: 10.0, n_points: 200}
  simulation: {duration: 3.0, output_step: 0.05, rtol: 1.0e-8, atol: 1.0e-10, momentum_rtols: [1.0e-7, 1.0e-9]}
solar_wing:
  mesh: {n_span: 6, n_width_inner: 6, n_width_outer: 1, n_arm: 8}
  modal: {n_modes: 8, spin: {omega_star_max: 0.5, n_points: 3, extra_points: [0.1]}}
# --- studies beyond the book, reduced (every study still built: fewer cases, shorter runs) ---
solar_wing_study:
  trust: [0.3]                       # one linearised trade-off instead of three
  max_evaluations: 4                 # the 10-mode re-fit stops early (its status is recorded, not enforced)
# --- chapters 6-7, reduced ---
hub_plate:
  mesh: {n_length: 20, n_width: 4}
  convergence_meshes: [[10, 4], [20, 4]]
attitude_smc:
  spacecraft: {solver: {method: DOP853, rtol: 1.0e-6, atol: 1.0e-9, max_step: 0.2, output_step: 0.1}}
attitude_hinf:
  hub_plate: {duration: 45.0, output_step: 0.1}
  spacecraft: {duration: 60.0, output_step: 0.2, frozen_grid_step_deg: 15.0}
coupling:
  solver: {rtol: 1.0e-7, atol: 1.0e-9, max_step: 0.05, output_step: 0.02}
testbed:
  record_step: 0.02
  sensitivity: {frequency_scale: {min: 0.95, max: 1.05, n: 3}, damping: [0.005]}   # 3 plates instead of 33
  ppf_first_swing: {kappa: [0.3, 0.9], mode1_share: 3, omega_c_scale: [1.0, 1.3], zeta_c: [0.4],   # 11 PPFs instead of 411
                    optimised: {families: [single], strain_bounds: [1.5], de: {popsize: 6, tol: 1.0e-3}}}   # one optimisation instead of 4
  voltage_bound: {hold: [0.5]}        # one linear programme instead of 4
montecarlo:                          # Monte Carlo: 2 samples per campaign; twin_smc in chunks of 1 (gathered from 2 jobs), the others in one chunk job
  campaigns:
    twin_smc: {samples: 2, chunk: 1}
    twin_smc_ppf: {samples: 2, chunk: 2}
    twin_bang_bang: {samples: 2, chunk: 2}
    twin_shaped: {samples: 2, chunk: 2}
    coupling_slew_10deg_ppf: {samples: 2, chunk: 2}
    coupling_slew_10deg: {samples: 2, chunk: 2}
    coupling_slew_10deg_hinf: {samples: 2, chunk: 2}
    smc_hub_plate: {samples: 2, chunk: 2}
    hinf_hub_plate: {samples: 2, chunk: 2}
    smc_spacecraft: {samples: 2, chunk: 2}
    shaping_zv: {samples: 2, chunk: 2}
