# Figs. 5 and 6 of the paper, and the velocity spectrum: at phi = 0.635, D = 1, the
# distribution P(dx) of the intruder's displacement over a lag of 0.1 time units with
# its Gaussian (Fig. 5: F_ex = 2e-3, 2e-2, 0.5), its skewness and excess kurtosis
# against F_drag = F_ex (Fig. 6, 5 seeds), and the power spectrum of v_x(t) (the
# stick-slip signal) at a few forces. Forces from 1e-3 (below the plateau) through the
# plateau (0.02 .. 0.036) to 1; sampled every 100 steps (0.1, the lag: the run files of
# the 20,000-time-unit runs stay near 20 MB, and each checkpoint copies the file).
# Expected cost: 55 runs, about 60 core-hours.
description: "Figs. 5, 6: P(dx), skewness, excess kurtosis, spectrum; phi 0.635, D 1"
cases: [[0.635, 1]]
F_ex: [0.001, 0.002, 0.005, 0.01, 0.02, 0.036, 0.05, 0.1, 0.2, 0.5, 1.0]
seeds: 5
threads: 4
overrides:
  run.duration: 1000.0
  output.sample_every: 100
  output.snapshot_every: 1000000  # a snapshot every 1000 time units: each checkpoint copies the file
force_overrides:
  - {max_F_ex: 0.0051, set: {run.duration: 20000.0}}
  - {max_F_ex: 0.051, set: {run.duration: 5000.0}}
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
