# Fig. 2 of the paper: the drag law F_drag(V) for phi = 0.550, 0.600, 0.620 and
# D = 1, 3, 5 (0.550 only with D = 5, as in the paper's table), 10 seeds each, on
# log-log axes against the collision model (1 + e) V^2 and the linear law
# zeta / (1 - e) V (the drag normalised by m_r (D + 1)^2 phi).
# Forces: the normalised drag F / (m_r (D + 1)^2 phi) from 1e-3 to 0.5 (V from about
# 1e-3 to 1, the paper's range); the slow runs are longer so that the intruder travels
# at least ~20 diameters in each.
# Expected cost: 630 runs, about 310 core-hours (print it with
#   /usr/bin/python3 runs/workflow/sweeps.py fig2).
description: "Fig. 2: drag law, phi 0.550-0.620, D 1, 3, 5"
cases: [[0.550, 5], [0.600, 1], [0.600, 3], [0.600, 5], [0.620, 1], [0.620, 3], [0.620, 5]]
F_norm: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5]
seeds: 10
threads: 4
overrides:
  run.duration: 1000.0
  output.snapshot_every: 1000000  # a snapshot every 1000 time units: each checkpoint copies the file
force_overrides:
  - {max_F_norm: 0.0021, set: {run.duration: 10000.0}}
  - {max_F_norm: 0.021, set: {run.duration: 3000.0}}
figures:
  - {name: fig2_drag_law, plot: drag_law}
small:
  cases: [[0.600, 1], [0.600, 3]]
  F_norm: [0.01, 0.05, 0.2]  # the R = 4 cylinder: higher forces push grains through the wall
