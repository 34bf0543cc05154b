#include "kernels/avx512.hpp"
#include "kernels/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>

namespace gd {

namespace {
// The candidates of one cell: the grains of its neighbour cells, in neighbours() order
// and ascending inside a cell, with their positions side by side; padded to a whole
// vector with slot -1 at a far point (never selected).
struct Candidates {
  std::vector<int> j;
  Doubles x, y, z;
  int count = 0;
  void gather(const CellGrid& grid, const CellList& cells, const Grains& g, int c) {
    const CellNeighbours nb = grid.neighbours(c);
    count = 0;
    for (int cc : nb) count += cells.cell_start(cc + 1) - cells.cell_start(cc);
    const std::size_t padded = (std::size_t(count) + 7) / 8 * 8;
    j.resize(padded), x.resize(padded), y.resize(padded), z.resize(padded);
    int q = 0;
    for (int cc : nb)
      for (int s = cells.cell_start(cc); s < cells.cell_start(cc + 1); ++s, ++q)
        j[q] = s, x[q] = g.x[s], y[q] = g.y[s], z[q] = g.z[s];
    for (; q < int(padded); ++q) j[q] = -1, x[q] = 0.0, y[q] = 1e6, z[q] = 0.0;
  }
};

// Writes to out, in candidate order, the candidates j != i (and not the padding, j < 0)
// closer to grain i at p than sqrt(r2max); returns how many. out has room for count + 8 slots (the
// vector path stores whole vectors). No branch on the test: a row's pairs are a coin
// toss among its candidates, and mispredicted branches were most of the build.
int select_in_range(const Candidates& c, const Cylinder& cyl, double r2max, int i, const double p[3],
                    int* out) {
  const double xi = p[0], yi = p[1], zi = p[2];
  int k = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  using lanes::Lanes8;
  const __m512d vx = _mm512_set1_pd(xi), vy = _mm512_set1_pd(yi), vz = _mm512_set1_pd(zi);
  const __m512d limit = _mm512_set1_pd(r2max);
  const __m256i vi = _mm256_set1_epi32(i);
  for (int q = 0; q < c.count; q += 8) {
    const Lanes8 dx = cyl.min_image(Lanes8{_mm512_sub_pd(vx, _mm512_loadu_pd(c.x.data() + q))});
    const Lanes8 dy{_mm512_sub_pd(vy, _mm512_loadu_pd(c.y.data() + q))};
    const Lanes8 dz{_mm512_sub_pd(vz, _mm512_loadu_pd(c.z.data() + q))};
    const __m512d r2 = squared(dx, dy, dz).v;
    const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(c.j.data() + q));
    const __mmask8 take = _mm512_cmp_pd_mask(r2, limit, _CMP_LT_OQ) &
                          _mm256_cmpneq_epi32_mask(j, vi) &
                          _mm256_cmpge_epi32_mask(j, _mm256_setzero_si256());
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + k), _mm256_maskz_compress_epi32(take, j));
    k += __builtin_popcount(take);
  }
#else
  for (int q = 0; q < c.count; ++q) {
    const int j = c.j[q];
    const double dx = cyl.min_image(xi - c.x[q]), dy = yi - c.y[q], dz = zi - c.z[q];
    out[k] = j;
    k += int(squared(dx, dy, dz) < r2max) & int(j != i) & int(j >= 0);
  }
#endif
  return k;
}
// Row i's k entries by distance from i, ties by slot (insertion sort: rows are short);
// r2 is scratch.
void sort_by_distance(const Cylinder& cyl, const Grains& g, int i, int* row, int k,
                      std::vector<double>& r2) {
  r2.resize(std::size_t(k));
  for (int a = 0; a < k; ++a) {
    const int j = row[a];
    r2[a] = squared(cyl.min_image(g.x[i] - g.x[j]), g.y[i] - g.y[j], g.z[i] - g.z[j]);
  }
  for (int a = 1; a < k; ++a) {
    const double d = r2[a];
    const int j = row[a];
    int b = a;
    for (; b > 0 && (r2[b - 1] > d || (r2[b - 1] == d && row[b - 1] > j)); --b)
      r2[b] = r2[b - 1], row[b] = row[b - 1];
    r2[b] = d, row[b] = j;
  }
}
}  // namespace

void NeighborList::build(double range, const Cylinder& cyl, const CellGrid& grid,
                         const CellList& cells, const Grains& g, bool nearest_first) {
  const int n = int(g.size());
  const double r2max = range * range;
  const int nt = omp_get_max_threads();
  part_index_.resize(nt);
  part_count_.resize(nt);
  start_.resize(n + 1);

  // Each thread lists a contiguous block of rows; blocks are concatenated in thread
  // order, so the list is the same for any thread count. The grains are in cell order,
  // so the candidates are gathered once per cell, not once per grain.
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
    Candidates cand;
    std::vector<double> r2;  // nearest_first's scratch
    // The cell holding slot lo, then the next non-empty one whenever i reaches its end:
    // the cells' slot ranges say where each grain was binned, nothing is recomputed.
    const std::span<const int> starts = cells.starts();
    int cell = int(std::upper_bound(starts.begin(), starts.end(), lo) - starts.begin()) - 1;
    int gathered = -1;
    std::size_t used = 0;
    for (int i = lo; i < hi; ++i) {
      while (starts[cell + 1] <= i) ++cell;
      if (cell != gathered) cand.gather(grid, cells, g, gathered = cell);
      if (idx.size() < used + cand.j.size() + 8)
        idx.resize(std::max(2 * idx.size(), used + cand.j.size() + 8));
      const double pi[3] = {x[i], y[i], z[i]};
      const int k = select_in_range(cand, cyl, r2max, i, pi, idx.data() + used);
      if (nearest_first) sort_by_distance(cyl, g, i, idx.data() + used, k, r2);
      used += std::size_t(k);
      cnt[i - lo] = k;
    }
    idx.resize(used);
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
  build_blocks();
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
  int reach = 0;
#pragma omp parallel for schedule(static) reduction(max : reach)
  for (int b = 0; b < nb; ++b) {
    for (int k = 0; k < block_start_[b + 1] - block_start_[b]; ++k)
      for (int l = 0; l < kGrainBlock; ++l) {
        const int i = b * kGrainBlock + l;
        const bool has = i < n && k < start_[i + 1] - start_[i];
        const int j = has ? index_[start_[i] + k] : n;
        block_index_[std::size_t(kGrainBlock) * (block_start_[b] + k) + l] = j;
        // Neighbours across the periodic seam sit at the far end: not ahead of the sweep.
        const int ahead = j - b * kGrainBlock;
        if (has && ahead < n / 2 && ahead > -n / 2) reach = std::max(reach, ahead);
      }
  }
  reach_ = reach;
  std::vector<int>().swap(index_);  // row() reads the blocked form
}

std::size_t NeighborList::bytes() const {
  std::size_t b = heap_bytes(start_) + heap_bytes(index_) + heap_bytes(block_start_) +
                  heap_bytes(block_index_);
  for (const auto& v : part_index_) b += heap_bytes(v);
  for (const auto& v : part_count_) b += heap_bytes(v);
  return b;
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
