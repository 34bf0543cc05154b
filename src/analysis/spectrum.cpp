#include "analysis/spectrum.hpp"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace gd {

namespace {

// A real-to-complex transform of a fixed length with its own buffers (FFTW's, aligned).
class RealFft {
 public:
  explicit RealFft(std::size_t n)
      : n_(n),
        in_(fftw_alloc_real(n)),
        out_(fftw_alloc_complex(n / 2 + 1)),
        forward_(fftw_plan_dft_r2c_1d(int(n), in_, out_, FFTW_ESTIMATE)),
        backward_(fftw_plan_dft_c2r_1d(int(n), out_, in_, FFTW_ESTIMATE)) {
    if (!in_ || !out_ || !forward_ || !backward_) throw std::runtime_error("FFTW: cannot plan a transform");
  }
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;
  ~RealFft() {
    if (forward_) fftw_destroy_plan(forward_);
    if (backward_) fftw_destroy_plan(backward_);
    fftw_free(in_);
    fftw_free(out_);
  }
  double* in() { return in_; }
  std::complex<double> out(std::size_t k) const { return {out_[k][0], out_[k][1]}; }
  void set_out(std::size_t k, double re, double im) { out_[k][0] = re, out_[k][1] = im; }
  void forward() { fftw_execute(forward_); }   // in -> out
  void backward() { fftw_execute(backward_); }  // out -> in, unnormalised (times n)

 private:
  std::size_t n_;
  double* in_;
  fftw_complex* out_;
  fftw_plan forward_, backward_;
};

double mean_of(std::span<const double> x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / double(x.size());
}

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

}  // namespace

const char* window_name(Window w) { return w == Window::Hann ? "hann" : "rectangular"; }

Psd welch_psd(std::span<const double> x, double dt, const PsdOptions& options) {
  const std::size_t n = x.size();
  const std::size_t L = options.segment == 0 ? n : options.segment;
  if (L < 2) throw std::invalid_argument("spectrum: a segment needs at least 2 samples");
  if (L > n)
    throw std::invalid_argument("spectrum: the segment (" + std::to_string(L) +
                                " samples) is longer than the series (" + std::to_string(n) + ")");
  if (!(dt > 0)) throw std::invalid_argument("spectrum: the sampling interval must be > 0");
  Psd p;
  p.segment = L;
  p.window = options.window;
  p.df = 1.0 / (double(L) * dt);
  std::vector<double> w(L, 1.0);
  if (options.window == Window::Hann)
    for (std::size_t i = 0; i < L; ++i) {
      const double s = std::sin(M_PI * double(i) / double(L));
      w[i] = s * s;
    }
  double U = 0;
  for (double v : w) U += v * v;
  U /= double(L);
  const std::size_t nf = L / 2 + 1;
  p.frequency.resize(nf);
  p.psd.assign(nf, 0.0);
  for (std::size_t k = 0; k < nf; ++k) p.frequency[k] = double(k) * p.df;
  RealFft fft(L);
  const std::size_t hop = options.segment == 0 ? L : std::max<std::size_t>(1, L / 2);
  for (std::size_t s0 = 0; s0 + L <= n; s0 += hop) {
    const std::span<const double> seg = x.subspan(s0, L);
    const double m = mean_of(seg);
    for (std::size_t i = 0; i < L; ++i) fft.in()[i] = (seg[i] - m) * w[i];
    fft.forward();
    for (std::size_t k = 0; k < nf; ++k) p.psd[k] += std::norm(fft.out(k));
    ++p.segments;
  }
  for (std::size_t k = 0; k < nf; ++k) {
    const bool edge = k == 0 || (L % 2 == 0 && k == L / 2);
    p.psd[k] *= (edge ? 1.0 : 2.0) * dt / (double(L) * U * double(p.segments));
  }
  for (double v : p.psd) p.integral += v * p.df;
  const double m = mean_of(x);
  for (double v : x) p.variance += (v - m) * (v - m);
  p.variance /= double(n);
  return p;
}

std::vector<double> autocorrelation(std::span<const double> x, std::size_t max_lag) {
  const std::size_t n = x.size();
  if (n == 0) return {};
  max_lag = std::min(max_lag, n - 1);
  const std::size_t N = next_pow2(2 * n);
  RealFft fft(N);
  const double m = mean_of(x);
  for (std::size_t i = 0; i < N; ++i) fft.in()[i] = i < n ? x[i] - m : 0.0;
  fft.forward();
  for (std::size_t k = 0; k < N / 2 + 1; ++k) fft.set_out(k, std::norm(fft.out(k)), 0.0);
  fft.backward();  // in[k] = N sum_i y_i y_{i+k}
  std::vector<double> rho(max_lag + 1);
  const double c0 = fft.in()[0] / double(n);
  for (std::size_t k = 0; k <= max_lag; ++k) rho[k] = c0 > 0 ? fft.in()[k] / double(n - k) / c0 : 0.0;
  if (c0 > 0) rho[0] = 1.0;
  return rho;
}

double integrated_time(std::span<const double> x, double c) {
  const std::vector<double> rho = autocorrelation(x, x.size() > 0 ? x.size() - 1 : 0);
  double tau = 0.5;
  for (std::size_t M = 1; M < rho.size(); ++M) {
    tau += rho[M];
    if (double(M) >= c * tau) return tau;
  }
  return tau;  // the window never closed: the series is shorter than c tau
}

}  // namespace gd
