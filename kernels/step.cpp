#include "step.hpp"

#include <omp.h>

#include <algorithm>
#include <utility>

#include "pair_kernel.hpp"
#include "team.hpp"

namespace gd {

void chunk_forces(const StepContext& ctx, const double* state, int n, int ahead,
                  IntruderPush& push, int first, int last, double* bx, double* by, double* bz) {
  const NeighborList& nl = ctx.nl;
  full_block_forces(ctx.law, ctx.cyl, state, nl.block_start().data(), nl.block_index().data(), n,
                    first / kGrainBlock, (last + kGrainBlock - 1) / kGrainBlock, ahead, bx, by, bz);
  const int* w_end = ctx.wall_near.data() + ctx.wall_near.size();
  for (const int* w = std::lower_bound(ctx.wall_near.data(), w_end, first); w != w_end && *w < last; ++w) {
    const double* a = state + std::size_t(kPackedWidth) * *w;
    wall_contact(ctx.law, ctx.cyl.radius, kGrainRadius, a[1], a[2], a[5], a[6], by[*w - first],
                 bz[*w - first]);
  }
  const int* c0 = ctx.intruder_near.data();
  const int* c_end = c0 + ctx.intruder_near.size();
  for (const int* c = std::lower_bound(c0, c_end, first); c != c_end && *c < last; ++c) {
    const std::size_t k = std::size_t(c - c0);
    const double* a = state + std::size_t(kPackedWidth) * *c;
    const double q[6] = {a[0], a[1], a[2], a[4], a[5], a[6]};
    intruder_grain_force(ctx.law, ctx.cyl, ctx.intruder, q, push.fx[k], push.fy[k], push.fz[k]);
    bx[*c - first] -= push.fx[k];
    by[*c - first] -= push.fy[k];
    bz[*c - first] -= push.fz[k];
  }
  // 0: no loop, so the default keeps its bits.
  if (push.body_fx != 0.0)
    for (int i = first; i < last; ++i) bx[i - first] += push.body_fx;
}

namespace {
// The force part of both passes: for each thread's share of the grains, chunk by chunk,
// the forces of buf.packed go to buffers and finish(first, last, fx, fy, fz) takes the
// chunk's grains [first, last) (fx[i - first] for grain i) and returns a squared
// displacement; the largest is returned. Times each thread's share for the rebalancing.
template <class Finish>
double force_pass(const StepContext& ctx, IntruderPush& push, int n, GrainShares& shares,
                  const StepBuffers& buf, Finish finish) {
  const double* packed = buf.packed.data();
  const int ahead = prefetch_ahead(ctx.nl.reach());
  size_push(push, ctx.intruder_near.size());
  const int nt = shares.threads();
  ThreadMax worst(nt);
  run_team(nt, [&](int t) {
    const double t0 = omp_get_wtime();
    const int lo = shares.lo(t), hi = shares.hi(t);
    alignas(64) double bx[kChunk], by[kChunk], bz[kChunk];
    for (int first = lo; first < hi; first += kChunk) {  // lo is a whole block
      const int last = std::min(first + kChunk, hi);
      // Each grain sums its own row: no pair forces to share, no barrier.
      chunk_forces(ctx, packed, n, ahead, push, first, last, bx, by, bz);
      worst[t] = std::max(worst[t], finish(first, last, bx, by, bz));
    }
    shares.record(t, omp_get_wtime() - t0);
  });
  return worst.value();
}
}  // namespace

void close_pass(const StepContext& ctx, IntruderPush& push, bool kick, GrainShares& shares,
                StepBuffers& buf, Grains& g) {
  const double h = 0.5 * ctx.dt;
  force_pass(ctx, push, int(g.size()), shares, buf,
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

double close_open_pass(const StepContext& ctx, IntruderPush& push, int n, GrainShares& shares,
                       StepBuffers& buf, bool stream) {
  size_packed(buf.next, n);
  const double* cur = buf.packed.data();
  double* out = buf.next.data();
  const double h = 0.5 * ctx.dt;
  const double worst = force_pass(
      ctx, push, n, shares, buf,
      [&](int first, int last, const double* fx, const double* fy, const double* fz) {
        return kick_kick_drift_rows(cur, fx, fy, fz, first, last, h, ctx.dt, ctx.rx.data(),
                                    ctx.ry.data(), ctx.rz.data(), out, stream);
      });
  std::swap(buf.packed, buf.next);
  return worst;
}

}  // namespace gd
