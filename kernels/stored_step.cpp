#include "stored_step.hpp"

#include <omp.h>

#include <algorithm>
#include <utility>

#include "pair_kernel.hpp"

namespace gd {

namespace {
// Grains whose forces a thread computes before finishing them: the forces stay in L1.
constexpr int kChunk = 8 * kGrainBlock;

// The force part both passes share: for each grain i of the calling thread's share, its
// force (pairs, wall, intruder's push) goes to finish(i, row_i, fx, fy, fz), which
// returns a squared displacement; the largest is returned. Runs the parallel region.
template <class Finish>
double force_pass(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                  std::span<const int> wall_near, std::span<const int> intruder_near,
                  const IntruderPush& push, int n, PairForces& pf, Finish finish) {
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
  double worst = 0.0;  // max is exact, so the reduction order does not matter
#pragma omp parallel reduction(max : worst)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = grain_share(n, t, nt), hi = grain_share(n, t + 1, nt);
    if (!full) {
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
    alignas(64) double bx[kChunk], by[kChunk], bz[kChunk];
    for (int first = lo; first < hi; first += kChunk) {  // lo is a whole block
      const int last = std::min(first + kChunk, hi);
      // Each grain sums its own row: no pair forces to share, no barrier.
      if (full)
        full_block_forces(law, cyl, packed, nl.block_start().data(), nl.block_index().data(), n,
                          first / kGrainBlock, (last + kGrainBlock - 1) / kGrainBlock, bx, by, bz);
      for (int i = first; i < last; ++i) {
        const double* a = packed + std::size_t(kPackedWidth) * i;
        double fx, fy, fz;
        if (full) {
          fx = bx[i - first], fy = by[i - first], fz = bz[i - first];
        } else {
          sum_pair_forces(f, start, cstart, cpairs, i, fx, fy, fz);
        }
        if (w != w_end && *w == i) {
          wall_contact(law, cyl.radius, 0.5, a[1], a[2], a[5], a[6], fy, fz);
          ++w;
        }
        if (c != c_end && *c == i) {
          const std::size_t k = std::size_t(c - c0);
          fx -= push.fx[k];
          fy -= push.fy[k];
          fz -= push.fz[k];
          ++c;
        }
        worst = std::max(worst, finish(i, a, fx, fy, fz));
      }
    }
  }
  return worst;
}
}  // namespace

void forces_stored(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                   std::span<const int> wall_near, std::span<const int> intruder_near,
                   const IntruderPush& push, bool kick, double h, PairForces& pf, Grains& g) {
  force_pass(law, cyl, nl, wall_near, intruder_near, push, int(g.size()), pf,
             [&](int i, const double*, double fx, double fy, double fz) {
               g.fx[i] = fx;
               g.fy[i] = fy;
               g.fz[i] = fz;
               if (kick) {
                 g.vx[i] += h * fx;
                 g.vy[i] += h * fy;
                 g.vz[i] += h * fz;
               }
               return 0.0;
             });
}

double forces_kick_drift(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                         std::span<const int> wall_near, std::span<const int> intruder_near,
                         const IntruderPush& push, double h, double dt, const Doubles& rx,
                         const Doubles& ry, const Doubles& rz, int n, PairForces& pf) {
  pf.next.resize(packed_doubles(n));
  write_sentinel(pf.next.data(), n);
  double* __restrict out = pf.next.data();
  const double* __restrict x0 = rx.data();
  const double* __restrict y0 = ry.data();
  const double* __restrict z0 = rz.data();
  const double worst = force_pass(
      law, cyl, nl, wall_near, intruder_near, push, n, pf,
      [&](int i, const double* a, double fx, double fy, double fz) {
        // The closing kick of this step, then the opening kick and drift of the next, as
        // forces_stored() and kick_drift() write them.
        double vx = a[4], vy = a[5], vz = a[6];
        vx += h * fx;
        vy += h * fy;
        vz += h * fz;
        vx += h * fx;
        vy += h * fy;
        vz += h * fz;
        double x = a[0], y = a[1], z = a[2];
        x += dt * vx;
        y += dt * vy;
        z += dt * vz;
        double* o = out + std::size_t(kPackedWidth) * i;
        o[0] = x, o[1] = y, o[2] = z, o[3] = 0.0;
        o[4] = vx, o[5] = vy, o[6] = vz, o[7] = 0.0;
        return squared(x - x0[i], y - y0[i], z - z0[i]);
      });
  std::swap(pf.packed, pf.next);
  return worst;
}

}  // namespace gd
