// The stick-slip segmentation (src/analysis/segments.hpp) on a synthetic stick-slip
// signal with planted active intervals plus noise: the planted intervals come back.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "setup/rng.hpp"
#include "analysis/segments.hpp"

namespace gd {
namespace {

struct Planted {
  double start, end;
};

struct Signal {
  std::vector<double> t, x, v;
  std::vector<Planted> bursts;
  double V = 0;
};

// Stuck (v = AR(1) noise of sd `noise`, correlated over ~5 samples) with rectangular
// bursts of velocity A lasting 0.5..3 time units, separated by 3..10; sampled every dt;
// x integrates v.
Signal stick_slip(double A, double noise, std::uint64_t seed) {
  const double dt = 0.01, T = 200;
  Rng rng(seed);
  Signal s;
  for (double t = 2 + rng.uniform(0, 3); t < T - 5;) {
    const double d = rng.uniform(0.5, 3.0);
    s.bursts.push_back({t, t + d});
    t += d + rng.uniform(3.0, 10.0);
  }
  const std::size_t n = std::size_t(T / dt);
  s.t.resize(n), s.x.resize(n), s.v.resize(n);
  double e = 0;
  std::size_t b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * double(i);
    const double u1 = rng.uniform(1e-300, 1.0), u2 = rng.uniform();
    e = 0.8 * e + 0.6 * noise * std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    while (b < s.bursts.size() && t > s.bursts[b].end) ++b;
    const bool on = b < s.bursts.size() && t >= s.bursts[b].start && t <= s.bursts[b].end;
    s.t[i] = t;
    s.v[i] = (on ? A : 0.0) + e;
    if (i > 0) s.x[i] = s.x[i - 1] + s.v[i - 1] * dt;
  }
  s.V = (s.x.back() - s.x.front()) / (s.t.back() - s.t.front());
  return s;
}

// Each edge is found within half the smoothing window plus a sample of the truth (the
// smoothed edge is a ramp of the window's width; the noise, 0.002 against a burst of 0.1
// smoothed over 11 samples, moves the crossing by ~1e-4); one more sample for the
// planted edge falling between samples.
constexpr double kTolerance = 0.1 / 2 + 2 * 0.01;

void expect_recovered(const Signal& s, const Segmentation& g, double A) {
  ASSERT_EQ(g.intervals.size(), s.bursts.size());
  double planted = 0;
  for (std::size_t i = 0; i < s.bursts.size(); ++i) {
    const Interval& r = g.intervals[i];
    const Planted& p = s.bursts[i];
    EXPECT_NEAR(r.start, p.start, kTolerance) << "interval " << i;
    EXPECT_NEAR(r.end, p.end, kTolerance) << "interval " << i;
    // The displacement is A times the duration, up to the edges' error.
    EXPECT_NEAR(r.displacement, A * (p.end - p.start), 2 * A * kTolerance) << "interval " << i;
    planted += p.end - p.start;
  }
  EXPECT_NEAR(g.active_fraction, planted / (s.t.back() - s.t.front()),
              2 * kTolerance * double(s.bursts.size()) / (s.t.back() - s.t.front()));
}

TEST(Segments, PlantedBurstsComeBackWithTheMeanVelocityScale) {
  const double A = 0.1;
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Signal s = stick_slip(A, 0.002, seed);
    const Segmentation g = segment(s.t, s.x, s.v, s.V);  // defaults: 2 V on, 1 V off, smooth 0.1
    EXPECT_EQ(g.window, 11u);
    EXPECT_DOUBLE_EQ(g.on, 2 * s.V);
    expect_recovered(s, g, A);
    for (std::size_t i = 0; i < std::min(g.intervals.size(), s.bursts.size()); ++i)
      worst = std::max({worst, std::abs(g.intervals[i].start - s.bursts[i].start),
                        std::abs(g.intervals[i].end - s.bursts[i].end)});
    EXPECT_EQ(g.durations.density.empty(), g.intervals.empty());
  }
  std::printf("largest edge error %.4f (tolerance %.3f)\n", worst, kTolerance);
}

TEST(Segments, PlantedBurstsComeBackWithTheMedianSpeedScale) {
  const double A = 0.1;
  const Signal s = stick_slip(A, 0.002, 7);
  SegmentRule rule;
  rule.scale = SegmentRule::Scale::MedianSpeed;  // median |v| ~ 0.67 sd = 0.0013 (stuck)
  rule.on_factor = 20;
  rule.off_factor = 10;
  const Segmentation g = segment(s.t, s.x, s.v, s.V, rule);
  EXPECT_LT(g.scale, 0.003);
  expect_recovered(s, g, A);
}

TEST(Segments, ShortSpikesAreDroppedAndShortGapsMerged) {
  const double A = 0.1;
  Signal s = stick_slip(A, 0.002, 3);
  ASSERT_GE(s.bursts.size(), 3u);
  // A one-sample spike in the middle of the first stuck stretch: after smoothing it is
  // an interval of 0.1, shorter than min_duration 0.3.
  const std::size_t spike = std::size_t((s.bursts[0].end + 1.0) / 0.01);
  s.v[spike] += 1.0;
  // Cut a 0.2 gap into the middle of the longest later burst (both halves stay longer
  // than min_duration): merged back with min_gap 0.5.
  std::size_t c = 1;
  for (std::size_t i = 1; i < s.bursts.size(); ++i)
    if (s.bursts[i].end - s.bursts[i].start > s.bursts[c].end - s.bursts[c].start) c = i;
  ASSERT_GT(s.bursts[c].end - s.bursts[c].start, 1.2);
  const double cut = 0.5 * (s.bursts[c].start + s.bursts[c].end) - 0.1;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] >= cut && s.t[i] < cut + 0.2) s.v[i] -= A;
  for (std::size_t i = 1; i < s.t.size(); ++i) s.x[i] = s.x[i - 1] + s.v[i - 1] * 0.01;
  SegmentRule rule;
  rule.min_duration = 0.3;
  const Segmentation split = segment(s.t, s.x, s.v, s.V, rule);
  EXPECT_EQ(split.intervals.size(), s.bursts.size() + 1);  // spike dropped, burst c in two
  rule.min_gap = 0.5;
  const Segmentation g = segment(s.t, s.x, s.v, s.V, rule);
  ASSERT_EQ(g.intervals.size(), s.bursts.size());
  EXPECT_NEAR(g.intervals[c].start, s.bursts[c].start, kTolerance);
  EXPECT_NEAR(g.intervals[c].end, s.bursts[c].end, kTolerance);
  rule.min_duration = 0.05;  // now the spike counts
  EXPECT_EQ(segment(s.t, s.x, s.v, s.V, rule).intervals.size(), s.bursts.size() + 1);
}

TEST(Segments, RejectsABadRule) {
  const Signal s = stick_slip(0.1, 0.002, 1);
  SegmentRule rule;
  rule.off_factor = 3;  // above on
  EXPECT_THROW(segment(s.t, s.x, s.v, s.V, rule), std::invalid_argument);
  EXPECT_THROW(segment(s.t, s.x, s.v, -0.01, SegmentRule{}), std::invalid_argument);  // V <= 0
}

}  // namespace
}  // namespace gd
