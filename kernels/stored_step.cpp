#include "stored_step.hpp"

#include <omp.h>

#include <algorithm>

#include "pair_kernel.hpp"

namespace gd {

double kick_drift_pack(Grains& g, double h, double dt, const Doubles& rx, const Doubles& ry,
                       const Doubles& rz, Doubles& packed) {
  const int n = int(g.size());
  packed.resize(packed_doubles(n));
  write_sentinel(packed.data(), n);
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
  double* __restrict out = packed.data();
  double worst = 0.0;  // max is exact, so the reduction order does not matter
#pragma omp parallel reduction(max : worst)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = grain_share(n, t, nt), hi = grain_share(n, t + 1, nt);
#pragma omp simd reduction(max : worst)
    for (int i = lo; i < hi; ++i) {
      vx[i] += h * fx[i];
      vy[i] += h * fy[i];
      vz[i] += h * fz[i];
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
      const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
      worst = std::max(worst, dx * dx + dy * dy + dz * dz);
    }
    for (int i = lo; i < hi; ++i) {
      double* o = out + std::size_t(kPackedWidth) * i;
      o[0] = x[i], o[1] = y[i], o[2] = z[i], o[3] = 0.0;
      o[4] = vx[i], o[5] = vy[i], o[6] = vz[i], o[7] = 0.0;
    }
  }
  return worst;
}

void intruder_push(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                   const Grains& g, Intruder& in, IntruderPush& push) {
  const std::size_t m = near.size();
  push.fx.resize(m);
  push.fy.resize(m);
  push.fz.resize(m);
  const double dij = 0.5 * (in.diameter + 1.0);
  double sx = 0, sy = 0, sz = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const int j = near[k];
    const double dx = cyl.min_image(in.x - g.x[j]), dy = in.y - g.y[j], dz = in.z - g.z[j];
    const double s =
        contact_scale(law, dij, dx, dy, dz, in.vx - g.vx[j], in.vy - g.vy[j], in.vz - g.vz[j]);
    sx += s * dx;
    sy += s * dy;
    sz += s * dz;
    push.fx[k] = s * dx;
    push.fy[k] = s * dy;
    push.fz[k] = s * dz;
  }
  in.fx += sx;
  in.fy += sy;
  in.fz += sz;
}

void forces_stored(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                   std::span<const int> wall_near, std::span<const int> intruder_near,
                   const IntruderPush& push, bool kick, double h, PairForces& pf, Grains& g) {
  const int n = int(g.size());
  const bool full = nl.kind() == ListKind::Full;
  const int m = full ? 0 : int(nl.pairs());
  if (!full) pf.f.resize(pair_force_doubles(m));
  const int* __restrict start = nl.start().data();
  const int* __restrict idx = nl.index().data();
  const int* __restrict row = nl.pair_row().data();
  const int* __restrict cstart = nl.col_start().data();
  const int* __restrict cpairs = nl.col_pairs().data();
  const double* packed = pf.packed.data();
  double* __restrict f = pf.f.data();
  const int blocks = (m + kPairBlock - 1) / kPairBlock;
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = grain_share(n, t, nt), hi = grain_share(n, t + 1, nt);
    if (full) {
      // Each grain sums its own row: no pair forces to share, no barrier.
      full_block_forces(law, cyl, packed, nl.block_start().data(), nl.block_index().data(), n,
                        lo / kGrainBlock, (hi + kGrainBlock - 1) / kGrainBlock, g.fx.data(),
                        g.fy.data(), g.fz.data());
    } else {
      // The blocks holding this thread's rows (a block across two threads' rows goes to
      // the first).
      const int b_lo = t == 0 ? 0 : (start[lo] + kPairBlock - 1) / kPairBlock;
      const int b_hi = t + 1 == nt ? blocks : (start[hi] + kPairBlock - 1) / kPairBlock;
      store_pair_forces(law, cyl, packed, row, idx, m, b_lo, b_hi, f);
#pragma omp barrier
    }
    const int* w = std::lower_bound(wall_near.data(), wall_near.data() + wall_near.size(), lo);
    const int* w_end = wall_near.data() + wall_near.size();
    const int* c0 = intruder_near.data();
    const int* c = std::lower_bound(c0, c0 + intruder_near.size(), lo);
    const int* c_end = c0 + intruder_near.size();
    for (int i = lo; i < hi; ++i) {
      double fx, fy, fz;
      if (full) {
        fx = g.fx[i], fy = g.fy[i], fz = g.fz[i];
      } else {
        sum_pair_forces(f, start, cstart, cpairs, i, fx, fy, fz);
      }
      if (w != w_end && *w == i) {
        wall_contact(law, cyl.radius, 0.5, g.y[i], g.z[i], g.vy[i], g.vz[i], fy, fz);
        ++w;
      }
      if (c != c_end && *c == i) {
        const std::size_t k = std::size_t(c - c0);
        fx -= push.fx[k];
        fy -= push.fy[k];
        fz -= push.fz[k];
        ++c;
      }
      g.fx[i] = fx;
      g.fy[i] = fy;
      g.fz[i] = fz;
      if (kick) {
        g.vx[i] += h * fx;
        g.vy[i] += h * fy;
        g.vz[i] += h * fz;
      }
    }
  }
}

}  // namespace gd
