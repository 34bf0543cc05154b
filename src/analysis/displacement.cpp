#include "analysis/displacement.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/spectrum.hpp"

namespace gd {

namespace {

constexpr std::size_t kMaxBins = 1000;
constexpr std::size_t kMinBlocks = 16;
constexpr std::size_t kMaxBlocks = 1000;
constexpr double kBlockTimes = 10;  // block length in integrated autocorrelation times

// Linear-interpolated quantile of sorted data.
double quantile(const std::vector<double>& s, double q) {
  const double pos = q * double(s.size() - 1);
  const std::size_t i = std::size_t(pos);
  const double f = pos - double(i);
  return i + 1 < s.size() ? s[i] + f * (s[i + 1] - s[i]) : s[i];
}

// Power sums about a fixed shift c: sum (x - c)^p, p = 0..4.
using Sums = std::array<double, 5>;

struct Moments {
  double mean, k2, skew, exkurt;
};

// The four statistics from power sums about c (population central moments).
Moments from_sums(const Sums& s, double c) {
  const double n = s[0];
  const double m1 = s[1] / n, m2 = s[2] / n, m3 = s[3] / n, m4 = s[4] / n;  // raw, about c
  const double k2 = m2 - m1 * m1;
  const double k3 = m3 - 3 * m1 * m2 + 2 * m1 * m1 * m1;
  const double k4 = m4 - 4 * m1 * m3 + 6 * m1 * m1 * m2 - 3 * m1 * m1 * m1 * m1;
  Moments m;
  m.mean = c + m1;
  m.k2 = k2;
  m.skew = k2 > 0 ? k3 / std::pow(k2, 1.5) : 0.0;
  m.exkurt = k2 > 0 ? k4 / (k2 * k2) - 3 : 0.0;
  return m;
}

}  // namespace

Histogram histogram(std::span<const double> x, std::size_t bins) {
  Histogram h;
  if (x.empty()) return h;
  std::vector<double> s(x.begin(), x.end());
  std::sort(s.begin(), s.end());
  const double lo = s.front(), hi = s.back();
  const double n = double(s.size());
  if (bins == 0) {
    const double iqr = quantile(s, 0.75) - quantile(s, 0.25);
    if (iqr > 0) {
      const double width = 2 * iqr * std::cbrt(1.0 / n);
      const double want = std::ceil((hi - lo) / width);
      bins = std::size_t(std::clamp(want, 1.0, double(kMaxBins)));
      h.rule = want > double(kMaxBins) ? "Freedman-Diaconis (2 IQR n^-1/3), clamped to 1000 bins"
                                       : "Freedman-Diaconis (2 IQR n^-1/3)";
    } else {
      bins = std::size_t(std::ceil(std::sqrt(n)));
      h.rule = "sqrt(n) bins (IQR = 0)";
    }
  } else {
    h.rule = std::to_string(bins) + " equal bins (fixed)";
  }
  double a = lo, b = hi;
  if (!(b > a)) a -= 0.5, b += 0.5;  // all equal: one unit bin around the value
  const double width = (b - a) / double(bins);
  h.edges.resize(bins + 1);
  for (std::size_t i = 0; i <= bins; ++i) h.edges[i] = a + width * double(i);
  h.edges.back() = b;
  std::vector<double> count(bins, 0.0);
  for (double v : s) {
    std::size_t i = std::size_t((v - a) / width);
    count[std::min(i, bins - 1)] += 1;  // the maximum falls in the last bin
  }
  h.density.resize(bins);
  for (std::size_t i = 0; i < bins; ++i) h.density[i] = count[i] / (n * width);
  return h;
}

std::vector<double> displacements(std::span<const double> time, std::span<const double> x,
                                  double lag, std::size_t* lag_samples) {
  if (time.size() != x.size()) throw std::invalid_argument("displacements: time and x differ in length");
  if (time.size() < 2) throw std::invalid_argument("displacements: fewer than 2 samples");
  const std::size_t n = time.size();
  const double dt = (time[n - 1] - time[0]) / double(n - 1);
  if (!(dt > 0)) throw std::invalid_argument("displacements: time does not increase");
  for (std::size_t i = 1; i < n; ++i)
    if (std::abs(time[i] - time[i - 1] - dt) > 1e-6 * dt)
      throw std::invalid_argument("displacements: the series is not uniformly sampled (at sample " +
                                  std::to_string(i) + ")");
  const double ratio = lag / dt;
  const double L = std::round(ratio);
  if (!(lag > 0) || L < 1 || std::abs(ratio - L) > 1e-6 * std::max(1.0, ratio))
    throw std::invalid_argument(fmt::format(
        "the lag {:g} is not a positive whole multiple of the sampling interval {:g} (output.sample_every * run.dt)",
        lag, dt));
  const std::size_t l = std::size_t(L);
  if (l >= n)
    throw std::invalid_argument(
        fmt::format("the lag {:g} is not shorter than the series ({:g})", lag, time[n - 1] - time[0]));
  if (lag_samples) *lag_samples = l;
  std::vector<double> dx(n - l);
  for (std::size_t k = 0; k + l < n; ++k) dx[k] = x[k + l] - x[k];
  return dx;
}

std::vector<double> gaussian_on_bins(const std::vector<double>& edges, double mean, double variance) {
  std::vector<double> g(edges.size() > 0 ? edges.size() - 1 : 0, 0.0);
  if (!(variance > 0)) return g;
  const double s = std::sqrt(2 * variance);
  auto Phi = [&](double e) { return 0.5 * std::erfc(-(e - mean) / s); };
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double w = edges[i + 1] - edges[i];
    g[i] = w > 0 ? (Phi(edges[i + 1]) - Phi(edges[i])) / w : 0.0;
  }
  return g;
}

