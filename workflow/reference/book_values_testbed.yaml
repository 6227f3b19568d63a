# Numbers the book prints for the testbed experiments (7.3, 7.4).  Comparison only: never an output.
# Keys: case -> metric (the metric names of results/tables/testbed_metrics.csv).
# 7.3: the jitter amplitudes, the final angle and the strain before/after are held out
# for validation: computed, not listed here.
smc:
  attitude_reached_s: 40.0           # 7.4.2: "a steady 60 deg position is reached in nearly 40 s"
smc_ppf:
  attitude_reached_s: 40.0           # 7.4.2 (the same sentence covers both cases of 7.4.2)
