# docs/validation/READINGS.md, item 2: claim 3 (i) (no yield force) above jamming under the
# compression protocol (packing.protocol = compress, smooth wall): readings_yield_bumpy.yaml's
# points, phi 0.645 and the paper's own N 13,055 (phi 0.6487 by the grain-count formula),
# D 5, normalised drags 0.001-0.02, three packings each. Runs of 5,000 t.u. up to F_norm
# 0.003 (V ~ 1e-3 travels 5 diameters), 2,000 above. Cost: 24 runs of 13,000 grains,
# ~1.5 core-hours at 22 ns per particle-step (AVX-512, one core), plus 6 compressions.
description: "Readings: is there a yield force at phi 0.645 and 0.6487, D 5, compression protocol?"
cases: [[0.645, 5], [0.6487, 5]]
base: runs/table/phi0.645_D5.toml
F_norm: [0.001, 0.003, 0.01, 0.02]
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
  - {max_F_norm: 0.0031, set: {run.duration: 5000.0, output.sample_every: 50}}
analysis: {pdf: false, spectrum: false, lag: 0.5}
figures: []
quick:
  F_norm: [0.001]
  seeds: [1]
  force_overrides: []
  overrides: {run.duration: 1000.0}
small:
  cases: [[0.645, 5]]
  F_norm: [0.01]
  overrides: {run.duration: 10.0, output.sample_every: 10}
