// tests/reference.hpp: the law of docs/MODEL.md written out again as plain O(N^2) loops over
// every pair, the wall and the intruder, independent of the engine's lists and kernels:
// forces, elastic and kinetic energy, and the dashpots' dissipation rate. The tests
// compare the engine with these.
#pragma once
#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include "sim/system.hpp"

namespace gd::test {

// One contact of the reference loops: the unit normal n (from the second body to the
// first), the overlap delta > 0 and the normal relative velocity (v_1 - v_2) . n.
struct RefContact {
  double nx, ny, nz, delta, vn;
};

using ContactVisitor = std::function<void(long, long, const RefContact&)>;

// Two spheres a, b (slots; -1 the intruder) of contact distance dij, the x axis periodic.
inline void sphere_contact(const Cylinder& cyl, long a, long b, double dij, double xa, double ya,
                           double za, double vxa, double vya, double vza, double xb, double yb,
                           double zb, double vxb, double vyb, double vzb, const ContactVisitor& visit) {
  const double dy = ya - yb, dz = za - zb;
  if (std::abs(dy) >= dij || std::abs(dz) >= dij) return;  // apart (cheap test first)
  double dx = xa - xb;
  dx -= cyl.length * std::round(dx / cyl.length);
  const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (dist >= dij) return;
  const double nx = dx / dist, ny = dy / dist, nz = dz / dist;
  visit(a, b, {nx, ny, nz, dij - dist, (vxa - vxb) * nx + (vya - vyb) * ny + (vza - vzb) * nz});
}

// A sphere of the given radius against the wall (b = -2), the normal inward.
inline void wall_contact_ref(const Cylinder& cyl, long a, double radius, double y, double z, double vy,
                             double vz, const ContactVisitor& visit) {
  const double rho = std::hypot(y, z);
  if (rho + radius <= cyl.radius) return;
  const double ny = -y / rho, nz = -z / rho;
  visit(a, -2, {0, ny, nz, rho + radius - cyl.radius, vy * ny + vz * nz});
}

// The intruder's contacts (a = -1): with every grain, then with the wall.
inline void for_each_intruder_contact(const EngineParams& p, const Grains& g, const Intruder& in,
                                      const ContactVisitor& visit) {
  for (std::size_t j = 0; j < g.size(); ++j)
    sphere_contact(p.cylinder, -1, long(j), 0.5 * (in.diameter + 1.0), in.x, in.y, in.z, in.vx, in.vy,
                   in.vz, g.x[j], g.y[j], g.z[j], g.vx[j], g.vy[j], g.vz[j], visit);
  wall_contact_ref(p.cylinder, -1, 0.5 * in.diameter, in.y, in.z, in.vy, in.vz, visit);
}

// Calls visit(a, b, contact) for every contact, with a and b grain slots, -1 for the
// intruder and -2 for the wall (b only).
inline void for_each_contact(const EngineParams& p, const Grains& g, const Intruder& in,
                             const ContactVisitor& visit) {
  const std::size_t n = g.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      sphere_contact(p.cylinder, long(i), long(j), 1.0, g.x[i], g.y[i], g.z[i], g.vx[i], g.vy[i], g.vz[i],
                     g.x[j], g.y[j], g.z[j], g.vx[j], g.vy[j], g.vz[j], visit);
  for (std::size_t i = 0; i < n; ++i)
    wall_contact_ref(p.cylinder, long(i), 0.5, g.y[i], g.z[i], g.vy[i], g.vz[i], visit);
  for_each_intruder_contact(p, g, in, visit);
}

struct ReferenceForces {
  std::vector<double> fx, fy, fz, scale;  // by grain id (index id - 1)
  double ix = 0, iy = 0, iz = 0, iscale = 0;  // the intruder, F_ex included
};

// The forces f = (k delta - zeta vn) n, with scale the sum of the terms' magnitudes
// (the size of the rounding error of a sum of terms of both signs).
inline ReferenceForces reference_forces(const EngineParams& p, const Grains& g, const Intruder& in) {
  const std::size_t n = g.size();
  ReferenceForces r;
  r.fx.assign(n, 0), r.fy.assign(n, 0), r.fz.assign(n, 0), r.scale.assign(n, 0);
  r.ix = p.external_force;
  r.iscale = std::abs(p.external_force);
  auto add = [&](long a, double s, const RefContact& c) {
    if (a == -2) return;
    if (a == -1) {
      r.ix += s * c.nx, r.iy += s * c.ny, r.iz += s * c.nz;
      r.iscale += std::abs(s);
      return;
    }
    const int k = g.id[std::size_t(a)] - 1;
    r.fx[k] += s * c.nx, r.fy[k] += s * c.ny, r.fz[k] += s * c.nz;
    r.scale[k] += std::abs(s);
  };
  if (p.counterforce)
    for (std::size_t i = 0; i < n; ++i) r.fx[g.id[i] - 1] -= p.external_force / double(n);
  for_each_contact(p, g, in, [&](long a, long b, const RefContact& c) {
    const double f = p.law.k * c.delta - p.law.zeta * c.vn;
    add(a, f, c);
    add(b, -f, c);
  });
  return r;
}

// Kinetic plus elastic energy, sum k delta^2 / 2 over every contact.
inline double reference_energy(const EngineParams& p, const Grains& g, const Intruder& in) {
  double e = 0.5 * in.mass * (in.vx * in.vx + in.vy * in.vy + in.vz * in.vz);
  for (std::size_t i = 0; i < g.size(); ++i)
    e += 0.5 * (g.vx[i] * g.vx[i] + g.vy[i] * g.vy[i] + g.vz[i] * g.vz[i]);
  for_each_contact(p, g, in, [&](long, long, const RefContact& c) {
    e += 0.5 * p.law.k * c.delta * c.delta;
  });
  return e;
}

// The rate at which the dashpots take energy out: sum zeta vn^2 over every contact.
inline double reference_dissipation_rate(const EngineParams& p, const Grains& g, const Intruder& in) {
  double d = 0;
  for_each_contact(p, g, in, [&](long, long, const RefContact& c) { d += p.law.zeta * c.vn * c.vn; });
  return d;
}

}  // namespace gd::test
