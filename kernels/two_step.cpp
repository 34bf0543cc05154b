#include "two_step.hpp"

#include <omp.h>

#include <algorithm>
#include <thread>

#include "pair_kernel.hpp"
#include "team.hpp"

namespace gd {

namespace {
// Which blocks' second step waits for whom: from the list's block neighbourhoods
// (NeighborList::block_low/high/seam) and the threads' shares.
class Plan {
 public:
  Plan(const NeighborList& nl, const GrainShares& shares, const SweepMark* marks)
      : nl_(nl), shares_(shares), marks_(marks), nt_(shares.threads()) {}
  // Thread u's blocks: [lo(u), hi(u)).
  int lo(int u) const { return shares_.lo(u) / kGrainBlock; }
  int hi(int u) const { return (shares_.hi(u) + kGrainBlock - 1) / kGrainBlock; }
  // Whether b waits for thread u's own first sweep alone (its neighbours all in u's
  // share, none across the seam): u does it right behind that sweep.
  bool inner(int b, int u) const {
    return nl_.block_seam()[b] == 0 && nl_.block_low()[b] >= lo(u) && nl_.block_high()[b] < hi(u);
  }
  // Whether b (of thread u) waits for the end of the previous thread's first sweep (for
  // the first thread, across the seam, the last one's): that thread does it at its end.
  bool lower(int b, int u) const { return nl_.block_low()[b] < lo(u) || nl_.block_seam()[b] > 0; }
  // Whether every first sweep has passed the neighbours of b. Acquire loads: the rows
  // written before a mark moved are visible once it is seen.
  bool ready(int b) const {
    const signed char seam = nl_.block_seam()[b];
    const int last = int(nl_.block_low().size()) - 1;
    return swept(nl_.block_low()[b], nl_.block_high()[b]) &&
           (seam == 0 || (seam > 0 ? swept(nl_.wrap_low(), last) : swept(0, nl_.wrap_high())));
  }

 private:
  // Whether blocks [x, y] are all swept (the shares are in block order).
  bool swept(int x, int y) const {
    for (int u = 0; u < nt_ && lo(u) <= y; ++u)
      if (hi(u) > x && lo(u) < hi(u) &&
          marks_[u].next.load(std::memory_order_acquire) <= std::min(y, hi(u) - 1))
        return false;
    return true;
  }
  const NeighborList& nl_;
  const GrainShares& shares_;
  const SweepMark* marks_;
  int nt_;
};

// Until plan.ready(b); returns the seconds spent waiting.
double wait_for(const Plan& plan, int b) {
  if (plan.ready(b)) return 0.0;
  const double t0 = omp_get_wtime();
  while (!plan.ready(b)) std::this_thread::yield();
  return omp_get_wtime() - t0;
}
}  // namespace

void close_open_pass_twice(const StepContext& ctx, IntruderPush& push, const Intruder& next_in,
                           int n, GrainShares& shares, StepBuffers& buf, SweepMarks& sweep_marks,
                           double& worst1, double& worst2, bool stream) {
  const NeighborList& nl = ctx.nl;
  const double h = 0.5 * ctx.dt;
  size_packed(buf.next, n);
  size_push(push, ctx.intruder_near.size());
  double* a = buf.packed.data();  // state t, then t + 2
  double* b = buf.next.data();    // state t + 1
  const int ahead = prefetch_ahead(nl.reach());
  const int nt = shares.threads();
  SweepMark* marks = sweep_marks.get(nt);
  const Plan plan(nl, shares, marks);
  for (int u = 0; u < nt; ++u) marks[u].next.store(plan.lo(u), std::memory_order_relaxed);
  // One fused step of grains [first, last): forces on `from`, kicks and drift into `to`.
  const auto step = [&](const double* from, double* to, const Intruder* renew, int first, int last,
                        bool past_caches) {
    alignas(64) double bx[kChunk], by[kChunk], bz[kChunk];
    chunk_forces(ctx, from, n, ahead, renew, push, first, last, bx, by, bz);
    return kick_kick_drift_rows(from, bx, by, bz, first, last, h, ctx.dt, ctx.rx.data(),
                                ctx.ry.data(), ctx.rz.data(), to, past_caches);
  };
  // Step t + 1: A into B, kept in cache for the second sweep.
  const auto first_step = [&](int first, int last) {
    return step(a, b, nullptr, first, last, false);
  };
  // Step t + 2 on blocks [q, r): B into A, with the pushes renewed for the intruder at t + 1.
  const auto second_step = [&](int q, int r) {
    const int first = q * kGrainBlock, last = std::min(r * kGrainBlock, n);
    return step(b, a, &next_in, first, last, stream);
  };
  constexpr int kRun = kChunk / kGrainBlock;  // blocks per call of second_step
  ThreadMax w1(nt), w2(nt);
  run_team(nt, [&](int t) {
    const double t0 = omp_get_wtime();
    const int lo = shares.lo(t), hi = shares.hi(t);
    const int b_lo = plan.lo(t), b_hi = plan.hi(t);
    int q = b_lo;  // the next block the second sweep considers
    for (int first = lo; first < hi; first += kChunk) {
      const int last = std::min(first + kChunk, hi);
      w1[t] = std::max(w1[t], first_step(first, last));
      const int swept = (last + kGrainBlock - 1) / kGrainBlock;  // blocks [b_lo, swept) done
      marks[t].next.store(swept, std::memory_order_release);
      // Behind it, the blocks that wait for this sweep alone, in order.
      const auto ready = [&](int k) { return plan.inner(k, t) && nl.block_high()[k] < swept; };
      while (q < b_hi && (!plan.inner(q, t) || nl.block_high()[q] < swept)) {
        if (!plan.inner(q, t)) {
          ++q;
          continue;
        }
        int r = q + 1;
        while (r < b_hi && r - q < kRun && ready(r)) ++r;
        w2[t] = std::max(w2[t], second_step(q, r));
        q = r;
      }
    }
    // Then this thread's blocks that wait for the next thread's start, and the next
    // thread's that wait for this one's end (all of them when alone): the rows they read
    // were written last, here or there.
    double waited = 0.0;
    const auto finish = [&](int u, bool lower) {
      for (int k = plan.lo(u); k < plan.hi(u);) {
        if (plan.inner(k, u) || plan.lower(k, u) != lower) {
          ++k;
          continue;
        }
        waited += wait_for(plan, k);
        int r = k + 1;
        while (r < plan.hi(u) && r - k < kRun && !plan.inner(r, u) &&
               plan.lower(r, u) == lower && plan.ready(r))
          ++r;
        w2[t] = std::max(w2[t], second_step(k, r));
        k = r;
      }
    };
    finish(t, false);
    finish((t + 1) % nt, true);
    shares.record(t, omp_get_wtime() - t0 - waited);
  });
  worst1 = w1.value();
  worst2 = w2.value();
}

}  // namespace gd
