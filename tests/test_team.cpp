// The held threads of kernels/team.hpp: every pass runs body(t) once for each t, on
// thread t, and what a pass wrote is visible when run() returns, held or not; a barrier
// inside a body holds all threads; an exception leaves the driver and the team idle; a
// pass of another thread count inside a hold is refused rather than run on one thread;
// more threads than processors are not held.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "team.hpp"

namespace gd {
namespace {

// Threads a hold holds here: every processor, at least 2 (the CI has 2).
const int kThreads = std::max(2, Team::usable_cpus());

// `passes` passes of nt threads through team.run(); returns the number of checks that
// failed.
int passes_see_each_other(Team& team, int nt, int passes) {
  std::vector<long> ran(nt, 0), wrote(nt, -1), seen(nt, -1);
  std::vector<int> on(nt, -1);
  int bad = 0;
  for (int p = 0; p < passes; ++p) {
    team.run(nt, [&](int t) {
      ++ran[t];
      on[t] = omp_get_thread_num();
      wrote[t] = p;
#pragma omp barrier
      seen[t] = wrote[(t + 1) % nt];  // written by another thread before the barrier
    });
    for (int t = 0; t < nt; ++t) bad += (seen[t] != p) + (on[t] != t);
  }
  for (int t = 0; t < nt; ++t) bad += ran[t] != passes;
  return bad;
}

// passes_see_each_other() inside team.hold(nt); `held`: whether the driver ran held.
int held_passes(Team& team, int nt, int passes, bool& held) {
  int bad = -1;
  team.hold(nt, [&] {
    held = team.held();
    bad = passes_see_each_other(team, nt, passes);
  });
  return bad;
}

TEST(Team, HeldPassesRunEachThreadOnceAndSeeEachOther) {
  if (!Team::holds(kThreads)) GTEST_SKIP() << "one processor: nothing to hold";
  Team team;
  bool held = false;
  EXPECT_EQ(held_passes(team, kThreads, 2000, held), 0);
  EXPECT_TRUE(held);
  EXPECT_FALSE(team.held());
}

TEST(Team, PassesOutsideAHoldRunTheSame) {
  Team team;
  EXPECT_EQ(passes_see_each_other(team, kThreads, 50), 0);
}

// More threads than processors: hold() holds none (a spinning thread would take the
// processor of the one it waits for), and the passes run all threads all the same.
TEST(Team, MoreThreadsThanProcessorsAreNotHeld) {
  Team team;
  bool held = true;
  EXPECT_EQ(held_passes(team, Team::usable_cpus() + 1, 50, held), 0);
  EXPECT_FALSE(held);
}

TEST(Team, ADriversExceptionLeavesTheTeamIdle) {
  Team team;
  EXPECT_THROW(team.hold(kThreads, [&] {
    passes_see_each_other(team, kThreads, 10);
    throw std::runtime_error("driver failed");
  }), std::runtime_error);
  EXPECT_FALSE(team.held());
  bool held = false;
  EXPECT_EQ(held_passes(team, kThreads, 10, held), 0);  // again
  EXPECT_EQ(held, Team::holds(kThreads));
}

TEST(Team, APassOfAnotherThreadCountInsideAHoldIsRefused) {
  if (!Team::holds(kThreads)) GTEST_SKIP() << "one processor: nothing to hold";
  Team team;
  EXPECT_THROW(team.hold(kThreads, [&] { team.run(kThreads + 1, [](int) {}); }), std::logic_error);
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
