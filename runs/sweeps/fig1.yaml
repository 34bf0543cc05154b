# Fig. 1 of the paper: a snapshot of the force chains around the intruder, phi = 0.620,
# D = 5, F_ex = 0.05 (a cut plane through the axis; line width proportional to the
# normal force). One run of 10^6 steps with a snapshot every 100 time units; the
# figure uses the last one.
# Expected cost: 12,478 grains x 10^6 steps ~ 0.14 core-hours (+ one packing).
description: "Fig. 1: force chains, phi 0.620, D 5, F 0.05"
cases: [[0.620, 5]]
F_ex: [0.05]
seeds: [1]
threads: 4
overrides:
  run.duration: 1000.0
  output.snapshot_every: 100000
figures:
  - {name: fig1_force_chains, plot: force_chains}
small:
  cases: [[0.620, 3]]
  overrides: {run.duration: 20.0, output.snapshot_every: 5000}
