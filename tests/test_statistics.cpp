// The displacement statistics (src/analysis/displacement.hpp) on synthetic series with
// known answers: skewness and excess kurtosis of gamma and Gaussian samples, the
// jackknife errors on correlated data, the histogram's normalisation and bin rule, and
// the lag check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/displacement.hpp"
#include "setup/rng.hpp"
#include "support.hpp"

namespace gd {
namespace {

using test::Gauss;

// Gamma(k, 1) for integer k: a sum of k exponentials. Mean k, variance k, skewness
// 2 / sqrt(k), excess kurtosis 6 / k.
std::vector<double> gamma_samples(std::size_t n, int k, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> x(n);
  for (double& v : x) {
    v = 0;
    for (int i = 0; i < k; ++i) v -= std::log(rng.uniform(1e-300, 1.0));
  }
  return x;
}

void expect_within(const Estimate& e, double exact, double sigmas, const char* what) {
  EXPECT_LT(std::abs(e.value - exact), sigmas * e.error)
      << what << ": " << e.value << " +- " << e.error << ", exact " << exact;
}

TEST(DisplacementStats, GammaSamplesGiveTheAnalyticSkewnessAndExcessKurtosis) {
  // Gamma(4): skewness 1, excess kurtosis 1.5.
  const int k = 4;
  const double skew = 2 / std::sqrt(double(k)), exkurt = 6.0 / k;
  int within_skew = 0, within_kurt = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const DisplacementStats s = displacement_stats(gamma_samples(1 << 15, k, seed));
    EXPECT_TRUE(s.errors_converged);
    expect_within(s.mean, k, 4, "mean");
    expect_within(s.variance, k, 4, "variance");
    expect_within(s.skewness, skew, 4, "skewness");
    expect_within(s.excess_kurtosis, exkurt, 4, "excess kurtosis");
    // The errors are the statistical ones: for n = 32768 about 0.023 and 0.14.
    EXPECT_LT(s.skewness.error, 0.04);
    EXPECT_LT(s.excess_kurtosis.error, 0.25);
    within_skew += std::abs(s.skewness.value - skew) < s.skewness.error;
    within_kurt += std::abs(s.excess_kurtosis.value - exkurt) < s.excess_kurtosis.error;
    if (seed == 1)
      std::printf("gamma(4), n = 32768: skewness %.4f +- %.4f (exact %.4f), excess kurtosis %.4f +- %.4f (exact %.4f)\n",
                  s.skewness.value, s.skewness.error, skew, s.excess_kurtosis.value, s.excess_kurtosis.error,
                  exkurt);
  }
  // Within one error in 68% of cases; fewer than 3 of 8 is a 2% tail.
  EXPECT_GE(within_skew, 3);
  EXPECT_GE(within_kurt, 3);
}

TEST(DisplacementStats, DisplacementsOfAGammaWalkOverTheLag) {
  // x(t) with independent Gamma(1/2) increments (g^2 / 2, g Gaussian) every 0.01: the
  // displacement over the lag 0.1 (10 increments) is Gamma(5): skewness 2/sqrt(5),
  // excess kurtosis 6/5. The windows overlap, so the dx are correlated over 10 samples,
  // which the jackknife blocks must cover.
  const std::size_t n = 1 << 17;
  Gauss g(11);
  std::vector<double> t(n), x(n);
  for (std::size_t i = 1; i < n; ++i) {
    const double z = g();
    t[i] = 0.01 * double(i);
    x[i] = x[i - 1] + 0.5 * z * z;
  }
  const DisplacementStats s = displacement_stats(t, x, 0.1);
  EXPECT_EQ(s.lag_samples, 10u);
  EXPECT_EQ(s.count, n - 10);
  EXPECT_TRUE(s.errors_converged);
  // Overlapping sums of 10 independent increments: tau_int of dx is about 5 samples.
  EXPECT_GT(s.correlation_time, 4.0);
  EXPECT_GE(s.block_length, std::size_t(10 * s.correlation_time));
  expect_within(s.mean, 5, 4, "mean");
  expect_within(s.variance, 5, 4, "variance");
  expect_within(s.skewness, 2 / std::sqrt(5.0), 4, "skewness");
  expect_within(s.excess_kurtosis, 1.2, 4, "excess kurtosis");
  // The errors themselves, so that an inflated error cannot make the checks above pass.
  // The mean of the n overlapping dx is (up to the ends) 10 (x_n - x_0) / n: its standard
  // error is exactly 10 sqrt(var_increment / n) = sqrt(50 / n) = 0.0195.
  const double se_mean = std::sqrt(50.0 / double(n));
  EXPECT_GT(s.mean.error, 0.7 * se_mean);
  EXPECT_LT(s.mean.error, 1.4 * se_mean);
  // Skewness and kurtosis: the scale is that of n / 10 independent (non-overlapping)
  // samples of a Gaussian, sqrt(6 / m) and sqrt(24 / m); Gamma(5)'s heavier tail raises
  // them (by ~1.1 and ~2.4), overlap adds no information, so a factor of 2 below or 4
  // above that scale would be a wrong error.
  const double m = double(n) / 10;
  EXPECT_GT(s.skewness.error, 0.5 * std::sqrt(6 / m));
  EXPECT_LT(s.skewness.error, 2.0 * std::sqrt(6 / m));
  EXPECT_GT(s.excess_kurtosis.error, 0.5 * std::sqrt(24 / m));
  EXPECT_LT(s.excess_kurtosis.error, 4.0 * std::sqrt(24 / m));
  std::printf("mean %.4f +- %.4f (exact 5, standard error %.4f)\n", s.mean.value, s.mean.error, se_mean);
  std::printf("gamma walk, lag 10 samples: skewness %.4f +- %.4f (exact %.4f), excess kurtosis %.4f +- %.4f (exact 1.2), "
              "tau %.2f, %zu blocks of %zu\n",
              s.skewness.value, s.skewness.error, 2 / std::sqrt(5.0), s.excess_kurtosis.value,
              s.excess_kurtosis.error, s.correlation_time, s.blocks, s.block_length);
}

TEST(DisplacementStats, GaussianSamplesHaveNoSkewnessOrExcessKurtosis) {
  int within = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Gauss g(seed);
    std::vector<double> x(1 << 15);
    for (double& v : x) v = 0.3 + 2.0 * g();
    const DisplacementStats s = displacement_stats(x);
    expect_within(s.mean, 0.3, 4, "mean");
    expect_within(s.variance, 4.0, 4, "variance");
    expect_within(s.skewness, 0, 4, "skewness");
    expect_within(s.excess_kurtosis, 0, 4, "excess kurtosis");
    // The Gaussian values: sd(skewness) = sqrt(6/n) = 0.0135, sd(excess kurtosis) = sqrt(24/n) = 0.027.
    EXPECT_NEAR(s.skewness.error, 0.0135, 0.005);
    EXPECT_NEAR(s.excess_kurtosis.error, 0.027, 0.01);
    within += std::abs(s.skewness.value) < s.skewness.error;
    if (seed == 1)
      std::printf("Gaussian, n = 32768: skewness %.4f +- %.4f, excess kurtosis %.4f +- %.4f\n", s.skewness.value,
                  s.skewness.error, s.excess_kurtosis.value, s.excess_kurtosis.error);
  }
  EXPECT_GE(within, 3);
}

