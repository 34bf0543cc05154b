#include "sim/observables.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/friction.hpp"
#include "kernels/reduce.hpp"

namespace gd {

namespace {
// visit(grain slot, overlap) for each contact of a grain with the bumpy wall's grains, in
// the bump list's order.
template <class Visit>
void for_bump_overlaps(const System& s, Visit visit) {
  const Grains& g = s.grains();
  const BumpyWall& w = s.bumps();
  const Cylinder& cyl = s.params().cylinder;
  const auto near = s.wall_near();
  const auto start = s.bump_start();
  const auto index = s.bump_index();
  for (std::size_t k = 0; k < near.size(); ++k)
    for (int e = start[k]; e < start[k + 1]; ++e) {
      const int j = near[k], b = index[e];
      const double d = overlap(kGrainDiameter, cyl.min_image(g.x[j] - w.x[b]), g.y[j] - w.y[b], g.z[j] - w.z[b]);
      if (d > 0) visit(j, d);
    }
}

// Sum of (k delta^2 / 2, 1) over grain pairs in contact.
std::array<double, 2> pair_terms(const System& s) {
  const Grains& g = s.grains();
  const NeighborList& nl = s.neighbors();
  const Cylinder& cyl = s.params().cylinder;
  const double k = s.params().law.k;
  const double w = 0.5;  // the full list holds each pair twice
  return ordered_sum<2>(int(g.size()), [&](int i) {
    std::array<double, 2> t{};
    for (int j : nl.row(i)) {
      const double d = overlap(kGrainDiameter, cyl.min_image(g.x[i] - g.x[j]), g.y[i] - g.y[j], g.z[i] - g.z[j]);
      if (d > 0) {
        t[0] += w * 0.5 * k * d * d;
        t[1] += w;
      }
    }
    return t;
  });
}
}  // namespace

Energies energies(const System& s) {
  const Grains& g = s.grains();
  const Intruder& in = s.intruder();
  const Cylinder& cyl = s.params().cylinder;
  const double k = s.params().law.k;
  Energies e;
  e.kinetic = ordered_sum<1>(int(g.size()), [&](int i) {
                return std::array<double, 1>{
                    0.5 * (g.vx[i] * g.vx[i] + g.vy[i] * g.vy[i] + g.vz[i] * g.vz[i])};
              })[0] +
              0.5 * in.mass * (in.vx * in.vx + in.vy * in.vy + in.vz * in.vz);
  e.pair = pair_terms(s)[0];
  auto wall_energy = [&](double y, double z, double a) {
    const double d = std::sqrt(y * y + z * z) + a - cyl.radius;
    return d > 0 ? 0.5 * k * d * d : 0.0;
  };
  if (s.params().wall == EngineParams::Wall::Bumpy) {
    for_bump_overlaps(s, [&](int, double d) { e.wall += 0.5 * k * d * d; });
  } else {
    for (int j : s.wall_near()) e.wall += wall_energy(g.y[j], g.z[j], 0.5);
  }
  e.wall += wall_energy(in.y, in.z, 0.5 * in.diameter);
  const double dij = intruder_contact_distance(in.diameter);
  for (int j : s.intruder_near()) {
    const double d = overlap(dij, cyl.min_image(g.x[j] - in.x), g.y[j] - in.y, g.z[j] - in.z);
    if (d > 0) e.intruder += 0.5 * k * d * d;
  }
  if (g.spin) {
    const double I = sphere_inertia(1.0, kGrainDiameter);
    e.rotational = ordered_sum<1>(int(g.size()), [&](int i) {
                     return std::array<double, 1>{
                         0.5 * I * (g.wx[i] * g.wx[i] + g.wy[i] * g.wy[i] + g.wz[i] * g.wz[i])};
                   })[0] +
                   0.5 * sphere_inertia(in.mass, in.diameter) *
                       (in.wx * in.wx + in.wy * in.wy + in.wz * in.wz);
    const ContactHistory& h = s.history();
    const ContactLaw& law = s.params().law;
    // Each grain pair keeps the history twice (once per side): half of each.
    for (std::size_t c = 0; c < h.pairs.size(); c += 3)
      e.tangential += 0.5 * tangential_energy(law, h.pairs.data() + c);
    for (std::size_t c = 0; c < h.intruder.size(); c += 3)
      e.tangential += tangential_energy(law, h.intruder.data() + c);
    for (std::size_t c = 0; c < h.wall.size(); c += 3)
      e.tangential += tangential_energy(law, h.wall.data() + c);
  }
  return e;
}

std::array<double, 3> momentum(const System& s) {
  const Grains& g = s.grains();
  const Intruder& in = s.intruder();
  auto p = ordered_sum<3>(int(g.size()), [&](int i) {
    return std::array<double, 3>{g.vx[i], g.vy[i], g.vz[i]};
  });
  p[0] += in.mass * in.vx;
  p[1] += in.mass * in.vy;
  p[2] += in.mass * in.vz;
  return p;
}

CentreOfMass grains_centre_of_mass(const System& s) {
  const Grains& g = s.grains();
  const int n = int(g.size());
  CentreOfMass c;
  if (n == 0) return c;
  const auto sum = ordered_sum<6>(n, [&](int i) {
    return std::array<double, 6>{g.x[i], g.y[i], g.z[i], g.vx[i], g.vy[i], g.vz[i]};
  });
  const double inv = 1.0 / double(n);
  const double wraps = double(s.grain_images()) * s.params().cylinder.length;
  c.position = {(sum[0] + wraps) * inv, sum[1] * inv, sum[2] * inv};
  c.velocity = {sum[3] * inv, sum[4] * inv, sum[5] * inv};
  return c;
}

int grain_contacts(const System& s) { return int(std::lround(pair_terms(s)[1])); }

IntruderContacts intruder_contacts(const System& s) {
  const Grains& g = s.grains();
  const Intruder& in = s.intruder();
  const Cylinder& cyl = s.params().cylinder;
  const double dij = intruder_contact_distance(in.diameter);
  IntruderContacts c;
  for (int j : s.intruder_near()) {
    const double dx = cyl.min_image(g.x[j] - in.x), dy = g.y[j] - in.y, dz = g.z[j] - in.z;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r < dij) {
      ++c.count;
      c.fc += s.params().law.k * (dij - r) * dx / r;
    }
  }
  return c;
}

