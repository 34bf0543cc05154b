// The choice between one and two steps per sweep (src/sim/sweep_choice.hpp): it settles
// on the faster of the two, whichever that is, keeps timing both now and then so that it
// follows a change of speed, and counts every step it is told of.
#include <gtest/gtest.h>

#include "sweep_choice.hpp"

namespace gd {
namespace {

// Drives a choice for `steps` steps of `chunk` each, with seconds per step of one and two
// per sweep given by cost(per_sweep); returns the steps run at two per sweep.
template <class Cost>
long run(SweepChoice& c, long steps, long chunk, Cost cost) {
  long two = 0;
  for (long done = 0; done < steps; done += chunk) {
    const int k = c.steps_per_sweep();
    EXPECT_TRUE(k == 1 || k == 2);
    if (k == 2) two += chunk;
    c.record(chunk, double(chunk) * cost(k));
  }
  return two;
}

TEST(SweepChoice, SettlesOnTheFasterOne) {
  for (int faster : {1, 2}) {
    SweepChoice c;
    const auto cost = [&](int k) { return k == faster ? 1.0e-4 : 1.1e-4; };
    const long steps = 100000, two = run(c, steps, 2, cost);
    // Only the timing rounds (256 steps of each per 8,192) run the slower one.
    const double share = double(faster == 2 ? two : steps - two) / double(steps);
    EXPECT_GT(share, 0.9) << faster;
    EXPECT_LT(share, 1.0) << faster;  // the slower one is still timed now and then
  }
}

TEST(SweepChoice, FollowsAChangeOfSpeed) {
  SweepChoice c;
  run(c, 50000, 1, [](int k) { return k == 2 ? 1.0e-4 : 2.0e-4; });
  EXPECT_EQ(c.steps_per_sweep(), 2);
  // Now two per sweep is slower: at the next round of timings (at most one stay, 8,192
  // steps, away) the choice moves to one; after that only timings run two.
  const long two = run(c, 30000, 1, [](int k) { return k == 2 ? 2.0e-4 : 1.0e-4; });
  EXPECT_LE(two, 8192 + 4 * 256);
  EXPECT_GT(two, 256);
}

}  // namespace
}  // namespace gd
