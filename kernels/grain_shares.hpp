// kernels/grain_shares.hpp: which grains each thread updates in the passes of a step, and
// the feedback that keeps the threads finishing together.
//
// Every pass that takes these shares computes each grain's result from the same inputs
// in the same order whichever thread does it, so the shares change the speed, never the
// bits. They start equal; after each timed pass, rebalance() moves the boundaries so that
// each thread's share of the work is proportional to the speed it showed. Cores of one
// machine need not be equally fast: hybrid desktop CPUs have fast and slow cores, and on
// shared machines a core's speed changes with its neighbours' load (bench/LOG.md).
// Boundaries move a little at a time, so a grain stays with the core whose cache has it.
#pragma once
#include <span>
#include <vector>

namespace gd {

class GrainShares {
 public:
  // Equal shares of n grains among `threads`, in whole blocks of kGrainBlock.
  void reset(int n, int threads);
  // reset(n, omp_get_max_threads()) unless the shares are already for those.
  void fit(int n);

  int threads() const { return int(first_.size()) - 1; }
  int lo(int t) const { return first_[t]; }
  int hi(int t) const { return first_[t + 1]; }

  // Called by thread t inside a pass: the seconds its share took.
  void record(int t, double seconds) { seconds_[t] = seconds; }
  // After a timed pass. work_prefix[b] is the work of blocks [0, b) (the blocked list's
  // block_start()); empty for work proportional to the grains.
  void rebalance(std::span<const int> work_prefix);

 private:
  double work(std::span<const int> prefix, int b) const;
  int n_ = -1;
  std::vector<int> first_{0, 0};
  std::vector<double> seconds_, speed_;
};

// The shares when nothing is known about the cores (the non-fused entry points).
GrainShares equal_shares(int n);

}  // namespace gd
