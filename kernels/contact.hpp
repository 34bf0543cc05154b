// kernels/contact.hpp: the pair law of docs/MODEL.md and the contact distances, written once and
// used by every loop (grain pairs in scalar and vector lanes, wall, intruder, reference
// loops, observables).
//
//   f_ij = k delta n - zeta (v_ij . n) n   for delta = d_ij - r_ij > 0, else 0,
//
// with n = r_ij / r_ij and zeta a constant (not scaled by the reduced mass).
#pragma once
#include <cmath>

#include "kernels/contact_law.hpp"
#include "kernels/geometry.hpp"
#include "kernels/lanes.hpp"

namespace gd {

// Grains have diameter 1 (the unit of length); the intruder's contact distance with a
// grain is the mean of their diameters.
inline constexpr double kGrainDiameter = 1.0;
inline constexpr double kGrainRadius = 0.5 * kGrainDiameter;
inline double intruder_contact_distance(double intruder_diameter) {
  return 0.5 * (intruder_diameter + kGrainDiameter);
}

// The normal part of every contact, grain pair, wall or bump, frictionless or not: the
// spring-dashpot f_n = k delta - zeta v_n of an overlap delta and a normal velocity v_n,
// in one lane or several. k delta is rounded first, zeta v_n is taken off in one fused
// operation.
template <class L>
inline L normal_force(const ContactLaw& law, L delta, L vn) {
  using namespace lanes;
  return fnmadd(splat(law.zeta, delta), vn, mul(splat(law.k, delta), delta));
}

// Scalar s with f_ij = s * r_ij, for separation d = r_ij = r_i - r_j and relative velocity
// dv = v_ij = v_i - v_j, in one lane or several (lanes.hpp): the same operations either way.
// Branch-free: the contact test is a select, so loops that call it vectorise. Pairs out
// of contact give exactly 0. Every operation is odd in (r_ij, v_ij), so f_ji = -f_ij to
// the last bit.
template <class L>
inline L contact_scale(const ContactLaw& law, L dij, const L d[3], const L dv[3]) {
  using namespace lanes;
  const L dx = d[0], dy = d[1], dz = d[2], dvx = dv[0], dvy = dv[1], dvz = dv[2];
  // The roundings of the scalar law as GCC 12 contracted it before the law was written in
  // lanes, so that the scalar loops kept their bits: r2 sums dy^2 first (not squared()'s
  // order), and k delta is rounded before zeta vn is taken off.
  const L r2 = fmadd(dz, dz, fmadd(dx, dx, mul(dy, dy)));
  const L inv_r = div(splat(1.0, dx), sqrt(r2));
  const L delta = fnmadd(r2, inv_r, dij);
  const L vn = mul(fmadd(dz, dvz, fmadd(dy, dvy, mul(dx, dvx))), inv_r);
  return mul_where_positive(delta, normal_force(law, delta, vn), inv_r);
}

// A particle as the smooth wall sees it: its distance from the axis (y, z) and velocity.
struct WallPoint {
  double y, z, vy, vz;
};

// Force on a particle of radius a from the wall, added to (fy, fz). The inward normal
// is -(y, z) / rho; the wall is at rest.
inline void wall_contact(const ContactLaw& law, double radius, double a, const WallPoint& p,
                         double& fy, double& fz) {
  const double rho = std::sqrt(p.y * p.y + p.z * p.z);
  const double delta = rho + a - radius;
  const double inv = 1.0 / rho;
  const double vn = -(p.vy * p.y + p.vz * p.z) * inv;  // velocity along the inward normal
  const double f = normal_force(law, delta, vn);
  // The select also discards the NaN of a particle on the axis (rho = 0), never in contact.
  const double s = delta > 0.0 ? f * inv : 0.0;
  fy -= s * p.y;
  fz -= s * p.z;
}

// Overlap d_ij - r_ij of a pair (negative when apart); for observables.
inline double overlap(double dij, double dx, double dy, double dz) {
  return dij - std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace gd
