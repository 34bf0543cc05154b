#include "kernels/integrate.hpp"

#include <omp.h>

#include <algorithm>

#include "kernels/contact.hpp"
#include "kernels/geometry.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/pair_kernel.hpp"
#include "kernels/team.hpp"

namespace gd {

double kick_drift(Grains& g, double h, double dt, const Positions& ref, const GrainShares& shares,
                  Doubles* packed) {
  const int n = int(g.size());
  if (packed) size_packed(*packed, n);
  double* __restrict x = g.x.data();
  double* __restrict y = g.y.data();
  double* __restrict z = g.z.data();
  double* __restrict vx = g.vx.data();
  double* __restrict vy = g.vy.data();
  double* __restrict vz = g.vz.data();
  const double* __restrict fx = g.fx.data();
  const double* __restrict fy = g.fy.data();
  const double* __restrict fz = g.fz.data();
  const double* __restrict x0 = ref.x.data();
  const double* __restrict y0 = ref.y.data();
  const double* __restrict z0 = ref.z.data();
  double* __restrict out = packed ? packed->data() : nullptr;
  ThreadMax most(shares.threads());
  run_team(shares.threads(), [&](int t) {
    const int lo = shares.lo(t), hi = shares.hi(t);
    double worst = 0.0;
#pragma omp simd reduction(max : worst)
    for (int i = lo; i < hi; ++i) {
      vx[i] += h * fx[i];
      vy[i] += h * fy[i];
      vz[i] += h * fz[i];
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
      worst = std::max(worst, squared(x[i] - x0[i], y[i] - y0[i], z[i] - z0[i]));
    }
    for (int i = lo; out && i < hi; ++i) {
      double* o = out + std::size_t(kPackedWidth) * i;
      o[0] = x[i], o[1] = y[i], o[2] = z[i], o[3] = 0.0;
      o[4] = vx[i], o[5] = vy[i], o[6] = vz[i], o[7] = 0.0;
    }
    most[t] = worst;
  });
  return most.value();
}

void mix_velocities(Grains& g, double a, double b) {
  const int n = int(g.size());
  double* __restrict vx = g.vx.data();
  double* __restrict vy = g.vy.data();
  double* __restrict vz = g.vz.data();
  const double* __restrict fx = g.fx.data();
  const double* __restrict fy = g.fy.data();
  const double* __restrict fz = g.fz.data();
#pragma omp parallel for simd schedule(static)
  for (int i = 0; i < n; ++i) {
    vx[i] = a * vx[i] + b * fx[i];
    vy[i] = a * vy[i] + b * fy[i];
    vz[i] = a * vz[i] + b * fz[i];
  }
}

void kick_spins(Grains& g, double h, const GrainShares& shares) {
  const double a = h / sphere_inertia(1.0, kGrainDiameter);
  double* __restrict wx = g.wx.data();
  double* __restrict wy = g.wy.data();
  double* __restrict wz = g.wz.data();
  const double* __restrict tx = g.tx.data();
  const double* __restrict ty = g.ty.data();
  const double* __restrict tz = g.tz.data();
  run_team(shares.threads(), [&](int t) {
    for (int i = shares.lo(t); i < shares.hi(t); ++i) {
      wx[i] += a * tx[i];
      wy[i] += a * ty[i];
      wz[i] += a * tz[i];
    }
  });
}

void kick_drift(Intruder& in, double h, double dt, bool spin) {
  kick(in, h, spin);
  in.x += dt * in.vx;
  in.y += dt * in.vy;
  in.z += dt * in.vz;
}

void kick(Intruder& in, double h, bool spin) {
  const double a = h / in.mass;
  in.vx += a * in.fx;
  in.vy += a * in.fy;
  in.vz += a * in.fz;
  if (!spin) return;
  const double b = h / sphere_inertia(in.mass, in.diameter);
  in.wx += b * in.tx;
  in.wy += b * in.ty;
  in.wz += b * in.tz;
}

}  // namespace gd
