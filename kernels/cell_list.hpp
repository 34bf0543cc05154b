// kernels/cell_list.hpp: the cell grid over the cylinder's bounding box and the cell list
// built as count -> exclusive scan -> scatter. Cells are numbered in Morton (Z-order) so
// that particles sorted by cell are close in memory when they are close in space.
// The permutation is kept apart from the particle data; the caller applies it.
//
// Slabs: where a cross-section of the grid has at most kMaxSlabCells cells (the study's
// cylinders, R up to ~30), cells are numbered slab by slab along the axis, in Morton order
// of (y, z) inside a slab. A grain's 27 neighbour cells then lie in three consecutive
// slabs, so a sweep in memory order touches each grain first within about a slab's
// distance ahead (a few tens of KiB, in order) and drops it a slab behind. In 3-D Morton
// order of a long cylinder, neighbours are up to a 32-cell cube apart (2 MB at R = 15), the
// first touches jump about inside it, and once the state outgrows the last-level cache each
// is a memory round trip: the pair kernel cost 2.8x more per grain at a million grains than
// at 100,000 (bench/LOG.md). Fatter cross-sections keep 3-D Morton order.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/geometry.hpp"
#include "kernels/particles.hpp"

namespace gd {

// The cells adjacent to (and including) one cell, in a fixed order.
struct CellNeighbours {
  int cell[27];
  int count = 0;
  const int* begin() const { return cell; }
  const int* end() const { return cell + count; }
  std::size_t size() const { return std::size_t(count); }
};

class CellGrid {
 public:
  // Cells at least `range` wide in every direction; needs Lx >= 3 * range so that the
  // 27 neighbour cells of a cell are distinct under the periodic wrap in x.
  CellGrid(const Cylinder& cyl, double range);

  int cell_count() const { return nx_ * ny_ * nz_; }
  std::size_t bytes() const { return heap_bytes(rank_) + heap_bytes(linear_of_); }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  // Rank (place in the numbering) of the cell holding a point with x in [0, Lx); y, z
  // are clamped to the grid, so a point outside the cylinder still lands in a valid (edge)
  // cell.
  int cell_of(double x, double y, double z) const {
    return rank_[linear(clampi(int(x * inv_w_[0]), nx_), clampi(int((y - lo_) * inv_w_[1]), ny_),
                        clampi(int((z - lo_) * inv_w_[2]), nz_))];
  }
  // Ranks of the cells adjacent to (and including) cell c, in a fixed order: computed,
  // not stored (a table of them was a fifth of the memory per grain).
  CellNeighbours neighbours(int c) const;
  // Morton code of integer cell coordinates (21 bits each), exposed for tests.
  static constexpr int kMaxCells = 1 << 21;
  // Largest cross-section (ny * nz cells) numbered in slabs: 64 x 64 cells, at most
  // ~5,600 grains (360 KB of packed state) per slab, so three slabs about fill a 1 MB L2.
  static constexpr int kMaxSlabCells = 64 * 64;
  // Whether cells are numbered slab by slab (true) or in 3-D Morton order.
  bool slabs() const { return slabs_; }
  static std::uint64_t morton(std::uint32_t ix, std::uint32_t iy, std::uint32_t iz);

 private:
  static int clampi(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }
  int linear(int ix, int iy, int iz) const { return (ix * ny_ + iy) * nz_ + iz; }

  int nx_, ny_, nz_;
  bool slabs_ = false;
  double lo_;
  double inv_w_[3];
  std::vector<int> rank_;  // linear cell index -> rank
  std::vector<int> linear_of_;  // rank -> linear cell index
};

// Particles binned by cell. After build(), order[s] is the current slot of the grain that
// belongs in sorted slot s: sorted by cell rank, ties by grain id, so the order never
// depends on the order the grains arrived in.
class CellList {
 public:
  void build(const CellGrid& grid, const Grains& g);
  std::span<const int> order() const { return order_; }
  // Sorted slots [cell_start(c), cell_start(c + 1)) hold the grains of cell c.
  int cell_start(int c) const { return start_[c]; }
  std::span<const int> starts() const { return start_; }
  std::size_t bytes() const { return heap_bytes(cell_) + heap_bytes(start_) + heap_bytes(order_); }

 private:
  std::vector<int> cell_, start_, order_;
};

}  // namespace gd
