# Beyond the paper (issue 17): where a yield force comes from. The intruder (D 5) pulled by
# small forces through packings at phi 0.62 and 0.635 with friction mu = 0, 0.1, 0.3, 0.5
# between all particles, along the smooth wall (the packing can slide as a whole) and the
# bumpy one (lined with fixed grains: it cannot). Packings are made frictionless (FIRE)
# against their own wall; friction is switched on when the pull starts.
# Criterion for the yield force F_y (python/granudrag_tools/plots/yield_force.py): the intruder "does not
# advance" when its speed relative to the packing, over the steady window of a run of
# 1,000 time units, is below 3 errors or below 1e-3 (one grain diameter in 1,000 t.u.);
# F_y lies between the largest such force and the smallest force that moves it.
# dt 0.005 (validation item 6), skin 0.1. Cost: 2 x 4 x 2 x 7 = 112 runs of 200,000 steps
# of 12,478 grains: ~10 core-hours at the 500-700 steps/s these runs make on one
# core (docs/yield/YIELD.md); `quick` is both phi, all four mu, both walls, five forces
# (0.05 .. 1, a factor 2-2.5 apart), 200 t.u., three packings (240 runs of ~75 s: ~5
# core-hours; phi 0.635 jams the bumpy cylinder, which phi 0.62 does not).
description: "Yield force against friction and wall (phi 0.62, 0.635, D 5)"
cases: [[0.620, 5], [0.635, 5]]
F_ex: [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
vary:
  contact.friction: [0.0, 0.1, 0.3, 0.5]
  system.wall: ["smooth", "bumpy"]
seeds: [1]
threads: 1
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 1000.0
  output.sample_every: 50
  output.snapshot_every: 0
analysis: {pdf: false, spectrum: false, lag: 0.25}
figures:
  - {name: yield_friction, plot: yield_force}
quick:
  cases: [[0.620, 5], [0.635, 5]]
  F_ex: [0.05, 0.1, 0.2, 0.5, 1.0]
  seeds: [1, 2, 3]
  vary:
    contact.friction: [0.0, 0.1, 0.3, 0.5]
    system.wall: ["smooth", "bumpy"]
  overrides: {run.duration: 200.0}
small:
  cases: [[0.620, 3]]
  F_ex: [0.2]
  vary:
    contact.friction: [0.0, 0.3]
    system.wall: ["smooth", "bumpy"]
  overrides: {run.duration: 10.0, output.sample_every: 10}
