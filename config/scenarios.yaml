# Scenarios: name -> overlay, each merged over the config of the run that builds
# results/scenarios/comparison.csv (the defaults, or the defaults plus your --configfile).
# Every scenario is built as its own named run, results/<name>/ (run.name is set to the
# scenario's name); the comparison lists the computed value of every validation quantity for
# the default run (scenario "book") and each scenario.  An empty or missing file is fine.
#   snakemake --cores 2 results/scenarios/comparison.csv
thick_hub_plate:             # chapters 6-7: a 1.6 mm hub plate instead of 1.4 mm; on it the 7.3 shaped
  hub_plate: {plate: {thickness: 1.6e-3}}   # torque needs 24 s (not 22 s) to stay within the wheel's 0.1 N m,
  testbed:                                  # so its windows move by 2 s
    shaped: {duration: 24.0}
    cases:
      shaped: {kind: shaped, t_end: 37.0, during: [5.0, 30.7], after: [31.7, 37.0]}
      shaped_nominal: {kind: shaped, robust_order: 0, t_end: 37.0, during: [5.0, 29.0], after: [30.0, 37.0]}
slow_slew:                   # chapter 5: the spacecraft slew in 30 s instead of 20 s
  shaping: {maneuver: {duration: 30.0}}
