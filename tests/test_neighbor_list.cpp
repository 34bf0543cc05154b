// Verlet lists against an O(N^2) brute force on random configurations: pairs across
// the periodic boundary, grains beyond the wall, the intruder's and the wall's lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "kernels/cell_list.hpp"
#include "kernels/neighbor_list.hpp"
#include "support.hpp"

namespace gd {
namespace {

using PairSet = std::multiset<std::pair<int, int>>;  // (id, id), a multiset so duplicates show

struct Sorted {
  Grains g;
  CellGrid grid;
  CellList cells;
};

Sorted sorted_random(const Cylinder& cyl, int n, double range, std::uint64_t seed) {
  Sorted s{test::random_grains(cyl, n, 0, seed), CellGrid(cyl, range), {}};
  s.cells.build(s.grid, s.g);
  Doubles scratch;
  Ints iscratch;
  s.g.permute(s.cells.order(), scratch, iscratch);
  return s;
}

PairSet brute_force(const Cylinder& cyl, const Grains& g, double range, bool both_ways) {
  PairSet out;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) {
      const double dx = cyl.min_image(g.x[i] - g.x[j]), dy = g.y[i] - g.y[j], dz = g.z[i] - g.z[j];
      if (dx * dx + dy * dy + dz * dz < range * range) {
        out.insert({std::min(g.id[i], g.id[j]), std::max(g.id[i], g.id[j])});
        if (both_ways) out.insert({std::max(g.id[i], g.id[j]), std::min(g.id[i], g.id[j])});
      }
    }
  return out;
}

PairSet listed(const NeighborList& nl, const Grains& g, bool ordered) {
  PairSet out;
  for (std::size_t i = 0; i < nl.rows(); ++i)
    for (int j : nl.row(int(i))) {
      const int a = g.id[i], b = g.id[j];
      out.insert(ordered ? std::make_pair(a, b) : std::make_pair(std::min(a, b), std::max(a, b)));
    }
  return out;
}

class ListVsBruteForce : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(ListVsBruteForce, TheListHoldsExactlyThePairsInRangeTwice) {
  const Cylinder cyl{4.0, 9.0};  // short in x: many pairs cross the periodic boundary
  const double range = 1.25;
  Sorted s = sorted_random(cyl, 700, range, GetParam());
  NeighborList full;
  full.build(range, cyl, s.grid, s.cells, s.g);

  const PairSet ref_once = brute_force(cyl, s.g, range, false);
  const PairSet ref_twice = brute_force(cyl, s.g, range, true);
  // Pairs in range only through the periodic image.
  const PairSet direct = brute_force(Cylinder{cyl.radius, 1e9}, s.g, range, false);
  ASSERT_GT(ref_once.size(), direct.size() + 50) << "the configuration must test the boundary";
  ASSERT_GT(ref_once.size(), 1000u);

  EXPECT_EQ(listed(full, s.g, true), ref_twice);
  EXPECT_EQ(ref_once.size() * 2, full.pairs());
}

// nearest_first (the frictional rows' order): the same pairs, each row by distance.
TEST_P(ListVsBruteForce, NearestFirstRowsHoldTheSamePairsByDistance) {
  const Cylinder cyl{4.0, 9.0};
  const double range = 1.25;
  Sorted s = sorted_random(cyl, 700, range, GetParam());
  NeighborList plain, nearest;
  plain.build(range, cyl, s.grid, s.cells, s.g);
  nearest.build(range, cyl, s.grid, s.cells, s.g, true);
  EXPECT_EQ(listed(nearest, s.g, true), listed(plain, s.g, true));
  int reordered = 0;
  for (std::size_t i = 0; i < nearest.rows(); ++i) {
    double before = -1.0;
    auto p = plain.row(int(i)).begin();
    for (int j : nearest.row(int(i))) {
      const double dx = cyl.min_image(s.g.x[i] - s.g.x[j]), dy = s.g.y[i] - s.g.y[j],
                   dz = s.g.z[i] - s.g.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      EXPECT_GE(r2, before) << "row " << i;
      before = r2;
      reordered += *p != j;
      ++p;
    }
  }
  EXPECT_GT(reordered, 100) << "the candidate order must differ for the test to mean anything";
}

// reach() against its definition, and the bound the slab numbering gives it: a grain's
// neighbours lie in its own slab and the two beside it, so no sweep touches a grain more
// than two slabs (plus a block) ahead.
TEST_P(ListVsBruteForce, ReachIsTheFurthestNeighbourAheadAndAtMostTwoSlabs) {
  const Cylinder cyl{4.0, 30.0};
  const double range = 1.05;
  Sorted s = sorted_random(cyl, 2400, range, GetParam());
  ASSERT_TRUE(s.grid.slabs());
  NeighborList nl;
  nl.build(range, cyl, s.grid, s.cells, s.g);
  const int n = int(s.g.size());
  int reach = 0;
  for (int i = 0; i < n; ++i)
    for (int j : nl.row(i)) {
      const int ahead = j - i / kGrainBlock * kGrainBlock;
      if (ahead < n / 2) reach = std::max(reach, ahead);
    }
  EXPECT_EQ(nl.reach(), reach);
  EXPECT_GT(reach, 0);
  int widest = 0;  // the most grains two consecutive slabs hold
  const int per_slab = s.grid.ny() * s.grid.nz();
  for (int ix = 0; ix + 1 < s.grid.nx(); ++ix)
    widest = std::max(widest, s.cells.cell_start((ix + 2) * per_slab) - s.cells.cell_start(ix * per_slab));
  EXPECT_LE(reach, widest + kGrainBlock);
}

TEST_P(ListVsBruteForce, IntruderAndWallListsMatchBruteForce) {
  const Cylinder cyl{6.0, 12.0};
  Sorted s = sorted_random(cyl, 1500, 1.1, GetParam());
  // Intruder near the periodic boundary so that its list wraps too.
  const Intruder in = test::make_intruder(5.0, 0.8, 0.3, -0.2);
  const double range = 0.5 * (in.diameter + 1) + 0.1;
  std::vector<int> near;
  build_intruder_list(in, range, cyl, s.g, near);
  std::set<int> ref;
  bool wraps = false;
  for (std::size_t j = 0; j < s.g.size(); ++j) {
    const double dx = cyl.min_image(s.g.x[j] - in.x), dy = s.g.y[j] - in.y, dz = s.g.z[j] - in.z;
    if (dx * dx + dy * dy + dz * dz < range * range) {
      ref.insert(int(j));
      wraps |= s.g.x[j] > cyl.length / 2;
    }
  }
  EXPECT_TRUE(wraps);
  EXPECT_EQ(std::set<int>(near.begin(), near.end()), ref);
  EXPECT_EQ(near.size(), ref.size());

  std::vector<int> wall;
  const double inner = cyl.radius - 0.6;
  build_wall_list(inner, s.g, wall);
  std::set<int> wref;
  for (std::size_t j = 0; j < s.g.size(); ++j)
    if (std::hypot(s.g.y[j], s.g.z[j]) > inner) wref.insert(int(j));
  EXPECT_EQ(std::set<int>(wall.begin(), wall.end()), wref);
  EXPECT_EQ(wall.size(), wref.size());
}

INSTANTIATE_TEST_SUITE_P(Seeds, ListVsBruteForce, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace gd
