#include "stored_step.hpp"

#include <omp.h>

#include <algorithm>

#include "pair_kernel.hpp"

namespace gd {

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
