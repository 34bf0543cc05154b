# Beyond the paper (issue 17): gravity alone as the source of a yield force. Frictionless
# grains (mu 0) under gravity across the pull (g along -y, the intruder pulled along x,
# as in a horizontal channel) in the smooth and the bumpy cylinder, phi 0.62, D 5; the
# criterion of yield_friction.yaml. g = 1e-4 and 1e-3 in units of k / (m d): the weight of
# a grain column across the cylinder (15 grains) is 0.15% and 1.5% of a contact's
# stiffness times a diameter. At 1e-2 (15%) the soft grains are pressed through the bumpy
# wall's gaps (the health check stops the run: a grain beyond R). Cost: 2 x 2 x 7 = 28
# runs of 200,000 steps: ~2 core-hours; `quick` is g = 1e-3 on both walls, five forces,
# 200 t.u., three packings (30 runs of 40,000 steps: ~0.5 core-hours).
description: "Yield force from gravity (mu 0, phi 0.62, D 5)"
cases: [[0.620, 5]]
F_ex: [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
vary:
  drive.gravity: [[0.0, -0.0001, 0.0], [0.0, -0.001, 0.0]]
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
  # Rows of one gravity do not name it (the drag table lists what differs): given here.
  - {name: yield_gravity, plot: yield_force, options: {gravity: "[0.0, -0.001, 0.0]"}}
quick:
  F_ex: [0.05, 0.1, 0.2, 0.5, 1.0]
  seeds: [1, 2, 3]
  vary:
    drive.gravity: [[0.0, -0.001, 0.0]]
    system.wall: ["smooth", "bumpy"]
  overrides: {run.duration: 200.0}
small:
  cases: [[0.620, 3]]
  F_ex: [0.2]
  vary:
    drive.gravity: [[0.0, -0.001, 0.0]]
    system.wall: ["bumpy"]
  overrides: {run.duration: 10.0, output.sample_every: 10}
