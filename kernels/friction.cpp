#include "friction.hpp"

#include <cmath>

#include "neighbor_list.hpp"
#include "pair_kernel.hpp"

namespace gd {

namespace {
inline double dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
// a x b added to out with factor s: out += s (a x b).
inline void add_cross(double s, const double a[3], const double b[3], double* out) {
  out[0] += s * (a[1] * b[2] - a[2] * b[1]);
  out[1] += s * (a[2] * b[0] - a[0] * b[2]);
  out[2] += s * (a[0] * b[1] - a[1] * b[0]);
}
// LAMMPS's threshold for turning the history into the new contact plane: below it the
// out-of-plane part is rounding (gran_sub_mod_tangential.cpp, EPSILON).
constexpr double kFrameEpsilon = 1e-10;
}  // namespace

bool frictional_contact(const ContactLaw& law, double dij, const SpinSide& a, const SpinSide& b,
                        const double d[3], const double dv[3], double xi[3], bool update,
                        double dt, double f[3], double* ti, double* tj) {
  const double r2 = dot(d, d);
  if (!(r2 < dij * dij)) {
    xi[0] = xi[1] = xi[2] = 0.0;
    return false;
  }
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double n[3] = {d[0] * inv_r, d[1] * inv_r, d[2] * inv_r};
  const double delta = dij - r;
  const double vn = dot(dv, n);
  const double fn = law.k * delta - law.zeta * vn;
  // The surfaces' relative velocity at the contact, in the contact plane.
  const double wr[3] = {a.radius * a.w[0] + b.radius * b.w[0], a.radius * a.w[1] + b.radius * b.w[1],
                        a.radius * a.w[2] + b.radius * b.w[2]};
  double vt[3] = {dv[0] - vn * n[0], dv[1] - vn * n[1], dv[2] - vn * n[2]};
  add_cross(-1.0, wr, n, vt);
  const double f_slip = law.mu * std::abs(fn);
  if (update) {
    const double out = dot(xi, n);
    if (std::abs(out) * law.kt > kFrameEpsilon * f_slip) {
      const double before = std::sqrt(dot(xi, xi));
      for (int c = 0; c < 3; ++c) xi[c] -= out * n[c];
      const double after = std::sqrt(dot(xi, xi));
      const double keep = after > 0.0 ? before / after : 0.0;
      for (int c = 0; c < 3; ++c) xi[c] *= keep;
    }
    for (int c = 0; c < 3; ++c) xi[c] += dt * vt[c];
  }
  double ft[3] = {-law.kt * xi[0] - law.gamma_t * vt[0], -law.kt * xi[1] - law.gamma_t * vt[1],
                  -law.kt * xi[2] - law.gamma_t * vt[2]};
  const double ft_mag = std::sqrt(dot(ft, ft));
  if (ft_mag > f_slip) {
    // Slip: the spring is reset to give the capped force (LAMMPS does this in the starting
    // state's evaluation too; a contact without history then carries no tangential force).
    if (dot(xi, xi) != 0.0) {
      for (int c = 0; c < 3; ++c) xi[c] = -1.0 / law.kt * (f_slip * ft[c] / ft_mag + law.gamma_t * vt[c]);
      for (int c = 0; c < 3; ++c) ft[c] *= f_slip / ft_mag;
    } else {
      ft[0] = ft[1] = ft[2] = 0.0;
    }
  }
  for (int c = 0; c < 3; ++c) f[c] += fn * n[c] + ft[c];
  if (ti) add_cross(-(a.radius - 0.5 * delta), n, ft, ti);
  if (tj) add_cross(-(b.radius - 0.5 * delta), n, ft, tj);
  return true;
}

void friction_rows(const ContactLaw& law, const Cylinder& cyl, const double* packed,
                   const double* wx, const double* wy, const double* wz, const int* block_start,
                   const int* block_index, int n, int first, int last, double* xi, bool update,
                   double dt, double* fx, double* fy, double* fz, double* tx, double* ty,
                   double* tz) {
  for (int i = first; i < last; ++i) {
    const int b = i / kGrainBlock, l = i % kGrainBlock;
    const double* p = packed + std::size_t(kPackedWidth) * i;
    const SpinSide si{kGrainRadius, {wx[i], wy[i], wz[i]}};
    double f[3] = {0, 0, 0}, t[3] = {0, 0, 0};
    for (int k = block_start[b]; k < block_start[b + 1]; ++k) {
      const std::size_t e = std::size_t(kGrainBlock) * k + l;
      const int j = block_index[e];
      if (j >= n) continue;  // the padding's sentinel
      const double* q = packed + std::size_t(kPackedWidth) * j;
      const double d[3] = {cyl.min_image(p[0] - q[0]), p[1] - q[1], p[2] - q[2]};
      const double dv[3] = {p[4] - q[4], p[5] - q[5], p[6] - q[6]};
      const SpinSide sj{kGrainRadius, {wx[j], wy[j], wz[j]}};
      frictional_contact(law, kGrainDiameter, si, sj, d, dv, xi + 3 * e, update, dt, f, t, nullptr);
    }
    const int o = i - first;
    fx[o] = f[0], fy[o] = f[1], fz[o] = f[2];
    tx[o] = t[0], ty[o] = t[1], tz[o] = t[2];
  }
}

}  // namespace gd
