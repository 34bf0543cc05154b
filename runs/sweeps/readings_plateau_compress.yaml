# docs/validation/READINGS.md, item 2: readings_plateau.yaml's point (phi 0.635, D 1, ten
# forces F_ex 0.005-0.2, three packings) under the compression protocol (packing.protocol =
# compress: 20 affine stages from phi 0.5, FIRE after each) along the smooth wall. Its
# packings match the quench's in z, core phi and order (the jamming scan), so the default
# reading's arrest below F_ex ~ 0.03 is expected; `quick` is the short probe (two forces,
# one packing, 1,000 t.u.). Cost as readings_plateau: ~1.3 core-hours for the 30 runs.
description: "Readings: the D = 1 plateau at phi 0.635 after the compression protocol"
cases: [[0.635, 1]]
F_ex: [0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.036, 0.05, 0.1, 0.2]
seeds: [1, 2, 3]
threads: 1
overrides:
  packing.protocol: "compress"
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 2000.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_ex: 0.0149, set: {run.duration: 5000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.1}
figures:
  - {name: readings_plateau_compress_drag_law, plot: drag_law, options: {log-law: true}}
quick:
  F_ex: [0.01, 0.036]
  seeds: [1]
  force_overrides: []
  overrides: {run.duration: 1000.0}
small:
  F_ex: [0.036]
  overrides: {run.duration: 10.0, output.sample_every: 10}
