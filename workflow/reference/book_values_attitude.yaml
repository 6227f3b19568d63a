# Book numbers of 6.3 (sliding-mode attitude control on MRPs) for comparison; never used as outputs.
# Per-case metrics (the `book` column of results/attitude/metrics/<case>.csv).
smc_hub_plate:                     # 6.3.2.1
  boundary_layer_entry_s: 19.8     # "about 19.8 s after the start the state enters the boundary layer"
  settling_time_s: 40.0            # "at about 40 s the angular velocity tends to zero, the hub at the target"
  tip_vibration_amplitude_mm: 4.2  # "the plate tip vibrates with 4.2 mm at the beginning" (read as peak-to-peak)
smc_spacecraft:                    # 6.3.2.2
  settling_time_s: 100.0           # "after about 100 s the MRP and Euler angles reach the target"
# Eq 6.57 (6.3.2.2): J_nom = J(gamma = 45 deg), kg m^2
eq_6_57: [[2774.0, 0.0, 0.0], [0.0, 7241.4, -53.7], [0.0, -53.7, 5641.4]]
# Table 6.2 as printed; the quaternion is printed vector first, scalar last (q4)
table_6_2:
  initial_euler_deg: [0.0, 0.0, 0.0]
  initial_quaternion: [0.0, 0.0, 0.0, 1.0]
  initial_mrp: [0.0, 0.0, 0.0]
  initial_rate_dps: [0.05, -0.2, 0.05]
  target_euler_deg: [60.0, 45.0, 30.0]
  target_quaternion: [0.361, 0.440, 0.392, 0.724]
  target_mrp: [0.209, 0.255, 0.227]
  target_rate_dps: [0.0, 0.0, 0.0]
