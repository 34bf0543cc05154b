#include "stored_step.hpp"

#include <omp.h>

#include <algorithm>
#include <utility>

#include "chunk_forces.hpp"
#include "pair_kernel.hpp"

namespace gd {

namespace {
// The force part both passes share: for the calling thread's share of the grains, chunk
// by chunk, the forces (pairs, then wall, then the intruder's push) go to buffers and
// finish(first, last, fx, fy, fz) takes the chunk's grains [first, last) (fx[i - first]
// for grain i) and returns a squared displacement; the largest is returned. Runs the
// parallel region and times each thread's share.
template <class Finish>
double force_pass(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                  std::span<const int> wall_near, std::span<const int> intruder_near,
                  IntruderPush& push, const Intruder* renew, int n, GrainShares& shares,
                  PairForces& pf, Finish finish) {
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
  const int ahead = full ? prefetch_ahead(nl.reach()) : 0;
  if (renew) size_push(push, intruder_near.size());
  const int nt = shares.threads();
  ThreadMax worst(nt);
  pf.team.run(nt, [&](int t) {
    const double t0 = omp_get_wtime();
    const int lo = shares.lo(t), hi = shares.hi(t);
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
      if (full) {
        // Each grain sums its own row: no pair forces to share, no barrier.
        full_chunk_pairs(law, cyl, nl, packed, n, ahead, first, last, bx, by, bz);
      } else {
        for (int i = first; i < last; ++i)
          sum_pair_forces(f, start, cstart, cpairs, i, bx[i - first], by[i - first], bz[i - first]);
      }
      if (renew) renew_push(law, cyl, packed, intruder_near, *renew, first, last, push);
      add_wall_and_push(law, cyl, packed, w, w_end, c0, c, c_end, push, first, last, bx, by, bz);
      worst[t] = std::max(worst[t], finish(first, last, bx, by, bz));
    }
    shares.record(t, omp_get_wtime() - t0);
  });
  return worst.value();
}
}  // namespace

void forces_stored(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                   std::span<const int> wall_near, std::span<const int> intruder_near,
                   IntruderPush& push, bool kick, double h, GrainShares& shares,
                   PairForces& pf, Grains& g) {
  force_pass(law, cyl, nl, wall_near, intruder_near, push, nullptr, int(g.size()), shares, pf,
             [&](int first, int last, const double* fx, const double* fy, const double* fz) {
               for (int i = first; i < last; ++i) {
                 g.fx[i] = fx[i - first];
                 g.fy[i] = fy[i - first];
                 g.fz[i] = fz[i - first];
               }
               for (int i = first; kick && i < last; ++i) {
                 g.vx[i] += h * fx[i - first];
                 g.vy[i] += h * fy[i - first];
                 g.vz[i] += h * fz[i - first];
               }
               return 0.0;
             });
}

double forces_kick_drift(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                         std::span<const int> wall_near, std::span<const int> intruder_near,
                         IntruderPush& push, const Intruder* renew, double h, double dt, const Doubles& rx,
                         const Doubles& ry, const Doubles& rz, int n, GrainShares& shares,
                         PairForces& pf, bool stream) {
  size_packed(pf.next, n);
  const double* cur = pf.packed.data();
  double* out = pf.next.data();
  const double worst = force_pass(
      law, cyl, nl, wall_near, intruder_near, push, renew, n, shares, pf,
      [&](int first, int last, const double* fx, const double* fy, const double* fz) {
        return kick_kick_drift_rows(cur, fx, fy, fz, first, last, h, dt, rx.data(), ry.data(),
                                    rz.data(), out, stream);
      });
  std::swap(pf.packed, pf.next);
  return worst;
}

}  // namespace gd
