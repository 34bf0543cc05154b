# Validation (docs/validation/VALIDATION.md, "The frame of V"): the plain drive (F_ex on
# the intruder only: the packing accelerates at F_ex / (N + m0)) against the momentum-
# conserving drive (drive.counterforce: -F_ex / N on every grain as well), at three points
# of phi 0.60, D 5 (F_norm 0.005, 0.016, 0.1: F_ex 0.107, 0.343, 2.14; V from ~0.03 to
# 0.2). V is measured relative to the grains' centre of mass in both. In principle the
# plain drive at F_ex is the counterforce drive at F_ex N / (N + m0) = 0.990 F_ex (exact:
# the frame of the whole system's centre of mass adds -F_ex / (N + m0) to every grain and
# -m0 F_ex / (N + m0) to the intruder), so the two V differ by ~1% or less here.
# dt 0.005 (validation item 6); 400 time units (12 to 80 diameters of travel), the
# slowest 1,000.
description: "Validation: plain and momentum-conserving drives"
cases: [[0.600, 5]]
F_norm: [0.005, 0.016, 0.1]
seeds: [1]
threads: 1
vary:
  drive.counterforce: [false, true]
overrides:
  run.dt: 0.005
  engine.skin: 0.1  # at dt 0.005 the default 0.05 rebuilds every ~70 steps: 20% slower (VALIDATION.md)
  run.duration: 400.0
  output.sample_every: 20
force_overrides:
  - {max_F_ex: 0.2, set: {run.duration: 1000.0}}
allow_mixed: true
analysis: {pdf: false, spectrum: false}
figures: []
quick:
  F_norm: [0.1]
  overrides: {run.duration: 100.0}
small:
  F_norm: [0.05]
  overrides: {run.duration: 20.0, output.sample_every: 10}
