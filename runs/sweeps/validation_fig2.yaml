# Validation items 1 and 8 (docs/validation/VALIDATION.md): the drag law below jamming,
# a subset of Fig. 2 sized for a 2-core workstation: phi 0.55 and 0.60 (D 5: the V^2 -> V
# crossover and the collision model), 0.62 (D 5: linear throughout?) and phi 0.60 with
# D 1 and 3 (the collapse by (D + 1)^2). Normalised forces 0.002 .. 0.5; seed 1 (more
# seeds: `seeds: [1, 2, 3]`, the finished runs are kept).
# dt 0.005 (validation item 6). Run lengths from the travel: at least ~15 diameters
# after a transient of up to ~10 (validation item 8): 2,000 time units below F_norm 0.005,
# 800 below 0.03, else 300.
description: "Validation: drag law below jamming (Fig. 2 subset)"
cases: [[0.550, 5], [0.600, 5], [0.620, 5], [0.600, 1], [0.600, 3]]
F_norm: [0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5]
seeds: [1]
threads: 1
overrides:
  run.dt: 0.005
  engine.skin: 0.1  # at dt 0.005 the default 0.05 rebuilds every ~70 steps: 20% slower (VALIDATION.md)
  run.duration: 300.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_norm: 0.0051, set: {run.duration: 2000.0}}
  - {max_F_norm: 0.031, set: {run.duration: 800.0}}
analysis: {pdf: false, spectrum: false}
figures:
  - {name: validation_fig2_drag_law, plot: drag_law}
quick:  # phi 0.55, 0.60, 0.62 at D 5, four forces: ~20 core-minutes at 63 ns per particle-step
  cases: [[0.550, 5], [0.600, 5], [0.620, 5]]
  F_norm: [0.005, 0.02, 0.1, 0.5]
  force_overrides:
    - {max_F_norm: 0.0051, set: {run.duration: 1000.0}}
    - {max_F_norm: 0.021, set: {run.duration: 500.0}}
    - {max_F_norm: 0.11, set: {run.duration: 300.0}}
  overrides: {run.duration: 200.0}
small:
  cases: [[0.600, 3]]
  F_norm: [0.05, 0.2]
  overrides: {run.duration: 20.0, output.sample_every: 10}
