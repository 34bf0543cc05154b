// The held threads of kernels/team.hpp: every pass runs body(t) once for each t, on
// thread t, and what a pass wrote is visible when run() returns, held or not; a barrier
// inside a body holds all threads; an exception leaves the driver and the team idle; a
// pass of another thread count inside a hold is refused rather than run on one thread.
#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>
#include <vector>

#include "team.hpp"

namespace gd {
namespace {

constexpr int kThreads = 3;  // more than the CI's 2 cores: the waits must give way

// `passes` passes through team.run(); returns the number of checks that failed.
int passes_see_each_other(Team& team, int passes) {
  std::vector<long> ran(kThreads, 0), wrote(kThreads, -1), seen(kThreads, -1);
  std::vector<int> on(kThreads, -1);
  int bad = 0;
  for (int p = 0; p < passes; ++p) {
    team.run(kThreads, [&](int t) {
      ++ran[t];
      on[t] = omp_get_thread_num();
      wrote[t] = p;
#pragma omp barrier
      seen[t] = wrote[(t + 1) % kThreads];  // written by another thread before the barrier
    });
    for (int t = 0; t < kThreads; ++t) bad += (seen[t] != p) + (on[t] != t);
  }
  for (int t = 0; t < kThreads; ++t) bad += ran[t] != passes;
  return bad;
}

TEST(Team, HeldPassesRunEachThreadOnceAndSeeEachOther) {
  Team team;
  int bad = -1;
  team.hold(kThreads, [&] { bad = passes_see_each_other(team, 2000); });
  EXPECT_EQ(bad, 0);
}

TEST(Team, PassesOutsideAHoldRunTheSame) {
  Team team;
  EXPECT_EQ(passes_see_each_other(team, 50), 0);
}

TEST(Team, ADriversExceptionLeavesTheTeamIdle) {
  Team team;
  EXPECT_THROW(team.hold(kThreads, [&] {
    passes_see_each_other(team, 10);
    throw std::runtime_error("driver failed");
  }), std::runtime_error);
  int bad = -1;
  team.hold(kThreads, [&] { bad = passes_see_each_other(team, 10); });  // held again
  EXPECT_EQ(bad, 0);
}

TEST(Team, APassOfAnotherThreadCountInsideAHoldIsRefused) {
  Team team;
  EXPECT_THROW(team.hold(kThreads, [&] { team.run(kThreads - 1, [](int) {}); }), std::logic_error);
}

TEST(Team, MaximaOfThePass) {
  for (int nt : {kThreads, 20}) {  // on the stack and on the heap
    ThreadMax m(nt);
    Team team;
    team.run(nt, [&](int t) { m[t] = 1.0 + t; });
    EXPECT_EQ(m.value(), double(nt));
  }
}

}  // namespace
}  // namespace gd
