# Validation item 5 (docs/validation/VALIDATION.md), Fig. 7 and Eq. 6: the drag at zeta =
# 0.1, 1 and 10 (grain-grain e 0.80, 0.043, overdamped) at phi 0.620 (this protocol's
# jamming point, item 7) and 0.600 (below it, where zeta 0.1 meets the linear law, claim
# 1e), D 5, against the linear law F = zeta / (1 - e) m_r (D + 1)^2 phi V, three
# normalised forces each, seed 1.
# dt 0.005 (validation item 6; at zeta 10 the fastest damping rate, ~6 contacts x zeta / m
# = 60, times dt is 0.3, inside velocity Verlet's stable range; at zeta 10, F_norm 0.3 dt 0.002
# and 0.001 give the same V within one error, VALIDATION.md).
# Run lengths from the travel the linear law predicts, V = F_norm (1 - e) / zeta: at least
# ~25 grain diameters after the transient (validation item 8).
# Cost ~1 core-hour at 42 ns per particle-step.
description: "Validation: the drag at zeta 0.1, 1, 10 against the linear law (Fig. 7)"
cases: [[0.620, 5], [0.600, 5]]
F_norm: [0.02, 0.1, 0.3]
vary:
  contact.zeta: [0.1, 1.0, 10.0]
seeds: [1]
threads: 1
overrides:
  run.dt: 0.005
  engine.skin: 0.1
  run.duration: 300.0
  output.sample_every: 20
  output.snapshot_every: 0
force_overrides:
  - {where: {contact.zeta: 10.0}, max_F_norm: 0.021, set: {run.duration: 10000.0, output.sample_every: 100}}
  - {where: {contact.zeta: 10.0}, max_F_norm: 0.11, set: {run.duration: 3000.0, output.sample_every: 50}}
  - {where: {contact.zeta: 10.0}, set: {run.duration: 1000.0}}
  - {where: {contact.zeta: 1.0}, max_F_norm: 0.021, set: {run.duration: 1500.0}}
  - {where: {contact.zeta: 1.0}, set: {run.duration: 400.0}}
  - {max_F_norm: 0.021, set: {run.duration: 800.0}}
analysis: {pdf: false, spectrum: false, lag: 0.5}  # a whole number of samples at every interval
figures:
  - {name: validation_fig7_zeta, plot: zeta}
small:
  cases: [[0.620, 3]]
  F_norm: [0.05, 0.2]
  force_overrides: []
  overrides: {run.duration: 20.0, output.sample_every: 10}