TEST(DisplacementStats, JackknifeErrorOfTheMeanOfCorrelatedNoiseMatchesTheAnalyticValue) {
  // AR(1), rho = 0.95: the error of the mean is sigma/sqrt(n) sqrt((1 + rho)/(1 - rho)),
  // 6.2 times the naive one; the blocks must be long enough to see it.
  const std::size_t n = 1 << 16;
  const double rho = 0.95;
  const double exact = 1 / std::sqrt(double(n)) * std::sqrt((1 + rho) / (1 - rho));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Gauss g(seed);
    std::vector<double> x(n);
    double v = 0;
    for (double& e : x) e = v = rho * v + std::sqrt(1 - rho * rho) * g();
    const DisplacementStats s = displacement_stats(x);
    EXPECT_TRUE(s.errors_converged);
    // tau_int = (1 + rho) / (2 (1 - rho)) = 19.5 samples.
    EXPECT_NEAR(s.correlation_time, 19.5, 4.0);
    // ~340 blocks of 10 tau: the error of the error is ~ 1/sqrt(2 M), 4%.
    EXPECT_NEAR(s.mean.error / exact, 1.0, 0.2) << "seed " << seed;
    std::printf("AR(1) rho 0.95, seed %d: jackknife error / exact %.3f, tau %.2f (exact 19.5), %zu blocks\n",
                int(seed), s.mean.error / exact, s.correlation_time, s.blocks);
  }
}

