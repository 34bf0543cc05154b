// src/analysis/spectrum.hpp: spectra and correlations of a uniformly sampled signal
// (the intruder's v_x(t), docs/MODEL.md "What is measured"), by FFT (FFTW3): the power spectral
// density by Welch's method, the autocorrelation function, and the integrated
// autocorrelation time that displacement.cpp uses to size its jackknife blocks.
//
// PSD (Welch 1967): the signal is cut into segments of L samples with 50% overlap
// (hop L/2; a trailing remainder shorter than a hop is dropped), each segment has its
// own mean subtracted, is multiplied by the window w (Hann w_i = sin^2(pi i / L), the
// periodic form, or rectangular w = 1) and transformed; the one-sided estimate at
// f_k = k / (L dt), k = 0..L/2, is the segment average of
//     S_k = c_k dt |X_k|^2 / (L U),   U = (1/L) sum_i w_i^2,   c_k = 2 except c_0 = c_{L/2} = 1.
// Normalisation: sum_k S_k df (df = 1 / (L dt)) = the segment-averaged variance of the
// windowed signal; for one segment with the rectangular window it is exactly the
// (population) variance (1/L) sum (x - mean)^2 (Parseval), and for Welch it estimates the
// variance. So the PSD is in (signal units)^2 per frequency unit, and white noise of
// variance s^2 gives the flat level s^2 / f_N = 2 s^2 dt (f_N = 1 / (2 dt) the Nyquist
// frequency).
//
// Autocorrelation: C(k) = (1 / (n - k)) sum_{i < n - k} (x_i - m)(x_{i+k} - m) (the mean of
// the n - k available products), computed by FFT with zero padding to >= 2n (no
// wrap-around), returned as rho(k) = C(k) / C(0) for k = 0..max_lag; rho(0) = 1.
//
// Integrated autocorrelation time (Sokal 1997): tau(M) = 1/2 + sum_{k=1}^{M} rho(k) with
// the window M the smallest with M >= 5 tau(M); in samples. 1/2 for white noise,
// (1 + rho) / (2 (1 - rho)) for AR(1); the variance of a mean of n samples is
// 2 tau var / n.
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace gd {

enum class Window { Hann, Rectangular };
const char* window_name(Window w);

struct PsdOptions {
  std::size_t segment = 0;  // samples per segment; 0: the whole series (one segment)
  Window window = Window::Hann;
};

struct Psd {
  std::vector<double> frequency;  // f_k = k / (L dt), k = 0..L/2
  std::vector<double> psd;        // one-sided, as above
  std::size_t segment = 0;        // L
  std::size_t segments = 0;       // segments averaged
  double df = 0;
  Window window = Window::Hann;
  double variance = 0;  // (1/n) sum (x - mean)^2 of the whole series
  double integral = 0;  // sum_k psd_k df
};

// Throws std::invalid_argument if the series is shorter than a segment or L < 2.
Psd welch_psd(std::span<const double> x, double dt, const PsdOptions& options = {});

// rho(0..max_lag) as above; max_lag is clamped to n - 1.
std::vector<double> autocorrelation(std::span<const double> x, std::size_t max_lag);

// Sokal's windowed integrated autocorrelation time of x, in samples (c = window factor).
double integrated_time(std::span<const double> x, double c = 5.0);

}  // namespace gd
