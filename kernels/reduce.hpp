// kernels/reduce.hpp: global sums in a fixed order. The range is cut into blocks of a
// fixed size (not one block per thread); threads sum whole blocks and the block sums are
// added in block order. The result is bitwise the same on every run and at every thread
// count (an OpenMP reduction clause promises neither).
#pragma once
#include <array>
#include <vector>

namespace gd {

inline constexpr int kSumBlock = 2048;

template <int K, class F>
std::array<double, K> ordered_sum(int n, F&& term) {
  const int blocks = (n + kSumBlock - 1) / kSumBlock;
  std::vector<std::array<double, K>> part(std::size_t(blocks), std::array<double, K>{});
#pragma omp parallel for schedule(static)
  for (int b = 0; b < blocks; ++b) {
    const int lo = b * kSumBlock, hi = lo + kSumBlock < n ? lo + kSumBlock : n;
    std::array<double, K> s{};
    for (int i = lo; i < hi; ++i) {
      const std::array<double, K> v = term(i);
      for (int k = 0; k < K; ++k) s[k] += v[k];
    }
    part[std::size_t(b)] = s;
  }
  std::array<double, K> total{};
  for (const auto& s : part)
    for (int k = 0; k < K; ++k) total[k] += s[k];
  return total;
}

}  // namespace gd
