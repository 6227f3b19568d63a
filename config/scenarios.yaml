# Scenarios: name -> overlay, each merged over the config of the run that builds
# results/scenarios/comparison.csv (the defaults, or the defaults plus your --configfile).
# Every scenario is built as its own named run, results/<name>/ (run.name is set to the
# scenario's name); the comparison lists the computed value of every validation quantity for
# the default run (scenario "book") and each scenario.  An empty or missing file is fine.
#   snakemake --cores 2 results/scenarios/comparison.csv
thick_hub_plate:             # chapters 6-7: a 1.6 mm hub plate instead of 1.4 mm
  hub_plate: {plate: {thickness: 1.6e-3}}
slow_slew:                   # chapter 5: the spacecraft slew in 30 s instead of 20 s
  shaping: {maneuver: {duration: 30.0}}
