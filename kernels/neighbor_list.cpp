#include "neighbor_list.hpp"

#include <omp.h>

#include <algorithm>

namespace gd {

void NeighborList::build(ListKind kind, double range, const Cylinder& cyl, const CellGrid& grid,
                         const CellList& cells, const Grains& g) {
  kind_ = kind;
  const int n = int(g.size());
  const double r2max = range * range;
  const int nt = omp_get_max_threads();
  part_index_.resize(nt);
  part_count_.resize(nt);
  start_.resize(n + 1);

  // Each thread lists a contiguous block of rows; blocks are concatenated in thread
  // order, so the list is the same for any thread count.
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const int lo = int((long long)n * t / nt), hi = int((long long)n * (t + 1) / nt);
    auto& idx = part_index_[t];
    auto& cnt = part_count_[t];
    idx.clear();
    cnt.assign(hi - lo, 0);
    const double* x = g.x.data();
    const double* y = g.y.data();
    const double* z = g.z.data();
    for (int i = lo; i < hi; ++i) {
      const int ci = grid.cell_of(cyl.wrap(x[i]), y[i], z[i]);
      const std::size_t before = idx.size();
      for (int c : grid.neighbours(ci)) {
        const int b = cells.cell_start(c), e = cells.cell_start(c + 1);
        for (int j = (kind == ListKind::Half && b <= i) ? i + 1 : b; j < e; ++j) {
          if (j == i) continue;
          const double dx = cyl.min_image(x[i] - x[j]), dy = y[i] - y[j], dz = z[i] - z[j];
          if (dx * dx + dy * dy + dz * dz < r2max) idx.push_back(j);
        }
      }
      cnt[i - lo] = int(idx.size() - before);
    }
#pragma omp barrier
#pragma omp single
    {
      start_[0] = 0;
      int s = 0;
      for (int u = 0; u < nt; ++u)
        for (int c : part_count_[u]) start_[s + 1] = start_[s] + c, ++s;
      index_.resize(start_[n]);
    }
    const int off = start_[lo];
    std::copy(idx.begin(), idx.end(), index_.begin() + off);
    // Rebuilds are rare: the pieces are freed rather than kept (a whole list's worth).
    std::vector<int>().swap(idx);
    std::vector<int>().swap(cnt);
  }
  if (kind == ListKind::Half) build_transpose();
  if (kind == ListKind::Full) build_blocks();
}

void NeighborList::build_blocks() {
  const int n = int(rows());
  const int nb = (n + kGrainBlock - 1) / kGrainBlock;
  block_start_.assign(nb + 1, 0);
  for (int b = 0; b < nb; ++b) {
    int width = 0;
    for (int i = b * kGrainBlock; i < std::min(n, (b + 1) * kGrainBlock); ++i)
      width = std::max(width, start_[i + 1] - start_[i]);
    block_start_[b + 1] = block_start_[b] + width;
  }
  block_index_.resize(std::size_t(kGrainBlock) * block_start_[nb]);
  // The list's size follows the packing; capacity left by a larger list at an earlier
  // rebuild is given back (rebuilds are rare, a copy is cheap against one).
  if (block_index_.capacity() > block_index_.size() + block_index_.size() / 8)
    block_index_.shrink_to_fit();
#pragma omp parallel for schedule(static)
  for (int b = 0; b < nb; ++b)
    for (int k = 0; k < block_start_[b + 1] - block_start_[b]; ++k)
      for (int l = 0; l < kGrainBlock; ++l) {
        const int i = b * kGrainBlock + l;
        const bool has = i < n && k < start_[i + 1] - start_[i];
        block_index_[std::size_t(kGrainBlock) * (block_start_[b] + k) + l] =
            has ? index_[start_[i] + k] : n;
      }
  std::vector<int>().swap(index_);  // row() reads the blocked form
}

std::size_t NeighborList::bytes() const {
  std::size_t b = heap_bytes(start_) + heap_bytes(index_) + heap_bytes(pair_row_) +
                  heap_bytes(col_start_) + heap_bytes(col_pairs_) + heap_bytes(block_start_) +
                  heap_bytes(block_index_);
  for (const auto& v : part_index_) b += heap_bytes(v);
  for (const auto& v : part_count_) b += heap_bytes(v);
  return b;
}

void NeighborList::build_transpose() {
  const int n = int(rows());
  const int m = int(index_.size());
  pair_row_.resize(m);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    for (int p = start_[i]; p < start_[i + 1]; ++p) pair_row_[p] = i;
  col_start_.assign(n + 1, 0);
  for (int p = 0; p < m; ++p) ++col_start_[index_[p] + 1];
  for (int j = 0; j < n; ++j) col_start_[j + 1] += col_start_[j];
  col_pairs_.resize(m);
  std::vector<int> fill(col_start_.begin(), col_start_.end() - 1);
  for (int p = 0; p < m; ++p) col_pairs_[fill[index_[p]]++] = p;
}

void build_intruder_list(const Intruder& in, double range, const Cylinder& cyl, const Grains& g,
                         std::vector<int>& out) {
  out.clear();
  const double r2max = range * range;
  const int n = int(g.size());
  for (int j = 0; j < n; ++j) {
    const double dx = cyl.min_image(g.x[j] - in.x), dy = g.y[j] - in.y, dz = g.z[j] - in.z;
    if (dx * dx + dy * dy + dz * dz < r2max) out.push_back(j);
  }
}

void build_wall_list(double inner, const Grains& g, std::vector<int>& out) {
  out.clear();
  const double r2min = inner > 0 ? inner * inner : 0.0;
  const int n = int(g.size());
  for (int j = 0; j < n; ++j)
    if (g.y[j] * g.y[j] + g.z[j] * g.z[j] > r2min) out.push_back(j);
}

}  // namespace gd
