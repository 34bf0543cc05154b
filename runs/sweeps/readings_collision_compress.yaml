# docs/validation/READINGS.md, item 2: claim 1d (the collision model, Eq. 5) under the
# compression protocol (packing.protocol = compress, smooth wall): the points of
# readings_collision_bumpy.yaml, phi 0.55 (D 5) and 0.60 (D 1, 3, 5), normalised drags
# 0.002-0.02, three packings each. Cost: 48 runs, ~1 core-hour at 22 ns per particle-step
# (AVX-512, one core), plus 12 compressions.
description: "Readings: the collision model below jamming, compression protocol"
cases: [[0.550, 5], [0.600, 5], [0.600, 3], [0.600, 1]]
F_norm: [0.002, 0.005, 0.01, 0.02]
seeds: [1, 2, 3]
threads: 1
overrides:
  packing.protocol: "compress"
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 800.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_norm: 0.0051, set: {run.duration: 2000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.1}
figures:
  - {name: readings_collision_compress_drag_law, plot: drag_law}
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
