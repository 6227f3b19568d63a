# Published numbers of the book (Wang & Li 2021) for the solar-wing stage (3.2.2, 3.3.1).
# Reference data for the `book_hz` and `rel_error` columns only; never used as an output.
# (The calibration targets are config values, `solar_wing.calibration.targets`.)

table_3_8:   # cantilever modes of the solar wing, Hz, with the book's descriptions
  - {frequency_hz: 0.318, description: "1st out-of-plane bending"}
  - {frequency_hz: 0.857, description: "1st in plane bending"}
  - {frequency_hz: 1.774, description: "1st torsion"}
  - {frequency_hz: 1.797, description: "2nd out-of-plane bending"}
  - {frequency_hz: 4.514, description: "3rd out-of-plane bending"}
  - {frequency_hz: 5.185, description: "2nd torsion"}
  - {frequency_hz: 8.292, description: "4th out-of-plane bending"}
  - {frequency_hz: 8.508, description: "3rd torsion"}
  - {frequency_hz: 12.169, description: "5th out-of-plane bending"}
  - {frequency_hz: 12.486, description: "6th out-of-plane bending"}

spin_anchors:   # 3.2.2.2: first frequency against Omega* = Omega / omega_1,0
  - {omega_star: 0.0, mode: 1, frequency_hz: 0.318}
  - {omega_star: 0.1, mode: 1, frequency_hz: 0.315}
  - {omega_star: 0.5, mode: 1, frequency_hz: 0.257}

spin_prose:   # 3.2.2.2 text: "from 0 to 0.1 (speed is 11.48 deg/s) ... (0.8% reduction) ... 0.5 ... (19.2% reduction)"
  spin_rate_deg_s_at_omega_star_0_1: 11.48
  reduction_pct_at_omega_star_0_1: 0.8
  reduction_pct_at_omega_star_0_5: 19.2

mass_properties:   # 3.3.1
  mass_kg: 118.6
  hinge_inertia_kg_m2: [53.6, 1607.9, 1661.6]
