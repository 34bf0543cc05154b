// Cell grid and cell list: Morton numbering, binning, and the sort order that does not
// depend on the order the grains arrived in.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "cell_list.hpp"
#include "support.hpp"

namespace gd {
namespace {

TEST(CellGrid, MortonRanksArePermutationAndFollowZOrder) {
  const Cylinder cyl{7.5, 60};
  const CellGrid grid(cyl, 1.1);
  // Codes of a 2x2x2 block are consecutive and interleave x fastest.
  EXPECT_EQ(CellGrid::morton(0, 0, 0), 0u);
  EXPECT_EQ(CellGrid::morton(1, 0, 0), 1u);
  EXPECT_EQ(CellGrid::morton(0, 1, 0), 2u);
  EXPECT_EQ(CellGrid::morton(0, 0, 1), 4u);
  EXPECT_EQ(CellGrid::morton(1, 1, 1), 7u);
  EXPECT_EQ(CellGrid::morton(2, 0, 0), 8u);
  // Every cell of the grid gets a distinct rank in [0, count).
  std::set<int> ranks;
  const double wx = cyl.length / grid.nx(), wy = 2 * cyl.radius / grid.ny();
  for (int ix = 0; ix < grid.nx(); ++ix)
    for (int iy = 0; iy < grid.ny(); ++iy)
      for (int iz = 0; iz < grid.nz(); ++iz)
        ranks.insert(grid.cell_of((ix + 0.5) * wx, -cyl.radius + (iy + 0.5) * wy,
                                  -cyl.radius + (iz + 0.5) * wy));
  EXPECT_EQ(int(ranks.size()), grid.cell_count());
  EXPECT_EQ(*ranks.begin(), 0);
  EXPECT_EQ(*ranks.rbegin(), grid.cell_count() - 1);
}

TEST(CellGrid, NeighbourCellsAreDistinctAndWrapInX) {
  const Cylinder cyl{3.0, 10};
  const CellGrid grid(cyl, 1.1);
  for (int c = 0; c < grid.cell_count(); ++c) {
    auto nb = grid.neighbours(c);
    std::set<int> s(nb.begin(), nb.end());
    EXPECT_EQ(s.size(), nb.size()) << "cell " << c;
    EXPECT_TRUE(s.count(c));
  }
  // A point at x = 0.1 and one at x = Lx - 0.1 are in neighbouring cells.
  const int a = grid.cell_of(0.1, 0, 0), b = grid.cell_of(cyl.length - 0.1, 0, 0);
  auto nb = grid.neighbours(a);
  EXPECT_NE(std::find(nb.begin(), nb.end(), b), nb.end());
}

TEST(CellGrid, PointsOutsideTheGridAreClamped) {
  const Cylinder cyl{3.0, 10};
  const CellGrid grid(cyl, 1.1);
  EXPECT_EQ(grid.cell_of(1.0, 2.999, 0), grid.cell_of(1.0, 100.0, 0));
  EXPECT_EQ(grid.cell_of(1.0, -2.999, 0), grid.cell_of(1.0, -100.0, 0));
}

TEST(CellList, SortedByCellThenIdWhateverTheInputOrder) {
  const Cylinder cyl{4.0, 12};
  const CellGrid grid(cyl, 1.1);
  Grains g = test::random_grains(cyl, 800, 0, 3);
  CellList cl;
  cl.build(grid, g);
  auto order = cl.order();
  // A permutation; cells ascending; ids ascending inside a cell; each grain in its cell.
  std::vector<int> seen(order.begin(), order.end());
  std::sort(seen.begin(), seen.end());
  std::vector<int> iota(g.size());
  std::iota(iota.begin(), iota.end(), 0);
  ASSERT_EQ(seen, iota);
  for (int c = 0; c < grid.cell_count(); ++c)
    for (int s = cl.cell_start(c); s < cl.cell_start(c + 1); ++s) {
      const int i = order[s];
      EXPECT_EQ(grid.cell_of(g.x[i], g.y[i], g.z[i]), c);
      if (s > cl.cell_start(c)) {
        EXPECT_LT(g.id[order[s - 1]], g.id[i]);
      }
    }
  std::vector<int> ids;
  for (int s : order) ids.push_back(g.id[s]);

  // The same grains in reversed memory order give the same sorted ids.
  Grains r = g;
  std::vector<int> rev(g.size());
  std::iota(rev.rbegin(), rev.rend(), 0);
  Doubles scratch;
  Ints iscratch;
  r.permute(rev, scratch, iscratch);
  CellList cr;
  cr.build(grid, r);
  std::vector<int> ids_r;
  for (int s : cr.order()) ids_r.push_back(r.id[s]);
  EXPECT_EQ(ids, ids_r);
}

TEST(CellGrid, RejectsBoxesShorterThanThreeCells) {
  EXPECT_THROW(CellGrid(Cylinder{3.0, 3.0}, 1.1), std::invalid_argument);
}

}  // namespace
}  // namespace gd
