// The steady-state detection and block averaging on synthetic series with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blocking.hpp"
#include "rng.hpp"
#include "steady_state.hpp"

namespace gd {
namespace {

// AR(1) noise x_k = rho x_{k-1} + sigma sqrt(1 - rho^2) g_k: stationary variance sigma^2,
// and the standard error of the mean of n samples is, for large n,
// sigma / sqrt(n) * sqrt((1 + rho) / (1 - rho)).
std::vector<double> ar1(std::size_t n, double rho, double sigma, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> x(n);
  double v = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double g = rng.gaussian();
    v = rho * v + sigma * std::sqrt(1 - rho * rho) * g;
    x[k] = v;
  }
  return x;
}

TEST(BlockAverage, ErrorOfCorrelatedNoiseMatchesTheAnalyticValue) {
  const std::size_t n = 1 << 17;
  const double rho = 0.9, sigma = 1.0;
  const double exact = sigma / std::sqrt(double(n)) * std::sqrt((1 + rho) / (1 - rho));
  int within = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const MeanError m = block_average(ar1(n, rho, sigma, seed));
    EXPECT_TRUE(m.converged);
    // The plateau estimate has a relative uncertainty ~ 1/sqrt(2 n_blocks) ~ 5-15%.
    EXPECT_NEAR(m.error / exact, 1.0, 0.3) << "seed " << seed;
    within += std::abs(m.mean) < m.error;
  }
  EXPECT_GE(within, 4);  // |mean| < 1 error in 68% of cases; 4 of 10 is a 1% tail
}

TEST(BlockAverage, UncorrelatedNoiseGivesTheNaiveError) {
  const std::size_t n = 1 << 14;
  const MeanError m = block_average(ar1(n, 0.0, 2.0, 7));
  EXPECT_NEAR(m.error, 2.0 / std::sqrt(double(n)), 0.2 * 2.0 / std::sqrt(double(n)));
}

TEST(SteadyState, DropsAnExponentialTransientAndFindsTheMean) {
  // A relaxing intruder: v(t) = V (1 - exp(-t / tau)) + noise, V = 0.05, tau = 1000
  // samples, noise of standard deviation 0.01 correlated over ~10 samples.
  const std::size_t n = 20000;
  const double V = 0.05, tau = 1000;
  int within = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    std::vector<double> x = ar1(n, 0.8, 0.01, seed);
    for (std::size_t k = 0; k < n; ++k) x[k] += V * (1 - std::exp(-double(k) / tau));
    const std::size_t start = steady_state_start(x);
    // At t = tau the transient (0.018) still exceeds the noise: it must be dropped; by
    // 4 tau (0.0009) it is buried in it, and MSER should not cut much beyond.
    EXPECT_GT(start, std::size_t(tau)) << "seed " << seed << " start " << start;
    EXPECT_LT(start, std::size_t(5 * tau)) << "seed " << seed << " start " << start;
    const MeanError m = block_average(std::span<const double>(x).subspan(start));
    EXPECT_LT(std::abs(m.mean - V), 3 * m.error + 1e-4) << "seed " << seed;
    within += std::abs(m.mean - V) < 2 * m.error;
    // Keeping the transient would bias the mean by far more than the error.
    EXPECT_GT(std::abs(block_average(x).mean - V), 3 * m.error);
  }
  EXPECT_GE(within, 7);
}

TEST(SteadyState, AStationarySeriesKeepsAlmostEverything) {
  const std::vector<double> x = ar1(10000, 0.5, 1.0, 3);
  EXPECT_LT(steady_state_start(x), 2500u);
}

}  // namespace
}  // namespace gd
