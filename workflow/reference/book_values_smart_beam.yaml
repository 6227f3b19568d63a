# Numbers the book prints for the smart beam (4.3.2).  Comparison only: never an output.
ppf:
  Omega_rad_s: 3.7699112            # 1.2 pi
  frequencies_hz_at_1_2pi: [0.32, 1.78, 1.78, 3.04, 7.32]
  rest: {Kc: [12.6, 149.7, 245.0, 400.4, 2116.9], Cc: [3.6, 12.2, 15.7, 20.0, 46.0], G: [160, 95, 10, 1430, 60]}
  design: {Kc: [3.9, 124.4, 124.4, 365.4, 2115.9], Cc: [2.0, 11.2, 11.2, 19.1, 46.0], G: [215, 125, 430, 425, 825]}
impulse:
  open:
    y: {max_deflection_mm: 4.78, reduction_50s_pct: 19.9}
    z: {max_deflection_mm: 41.66, reduction_50s_pct: 25.0}
  closed:
    y: {reduction_50s_pct: 98.3}
    z: {reduction_50s_pct: 98.0}
random_reduction_pct: 80.0          # "all reduced by almost 80 %"
