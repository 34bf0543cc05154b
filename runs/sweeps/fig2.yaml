# Fig. 2 of the paper: the drag law F_drag(V) for phi = 0.550, 0.600, 0.620 and
# D = 1, 3, 5 (0.550 only with D = 5, as in the paper's table), 10 seeds each, on
# log-log axes against the collision model (1 + e) V^2 and the linear law
# zeta / (1 - e) V (the drag normalised by m_r (D + 1)^2 phi).
# Forces: the normalised drag F / (m_r (D + 1)^2 phi) from 1e-4 to 0.5, chosen from what
# the validation measured in the packing's frame (docs/validation/VALIDATION.md, claims
# 1a-1c): at phi 0.60 F_norm 0.002 already gives V ~ 0.02 and the drag goes as V^1.7-1.9,
# so V ~ 4e-3 (the bottom of the paper's range) needs F_norm ~ 1e-4; at phi 0.62 V is
# 0.003 at F_norm 0.002. Run lengths from the travel: at least ~30 grain diameters after a
# transient of 10-25 (validation item 8) at the V measured or extrapolated there.
# dt 0.005 and skin 0.1: validation item 6 finds V unchanged from dt 1e-3 within 1.4
# errors in both regimes at phi 0.60, D 5 (5x fewer steps).
# Expected cost: 700 runs, about 71 core-hours (print it with
#   python/run sweeps fig2).
description: "Fig. 2: drag law, phi 0.550-0.620, D 1, 3, 5"
cases: [[0.550, 5], [0.600, 1], [0.600, 3], [0.600, 5], [0.620, 1], [0.620, 3], [0.620, 5]]
F_norm: [0.0001, 0.0003, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2]  # 0.5: grains pushed through the k = 1 wall (VALIDATION.md)
seeds: 10
threads: 4
overrides:
  run.dt: 0.005
  engine.skin: 0.1  # at dt 0.005 the default 0.05 rebuilds every ~70 steps: 20% slower
  run.duration: 600.0
  output.sample_every: 20
  output.snapshot_every: 200000  # a snapshot every 1000 time units: each checkpoint copies the file
force_overrides:
  - {max_F_norm: 0.00031, set: {run.duration: 10000.0, output.sample_every: 100}}
  - {max_F_norm: 0.0021, set: {run.duration: 5000.0, output.sample_every: 50}}
  - {max_F_norm: 0.021, set: {run.duration: 2000.0}}
analysis: {pdf: false, spectrum: false, lag: 0.5}  # the drag law needs V only
figures:
  - {name: fig2_drag_law, plot: drag_law}
small:
  cases: [[0.600, 1], [0.600, 3]]
  F_norm: [0.01, 0.05, 0.2]  # the R = 4 cylinder: higher forces push grains through the wall
