// The thread team of kernels/team.hpp: every pass runs body(t) once for each t, on thread
// t, a barrier inside a body holds all threads and what they wrote before it is seen
// after it; a pass that OpenMP would give fewer threads is refused rather than run with
// shares left undone; the maxima of a pass; a team of every owned CPU pinned one thread
// to a CPU, any other team size not.
#include <gtest/gtest.h>
#include <omp.h>

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <vector>

#include "kernels/team.hpp"

namespace gd {
namespace {

TEST(Team, PassesRunEachThreadOnceAndSeeEachOther) {
  for (int nt : {1, 2, 3}) {
    std::vector<long> ran(nt, 0), wrote(nt, -1), seen(nt, -1);
    std::vector<int> on(nt, -1);
    int bad = 0;
    for (int p = 0; p < 50; ++p) {
      run_team(nt, [&](int t) {
        ++ran[t];
        on[t] = omp_get_thread_num();
        wrote[t] = p;
#pragma omp barrier
        seen[t] = wrote[(t + 1) % nt];  // written by another thread before the barrier
      });
      for (int t = 0; t < nt; ++t) bad += (seen[t] != p) + (on[t] != t);
    }
    for (int t = 0; t < nt; ++t) bad += ran[t] != 50;
    EXPECT_EQ(bad, 0) << nt << " threads";
  }
}

TEST(Team, FewerThreadsThanAskedAreRefused) {
  const int limit = omp_get_thread_limit();
  if (limit < 2) GTEST_SKIP() << "OMP_THREAD_LIMIT below 2";
  // A nested region gets one thread (nesting is off by default): a pass of two there
  // would leave a share undone.
  omp_set_max_active_levels(1);
  bool threw = false;
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    {
      try {
        run_team(2, [](int) {});
      } catch (const std::runtime_error&) {
        threw = true;
      }
    }
  }
  EXPECT_TRUE(threw);
}

TEST(Team, SettleTeamTurnsDynamicOffAndRespectsTheLimit) {
  omp_set_dynamic(1);
  const int n = settle_team();
  EXPECT_FALSE(omp_get_dynamic());
  EXPECT_LE(n, omp_get_thread_limit());
  EXPECT_EQ(n, omp_get_max_threads());
}

TEST(Team, MaximaOfThePass) {
  for (int nt : {2, 20}) {  // on the stack and on the heap
    ThreadMax m(nt);
    run_team(std::min(nt, 4), [&](int t) {
      for (int u = t; u < nt; u += std::min(nt, 4)) m[u] = 1.0 + u;
    });
    EXPECT_EQ(m.value(), double(nt));
  }
}

// The affinity mask of each thread of a settled team of nt.
std::vector<cpu_set_t> masks_of_team(int nt) {
  omp_set_num_threads(nt);
  EXPECT_EQ(settle_team(), nt);
  std::vector<cpu_set_t> masks(nt);
  run_team(nt, [&](int t) { pthread_getaffinity_np(pthread_self(), sizeof masks[t], &masks[t]); });
  return masks;
}

TEST(Team, ATeamOfEveryOwnedCpuRunsOneThreadPerCpu) {
  const int n = owned_cpus();
  if (n < 2) GTEST_SKIP() << "fewer than two CPUs";
  if (user_places_threads()) GTEST_SKIP() << "OpenMP places the threads as asked";
  const auto pinned = [&] {
    std::set<int> cpus;
    for (const cpu_set_t& m : masks_of_team(n)) {
      if (CPU_COUNT(&m) != 1) return false;
      for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &m)) cpus.insert(c);
    }
    return int(cpus.size()) == n;  // each on its own
  };
  EXPECT_TRUE(pinned());
  // One thread more than CPUs: all of them free to run anywhere again.
  for (const cpu_set_t& m : masks_of_team(n + 1)) EXPECT_EQ(CPU_COUNT(&m), n);
  EXPECT_TRUE(pinned());
  // A thread alone runs where it was started.
  EXPECT_EQ(CPU_COUNT(&masks_of_team(1)[0]), n);
}

}  // namespace
}  // namespace gd
