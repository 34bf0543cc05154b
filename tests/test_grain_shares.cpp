// The threads' shares of the grains: rebalance() gives faster threads more work, keeps
// the shares whole blocks that cover every grain once, and no division of the grains
// changes a bit of the fused pass (step.hpp).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "kernels/cell_list.hpp"
#include "kernels/grain_shares.hpp"
#include "kernels/pair_kernel.hpp"
#include "kernels/step.hpp"
#include "support.hpp"

namespace gd {
namespace {

void expect_cover(const GrainShares& s, int n) {
  EXPECT_EQ(s.lo(0), 0);
  EXPECT_EQ(s.hi(s.threads() - 1), n);
  for (int t = 0; t < s.threads(); ++t) {
    EXPECT_LE(s.lo(t), s.hi(t));
    EXPECT_EQ(s.lo(t) % kGrainBlock, 0);
    if (t > 0) {
      EXPECT_EQ(s.lo(t), s.hi(t - 1));
    }
  }
}

TEST(GrainShares, FasterThreadGetsProportionallyMore) {
  GrainShares s;
  s.reset(1000, 2);
  expect_cover(s, 1000);
  EXPECT_NEAR(s.hi(0), 500, kGrainBlock);
  s.record(0, 1.0);  // thread 1 took three times as long for the same grains
  s.record(1, 3.0);
  s.rebalance({});
  expect_cover(s, 1000);
  EXPECT_NEAR(s.hi(0), 750, kGrainBlock);
  // Equal times from now on: the running speeds converge back toward equal shares.
  for (int k = 0; k < 60; ++k) {
    s.record(0, double(s.hi(0)) / 500.0);
    s.record(1, double(1000 - s.hi(0)) / 500.0);
    s.rebalance({});
  }
  EXPECT_NEAR(s.hi(0), 500, kGrainBlock);
}

TEST(GrainShares, WorkPrefixWeighsBlocks) {
  // 64 blocks; the first 16 carry 7 list slots each, the rest 1. With a block's own work
  // of 2 slots, the work of blocks [0, b) is 9 b up to b = 16 and 144 + 3 (b - 16) after:
  // 288 in all. The equal shares of 32 blocks hold 192 and 96; times in that ratio mean
  // equal speeds, and the boundary moves to half the work, b = 16.
  const int n = 64 * kGrainBlock;
  std::vector<int> prefix(65, 0);
  for (int b = 0; b < 64; ++b) prefix[b + 1] = prefix[b] + (b < 16 ? 7 : 1);
  GrainShares s;
  s.reset(n, 2);
  s.record(0, 192e-6);
  s.record(1, 96e-6);
  s.rebalance(prefix);
  expect_cover(s, n);
  EXPECT_EQ(s.hi(0), 16 * kGrainBlock);
}

TEST(GrainShares, FusedPassIsTheSameForAnyDivision) {
  omp_set_num_threads(2);
  const Cylinder cyl{4.0, 12.0};
  const ContactLaw law{1.0, 0.3};
  const double range = 1.1;
  Grains g = test::random_grains(cyl, 1500, 0.2, 7);
  const CellGrid grid(cyl, range);
  CellList cells;
  cells.build(grid, g);
  Doubles sc;
  Ints isc;
  g.permute(cells.order(), sc, isc);
  std::vector<int> wall;
  build_wall_list(cyl.radius - 0.5 - 0.1, g, wall);
  NeighborList nl;
  nl.build(range, cyl, grid, cells, g);
  const int n = int(g.size());
  const Intruder none_near;  // its list is empty: no pushes
  const StepContext ctx{law, cyl, nl, wall, {}, g.x, g.y, g.z, none_near, 1e-3};
  auto run = [&](GrainShares& shares) {
    StepBuffers buf;
    IntruderPush push;
    pack_state(g, buf.packed);
    const double w = close_open_pass(ctx, push, n, shares, buf, false);
    buf.packed.push_back(w);
    return buf.packed;
  };
  GrainShares equal, skewed;
  equal.reset(n, 2);
  skewed.reset(n, 2);
  skewed.record(0, 1.0);
  skewed.record(1, 9.0);
  skewed.rebalance({});
  ASSERT_GT(skewed.hi(0), 1300);
  const Doubles a = run(equal), b = run(skewed);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  GrainShares one;
  one.reset(n, 1);
  omp_set_num_threads(1);
  const Doubles c = run(one);
  omp_set_num_threads(2);
  EXPECT_EQ(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace gd
