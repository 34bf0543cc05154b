# Fig. 1 of the paper: a snapshot of the force chains around the intruder, phi = 0.620,
# D = 5, F_ex = 0.05 (a cut plane through the axis; line width proportional to the
# normal force). One run of 2,000 time units at dt 0.005 (validation item 6) with a
# snapshot every 100; the figure uses the last one. At this force the intruder moves at
# V ~ 3e-3 relative to the packing (validation, phi 0.62, F_norm 0.002): ~6 diameters.
# Expected cost: 12,478 grains x 4 10^5 steps ~ 0.06 core-hours (+ one packing).
description: "Fig. 1: force chains, phi 0.620, D 5, F 0.05"
cases: [[0.620, 5]]
F_ex: [0.05]
seeds: [1]
threads: 4
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 2000.0
  output.sample_every: 20
  output.snapshot_every: 20000
figures:
  - {name: fig1_force_chains, plot: force_chains}
small:
  cases: [[0.620, 3]]
  overrides: {run.duration: 20.0, output.snapshot_every: 1000}
