# Reduced config for the integration test: same cases, coarse meshes and sweeps.
# Passed with --configfile, it is merged over config/config.yaml.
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
