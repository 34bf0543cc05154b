#include "packing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "observables.hpp"
#include "rng.hpp"

namespace gd {

long grain_count(double phi, double radius, double length, double intruder_diameter) {
  const double d3 = intruder_diameter * intruder_diameter * intruder_diameter;
  return std::lround(phi * (6.0 * radius * radius * length - d3));
}

std::pair<Grains, Intruder> random_placement(const Cylinder& cyl, long n, double intruder_diameter,
                                             std::uint64_t seed) {
  if (cyl.radius <= 0.5 * intruder_diameter + 0.5)
    throw std::invalid_argument("cylinder radius too small for the intruder");
  Intruder in;
  in.diameter = intruder_diameter;
  in.mass = intruder_diameter * intruder_diameter * intruder_diameter;
  in.x = 0.5 * cyl.length;
  Grains g;
  g.resize(std::size_t(n));
  Rng rng(seed);
  const double rmax = cyl.radius - 0.5;
  const double excl = 0.5 * (intruder_diameter + 1.0);
  for (long i = 0; i < n; ++i) {
    double x, y, z;
    do {
      x = rng.uniform(0.0, cyl.length);
      y = rng.uniform(-rmax, rmax);
      z = rng.uniform(-rmax, rmax);
    } while (y * y + z * z > rmax * rmax ||
             std::pow(cyl.min_image(x - in.x), 2) + y * y + z * z < excl * excl);
    g.x[i] = x;
    g.y[i] = y;
    g.z[i] = z;
    g.id[i] = int(i + 1);
  }
  return {std::move(g), in};
}

RelaxReport relax_damped(const Cylinder& cyl, Grains& grains, const Intruder& intruder,
                         long max_steps, double force_tolerance, double dt, double damping) {
  EngineParams p;
  p.cylinder = cyl;
  p.law = ContactLaw{1.0, 0.0};
  p.dt = dt;
  p.skin = 0.3;
  p.hold_intruder = true;
  System s(p, std::move(grains), intruder);
  RelaxReport r;
  auto max_force = [&] {
    const Grains& g = s.grains();
    double m = 0;
    for (std::size_t i = 0; i < g.size(); ++i)
      m = std::max(m, g.fx[i] * g.fx[i] + g.fy[i] * g.fy[i] + g.fz[i] * g.fz[i]);
    return std::sqrt(m);
  };
  while (r.steps < max_steps && max_force() > force_tolerance) {
    s.step();
    s.scale_velocities(damping);
    ++r.steps;
  }
  r.max_force = max_force();
  const Grains& g = s.grains();
  const Energies e = energies(s);
  r.energy_per_grain = e.potential() / double(g.size());
  for (std::size_t i = 0; i < g.size(); ++i)
    for (int j : s.neighbors().row(int(i)))
      r.max_overlap = std::max(r.max_overlap, overlap(1.0, cyl.min_image(g.x[i] - g.x[j]),
                                                      g.y[i] - g.y[j], g.z[i] - g.z[j]));
  const double dij = 0.5 * (intruder.diameter + 1.0);
  for (int j : s.intruder_near())
    r.max_overlap = std::max(r.max_overlap, overlap(dij, cyl.min_image(g.x[j] - intruder.x),
                                                    g.y[j] - intruder.y, g.z[j] - intruder.z));
  grains = g;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    grains.vx[i] = grains.vy[i] = grains.vz[i] = 0.0;
    grains.fx[i] = grains.fy[i] = grains.fz[i] = 0.0;
  }
  return r;
}

}  // namespace gd
