# Validation items 2, 4 (docs/validation/VALIDATION.md): phi 0.635, D 1 through the paper's
# plateau (Figs. 3-6): forces every 0.0025 in F_ex from 0.005 to 0.04 and four beyond, so
# that the logarithmic law F = a + b ln(c V) can be fitted in both readings; every run
# sampled every 0.1 time units (20 steps of dt 0.005) for P(dx) at lag 0.1, its moments,
# the spectrum and the stick-slip segments. Runs of 2,000 time units (the plateau's V ~ 3e-3
# travels ~6 diameters; D = 1 has no transient to speak of), 5,000 below F_ex 0.015.
# Cost ~4.5 core-hours for the two seeds at 76 ns per particle-step.
description: "Validation: the D = 1 plateau at phi 0.635 (Figs. 3-6)"
cases: [[0.635, 1]]
F_ex: [0.005, 0.0075, 0.01, 0.0125, 0.015, 0.0175, 0.02, 0.0225, 0.025, 0.0275, 0.03, 0.0325, 0.036, 0.04, 0.05, 0.1, 0.2, 0.5]
seeds: [1, 2]
threads: 1
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 2000.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {max_F_ex: 0.0149, set: {run.duration: 5000.0}}
  - {max_F_ex: 0.11, set: {run.duration: 2000.0}}
  - {max_F_ex: 10.0, set: {run.duration: 300.0}}
analysis: {lag: 0.1, segment_length: 100.0, segments: true, segment_scale: median}
figures:
  - {name: validation_plateau_drag_law, plot: drag_law, options: {log-law: true}}
  - {name: validation_fig4_time_series, plot: time_series, select: {F_ex: 0.036, seed: 1}}
  - {name: validation_fig5_displacement_pdf, plot: displacement_pdf, select: {F_ex: [0.02, 0.5], seed: 1}}
  - {name: validation_fig6_moments, plot: moments}
quick:
  F_ex: [0.02, 0.036]
  seeds: [1]
  force_overrides: []
  overrides: {run.duration: 300.0}
  analysis: {lag: 0.1, segment_length: 20.0, segments: true, segment_scale: median}
  figures:
    - {name: validation_fig4_time_series, plot: time_series, select: {F_ex: 0.036, seed: 1}}
    - {name: validation_fig5_displacement_pdf, plot: displacement_pdf}
small:
  F_ex: [0.02, 0.5]
  overrides: {run.duration: 20.0, output.sample_every: 2}
  analysis: {lag: 0.1, segment_length: 2.0, segments: true, segment_scale: median}
  figures:
    - {name: validation_fig5_displacement_pdf, plot: displacement_pdf}
    - {name: validation_fig6_moments, plot: moments}
