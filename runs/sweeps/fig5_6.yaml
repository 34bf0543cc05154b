# Figs. 5 and 6 of the paper, and the velocity spectrum: at phi = 0.635, D = 1, the
# distribution P(dx) of the intruder's displacement over a lag of 0.1 time units with
# its Gaussian (Fig. 5: F_ex = 2e-3, 2e-2, 0.5), its skewness and excess kurtosis
# against F_drag = F_ex (Fig. 6, 5 seeds), and the power spectrum of v_x(t) (the
# stick-slip signal) at a few forces. Forces from 1e-3 (below the plateau) through the
# plateau to 0.5, chosen from what the validation measured (docs/validation/VALIDATION.md,
# claims 3-4): below F_ex ~0.02-0.03 the intruder arrests within ~1,000 time units (so
# 5,000 tell arrest from creep), the intermittent regime is 0.03-0.05 (three more forces
# there), and F_ex 1 is left out (V > 4: beyond what k = 1 contacts stop; 0.5 stays for
# Fig. 5c). dt 0.005, skin 0.1 (validation item 6), sampled every 20 steps (0.1, the lag).
# Expected cost: 65 runs, about 8 core-hours.
description: "Figs. 5, 6: P(dx), skewness, excess kurtosis, spectrum; phi 0.635, D 1"
cases: [[0.635, 1]]
F_ex: [0.001, 0.002, 0.005, 0.01, 0.02, 0.03, 0.0325, 0.036, 0.04, 0.05, 0.1, 0.2, 0.5]
seeds: 5
threads: 4
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 1000.0
  output.sample_every: 20
  output.snapshot_every: 200000  # a snapshot every 1000 time units: each checkpoint copies the file
force_overrides:
  - {max_F_ex: 0.051, set: {run.duration: 5000.0}}
  - {max_F_ex: 0.11, set: {run.duration: 2000.0}}
analysis: {lag: 0.1, segment_length: 100.0}
figures:
  - {name: fig5_displacement_pdf, plot: displacement_pdf, select: {F_ex: [0.002, 0.02, 0.5], seed: 1}}
  - {name: fig6_moments, plot: moments}
  - {name: velocity_spectrum, plot: spectrum, select: {F_ex: [0.002, 0.02, 0.036, 0.5], seed: 1}}
small:
  F_ex: [0.002, 0.02, 0.5]
  overrides: {run.duration: 50.0, output.sample_every: 10}
  analysis: {lag: 0.1, segment_length: 10.0}
  figures:
    - {name: fig5_displacement_pdf, plot: displacement_pdf}
    - {name: fig6_moments, plot: moments}
    - {name: velocity_spectrum, plot: spectrum}
