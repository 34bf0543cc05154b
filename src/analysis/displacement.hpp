// src/analysis/displacement.hpp: the intruder's displacements over a lag and their
// statistics (docs/MODEL.md, "What is measured", and Figs. 5-6): the displacements
// themselves, a normalised histogram (also used by segments.cpp), the first four
// central-moment statistics with block-jackknife errors, and the Gaussian of the same
// mean and variance on the same bins.
//
// Definitions (written out because the paper's printed ones are garbled: it subtracts 3
// from the skewness). With the central moments k_n = (1/n) sum_i (dx_i - mean)^n:
//     variance         k2
//     skewness         k3 / k2^(3/2)
//     excess kurtosis  k4 / k2^2 - 3        (0 for a Gaussian)
// These are the plain (population) estimators, biased by O(1/n), far below the errors.
//
// Displacements: dx_k = x(t_k + tau) - x(t_k) for every sample k whose partner t_k + tau
// is in the series (overlapping windows; the jackknife below accounts for the overlap).
// tau must be a whole number of sampling intervals, else std::invalid_argument.
//
// Errors: block jackknife. The series of dx is cut into M contiguous blocks of (nearly)
// equal length b; each statistic is recomputed with one block left out, and
//     err^2 = (M - 1) / M sum_j (theta_(j) - mean_j theta_(j))^2.
// The block length is b = ceil(10 tau_max) samples, where tau_max is the largest
// integrated autocorrelation time (spectrum.hpp: Sokal's window) of the series
// (dx - mean)^p, p = 1..4, so blocks are ten correlation times long and neighbouring
// blocks are nearly independent (what correlation is left between them makes the
// errors low by about tau / b, ~5%: measured 0.88-0.95 of the exact error of the mean of
// AR(1) noise with tau = 19.5). M = n / b, at most 1000 (more would not sharpen the
// estimate). When that leaves fewer than 16 blocks, 16 are used anyway and the errors
// are flagged unconverged (the run is too short for its correlation time).
//
// Histogram: Freedman-Diaconis bin width h = 2 IQR n^(-1/3) over [min, max], bins =
// ceil((max - min) / h) clamped to [1, 1000] (a heavy-tailed, mostly-stuck series has a
// tiny IQR and would otherwise ask for millions); when IQR = 0, ceil(sqrt(n)) bins. The
// density is count / (n h): it integrates to 1. The Gaussian on the same bins is the
// bin average (Phi(e_{i+1}) - Phi(e_i)) / h of the normal with the measured mean and
// variance, so it compares with the histogram bin for bin.
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace gd {

struct Histogram {
  std::vector<double> edges;    // bins + 1 edges, ascending, uniform
  std::vector<double> density;  // count / (n width): integrates to 1
  std::string rule;             // how the bins were chosen
};

// Freedman-Diaconis bins as above; `bins` > 0 forces that many equal bins over [min, max].
Histogram histogram(std::span<const double> x, std::size_t bins = 0);

// dx_k = x[k + L] - x[k] with L = lag / dt the lag in samples; `time` must be uniformly
// sampled (relative tolerance 1e-6) and the lag a whole multiple of the sampling interval.
// `lag_samples` (optional) receives L.
std::vector<double> displacements(std::span<const double> time, std::span<const double> x,
                                  double lag, std::size_t* lag_samples = nullptr);

struct Estimate {
  double value = 0;
  double error = 0;  // block jackknife
};

struct DisplacementStats {
  double lag = 0;              // time units
  std::size_t lag_samples = 0;
  std::size_t count = 0;       // displacements used
  Estimate mean, variance, skewness, excess_kurtosis;
  std::size_t blocks = 0, block_length = 0;  // jackknife blocks and their length (samples)
  double correlation_time = 0;  // tau_max above, in samples of dx
  bool errors_converged = false;  // at least 16 blocks of 10 correlation times
  Histogram pdf;
  std::vector<double> gaussian;  // same bins, same mean and variance
};

// The statistics of a series of displacements (already cut to the steady state).
DisplacementStats displacement_stats(std::span<const double> dx, std::size_t bins = 0);

// Convenience: displacements of x(t) over `lag`, then their statistics.
DisplacementStats displacement_stats(std::span<const double> time, std::span<const double> x,
                                     double lag, std::size_t bins = 0);

// The normal distribution's bin averages on `edges` (see above).
std::vector<double> gaussian_on_bins(const std::vector<double>& edges, double mean, double variance);

// Strings that every output of these statistics carries.
inline constexpr const char* kMomentDefinitions =
    "central moments k_n = <(dx - <dx>)^n>; skewness = k3/k2^(3/2); excess kurtosis = "
    "k4/k2^2 - 3 (0 for a Gaussian); the paper's printed definitions are garbled";
inline constexpr const char* kJackknifeMethod =
    "block jackknife, blocks of 10 integrated autocorrelation times (max over (dx - <dx>)^p, "
    "p = 1..4), at most 1000 and at least 16 blocks";

}  // namespace gd
