// kernels/reduce.hpp: global sums in a fixed order. Each thread sums a static block of
// the range; the partials are added in thread order. The result is bitwise the same on
// every run at a given thread count (an OpenMP reduction clause does not promise that).
#pragma once
#include <omp.h>

#include <array>
#include <vector>

namespace gd {

template <int K, class F>
std::array<double, K> ordered_sum(int n, F&& term) {
  const int nt = omp_get_max_threads();
  std::vector<std::array<double, K>> part(nt);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const int lo = int((long long)n * t / nt), hi = int((long long)n * (t + 1) / nt);
    std::array<double, K> s{};
    for (int i = lo; i < hi; ++i) {
      const std::array<double, K> v = term(i);
      for (int k = 0; k < K; ++k) s[k] += v[k];
    }
    part[t] = s;
  }
  std::array<double, K> total{};
  for (const auto& s : part)
    for (int k = 0; k < K; ++k) total[k] += s[k];
  return total;
}

}  // namespace gd
