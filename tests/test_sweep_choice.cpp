// The choice of how the inner steps run (src/sim/sweep_choice.hpp): among the variants
// offered it settles on the fastest, whichever that is, keeps timing all of them now and
// then so that it follows a change of speed, and with one variant never moves.
#include <gtest/gtest.h>

#include <vector>

#include "sweep_choice.hpp"

namespace gd {
namespace {

const std::vector<SweepVariant> kFour = {{2, false}, {1, false}, {2, true}, {1, true}};

int index_of(const SweepVariant& v) {
  for (int i = 0; i < int(kFour.size()); ++i)
    if (kFour[i] == v) return i;
  return -1;
}

// Drives a choice for `steps` steps of `chunk` each, with seconds per step of variant i
// of kFour given by cost(i); returns the steps run in each.
template <class Cost>
std::vector<long> run(SweepChoice& c, long steps, long chunk, Cost cost) {
  std::vector<long> ran(kFour.size(), 0);
  for (long done = 0; done < steps; done += chunk) {
    const int i = index_of(c.current());
    EXPECT_GE(i, 0);
    if (i < 0) break;
    ran[i] += chunk;
    c.record(chunk, double(chunk) * cost(i));
  }
  return ran;
}

TEST(SweepChoice, SettlesOnTheFastest) {
  for (int fastest = 0; fastest < 4; ++fastest) {
    SweepChoice c;
    c.offer(kFour);
    const auto cost = [&](int i) { return i == fastest ? 1.0e-4 : 1.1e-4 + 1e-6 * i; };
    const long steps = 100000;
    const std::vector<long> ran = run(c, steps, 2, cost);
    // Only the timing rounds (256 steps of each of the others per 8,192 + 1,024) run the
    // slower ones.
    EXPECT_GT(double(ran[fastest]) / double(steps), 0.85) << fastest;
    for (int i = 0; i < 4; ++i) EXPECT_GT(ran[i], 0) << fastest << " " << i;  // all timed
  }
}

TEST(SweepChoice, FollowsAChangeOfSpeed) {
  SweepChoice c;
  c.offer(kFour);
  run(c, 50000, 1, [](int i) { return i == 2 ? 1.0e-4 : 2.0e-4; });
  EXPECT_EQ(c.current(), kFour[2]);
  // Now variant 3 is the fastest: at the next round of timings (at most one stay, 8,192
  // steps, away) the choice moves to it; after that only timings run variant 2.
  const std::vector<long> ran = run(c, 30000, 1, [](int i) { return i == 3 ? 1.0e-4 : 2.0e-4; });
  EXPECT_LE(ran[2], 8192 + 4 * 256);
  EXPECT_GT(ran[2], 256);
  EXPECT_EQ(c.current(), kFour[3]);
}

TEST(SweepChoice, OneVariantNeverMoves) {
  SweepChoice c;
  c.offer({{1, true}});
  for (int k = 0; k < 20000; ++k) {
    c.record(1, 1e-4 * (1 + k % 7));
    ASSERT_EQ(c.current(), (SweepVariant{1, true}));
  }
}

TEST(SweepChoice, ANewOfferStartsWithItsFirst) {
  SweepChoice c;
  c.offer(kFour);
  run(c, 20000, 1, [](int i) { return i == 1 ? 1.0e-4 : 2.0e-4; });
  EXPECT_EQ(c.current(), kFour[1]);
  c.offer({{2, true}, {1, false}});
  EXPECT_EQ(c.current(), (SweepVariant{2, true}));
}

}  // namespace
}  // namespace gd