DisplacementStats displacement_stats(std::span<const double> dx, std::size_t bins) {
  DisplacementStats r;
  const std::size_t n = dx.size();
  r.count = n;
  if (n < 2 * kMinBlocks) throw std::invalid_argument("displacement statistics: fewer than 32 displacements");
  // Shift by the mean so that the power sums lose no precision.
  double c = 0;
  for (double v : dx) c += v;
  c /= double(n);
  // Block length from the slowest of the correlations of (dx - c)^p.
  std::vector<double> y(n);
  double tau = 0.5;
  for (int p = 1; p <= 4; ++p) {
    for (std::size_t i = 0; i < n; ++i) y[i] = std::pow(dx[i] - c, p);
    tau = std::max(tau, integrated_time(y));
  }
  r.correlation_time = tau;
  const std::size_t b = std::size_t(std::ceil(kBlockTimes * tau));
  std::size_t M = std::min(kMaxBlocks, n / std::max<std::size_t>(b, 1));
  r.errors_converged = M >= kMinBlocks;
  M = std::max(M, kMinBlocks);
  r.blocks = M;
  r.block_length = n / M;
  // Power sums per block (block j = [j n / M, (j + 1) n / M)).
  std::vector<Sums> block(M, Sums{});
  Sums total{};
  for (std::size_t j = 0; j < M; ++j) {
    for (std::size_t i = j * n / M; i < (j + 1) * n / M; ++i) {
      const double d = dx[i] - c;
      const double d2 = d * d;
      block[j][0] += 1, block[j][1] += d, block[j][2] += d2, block[j][3] += d2 * d, block[j][4] += d2 * d2;
    }
    for (int p = 0; p < 5; ++p) total[p] += block[j][p];
  }
  const Moments all = from_sums(total, c);
  std::vector<Moments> jk(M);
  for (std::size_t j = 0; j < M; ++j) {
    Sums s;
    for (int p = 0; p < 5; ++p) s[p] = total[p] - block[j][p];
    jk[j] = from_sums(s, c);
  }
  auto jackknife = [&](double value, double Moments::*f) {
    double m = 0;
    for (const Moments& q : jk) m += q.*f;
    m /= double(M);
    double ss = 0;
    for (const Moments& q : jk) ss += (q.*f - m) * (q.*f - m);
    return Estimate{value, std::sqrt(double(M - 1) / double(M) * ss)};
  };
  r.mean = jackknife(all.mean, &Moments::mean);
  r.variance = jackknife(all.k2, &Moments::k2);
  r.skewness = jackknife(all.skew, &Moments::skew);
  r.excess_kurtosis = jackknife(all.exkurt, &Moments::exkurt);
  r.pdf = histogram(dx, bins);
  r.gaussian = gaussian_on_bins(r.pdf.edges, all.mean, all.k2);
  return r;
}

DisplacementStats displacement_stats(std::span<const double> time, std::span<const double> x, double lag,
                                     std::size_t bins) {
  std::size_t l = 0;
  const std::vector<double> dx = displacements(time, x, lag, &l);
  DisplacementStats r = displacement_stats(dx, bins);
  r.lag = lag;
  r.lag_samples = l;
  return r;
}

}  // namespace gd
