// kernels/team.hpp: the threads of a pass over the grains, behind one small interface.
//
// The passes of a step split the grains into fixed shares, one per thread
// (grain_shares.hpp), and thread t does share t: the bits of a step depend on the thread
// count only where a sum crosses shares, never on which thread ran first. So every pass
// must get the whole team it asked for; run_team() checks that it did.
#pragma once
#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/placement.hpp"

namespace gd {

// The thread contract of the engine: OpenMP may give fewer threads than asked under
// OMP_DYNAMIC=true or OMP_THREAD_LIMIT; this turns dynamic adjustment off and lowers the
// count to the limit, so the team is what the passes count on, and places its threads
// (placement.hpp). Returns the team size. Called where a System starts and before each
// advance().
inline int settle_team() {
  if (omp_get_dynamic()) omp_set_dynamic(0);
  const int limit = omp_get_thread_limit();
  if (omp_get_max_threads() > limit) omp_set_num_threads(limit);
  place_team(omp_get_max_threads());
  return omp_get_max_threads();
}

// body(t) for t in [0, nt) on nt threads; returns when all have. A body may use
// `#pragma omp barrier`. Throws std::runtime_error if OpenMP gave fewer threads (a share
// would be left undone), which settle_team() prevents.
template <class Body>
void run_team(int nt, Body&& body) {
  if (nt == 1) {
    body(0);
    return;
  }
  int got = nt;
#pragma omp parallel num_threads(nt)
  {
    if (omp_get_num_threads() == nt) {
      body(omp_get_thread_num());
    } else {
#pragma omp single
      got = omp_get_num_threads();
    }
  }
  if (got != nt)
    throw std::runtime_error("OpenMP gave " + std::to_string(got) + " threads to a pass of " +
                             std::to_string(nt) + " (OMP_DYNAMIC or OMP_THREAD_LIMIT?)");
}

// The largest of values found by the threads of a pass, one cache line per thread (max
// is exact, so the order they are combined in does not matter). Up to kInline threads it
// lives on the stack: passes run every step.
class ThreadMax {
 public:
  explicit ThreadMax(int nt) : n_(nt), heap_(nt > kInline ? nt : 0) {}
  double& operator[](int t) { return slots()[t].v; }
  double value() {
    double m = 0.0;
    for (int t = 0; t < n_; ++t) m = std::max(m, slots()[t].v);
    return m;
  }

 private:
  static constexpr int kInline = 16;
  struct alignas(64) Slot {
    double v = 0.0;
  };
  Slot* slots() { return heap_.empty() ? inline_ : heap_.data(); }
  int n_;
  Slot inline_[kInline];
  std::vector<Slot> heap_;
};

}  // namespace gd
