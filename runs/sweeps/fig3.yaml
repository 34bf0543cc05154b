# Fig. 3 of the paper: the drag law near and above jamming, phi = 0.635 (D = 1, 3, 5,
# 10), 0.640 and 0.645 (D = 5), 10 seeds each, with the linear law and the logarithmic
# plateau F = a + b ln(c V) (a 0.021, b 0.0020, c 0.80) for D = 1 over
# 10^-2.5 <= V <= 10^-1.5. Forces: normalised drag 1e-3 .. 0.5, denser through the
# D = 1 plateau (F_ex 0.02 .. 0.036 is normalised 0.016 .. 0.028); the slow runs are
# longer (the plateau's V is ~10^-2.5).
# Expected cost: 660 runs, about 2,000 core-hours, 1,230 of them the D = 10 cylinder
# (R 15, Lx 120: 102,235 grains); print it with
#   /usr/bin/python3 runs/workflow/sweeps.py fig3.
description: "Fig. 3: drag law, phi 0.635-0.645, D 1-10"
cases: [[0.635, 1], [0.635, 3], [0.635, 5], [0.635, 10], [0.640, 5], [0.645, 5]]
F_norm: [0.001, 0.002, 0.005, 0.01, 0.015, 0.02, 0.03, 0.05, 0.1, 0.2, 0.5]
seeds: 10
threads: 4
overrides:
  run.duration: 1000.0
  output.snapshot_every: 1000000  # a snapshot every 1000 time units: each checkpoint copies the file
force_overrides:
  - {max_F_norm: 0.0051, set: {run.duration: 20000.0}}
  - {max_F_norm: 0.031, set: {run.duration: 10000.0}}
  - {max_F_norm: 0.11, set: {run.duration: 3000.0}}
figures:
  - {name: fig3_drag_law, plot: drag_law, options: {log-law: true}}
small:
  cases: [[0.635, 1], [0.635, 3]]
  F_norm: [0.01, 0.05, 0.2]  # the R = 4 cylinder: higher forces push grains through the wall
