# Fig. 4 of the paper: x(t) and v_x(t) of the intruder at phi = 0.635, D = 1,
# F_ex = 0.036 (the plateau: intermittent, stick-slip motion), with the active
# (hopping) intervals shaded. One long run at dt 0.005 (validation item 6) sampled every
# 2 steps (0.01 time units).
# The figure shows t = 1000 .. 1500 (the whole run where it is shorter).
# Expected cost: 12,858 grains x 10^6 steps ~ 0.15 core-hours.
description: "Fig. 4: x(t), v(t), phi 0.635, D 1, F 0.036"
cases: [[0.635, 1]]
F_ex: [0.036]
seeds: [1]
threads: 4
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 5000.0
  output.sample_every: 2
analysis: {lag: 0.1, segment_length: 100.0}
figures:
  - {name: fig4_time_series, plot: time_series, options: {window: [1000, 1500]}}
small:
  overrides: {run.duration: 50.0, output.sample_every: 10}
  analysis: {lag: 0.1, segment_length: 10.0}
