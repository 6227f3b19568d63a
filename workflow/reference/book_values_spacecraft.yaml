# Book numbers of 3.3 (spacecraft with rotating wings) for comparison; never used as outputs.
# Eq 3.4: system inertia (kg m^2) at three wing angles, as printed (symmetric entries).
eq_3_4:
  "0":  {xx: 2774.0, yy: 7187.7, zz: 5695.0, xy: 0.0, xz: 0.0, yz: 0.0}
  "45": {xx: 2774.0, yy: 7241.4, zz: 5641.4, xy: 0.0, xz: 0.0, yz: -53.7}
  "90": {xx: 2774.0, yy: 7295.0, zz: 5587.7, xy: 0.0, xz: 0.0, yz: 0.0}
# Eq 3.5 amplitudes (kg^0.5 m): D_x3, D_x6 constant; D_y1 = 63.5 cos g, ... (rows y, z)
eq_3_5: {x3: 8.433, x6: -3.4535, y1: 63.5, y2: 67.3, y4: 19.26, y5: 8.99}
# 3.3.2.1: change of J_yy and J_zz from gamma = 0 to 90 deg (percent)
inertia_change_percent: {yy: 1.49, zz: 1.88}
# 3.3.4: Euler-angle deviation first-order vs zero-order ("of the order of magnitude of 2 deg
# on the yaw angle" at 5 deg/s; only an order of magnitude)
first_vs_zero_order:
  "5": {yaw: 2.0}
# 3.3.4: "The maximum value of the elastic deflection of the solar panel remains 0.1 m
# approximately" (zero input, 5 deg/s), m
zero_input_deflection_m:
  "5": 0.1
# Table 3.9: held out for validation (not in the text available to the project)
