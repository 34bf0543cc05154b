#include "packing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "contact.hpp"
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
  const double excl = intruder_contact_distance(intruder_diameter);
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

Packing make_packing(const Cylinder& cyl, double phi, double intruder_diameter, long seed,
                     const FireParams& fp, const std::function<void(long, double)>& progress) {
  Packing p;
  p.cylinder = cyl;
  p.phi = phi;
  p.seed = seed;
  p.tolerance = fp.force_tolerance;
  auto [g, in] = random_placement(cyl, grain_count(phi, cyl.radius, cyl.length, intruder_diameter),
                                  intruder_diameter, std::uint64_t(seed));
  p.report = fire_minimize(cyl, g, in, fp, progress);
  p.grains = std::move(g);
  p.intruder = in;
  return p;
}

}  // namespace gd
