// Spectra and correlations (src/analysis/spectrum.hpp) on signals with known answers: a
// sine's peak, the flat level of white noise, Parseval for the plain periodogram, the
// autocorrelation and integrated time of AR(1) noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "setup/rng.hpp"
#include "analysis/spectrum.hpp"
#include "support.hpp"

namespace gd {
namespace {

using test::Gauss;

std::vector<double> white(std::size_t n, double sigma, std::uint64_t seed) {
  Gauss g(seed);
  std::vector<double> x(n);
  for (double& v : x) v = sigma * g();
  return x;
}

double population_variance(const std::vector<double>& x) {
  double m = 0, s = 0;
  for (double v : x) m += v;
  m /= double(x.size());
  for (double v : x) s += (v - m) * (v - m);
  return s / double(x.size());
}

TEST(Spectrum, ASinePeaksAtItsFrequency) {
  const double dt = 0.01, f0 = 3.3;  // not on a bin: df = 1/10.24
  std::vector<double> x = white(1 << 14, 0.5, 1);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.2 + std::sin(2 * M_PI * f0 * dt * double(i));
  const Psd p = welch_psd(x, dt, {1024, Window::Hann});
  EXPECT_EQ(p.segments, 31u);  // (16384 - 1024) / 512 + 1
  EXPECT_DOUBLE_EQ(p.frequency.back(), 0.5 / dt);
  const auto peak = std::max_element(p.psd.begin(), p.psd.end()) - p.psd.begin();
  EXPECT_LE(std::abs(p.frequency[std::size_t(peak)] - f0), p.df) << "peak at " << p.frequency[std::size_t(peak)];
  // The peak stands far above the noise floor 2 s^2 dt = 0.005.
  EXPECT_GT(p.psd[std::size_t(peak)], 100 * 2 * 0.25 * dt);
  // The integral estimates the variance, 1/2 + 1/4 (the mean 0.2 is removed).
  EXPECT_NEAR(p.integral, 0.75, 0.03);
}

TEST(Spectrum, WhiteNoiseIsFlatAtVarianceOverNyquist) {
  const double dt = 0.01, sigma = 1.5;
  const std::size_t L = 1024;
  const std::vector<double> x = white(1 << 18, sigma, 2);
  const Psd p = welch_psd(x, dt, {L, Window::Hann});
  ASSERT_EQ(p.segments, 511u);
  const double level = p.variance / (0.5 / dt);  // one-sided: variance / f_Nyquist
  // Interior bins (0 and Nyquist have half the degrees of freedom).
  double m = 0, s2 = 0;
  const std::size_t nb = L / 2 - 1;
  for (std::size_t k = 1; k <= nb; ++k) m += p.psd[k] / level;
  m /= double(nb);
  for (std::size_t k = 1; k <= nb; ++k) s2 += std::pow(p.psd[k] / level - m, 2);
  const double rel_sd = std::sqrt(s2 / double(nb - 1));
  // Each bin: a chi-square over ~K / 1.056 segments' worth of degrees of freedom (50%
  // overlapped Hann segments are correlated by 0.167): relative sd sqrt(1.056 / K).
  const double expected_sd = std::sqrt(1.056 / double(p.segments));
  EXPECT_NEAR(rel_sd / expected_sd, 1.0, 0.15);
  // Flat: the mean level within 4 of its own errors, and no bin beyond 6 bins' sd.
  EXPECT_LT(std::abs(m - 1), 4 * expected_sd / std::sqrt(double(nb))) << "mean level " << m;
  for (std::size_t k = 1; k <= nb; ++k) EXPECT_LT(std::abs(p.psd[k] / level - 1), 6 * expected_sd) << "bin " << k;
  // No slope: the lower and upper halves agree within their errors.
  double lo = 0, hi = 0;
  for (std::size_t k = 1; k <= nb / 2; ++k) lo += p.psd[k] / level;
  for (std::size_t k = nb / 2 + 1; k <= nb; ++k) hi += p.psd[k] / level;
  lo /= double(nb / 2), hi /= double(nb - nb / 2);
  EXPECT_LT(std::abs(lo - hi), 4 * expected_sd * std::sqrt(2.0 / double(nb / 2)));
  std::printf("white noise: mean level / (variance / f_N) = %.4f, bin sd %.4f (expected %.4f)\n", m, rel_sd,
              expected_sd);
}

TEST(Spectrum, ParsevalHoldsForThePlainPeriodogram) {
  for (std::size_t n : {1000u, 999u, 4096u}) {
    std::vector<double> x = white(n, 0.7, n);
    for (std::size_t i = 0; i < n; ++i) x[i] += 3.0 + 0.01 * double(i);  // a mean and a trend
    const Psd p = welch_psd(x, 0.02, {0, Window::Rectangular});
    EXPECT_EQ(p.segments, 1u);
    EXPECT_EQ(p.psd.size(), n / 2 + 1);
    const double var = population_variance(x);
    EXPECT_NEAR(p.integral / var, 1.0, 1e-10) << "n = " << n;
    EXPECT_NEAR(p.variance / var, 1.0, 1e-12);
  }
}

TEST(Autocorrelation, OfAR1NoiseIsRhoToTheK) {
  const std::size_t n = 1 << 17;
  const double rho = 0.8;
  Gauss g(4);
  std::vector<double> x(n);
  double v = 0;
  for (double& e : x) e = v = rho * v + std::sqrt(1 - rho * rho) * g();
  const std::vector<double> r = autocorrelation(x, 30);
  ASSERT_EQ(r.size(), 31u);
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  // Bartlett: sd(r_k) <= sqrt((1 + rho^2) / ((1 - rho^2) n)) = 0.0059.
  const double sd = std::sqrt((1 + rho * rho) / ((1 - rho * rho) * double(n)));
  double worst = 0;
  for (std::size_t k = 1; k <= 30; ++k) {
    EXPECT_NEAR(r[k], std::pow(rho, double(k)), 4 * sd) << "lag " << k;
    worst = std::max(worst, std::abs(r[k] - std::pow(rho, double(k))));
  }
  // tau_int = (1 + rho) / (2 (1 - rho)) = 4.5 samples.
  const double tau = integrated_time(x);
  EXPECT_NEAR(tau, 4.5, 0.3);
  std::printf("AR(1) rho 0.8: largest |r_k - rho^k| %.4f (sd %.4f); tau_int %.3f (exact 4.5)\n", worst, sd, tau);
}

TEST(Autocorrelation, TheFftEqualsTheDirectSum) {
  const std::vector<double> x = white(257, 1.0, 9);
  const std::vector<double> r = autocorrelation(x, 256);
  double m = 0;
  for (double v : x) m += v;
  m /= double(x.size());
  auto c = [&](std::size_t k) {
    double s = 0;
    for (std::size_t i = 0; i + k < x.size(); ++i) s += (x[i] - m) * (x[i + k] - m);
    return s / double(x.size() - k);
  };
  for (std::size_t k : {0u, 1u, 2u, 17u, 128u, 255u, 256u}) EXPECT_NEAR(r[k], c(k) / c(0), 1e-12) << "lag " << k;
  EXPECT_NEAR(integrated_time(white(1 << 14, 1.0, 10)), 0.5, 0.1);
}

TEST(Spectrum, RejectsSegmentsLongerThanTheSeries) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welch_psd(x, 0.1, {200, Window::Hann}), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, 0.1, {1, Window::Hann}), std::invalid_argument);
}

}  // namespace
}  // namespace gd
