# Published numbers of the book (Wang & Li 2021) that the workflow's tables compare
# against.  These are reference data for the `book` and `rel_error` columns only; no
# output is ever taken from here.  Values as printed; see docs/errata.md and docs/spinning_beam.md "Deviations".

table_3_2:   # omega_i* of the symmetric spinning beam; (omega_star, mode in ascending order, value)
  # The book's third column is the 22.034 + Omega* branch, i.e. mode 4 in ascending order
  # (mode 3 at Omega* = 0, where both branches coincide).  At Omega* = 4 the book prints
  # "-" for omega_1*: no value to compare.
  - [0.0, 1, 3.516]
  - [0.0, 2, 3.516]
  - [0.0, 3, 22.034]
  - [2.0, 1, 1.516]
  - [2.0, 2, 5.516]
  - [2.0, 4, 24.034]
  - [3.5, 1, 0.0]
  - [3.5, 2, 7.016]
  - [3.5, 4, 25.534]
  - [4.0, 2, 7.516]
  - [4.0, 4, 26.034]

table_3_3:   # Hz at Omega = 0; (2) present method with warping, (3) without; (1) literature
  example_1:
    with_warping:    [63.79, 137.7, 149.7, 278.4, 484.8, 663.8, 768.4]
    without_warping: [62.65, 130.4, 149.7, 261.5, 422.5, 613.3, 656.3]
    literature:      [63.79, 137.7, null, 278.4, 484.8, 663.8, null]
  example_2:
    with_warping:    [11.02, 18.10, 39.02, 58.20, 113.4, 152.4, 209.4]
    without_warping: [8.332, 18.10, 23.92, 36.74, 47.42, 67.41, 86.64]
    literature:      [11.03, null, 39.02, 58.19, null, 152.4, 209.4]

table_3_4:   # Example III, Hz; rows Omega* = 0, 0.2, ..., 1; modes 1-5
  omega_star: [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
  values:
    - [0.565, 1.947, 2.491, 3.185, 7.321]
    - [0.560, 1.951, 2.493, 3.185, 7.321]
    - [0.547, 1.961, 2.498, 3.187, 7.320]
    - [0.523, 1.977, 2.506, 3.191, 7.319]
    - [0.491, 1.999, 2.518, 3.196, 7.318]
    - [0.448, 2.027, 2.531, 3.203, 7.316]

# 3.2.1.3 (Fig 3.3, Example III at Omega* = 1): "the z-direction bending mode and the x-direction
# torsional mode have the same phase, and there is a 90 deg phase difference between the
# y-direction bending mode and the z-direction bending mode"
mode_phases_example_3:
  v_w_deg: 90.0
