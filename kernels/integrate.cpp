#include "integrate.hpp"

#include <algorithm>

namespace gd {

double kick_drift(Grains& g, double h, double dt, const Doubles& rx, const Doubles& ry,
                  const Doubles& rz) {
  const int n = int(g.size());
  double* __restrict x = g.x.data();
  double* __restrict y = g.y.data();
  double* __restrict z = g.z.data();
  double* __restrict vx = g.vx.data();
  double* __restrict vy = g.vy.data();
  double* __restrict vz = g.vz.data();
  const double* __restrict fx = g.fx.data();
  const double* __restrict fy = g.fy.data();
  const double* __restrict fz = g.fz.data();
  const double* __restrict x0 = rx.data();
  const double* __restrict y0 = ry.data();
  const double* __restrict z0 = rz.data();
  double worst = 0.0;  // max is exact, so the reduction order does not matter
#pragma omp parallel for simd schedule(static) reduction(max : worst)
  for (int i = 0; i < n; ++i) {
    vx[i] += h * fx[i];
    vy[i] += h * fy[i];
    vz[i] += h * fz[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    z[i] += dt * vz[i];
    const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
    worst = std::max(worst, dx * dx + dy * dy + dz * dz);
  }
  return worst;
}

void kick(Grains& g, double h) {
  const int n = int(g.size());
  double* __restrict vx = g.vx.data();
  double* __restrict vy = g.vy.data();
  double* __restrict vz = g.vz.data();
  const double* __restrict fx = g.fx.data();
  const double* __restrict fy = g.fy.data();
  const double* __restrict fz = g.fz.data();
#pragma omp parallel for simd schedule(static)
  for (int i = 0; i < n; ++i) {
    vx[i] += h * fx[i];
    vy[i] += h * fy[i];
    vz[i] += h * fz[i];
  }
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

void kick_drift(Intruder& in, double h, double dt) {
  kick(in, h);
  in.x += dt * in.vx;
  in.y += dt * in.vy;
  in.z += dt * in.vz;
}

void kick(Intruder& in, double h) {
  const double a = h / in.mass;
  in.vx += a * in.fx;
  in.vy += a * in.fy;
  in.vz += a * in.fz;
}

}  // namespace gd
