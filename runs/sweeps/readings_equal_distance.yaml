# docs/validation/READINGS.md, item 2: the comparison at equal distance to jamming. The
# default reading (smooth wall, FIRE quench) at phi 0.62, D 1: like the bumpy wall at
# 0.635, the lowest phi of the jamming scan at which every packing is jammed (core phi
# 0.641 and 0.637). Beside readings_plateau's runs it says whether phi - phi_J collapses
# the drag as it collapses z. Seven forces over the plateau, three packings, 2,000 t.u.
# (5,000 at F_ex 0.005). Cost: 21 runs, ~0.8 core-hour at 22 ns per particle-step.
description: "Readings: the default reading at its own jamming point, phi 0.62, D 1"
cases: [[0.620, 1]]
F_ex: [0.005, 0.01, 0.02, 0.036, 0.05, 0.1, 0.2]
seeds: [1, 2, 3]
threads: 1
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 2000.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_ex: 0.0051, set: {run.duration: 5000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.1}
figures:
  - {name: readings_equal_distance_drag_law, plot: drag_law, options: {log-law: true}}
small:
  F_ex: [0.036]
  overrides: {run.duration: 10.0, output.sample_every: 10}
