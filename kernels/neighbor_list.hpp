// kernels/neighbor_list.hpp: Verlet lists in CSR form, built from a cell list over grains
// already permuted into cell order, plus the two short lists of the grains near the
// intruder and near the wall. All lists use the same skin: they stay valid while no two
// particles have together moved more than the skin since the build.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "kernels/cell_list.hpp"
#include "kernels/geometry.hpp"
#include "kernels/particles.hpp"

namespace gd {

// Grains per block of the full list's blocked form (pair_kernel.hpp's vector width).
inline constexpr int kGrainBlock = 8;

// First grain of thread t's share when n grains are shared by nt threads, in whole
// blocks of kGrainBlock.
inline int grain_share(int n, int t, int nt) {
  const int blocks = (n + kGrainBlock - 1) / kGrainBlock;
  const int b = int((long long)blocks * t / nt);
  return b * kGrainBlock < n ? b * kGrainBlock : n;
}

class NeighborList {
 public:
  // Pairs of grains closer than `range`, each twice (i's row holds j and j's row holds
  // i: every grain sums its own row, no pair force is shared). grains must be in the
  // order of `cells`.
  // With nearest_first each row is in order of distance (ties by slot) rather than in
  // candidate order: the frictional rows (friction.hpp) find a grain's contacts in its
  // first slots.
  void build(double range, const Cylinder& cyl, const CellGrid& grid, const CellList& cells,
             const Grains& g, bool nearest_first = false);

  std::size_t rows() const { return start_.empty() ? 0 : start_.size() - 1; }
  std::size_t pairs() const { return start_.empty() ? 0 : std::size_t(start_.back()); }
  std::span<const int> start() const { return start_; }
  // The neighbours of grain i in list order (read from the blocked form).
  class Row;
  Row row(int i) const;
  // The blocked form (the CSR index is freed once it is built; start() stays):
  // grains 8b .. 8b+7 form block b; its slots
  // [block_start(b), block_start(b + 1)) each hold kGrainBlock indices, slot k the k-th
  // neighbour of each grain of the block in row order, or the sentinel index rows()
  // where a row is shorter (and for lanes beyond the last grain).
  std::span<const int> block_start() const { return block_start_; }
  std::span<const int> block_index() const { return block_index_; }
  // The largest j - 8b over the neighbours j of block b's grains, leaving
  // out those across the periodic seam. A sweep in slot order that has reached block b has
  // touched no grain beyond 8b + reach(): how far ahead its first touches run.
  int reach() const { return reach_; }
  std::size_t bytes() const;  // heap bytes, per-thread build pieces included

 private:
  void build_blocks();

  std::vector<int> start_, index_;
  std::vector<int> block_start_;
  Ints block_index_;
  int reach_ = 0;
  std::vector<std::vector<int>> part_index_;  // per-thread pieces of a build, freed after it
  std::vector<std::vector<int>> part_count_;
};

// Indices `stride` apart from `first` on: a row of the blocked form.
class NeighborList::Row {
 public:
  struct Iter {
    const int* p;
    int stride;
    int operator*() const { return *p; }
    Iter& operator++() {
      p += stride;
      return *this;
    }
    bool operator!=(const Iter& o) const { return p != o.p; }
  };
  Row(const int* first, int stride, int count) : first_(first), stride_(stride), count_(count) {}
  Iter begin() const { return {first_, stride_}; }
  Iter end() const { return {first_ + std::ptrdiff_t(stride_) * count_, stride_}; }
  int size() const { return count_; }

 private:
  const int* first_;
  int stride_, count_;
};

inline NeighborList::Row NeighborList::row(int i) const {
  const int count = start_[i + 1] - start_[i];
  const int b = i / kGrainBlock;
  return {block_index_.data() + std::size_t(kGrainBlock) * block_start_[b] + i % kGrainBlock,
          kGrainBlock, count};
}

// Slots of the grains whose centre is within `range` of the intruder's centre, ascending.
void build_intruder_list(const Intruder& in, double range, const Cylinder& cyl, const Grains& g,
                         std::vector<int>& out);

// Slots of the grains whose centre lies farther than `inner` from the axis, ascending.
void build_wall_list(double inner, const Grains& g, std::vector<int>& out);

}  // namespace gd
