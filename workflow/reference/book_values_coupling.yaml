# Numbers the book prints for the coupling-control simulations (6.4.3, 6.4.4).  Comparison only:
# never an output.  Keys: case -> metric (the metric names of results/tables/coupling_metrics.csv).
# 6.4.3: the voltage range, the amplitudes with and without PPF, the attenuation at 15 s
# and the time to reach the target are held out for validation: computed, not listed here.
slew_60deg:
  tip_amplitude_at_10s_mm: 1.73      # 6.4.3: "when the PPF controller is not used ... 1.73 mm"
  tip_p2p_at_10s_mm: 1.73            # the same number under the peak-to-peak reading (docs/coupling_testbed.md, Amplitude)
slew_60deg_ppf:
  tip_amplitude_at_10s_mm: 0.14      # 6.4.3: "the vibration amplitude with the PPF controller is 0.14 mm"
  tip_p2p_at_10s_mm: 0.14            # the same number under the peak-to-peak reading
