// kernels/two_step.hpp: two fused passes (step.hpp's close_open_pass()) in one sweep
// over the grains.
//
// Why: once the grains outgrow the caches, a fused step streams the whole state, the
// list and the reference positions from memory (about 270 bytes per grain), and one
// core's bandwidth, not its arithmetic, sets the pace. Here a second sweep trails the
// first by a few slabs: it computes step t + 2 from the rows of step t + 1 while they
// are still in cache, and reads the list and the reference positions the first sweep
// has just brought in. The state of t + 1 is still written out whole, as the step after
// it may find the list expired and need it.
//
// Order: each thread sweeps its share for step t + 1 (state A -> B) and, behind it,
// step t + 2 (B -> A) on every block b whose neighbours lie in blocks its own first
// sweep has finished (NeighborList::block_low/high(b) inside its share, high(b)
// already swept). As the list holds each pair twice, the same blocks are all those that
// read b's row of A in the first sweep, so overwriting it is safe. Blocks with a
// neighbour in another share or across the periodic seam are done at the end of a first
// sweep: a thread's own blocks that reach into the next share, and the next thread's
// that reach back into its own, once that thread's progress mark (SweepMark) says the
// rows they read are written; no barrier. The intruder's push on a grain at t + 1 depends on that grain
// and the intruder alone, so it is computed where the grain's block is (the intruder's
// own force, their sum, is left to the caller). The second step is computed whether or
// not the list outlives the first: the caller keeps it or falls back on B. Every block
// of either sweep is computed by the same instructions from the same inputs as in
// close_open_pass() (chunk_forces(), kick_kick_drift_rows()), so the trajectory is
// bitwise that of two single fused passes.
#pragma once
#include <atomic>
#include <memory>

#include "grain_shares.hpp"
#include "step.hpp"

namespace gd {

// How far a thread's first sweep has got: the first block it has not finished. One
// cache line each, so that a thread's updates do not stall the others.
struct alignas(64) SweepMark {
  std::atomic<int> next{0};
};
// One mark per thread, kept between steps. Scratch: a copy starts without any.
class SweepMarks {
 public:
  SweepMarks() = default;
  SweepMarks(const SweepMarks&) {}
  SweepMarks& operator=(const SweepMarks&) { return *this; }
  SweepMark* get(int threads) {
    if (size_ < threads) marks_ = std::make_unique<SweepMark[]>(size_ = threads);
    return marks_.get();
  }

 private:
  std::unique_ptr<SweepMark[]> marks_;
  int size_ = 0;
};

// Two close_open_pass()es of n grains from buf.packed: the first with the intruder's
// pushes `push` as they are (intruder_pushes() of the state at t), the second with the
// pushes renewed for the intruder `next_in` (its state at t + 1) on the grains of state
// t + 1, which replace `push` (add_push_to_intruder() then gives the intruder's force at
// t + 1). Afterwards buf.next holds state t + 1 and buf.packed state t + 2; worst1 and
// worst2 are their largest squared displacements from the reference positions. With
// `stream`, state t + 2 goes to memory past the caches (kick_kick_drift_rows()); state
// t + 1, which the second sweep reads, never does.
void close_open_pass_twice(const StepContext& ctx, IntruderPush& push, const Intruder& next_in,
                           int n, GrainShares& shares, StepBuffers& buf, SweepMarks& marks,
                           double& worst1, double& worst2, bool stream);

}  // namespace gd
