# Fig. 7 of the paper: the drag against V for zeta = 0.1, 1.0 and 10 (e = 0.80, 0.043
# and overdamped) at phi = 0.620, D = 5 (the dense, linear regime of Figs. 1-2), with
# the linear law F = zeta / (1 - e) (m_r / m) (D + 1)^2 phi V for each zeta. 5 seeds.
# Run lengths from what the validation measured (docs/validation/VALIDATION.md, claim 5):
# V depends on zeta far less than the linear law says (at F_norm 0.02 zeta 1 moves 0.93x
# as fast as zeta 0.1, not 0.48x), so every zeta gets the run lengths of zeta 0.1's
# speeds (V ~ 0.003 at F_norm 0.002): at least ~30 grain diameters of travel.
# dt 0.005 and skin 0.1 (validation item 6; at zeta 10 dt 0.001 and 0.002 give the same V).
# Expected cost: 90 runs, about 11 core-hours.
description: "Fig. 7: zeta = 0.1, 1, 10 at phi 0.620, D 5"
cases: [[0.620, 5]]
F_norm: [0.001, 0.003, 0.01, 0.03, 0.1, 0.3]
vary:
  contact.zeta: [0.1, 1.0, 10.0]
seeds: 5
threads: 4
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 600.0
  output.sample_every: 20
  output.snapshot_every: 200000  # a snapshot every 1000 time units: each checkpoint copies the file
force_overrides:
  - {max_F_norm: 0.0031, set: {run.duration: 10000.0, output.sample_every: 100}}
  - {max_F_norm: 0.011, set: {run.duration: 3000.0, output.sample_every: 50}}
  - {max_F_norm: 0.031, set: {run.duration: 1000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.5}  # the drag law needs V only
figures:
  - {name: fig7_zeta, plot: zeta}
small:
  cases: [[0.620, 3]]
  F_norm: [0.05, 0.2]  # the R = 4 cylinder: higher forces push grains through the wall
  force_overrides: []
