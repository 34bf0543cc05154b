#include "sim/health.hpp"

#include <fmt/core.h>

#include <cmath>

#include "sim/observables.hpp"

namespace gd {

namespace {
bool finite6(double a, double b, double c, double d, double e, double f) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d) &&
         std::isfinite(e) && std::isfinite(f);
}
}  // namespace

std::string health_fault(const System& s, double overlap_limit) {
  const Grains& g = s.grains();
  const Intruder& in = s.intruder();
  const double R = s.params().cylinder.radius;
  const int n = int(g.size());
  // The first offending slot in memory order (a min reduction is exact, so the answer
  // does not depend on the thread count).
  int bad = n, out = n;
#pragma omp parallel for schedule(static) reduction(min : bad, out)
  for (int i = 0; i < n; ++i) {
    if (!finite6(g.x[i], g.y[i], g.z[i], g.vx[i], g.vy[i], g.vz[i]) ||
        !std::isfinite(g.fx[i] + g.fy[i] + g.fz[i]))
      bad = std::min(bad, i);
    if (g.y[i] * g.y[i] + g.z[i] * g.z[i] > R * R) out = std::min(out, i);
  }
  const long step = s.steps();
  if (!finite6(in.x, in.y, in.z, in.vx, in.vy, in.vz))
    return fmt::format("step {}: the intruder's state is not finite (x {} v {} {} {})", step, in.x,
                       in.vx, in.vy, in.vz);
  if (bad < n)
    return fmt::format("step {}: grain {} has a non-finite state (x {} {} {}, v {} {} {}, f {} {} {})",
                       step, g.id[bad], g.x[bad], g.y[bad], g.z[bad], g.vx[bad], g.vy[bad], g.vz[bad],
                       g.fx[bad], g.fy[bad], g.fz[bad]);
  if (out < n)
    return fmt::format("step {}: grain {} is outside the wall (distance {} from the axis, R = {})",
                       step, g.id[out], std::hypot(g.y[out], g.z[out]), R);
  const double worst = max_overlap(s);
  if (worst > overlap_limit)
    return fmt::format("step {}: an overlap of {:.3g} grain diameters exceeds engine.max_overlap = {} "
                       "(is run.dt too large for the forces?)",
                       step, worst, overlap_limit);
  return {};
}

namespace {
std::array<double, 3> intruder_at(const System& s) {
  return {s.intruder_unwrapped_x(), s.intruder().y, s.intruder().z};
}
}  // namespace

EnergyBalance::EnergyBalance(const System& s)
    : e0_(energies(s).total()), in0_(intruder_at(s)), com0_(grains_centre_of_mass(s).position) {}

double EnergyBalance::drive_work(const System& s) const {
  const EngineParams& p = s.params();
  const std::array<double, 3> in = intruder_at(s), com = grains_centre_of_mass(s).position;
  double dx = in[0] - in0_[0];
  // The counterforce -F_ex / N on each of the N grains does -F_ex times their centre's travel.
  if (p.counterforce) dx -= com[0] - com0_[0];
  double work = p.external_force * dx;
  // Gravity does g . (m0 travel of the intruder + N travel of the grains' centre).
  const double n = double(s.grains().size()), m0 = s.intruder().mass;
  for (int c = 0; c < 3; ++c)
    if (p.gravity[c] != 0.0) work += p.gravity[c] * (m0 * (in[c] - in0_[c]) + n * (com[c] - com0_[c]));
  return work;
}

std::string EnergyBalance::check(const System& s) const {
  const double e = energies(s).total();
  const double work = drive_work(s);
  // The floor keeps rounding of sums over N grains at rest from counting as growth.
  const double allowed = kSlack * (std::abs(e0_) + std::abs(work)) + 1e-12 * double(s.grains().size());
  if (!(e - e0_ - work <= allowed))
    return fmt::format("step {}: the energy grew from {:.6g} to {:.6g}, {:.3g} more than the drive's "
                       "work {:.6g} (a time step too large for the forces: lower run.dt)",
                       s.steps(), e0_, e, e - e0_ - work, work);
  return {};
}

}  // namespace gd
