#include "analysis/steady_state.hpp"

#include <vector>

namespace gd {

std::size_t steady_state_start(std::span<const double> x, std::size_t batch) {
  const std::size_t m = x.size() / batch;
  if (m < 4) return 0;
  std::vector<double> b(m);
  for (std::size_t k = 0; k < m; ++k) {
    double s = 0;
    for (std::size_t i = 0; i < batch; ++i) s += x[k * batch + i];
    b[k] = s / double(batch);
  }
  // Shift by the mean so that the one-pass sums below lose no precision.
  double mean = 0;
  for (double v : b) mean += v;
  mean /= double(m);
  for (double& v : b) v -= mean;
  // Suffix sums give every MSER(d) in one pass from the end.
  double sum = 0, sum2 = 0, best = 0;
  std::size_t best_d = 0;
  bool first = true;
  for (std::size_t d = m; d-- > 0;) {
    sum += b[d];
    sum2 += b[d] * b[d];
    const double n = double(m - d);
    if (d > m / 2) continue;
    const double ss = sum2 - sum * sum / n;  // sum of squared deviations
    const double mser = ss / (n * n);
    if (first || mser <= best) best = mser, best_d = d, first = false;
  }
  return best_d * batch;
}

}  // namespace gd
