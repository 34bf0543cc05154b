# Beyond the paper (issue 17): the drag law above the yield force, one frictional case
# beside the frictionless one. phi 0.62, D 5, smooth wall, mu 0.3 (F_y between 0.2 and 1
# at the quick scale of yield_friction.yaml) and mu 0, F_ex 0.3 .. 5.
# Run lengths from the travel: at least ~20 diameters in the steady window. The slowest
# frictional run (F_ex 0.3, V ~ 1e-2 or less) gets 1,000 time units, the others 400.
# Three packings (seeds 1-3): the drag's error is the spread between packings, not a block
# error of one. Cost per packing: 5 frictional runs (~600 steps/s on one core, bench/RESULTS.md
# "Friction") and 5 frictionless: ~35 core-minutes; ~1.7 core-hours in all.
description: "Drag law above the yield force: mu 0.3 against mu 0 (phi 0.62, D 5)"
cases: [[0.620, 5]]
F_ex: [0.3, 0.5, 1.0, 2.0, 5.0]
vary:
  contact.friction: [0.0, 0.3]
seeds: [1, 2, 3]
threads: 1
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 400.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_ex: 0.51, set: {run.duration: 1000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.2}
figures:
  - {name: yield_drag, plot: drag_law}
small:
  cases: [[0.620, 3]]
  F_ex: [0.5]
  vary:
    contact.friction: [0.0, 0.3]
  overrides: {run.duration: 10.0, output.sample_every: 10}
