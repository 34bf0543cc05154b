#include "setup/packing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kernels/contact.hpp"
#include "setup/rng.hpp"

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

namespace {
// Scales every position by `ratio` about the axis and the plane x = 0, into `to`; the
// intruder stays on the axis at Lx / 2 (where random_placement puts it).
void compress_into(const Cylinder& to, double ratio, Grains& g, Intruder& in) {
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.x[i] = to.wrap(g.x[i] * ratio);
    g.y[i] *= ratio;
    g.z[i] *= ratio;
  }
  in.x = 0.5 * to.length;
}
}  // namespace

Packing make_packing(const PackingSpec& spec, const FireParams& fp,
                     const std::function<void(long, double)>& progress) {
  Packing p;
  p.cylinder = spec.cylinder;
  p.phi = spec.phi;
  p.seed = spec.seed;
  p.tolerance = fp.force_tolerance;
  const bool compress = spec.protocol == PackingSpec::Protocol::Compress;
  const long stages = compress ? spec.stages : 1;
  // s_k = s0^(1 - k / stages): equal ratios of the packing fraction; the last is the target.
  const double s0 = compress ? std::cbrt(spec.phi / spec.start_phi) : 1.0;
  auto cylinder_at = [&](long k) {
    if (k == stages) return spec.cylinder;
    const double s = std::pow(s0, 1.0 - double(k) / double(stages));
    return Cylinder{spec.cylinder.radius * s, spec.cylinder.length * s};
  };
  Cylinder cyl = cylinder_at(compress ? 0 : stages);
  auto [g, in] = random_placement(cyl, spec.n, spec.intruder_diameter, std::uint64_t(spec.seed));
  long iterations = 0, rebuilds = 0;
  for (long k = compress ? 1 : stages; k <= stages; ++k) {
    if (compress) {
      const Cylinder next = cylinder_at(k);
      compress_into(next, next.length / cyl.length, g, in);
      cyl = next;
    }
    auto stage_progress = [&](long it, double fmax) {
      if (progress) progress(iterations + it, fmax);
    };
    p.report = fire_minimize(cyl, g, in, fp, stage_progress);
    iterations += p.report.iterations;
    rebuilds += p.report.rebuilds;
  }
  p.report.iterations = iterations;
  p.report.rebuilds = rebuilds;
  p.grains = std::move(g);
  p.intruder = in;
  return p;
}

}  // namespace gd
