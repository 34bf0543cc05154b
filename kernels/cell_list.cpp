#include "kernels/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gd {

namespace {
std::uint64_t spread3(std::uint64_t v) {  // insert two zero bits between the low 21 bits
  v &= 0x1fffff;
  v = (v | (v << 32)) & 0x1f00000000ffffULL;
  v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
  v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
  v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
  v = (v | (v << 2)) & 0x1249249249249249ULL;
  return v;
}
}  // namespace

std::uint64_t CellGrid::morton(std::uint32_t ix, std::uint32_t iy, std::uint32_t iz) {
  return spread3(ix) | (spread3(iy) << 1) | (spread3(iz) << 2);
}

CellGrid::CellGrid(const Cylinder& cyl, double range) {
  nx_ = int(std::floor(cyl.length / range));
  ny_ = nz_ = std::max(1, int(std::floor(2.0 * cyl.radius / range)));
  if (nx_ < 3) throw std::invalid_argument("cylinder length must be at least 3 interaction ranges");
  if (nx_ > kMaxCells || ny_ > kMaxCells)
    throw std::invalid_argument("cell grid larger than 2^21 cells per axis");
  lo_ = -cyl.radius;
  inv_w_[0] = nx_ / cyl.length;
  inv_w_[1] = inv_w_[2] = ny_ / (2.0 * cyl.radius);

  const int n = cell_count();
  slabs_ = ny_ * nz_ <= kMaxSlabCells;
  std::vector<std::pair<std::uint64_t, int>> code(n);
  for (int ix = 0; ix < nx_; ++ix)
    for (int iy = 0; iy < ny_; ++iy)
      for (int iz = 0; iz < nz_; ++iz) {
        const int l = linear(ix, iy, iz);
        code[l] = {slabs_ ? (std::uint64_t(ix) << 42) | morton(0, iy, iz) : morton(ix, iy, iz), l};
      }
  std::sort(code.begin(), code.end());
  rank_.resize(n);
  linear_of_.resize(n);
  for (int r = 0; r < n; ++r) {
    rank_[code[r].second] = r;
    linear_of_[r] = code[r].second;
  }
}

CellNeighbours CellGrid::neighbours(int c) const {
  CellNeighbours nb;
  const int l = linear_of_[c];
  const int ix = l / (ny_ * nz_), iy = (l / nz_) % ny_, iz = l % nz_;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const int jy = iy + dy, jz = iz + dz;
        if (jy < 0 || jy >= ny_ || jz < 0 || jz >= nz_) continue;
        const int jx = (ix + dx + nx_) % nx_;
        nb.cell[nb.count++] = rank_[linear(jx, jy, jz)];
      }
  return nb;
}

void CellList::build(const CellGrid& grid, const Grains& g) {
  const int n = int(g.size());
  const int nc = grid.cell_count();
  cell_.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) cell_[i] = grid.cell_of(g.x[i], g.y[i], g.z[i]);

  start_.assign(nc + 1, 0);
  for (int i = 0; i < n; ++i) ++start_[cell_[i] + 1];
  std::partial_sum(start_.begin(), start_.end(), start_.begin());

  order_.resize(n);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int i = 0; i < n; ++i) order_[fill[cell_[i]]++] = i;

  // Ties by id: cells hold one or two grains, so insertion sort is the right tool.
  const auto& id = g.id;
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nc; ++c) {
    for (int a = start_[c] + 1; a < start_[c + 1]; ++a) {
      const int v = order_[a];
      int b = a;
      for (; b > start_[c] && id[order_[b - 1]] > id[v]; --b) order_[b] = order_[b - 1];
      order_[b] = v;
    }
  }
}

}  // namespace gd
