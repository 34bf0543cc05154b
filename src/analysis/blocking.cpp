#include "analysis/blocking.hpp"

#include <algorithm>
#include <cmath>

namespace gd {

namespace {
constexpr std::size_t kMinBlocks = 16;

double mean_of(std::span<const double> x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / double(x.size());
}
}  // namespace

MeanError block_average(std::span<const double> x) {
  MeanError r;
  r.mean = mean_of(x);
  if (x.size() < 2) return r;
  std::vector<double> b(x.begin(), x.end());
  std::vector<double> sigma, sigma_err;
  while (b.size() >= kMinBlocks) {
    const double m = mean_of(b);
    double ss = 0;
    for (double v : b) ss += (v - m) * (v - m);
    const double n = double(b.size());
    const double e = std::sqrt(ss / (n * (n - 1)));
    sigma.push_back(e);
    sigma_err.push_back(e / std::sqrt(2.0 * (n - 1)));
    std::vector<double> h(b.size() / 2);
    for (std::size_t i = 0; i < h.size(); ++i) h[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
    b.swap(h);
  }
  r.level_errors = sigma;
  if (sigma.empty()) {  // fewer than 16 samples: the naive error is all there is
    double ss = 0;
    for (double v : x) ss += (v - r.mean) * (v - r.mean);
    const double n = double(x.size());
    r.error = std::sqrt(ss / (n * (n - 1)));
    return r;
  }
  for (std::size_t l = 0; l + 2 < sigma.size(); ++l) {
    if (sigma[l + 1] - sigma[l] < sigma_err[l] && sigma[l + 2] - sigma[l] < sigma_err[l]) {
      r.error = std::max({sigma[l], sigma[l + 1], sigma[l + 2]});
      r.level = int(l);
      r.converged = true;
      return r;
    }
  }
  const auto it = std::max_element(sigma.begin(), sigma.end());
  r.error = *it;
  r.level = int(it - sigma.begin());
  return r;
}

}  // namespace gd
