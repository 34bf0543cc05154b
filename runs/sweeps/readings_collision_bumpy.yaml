# docs/validation/READINGS.md, item 2: claim 1d (the collision model, Eq. 5) and the
# crossover below jamming under the bumpy-wall reading: phi 0.55 (D 5) and 0.60 (D 1, 3, 5),
# normalised drags 0.002-0.02, three packings made against the bumpy wall. Run lengths as
# validation_fig2 (from the travel: 2,000 t.u. below F_norm 0.005, 800 above).
# Cost: 4 cases x 4 forces x 3 packings = 48 runs, ~1 core-hour at 22 ns per
# particle-step (AVX-512, one core).
description: "Readings: the collision model below jamming, bumpy wall"
cases: [[0.550, 5], [0.600, 5], [0.600, 3], [0.600, 1]]
F_norm: [0.002, 0.005, 0.01, 0.02]
seeds: [1, 2, 3]
threads: 1
overrides:
  system.wall: "bumpy"
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 800.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_norm: 0.0051, set: {run.duration: 2000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.1}
figures:
  - {name: readings_collision_bumpy_drag_law, plot: drag_law}
quick:
  cases: [[0.550, 5]]
  F_norm: [0.005]
  seeds: [1]
  force_overrides: []
  overrides: {run.duration: 1000.0}
small:
  cases: [[0.600, 3]]
  F_norm: [0.02]
  overrides: {run.duration: 10.0, output.sample_every: 10}