std::vector<NormalForce> contact_network(const System& s) {
  const Grains& g = s.grains();
  const Intruder& in = s.intruder();
  const Cylinder& cyl = s.params().cylinder;
  const double k = s.params().law.k;
  std::vector<NormalForce> out;
  auto add = [&](int a, int b, double d) {
    if (d > 0) out.push_back({std::min(a, b), std::max(a, b), k * d});
  };
  for (std::size_t i = 0; i < g.size(); ++i)
    for (int j : s.neighbors().row(int(i)))
      if (g.id[i] < g.id[j])  // each pair once
        add(g.id[i], g.id[j],
            overlap(kGrainDiameter, cyl.min_image(g.x[i] - g.x[j]), g.y[i] - g.y[j], g.z[i] - g.z[j]));
  const double dij = intruder_contact_distance(in.diameter);
  for (int j : s.intruder_near())
    add(0, g.id[j], overlap(dij, cyl.min_image(g.x[j] - in.x), g.y[j] - in.y, g.z[j] - in.z));
  std::sort(out.begin(), out.end(),
            [](const NormalForce& a, const NormalForce& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return out;
}

int wall_contacts(const System& s) {
  if (s.params().wall == EngineParams::Wall::Bumpy) {
    int n = 0;
    for_bump_overlaps(s, [&](int, double) { ++n; });
    return n;
  }
  const Grains& g = s.grains();
  const double rin = s.params().cylinder.radius - 0.5;
  int n = 0;
  for (int j : s.wall_near()) n += g.y[j] * g.y[j] + g.z[j] * g.z[j] > rin * rin;
  return n;
}

double max_overlap(const System& s) {
  const Grains& g = s.grains();
  const Intruder& in = s.intruder();
  const Cylinder& cyl = s.params().cylinder;
  double worst = 0;  // max is exact: the reduction's order does not matter
  const NeighborList& nl = s.neighbors();
  const int n = int(g.size());
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (int i = 0; i < n; ++i)
    for (int j : nl.row(i))
      worst = std::max(worst, overlap(kGrainDiameter, cyl.min_image(g.x[i] - g.x[j]), g.y[i] - g.y[j],
                                      g.z[i] - g.z[j]));
  const double dij = intruder_contact_distance(in.diameter);
  for (int j : s.intruder_near())
    worst = std::max(worst, overlap(dij, cyl.min_image(g.x[j] - in.x), g.y[j] - in.y,
                                    g.z[j] - in.z));
  if (s.params().wall == EngineParams::Wall::Bumpy)
    for_bump_overlaps(s, [&](int, double d) { worst = std::max(worst, d); });
  else
    for (int j : s.wall_near())
      worst = std::max(worst, std::hypot(g.y[j], g.z[j]) + 0.5 - cyl.radius);
  return worst;
}

double max_grain_force(const System& s) {
  const Grains& g = s.grains();
  const int n = int(g.size());
  double worst = 0;  // max is exact: any reduction order gives the same result
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (int i = 0; i < n; ++i)
    worst = std::max(worst, g.fx[i] * g.fx[i] + g.fy[i] * g.fy[i] + g.fz[i] * g.fz[i]);
  return std::sqrt(worst);
}

}  // namespace gd
