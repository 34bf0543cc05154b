# docs/validation/READINGS.md, item 2: the decisive point of claims 2b and 3 (i) under the
# bumpy-wall reading: phi 0.635, D 1, ten forces across the plateau (F_ex 0.005-0.2), three
# packings made against the bumpy wall (the default reading's runs are
# validation_plateau's). The lab frame and the whole-run average come from the same runs
# (the drag table's V_lab, V_run, V_lab_run columns). Runs of 2,000 time units, 5,000
# below F_ex 0.015 (V ~ 1e-3 travels 5 diameters there); dt 0.005. Cost: 10 forces x 3
# packings = 30 runs of 400,000-1,000,000 steps of 12,858 grains, ~5 core-hours at ~50 ns
# per particle-step on one core (the bumpy wall's runs somewhat more). `quick` is the
# short probe: two forces, one packing, 1,000 t.u.
description: "Readings: the D = 1 plateau at phi 0.635 along the bumpy wall"
cases: [[0.635, 1]]
F_ex: [0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.036, 0.05, 0.1, 0.2]
seeds: [1, 2, 3]
threads: 1
overrides:
  system.wall: "bumpy"
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 2000.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_ex: 0.0149, set: {run.duration: 5000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.1}
figures:
  - {name: readings_plateau_drag_law, plot: drag_law, options: {log-law: true}}
quick:
  F_ex: [0.01, 0.036]
  seeds: [1]
  force_overrides: []
  overrides: {run.duration: 1000.0}
small:
  F_ex: [0.036]
  overrides: {run.duration: 10.0, output.sample_every: 10}
