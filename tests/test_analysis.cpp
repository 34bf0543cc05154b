// The steady-state detection and block averaging on synthetic series with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/blocking.hpp"
#include "setup/rng.hpp"
#include "analysis/steady_state.hpp"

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

// Stick-slip (Fig. 4 of the paper): the intruder rests (white noise of 0.002 on the
// interval velocity) and hops at random times (rate 1 per 400 samples) at 0.5 for 20
// samples: V = 0.025, carried by a few dozen hops per run. MSER can cut a run at a quiet or
// a busy stretch; the cut must not bias V beyond its error, and the block error must
// cover the spread over independent runs.
TEST(SteadyState, StickSlipSeriesGiveAnUnbiasedV) {
  const std::size_t n = 20000;
  const double rate = 1.0 / 400, hop = 0.5, stuck = 0.002;
  const int length = 20;
  const double V = rate * hop * length / (1 + rate * length);  // hops do not overlap
  std::vector<double> est, err;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    std::vector<double> u(n);
    int left = 0;  // samples of the current hop still to go
    for (std::size_t k = 0; k < n; ++k) {
      if (left == 0 && rng.uniform(0, 1) < rate) left = length;
      u[k] = (left > 0 ? hop : 0.0) + stuck * rng.gaussian();
      if (left > 0) --left;
    }
    const std::size_t start = steady_state_start(u);
    const MeanError m = block_average(std::span<const double>(u).subspan(start));
    est.push_back(m.mean);
    err.push_back(m.error);
  }
  double mean = 0, spread = 0, typical = 0;
  int covered = 0;
  for (std::size_t r = 0; r < est.size(); ++r) {
    mean += est[r] / double(est.size());
    typical += err[r] / double(est.size());
    covered += std::abs(est[r] - V) < 2 * err[r];
  }
  for (double e : est) spread += (e - mean) * (e - mean) / double(est.size() - 1);
  spread = std::sqrt(spread);
  std::printf("V planted %.5f, mean estimate %.5f, spread %.5f, mean error %.5f, %d of %zu within 2 errors\n",
              V, mean, spread, typical, covered, est.size());
  // The mean of 200 estimates is known to spread / sqrt(200) ~ 0.07 spread: a bias of a
  // quarter of one run's error would show at 3.5 standard errors.
  EXPECT_LT(std::abs(mean - V), 0.25 * typical);
  EXPECT_NEAR(spread / typical, 1.0, 0.25);
  EXPECT_GE(covered, 180);  // 95% expected
}

TEST(SteadyState, AStationarySeriesKeepsAlmostEverything) {
  const std::vector<double> x = ar1(10000, 0.5, 1.0, 3);
  EXPECT_LT(steady_state_start(x), 2500u);
}

}  // namespace
}  // namespace gd
