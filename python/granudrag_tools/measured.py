"""granudrag_tools.measured: the cost constants the sweep estimates start from, measured
on real hardware. Where finished runs exist, the workflow uses their own measured cost
instead (sweeps.measured_ns: the median over the output folder's run files, per thread
count), so these only seed a first estimate and the Slurm time limits of a first sweep.
Remeasure them with bench/ (bench/RESULTS.md says how) when the kernels change.
"""

# The frictionless time loop, per particle-step per core: ~40 ns (13 ns on one core of
# the Zen 5 machine of bench/LOG.md, 22 ns on one AVX-512 core of the 2-core machine of
# docs/validation/READINGS.md, 63 ns on a 2.0 GHz Xeon).
NS_PER_PARTICLE_STEP = 40.0

# A frictional particle-step (contact.friction > 0) costs this many frictionless ones
# (12,478 grains: 3.2-3.4x on the machine of bench/RESULTS.md "Friction", 4.5-5.6x on
# the faster AVX-512 one of bench/LOG.md 2026-12-19, whose frictionless step gains more).
# Estimates and Slurm limits scale frictional runs by it, and measured costs of frictional
# runs are divided by it.
FRICTION_COST = 4.7
