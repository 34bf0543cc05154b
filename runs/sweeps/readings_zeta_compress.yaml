# docs/validation/READINGS.md, item 2: claim 5 (Eq. 6's zeta dependence) under the
# compression protocol (packing.protocol = compress, smooth wall): the points of
# readings_zeta_bumpy.yaml, zeta 0.1, 1 and 10 at two normalised forces, phi 0.55 and
# 0.62, D 5, three packings. Cost: 36 runs, ~0.6 core-hour at 22 ns per particle-step
# (AVX-512, one core), plus 6 compressions.
description: "Readings: the drag at zeta 0.1, 1, 10, compression protocol"
cases: [[0.550, 5], [0.620, 5]]
F_norm: [0.1, 0.3]
vary:
  contact.zeta: [0.1, 1.0, 10.0]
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
  - {where: {contact.zeta: 10.0}, max_F_norm: 0.11, set: {run.duration: 3000.0, output.sample_every: 50}}
  - {where: {contact.zeta: 10.0}, set: {run.duration: 1000.0}}
  - {where: {contact.zeta: 1.0}, set: {run.duration: 400.0}}
analysis: {pdf: false, spectrum: false, lag: 0.5}
figures:
  - {name: readings_zeta_compress, plot: zeta}
small:
  cases: [[0.620, 3]]
  F_norm: [0.1]
  force_overrides: []
  overrides: {run.duration: 10.0, output.sample_every: 10}
