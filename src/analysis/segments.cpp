#include "analysis/segments.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gd {

const char* scale_name(SegmentRule::Scale s) {
  return s == SegmentRule::Scale::MeanVelocity ? "V" : "median|v|";
}

std::string SegmentRule::describe() const {
  return fmt::format(
      "active where v_x smoothed over {:g} (centred moving average) exceeds {:g} {} at least once, "
      "extended over the contiguous samples above {:g} {}; gaps < {:g} merged, intervals < {:g} dropped",
      smooth, on_factor, scale_name(scale), off_factor, scale_name(scale), min_gap, min_duration);
}

Segmentation segment(std::span<const double> time, std::span<const double> x, std::span<const double> vx,
                     double V, const SegmentRule& rule) {
  const std::size_t n = time.size();
  if (x.size() != n || vx.size() != n) throw std::invalid_argument("segments: time, x and vx differ in length");
  if (n < 2) throw std::invalid_argument("segments: fewer than 2 samples");
  if (!(rule.off_factor >= 0) || !(rule.on_factor >= rule.off_factor))
    throw std::invalid_argument("segments: need 0 <= off factor <= on factor");
  if (!(rule.smooth >= 0) || !(rule.min_duration >= 0) || !(rule.min_gap >= 0))
    throw std::invalid_argument("segments: the smoothing window, minimum duration and gap must be >= 0");
  const double dt = (time[n - 1] - time[0]) / double(n - 1);
  Segmentation r;
  // 1. Centred moving average of an odd number of samples.
  const std::size_t half = std::size_t(std::floor(rule.smooth / dt / 2 + 0.5 - 1e-9));
  r.window = 2 * half + 1;
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + vx[i];
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i >= half ? i - half : 0, b = std::min(n, i + half + 1);
    s[i] = (prefix[b] - prefix[a]) / double(b - a);
  }
  // 2. Scale and thresholds.
  if (rule.scale == SegmentRule::Scale::MeanVelocity) {
    r.scale = V;
  } else {
    std::vector<double> a(n);
    for (std::size_t i = 0; i < n; ++i) a[i] = std::abs(vx[i]);
    std::nth_element(a.begin(), a.begin() + std::ptrdiff_t(n / 2), a.end());
    r.scale = a[n / 2];
  }
  if (!(r.scale > 0))
    throw std::invalid_argument(fmt::format("segments: the threshold scale {} = {:g} is not positive{}",
                                            scale_name(rule.scale), r.scale,
                                            rule.scale == SegmentRule::Scale::MeanVelocity ? " (try the median scale)" : ""));
  r.on = rule.on_factor * r.scale;
  r.off = rule.off_factor * r.scale;
  // 3. Runs above off that contain a sample above on.
  std::vector<Interval> found;
  for (std::size_t i = 0; i < n;) {
    if (!(s[i] > r.off)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    bool triggered = false;
    while (j < n && s[j] > r.off) triggered = triggered || s[j] > r.on, ++j;
    if (triggered) found.push_back(Interval{time[i], time[j - 1], 0, i, j - 1});
    i = j;
  }
  // 4. Merge short gaps, drop short intervals.
  std::vector<Interval> merged;
  for (const Interval& v : found) {
    if (!merged.empty() && v.start - merged.back().end < rule.min_gap) {
      merged.back().end = v.end;
      merged.back().last = v.last;
    } else {
      merged.push_back(v);
    }
  }
  double total = 0;
  std::vector<double> dur, disp;
  for (Interval& v : merged) {
    if (v.end - v.start < rule.min_duration) continue;
    v.displacement = x[v.last] - x[v.first];
    r.intervals.push_back(v);
    dur.push_back(v.end - v.start);
    disp.push_back(v.displacement);
    total += v.end - v.start;
  }
  const double span = time[n - 1] - time[0];
  r.active_fraction = span > 0 ? total / span : 0.0;
  if (!r.intervals.empty()) {
    double d = 0;
    for (double v : disp) d += v;
    r.mean_duration = total / double(r.intervals.size());
    r.mean_displacement = d / double(r.intervals.size());
    r.durations = histogram(dur);
    r.displacements = histogram(disp);
  }
  return r;
}

}  // namespace gd
