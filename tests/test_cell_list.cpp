// Cell grid and cell list: Morton and slab numbering, binning, and the sort order that does not
// depend on the order the grains arrived in.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "kernels/cell_list.hpp"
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

// The rank of cell (ix, iy, iz) of a grid, from a point at the cell's centre.
int rank_at(const Cylinder& cyl, const CellGrid& g, int ix, int iy, int iz) {
  const double wx = cyl.length / g.nx(), wy = 2 * cyl.radius / g.ny();
  return g.cell_of((ix + 0.5) * wx, -cyl.radius + (iy + 0.5) * wy, -cyl.radius + (iz + 0.5) * wy);
}

TEST(CellGrid, ThinCylindersAreNumberedSlabBySlabInMortonOrderOfTheCrossSection) {
  const Cylinder cyl{7.5, 60};  // the paper's D = 5 cylinder: 13 x 13 cells per slab
  const CellGrid g(cyl, 1.05);
  ASSERT_TRUE(g.slabs());
  const int per_slab = g.ny() * g.nz();
  for (int ix = 0; ix < g.nx(); ++ix)
    for (int iy = 0; iy < g.ny(); ++iy)
      for (int iz = 0; iz < g.nz(); ++iz) {
        // Slab ix holds ranks [ix * per_slab, (ix + 1) * per_slab) ...
        const int r = rank_at(cyl, g, ix, iy, iz);
        EXPECT_EQ(r / per_slab, ix);
        // ... and inside it a 2 x 2 square of (y, z) cells is consecutive, y fastest.
        if (iy % 2 == 1 && iz % 2 == 1) {
          EXPECT_EQ(rank_at(cyl, g, ix, iy - 1, iz - 1) + 1, rank_at(cyl, g, ix, iy, iz - 1));
          EXPECT_EQ(rank_at(cyl, g, ix, iy - 1, iz - 1) + 2, rank_at(cyl, g, ix, iy - 1, iz));
          EXPECT_EQ(rank_at(cyl, g, ix, iy - 1, iz - 1) + 3, r);
        }
      }
}

TEST(CellGrid, FatCylindersKeepThreeDimensionalMortonOrder) {
  const Cylinder cyl{40.0, 16};  // 76 x 76 cells per cross-section: more than kMaxSlabCells
  const CellGrid g(cyl, 1.05);
  ASSERT_GT(g.ny() * g.nz(), CellGrid::kMaxSlabCells);
  ASSERT_FALSE(g.slabs());
  // A 2 x 2 x 2 block of cells at even coordinates has eight consecutive ranks, x fastest.
  for (int ix = 0; ix + 1 < g.nx(); ix += 2)
    for (int iy = 0; iy + 1 < g.ny(); iy += 2)
      for (int iz = 0; iz + 1 < g.nz(); iz += 2) {
        const int r0 = rank_at(cyl, g, ix, iy, iz);
        EXPECT_EQ(rank_at(cyl, g, ix + 1, iy, iz), r0 + 1);
        EXPECT_EQ(rank_at(cyl, g, ix, iy + 1, iz), r0 + 2);
        EXPECT_EQ(rank_at(cyl, g, ix + 1, iy + 1, iz + 1), r0 + 7);
      }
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
