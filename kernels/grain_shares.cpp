#include "kernels/grain_shares.hpp"

#include <omp.h>

#include <algorithm>

#include "kernels/neighbor_list.hpp"

namespace gd {

namespace {
// Work of a block besides its list slots (its kicks, drift and stores), in slots.
constexpr double kBlockWork = 2.0;
// Weight of the newest measurement in the running speed: a few steps' memory, so a
// single interrupted pass does not move the boundaries far.
constexpr double kNewest = 0.25;
}  // namespace

void GrainShares::reset(int n, int threads) {
  n_ = n;
  first_.resize(threads + 1);
  for (int t = 0; t <= threads; ++t) first_[t] = grain_share(n, t, threads);
  seconds_.assign(threads, 0.0);
  speed_.assign(threads, 0.0);
}

void GrainShares::fit(int n) {
  if (n != n_ || threads() != omp_get_max_threads()) reset(n, omp_get_max_threads());
}

double GrainShares::work(std::span<const int> prefix, int b) const {
  return prefix.empty() ? double(b) : double(prefix[b]) + kBlockWork * b;
}

void GrainShares::rebalance(std::span<const int> prefix) {
  const int nt = threads();
  if (nt < 2) return;
  const int blocks = (n_ + kGrainBlock - 1) / kGrainBlock;
  if (!prefix.empty() && int(prefix.size()) != blocks + 1) return;
  double total_speed = 0.0;
  for (int t = 0; t < nt; ++t) {
    const int b0 = first_[t] / kGrainBlock, b1 = (first_[t + 1] + kGrainBlock - 1) / kGrainBlock;
    const double w = work(prefix, b1) - work(prefix, b0);
    if (w > 0 && seconds_[t] > 0) {
      const double s = w / seconds_[t];
      speed_[t] = speed_[t] > 0 ? (1 - kNewest) * speed_[t] + kNewest * s : s;
    }
    if (!(speed_[t] > 0)) return;  // a thread not yet measured: keep the shares
    total_speed += speed_[t];
  }
  // Boundary t where the work before it is the faster threads' due share of the total.
  const double total = work(prefix, blocks);
  double due = 0.0;
  int b = 0;
  for (int t = 1; t < nt; ++t) {
    due += total * speed_[t - 1] / total_speed;
    // The last b with work(b) <= due (work is increasing): a binary search, as this runs
    // serially between two passes of every step.
    int hi = blocks;
    while (b < hi) {
      const int mid = b + (hi - b + 1) / 2;
      if (work(prefix, mid) <= due) b = mid; else hi = mid - 1;
    }
    first_[t] = std::min(n_, std::max(first_[t - 1], b * kGrainBlock));
  }
}

GrainShares equal_shares(int n) {
  GrainShares s;
  s.fit(n);
  return s;
}

}  // namespace gd
