# Fig. 3 of the paper: the drag law near and above jamming, phi = 0.635 (D = 1, 3, 5,
# 10), 0.640 and 0.645 (D = 5), 10 seeds each, with the linear law and the logarithmic
# plateau F = a + b ln(c V) (a 0.021, b 0.0020, c 0.80) for D = 1 over
# 10^-2.5 <= V <= 10^-1.5. Forces chosen from what the validation measured in the
# packing's frame (docs/validation/VALIDATION.md, claims 2-3): at D = 1 the intruder
# arrests below F_norm ~0.016-0.024 (F_ex 0.02-0.03, depending on the packing) and the
# log law's window is F_norm 0.022-0.035, so the grid steps there by 0.002 (F_ex 0.0025);
# at D = 5 the onset lies near F_norm 0.005-0.01 (phi 0.635) and above 0.002 (phi 0.645).
# F_norm 0.5 is left out (V > 1 at D = 1: beyond what k = 1 contacts stop). Run lengths
# from the travel at the measured speeds; the arrested runs are long enough to tell arrest
# from creep at V ~ 1e-4 (half a diameter).
# Expected cost: 900 runs, about 200 core-hours, 120 of them the D = 10 cylinder
# (R 15, Lx 120: 102,235 grains); print it with
#   python/run sweeps fig3.
description: "Fig. 3: drag law, phi 0.635-0.645, D 1-10"
cases: [[0.635, 1], [0.635, 3], [0.635, 5], [0.635, 10], [0.640, 5], [0.645, 5]]
F_norm: [0.002, 0.005, 0.01, 0.015, 0.02, 0.022, 0.024, 0.026, 0.028, 0.03, 0.035, 0.04, 0.05, 0.1, 0.2]
seeds: 10
threads: 4
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 600.0
  output.sample_every: 20
  output.snapshot_every: 200000  # a snapshot every 1000 time units: each checkpoint copies the file
force_overrides:
  - {max_F_norm: 0.0051, set: {run.duration: 5000.0, output.sample_every: 50}}
  - {max_F_norm: 0.041, set: {run.duration: 4000.0, output.sample_every: 50}}
  - {max_F_norm: 0.11, set: {run.duration: 1000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.5}  # the drag law needs V only
figures:
  - {name: fig3_drag_law, plot: drag_law, options: {log-law: true}}
small:
  cases: [[0.635, 1], [0.635, 3]]
  F_norm: [0.01, 0.05, 0.2]  # the R = 4 cylinder: higher forces push grains through the wall
