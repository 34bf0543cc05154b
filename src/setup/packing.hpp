// src/setup/packing.hpp: initial states. The grain count of SPEC.md, random placement of
// grains in the cylinder outside the intruder, and a damped relaxation that removes the
// large overlaps of a random placement (the FIRE protocol of SPEC.md builds on it).
#pragma once
#include <cstdint>
#include <utility>

#include "particles.hpp"
#include "system.hpp"

namespace gd {

// N = round(phi (6 R^2 Lx - D^3)), from phi = (pi/6) N / (pi R^2 Lx - (pi/6) D^3).
long grain_count(double phi, double radius, double length, double intruder_diameter);

// Grains (ids 1..n) uniform in the cylinder with centres inside radius R - 1/2 and
// outside the intruder's contact sphere; the intruder (mass D^3) at the axis, x = Lx/2.
// Overlaps between grains are allowed. All at rest.
std::pair<Grains, Intruder> random_placement(const Cylinder& cyl, long n, double intruder_diameter,
                                             std::uint64_t seed);

struct RelaxReport {
  long steps = 0;
  double max_force = 0;    // largest |f| on a grain
  double max_overlap = 0;  // largest grain-grain or grain-intruder overlap
  double energy_per_grain = 0;
};

// Damped dynamics (conservative contacts, intruder held, velocities scaled by `damping`
// each step) until the largest grain force is below `force_tolerance` or `max_steps`.
// Returns the relaxed grains at rest and the report.
RelaxReport relax_damped(const Cylinder& cyl, Grains& grains, const Intruder& intruder,
                         long max_steps, double force_tolerance, double dt = 0.1,
                         double damping = 0.98);

}  // namespace gd
