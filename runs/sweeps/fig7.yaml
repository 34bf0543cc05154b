# Fig. 7 of the paper: the drag against V for zeta = 0.1, 1.0 and 10 (e = 0.80, 0.043
# and overdamped) at phi = 0.620, D = 5 (the dense, linear regime of Figs. 1-2), with
# the linear law F = zeta / (1 - e) (m_r / m) (D + 1)^2 phi V for each zeta. 5 seeds.
# V is about F_norm / (zeta / (1 - e)): 20 times slower at zeta = 10 than at 0.1, so
# those runs are longer.
# Expected cost: 90 runs, about 180 core-hours.
description: "Fig. 7: zeta = 0.1, 1, 10 at phi 0.620, D 5"
cases: [[0.620, 5]]
F_norm: [0.001, 0.003, 0.01, 0.03, 0.1, 0.3]
vary:
  contact.zeta: [0.1, 1.0, 10.0]
seeds: 5
threads: 4
overrides:
  run.duration: 1000.0
  output.snapshot_every: 1000000  # a snapshot every 1000 time units: each checkpoint copies the file
force_overrides:
  - {where: {contact.zeta: 10.0}, max_F_norm: 0.011, set: {run.duration: 50000.0}}
  - {where: {contact.zeta: 10.0}, set: {run.duration: 10000.0}}
  - {where: {contact.zeta: 1.0}, max_F_norm: 0.0031, set: {run.duration: 20000.0}}
  - {where: {contact.zeta: 1.0}, max_F_norm: 0.031, set: {run.duration: 5000.0}}
  - {max_F_norm: 0.0031, set: {run.duration: 10000.0}}
  - {max_F_norm: 0.031, set: {run.duration: 3000.0}}
figures:
  - {name: fig7_zeta, plot: zeta}
small:
  cases: [[0.620, 3]]
  F_norm: [0.05, 0.2]  # the R = 4 cylinder: higher forces push grains through the wall
  force_overrides: []
