// src/analysis/segments.hpp: the stick-slip segmentation of the intruder's motion into
// active (hopping) intervals (docs/MODEL.md, Fig. 4 of the paper), and the distributions of
// their durations and displacements.
//
// The rule (a double threshold with hysteresis on the smoothed velocity):
//  1. s(t) = v_x(t) averaged over the 2 round(smooth / (2 dt)) + 1 samples centred on t
//     (a window spanning `smooth` time units from its first to its last sample; near the
//     ends it is cut to the samples that exist).
//  2. The scale u is the steady-state mean velocity V (`Scale::MeanVelocity`, default) or
//     the median of |v_x| (`Scale::MedianSpeed`: for a signal that is stuck most of the
//     time this is the rattling level). The thresholds are on = on_factor u and
//     off = off_factor u, off <= on.
//  3. An interval is triggered by a sample with s > on; it extends in both directions over
//     the contiguous samples with s > off (hysteresis: the edges are set by the lower
//     level on both sides, so the start is not biased late by the rise time).
//  4. Intervals separated by a gap shorter than `min_gap` are merged; then those shorter
//     than `min_duration` are dropped.
// An interval of samples i..j has t_start = t_i, t_end = t_j, displacement x_j - x_i;
// the active fraction is the sum of the durations over the span of the series.
//
// Accuracy for a rectangular burst of height A > on: the smoothed edge is a ramp of width
// w (the window), which crosses off at a distance w (off / A - 1/2) from the true edge,
// so each edge is found within w / 2 plus one sample (plus what the noise moves the
// crossing). Defaults: smooth 0.1 (the paper's lag), on 2 V, off 1 V, min_duration 0.1,
// min_gap 0.
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "analysis/displacement.hpp"

namespace gd {

struct SegmentRule {
  enum class Scale { MeanVelocity, MedianSpeed };
  Scale scale = Scale::MeanVelocity;
  double on_factor = 2.0;
  double off_factor = 1.0;
  double smooth = 0.1;        // time units
  double min_duration = 0.1;  // time units
  double min_gap = 0.0;       // time units
  std::string describe() const;  // the rule in one line, with its numbers
};
const char* scale_name(SegmentRule::Scale s);

struct Interval {
  double start = 0, end = 0, displacement = 0;
  std::size_t first = 0, last = 0;  // sample indices
};

struct Segmentation {
  std::vector<Interval> intervals;
  double scale = 0;          // u
  double on = 0, off = 0;    // thresholds (velocity units)
  std::size_t window = 1;    // smoothing window in samples
  double active_fraction = 0;
  double mean_duration = 0, mean_displacement = 0;  // over the intervals (0 if none)
  Histogram durations, displacements;  // displacement.hpp's bin rule; empty if no interval
};

// time, x (unwrapped) and vx of the steady state, uniformly sampled; V the mean velocity
// (used for Scale::MeanVelocity). Throws std::invalid_argument for a bad rule or a scale <= 0.
Segmentation segment(std::span<const double> time, std::span<const double> x, std::span<const double> vx,
                     double V, const SegmentRule& rule = {});

}  // namespace gd
