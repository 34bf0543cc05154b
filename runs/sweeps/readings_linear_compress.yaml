# docs/validation/READINGS.md, item 2: claim 1b (phi 0.62 linear throughout) under the
# compression protocol (packing.protocol = compress, smooth wall): the points of
# readings_linear_bumpy.yaml, phi 0.62, D 1 and 5, normalised drags 0.002-0.1, three
# packings. Cost: 30 runs, ~0.6 core-hour at 22 ns per particle-step (AVX-512, one core),
# plus 6 compressions.
description: "Readings: phi 0.62, D 1 and 5, compression protocol: linear throughout?"
cases: [[0.620, 5], [0.620, 1]]
F_norm: [0.002, 0.005, 0.01, 0.03, 0.1]
seeds: [1, 2, 3]
threads: 1
overrides:
  packing.protocol: "compress"
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 300.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_norm: 0.0051, set: {run.duration: 2000.0}}
  - {max_F_norm: 0.031, set: {run.duration: 800.0}}
analysis: {pdf: false, spectrum: false, lag: 0.1}
figures:
  - {name: readings_linear_compress_drag_law, plot: drag_law}
small:
  cases: [[0.620, 1]]
  F_norm: [0.03]
  overrides: {run.duration: 10.0, output.sample_every: 10}
