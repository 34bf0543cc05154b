# Validation, item 6 (docs/validation/VALIDATION.md): does V change with the time step?
# One packing per case, the same seed; V at dt = 1e-3 (the paper's), 2e-3, 5e-3 and
# 1e-2 at four points: phi 0.60, D 5 (quadratic regime, F_norm 0.016; linear, 0.1) and
# phi 0.635, D 1 (the plateau, 0.016, F_ex 0.020; above it, 0.1), sampled every 100
# steps. Runs of 400 time units (30 to 200 grain diameters of
# travel), the plateau 2,000 (V ~ 10^-2: 20 diameters).
# Compared by python/granudrag_tools/validation/dt_check.py, not by a drag table (dt varies within a row).
description: "Validation: V against the time step"
cases: [[0.600, 5], [0.635, 1]]
F_norm: [0.016, 0.1]
seeds: [1]
threads: 1
vary:
  run.dt: [0.001, 0.002, 0.005, 0.01]
overrides:
  run.duration: 400.0
force_overrides:
  - {max_F_ex: 0.05, set: {run.duration: 2000.0}}
allow_mixed: true
analysis: {pdf: false, spectrum: false, lag: 1.0}  # V only; lag 1.0: a whole number of samples at every dt
figures: []
small:
  F_norm: [0.05]
  overrides: {run.duration: 20.0, output.sample_every: 10}
