# Validation item 3 (docs/validation/VALIDATION.md), the paper's claim (i): no yield force.
# phi 0.645, D 5 (a jammed packing here: z = 6.95) pulled by small forces; the intruder must
# advance relative to the packing at every F > 0. Criterion: V > 3 V_err over the steady
# window of a run of 5,000 time units (V ~ 1e-3 would travel 5 diameters). dt 0.005.
# Cost ~1.3 core-hours at 76 ns per particle-step.
description: "Validation: is there a yield force at phi 0.645, D 5?"
cases: [[0.645, 5]]
F_ex: [0.002, 0.005, 0.01, 0.02, 0.05]
seeds: [1]
threads: 1
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 5000.0
  output.sample_every: 50
  output.snapshot_every: 0
analysis: {pdf: false, spectrum: false, lag: 0.25}  # lag: one sample (50 steps of 0.005)
figures: []
quick:
  F_ex: [0.02]
  overrides: {run.duration: 300.0}
small:
  F_ex: [0.05]
  overrides: {run.duration: 20.0, output.sample_every: 10}
