// kernels/contact.hpp: the pair law of SPEC.md, written once and used by every loop
// (pairs, wall, intruder, reference loops, observables).
//
//   f_ij = k delta n - zeta (v_ij . n) n   for delta = d_ij - r_ij > 0, else 0,
//
// with n = r_ij / r_ij and zeta a constant (not scaled by the reduced mass).
#pragma once
#include <cmath>

namespace gd {

struct ContactLaw {
  double k = 1.0;
  double zeta = 0.1;
};

// Scalar s with f_ij = s * r_ij, for separation r_ij = r_i - r_j and relative velocity
// v_ij = v_i - v_j. Branch-free: the contact test is a select, so loops that call it
// vectorise. Pairs out of contact give exactly 0.
inline double contact_scale(const ContactLaw& law, double dij, double dx, double dy, double dz,
                            double dvx, double dvy, double dvz) {
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double inv_r = 1.0 / std::sqrt(r2);
  const double delta = dij - r2 * inv_r;
  const double vn = (dx * dvx + dy * dvy + dz * dvz) * inv_r;
  const double s = (law.k * delta - law.zeta * vn) * inv_r;
  return delta > 0.0 ? s : 0.0;
}

// Force on a particle of radius a from the wall, added to (fy, fz). The inward normal
// is -(y, z) / rho; the wall is at rest.
inline void wall_contact(const ContactLaw& law, double radius, double a, double y, double z,
                         double vy, double vz, double& fy, double& fz) {
  const double rho = std::sqrt(y * y + z * z);
  const double delta = rho + a - radius;
  const double inv = 1.0 / rho;
  const double vn = -(vy * y + vz * z) * inv;  // velocity along the inward normal
  const double f = law.k * delta - law.zeta * vn;
  // The select also discards the NaN of a particle on the axis (rho = 0), never in contact.
  const double s = delta > 0.0 ? f * inv : 0.0;
  fy -= s * y;
  fz -= s * z;
}

// Overlap d_ij - r_ij of a pair (negative when apart); for observables.
inline double overlap(double dij, double dx, double dy, double dz) {
  return dij - std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace gd