TEST(Histogram, IntegratesToOneWithFreedmanDiaconisBins) {
  const std::vector<double> x = gamma_samples(20000, 2, 5);
  const Histogram h = histogram(x);
  ASSERT_EQ(h.edges.size(), h.density.size() + 1);
  double integral = 0;
  for (std::size_t i = 0; i < h.density.size(); ++i) integral += h.density[i] * (h.edges[i + 1] - h.edges[i]);
  EXPECT_NEAR(integral, 1.0, 1e-12);
  std::vector<double> s = x;
  std::sort(s.begin(), s.end());
  EXPECT_EQ(h.edges.front(), s.front());
  EXPECT_EQ(h.edges.back(), s.back());
  // Bin width 2 IQR n^(-1/3): count it independently (nearest-rank quartiles suffice
  // here: the bin count is a ceiling of a number with ~0.1% slack).
  const double iqr = s[3 * s.size() / 4] - s[s.size() / 4];
  const double want = std::ceil((s.back() - s.front()) / (2 * iqr * std::cbrt(1.0 / double(s.size()))));
  EXPECT_NEAR(double(h.density.size()), want, 1.0);
  EXPECT_NE(h.rule.find("Freedman-Diaconis"), std::string::npos);
}

TEST(Histogram, GaussianOnTheSameBinsMatchesGaussianData) {
  Gauss g(3);
  std::vector<double> x(1 << 16);
  for (double& v : x) v = g();
  const DisplacementStats s = displacement_stats(x);
  ASSERT_EQ(s.gaussian.size(), s.pdf.density.size());
  double integral = 0, chi2 = 0;
  const double n = double(x.size());
  for (std::size_t i = 0; i < s.gaussian.size(); ++i) {
    const double w = s.pdf.edges[i + 1] - s.pdf.edges[i];
    integral += s.gaussian[i] * w;
    const double expected = s.gaussian[i] * w * n;  // counts
    if (expected > 5) chi2 += std::pow(s.pdf.density[i] * w * n - expected, 2) / expected;
  }
  EXPECT_NEAR(integral, 1.0, 1e-3);  // the mass beyond the sample's extremes is missing
  // Chi-square per bin near 1 for data drawn from that Gaussian.
  EXPECT_LT(chi2 / double(s.gaussian.size()), 2.0);
}

TEST(Displacements, TheLagMustBeAWholeNumberOfSamplingIntervals) {
  std::vector<double> t(100), x(100);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.01 * double(i), x[i] = double(i);
  std::size_t l = 0;
  const std::vector<double> dx = displacements(t, x, 0.1, &l);
  EXPECT_EQ(l, 10u);
  ASSERT_EQ(dx.size(), 90u);
  EXPECT_EQ(dx.front(), 10.0);
  try {
    displacements(t, x, 0.015);
    FAIL() << "a lag of 1.5 sampling intervals was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("multiple of the sampling interval"), std::string::npos) << e.what();
  }
  EXPECT_THROW(displacements(t, x, 0.0), std::invalid_argument);
  EXPECT_THROW(displacements(t, x, 5.0), std::invalid_argument);  // longer than the series
  t[50] += 0.003;
  EXPECT_THROW(displacements(t, x, 0.1), std::invalid_argument);  // not uniformly sampled
}

}  // namespace
}  // namespace gd
