# Validation items 2a, 2c and 3 (docs/validation/VALIDATION.md): the drag at and above
# jamming with D 3 and 5 at phi 0.635, D 5 at 0.640 and 0.645, seed 1: no V^2 regime
# (local exponent), the drag nearly independent of phi (the paper's Fig. 3), and at phi
# 0.645 the force above which the intruder moves relative to the packing
# (`validation_yield` found it held at every F_ex <= 0.05, normalised 0.002). Normalised
# forces 0.005 .. 0.2 (F_ex 0.11 .. 4.5 at D 5).
# dt 0.005 (validation item 6). Run lengths from the travel: 2,000 time units up to
# F_norm 0.02 (V ~ 0.01 travels 20 diameters), 600 above.
# Cost ~1.3 core-hours at 42 ns per particle-step.
description: "Validation: the drag above jamming, phi 0.635-0.645, D 3 and 5 (Fig. 3 subset)"
cases: [[0.635, 3], [0.635, 5], [0.640, 5], [0.645, 5]]
F_norm: [0.005, 0.01, 0.02, 0.05, 0.1, 0.2]
seeds: [1]
threads: 1
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 600.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_norm: 0.021, set: {run.duration: 2000.0, output.sample_every: 50}}
analysis: {pdf: false, spectrum: false, lag: 0.5}  # lag: a whole number of samples at both intervals
figures:
  - {name: validation_fig3_drag_law, plot: drag_law}
small:
  cases: [[0.635, 3]]
  F_norm: [0.02, 0.1]
  force_overrides: []
  overrides: {run.duration: 20.0, output.sample_every: 10}
