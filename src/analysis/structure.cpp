#include "analysis/structure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace gd {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Nodes and weights of n-point Gauss-Legendre on [-1, 1] (Newton on P_n from the
// Chebyshev guesses; converged to rounding).
struct Quadrature {
  std::vector<double> t, w;
};

Quadrature gauss_legendre(int n) {
  Quadrature q;
  q.t.resize(std::size_t(n));
  q.w.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    q.t[std::size_t(i)] = x;
    q.w[std::size_t(i)] = 2 / ((1 - x * x) * dp * dp);
  }
  return q;
}

const Quadrature& quadrature() {
  static const Quadrature q = gauss_legendre(24);
  return q;
}

// Area of the intersection of the disc of radius c centred at distance s from the origin
// with the disc of radius r about the origin.
double disc_overlap(double c, double s, double r) {
  if (c <= 0 || r <= 0 || s >= r + c) return 0;
  if (s <= std::abs(r - c)) return kPi * std::min(r, c) * std::min(r, c);
  const double a1 = std::acos(std::clamp((s * s + r * r - c * c) / (2 * s * r), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((s * s + c * c - r * r) / (2 * s * c), -1.0, 1.0));
  const double k = (-s + r + c) * (s + r - c) * (s - r + c) * (s + r + c);
  return r * r * a1 + c * c * a2 - 0.5 * std::sqrt(std::max(0.0, k));
}

}  // namespace

double sphere_in_cylinder(double a, double s, double r) {
  if (s - a >= r) return 0;
  if (s + a <= r) return 4.0 / 3.0 * kPi * a * a * a;
  // The slices' area is smooth in t except where the slice's disc (radius sqrt(a^2 - t^2))
  // is tangent to the cylinder, c = |r - s|: there it starts or stops being a lens. Gauss-
  // Legendre on each side of that t*, the two halves of the sphere alike.
  const Quadrature& q = quadrature();
  auto integral = [&](double lo, double hi) {
    double v = 0;
    for (std::size_t i = 0; i < q.t.size(); ++i) {
      const double t = 0.5 * (lo + hi) + 0.5 * (hi - lo) * q.t[i];
      v += q.w[i] * disc_overlap(std::sqrt(std::max(0.0, a * a - t * t)), s, r);
    }
    return 0.5 * (hi - lo) * v;
  };
  const double gap = std::abs(r - s);
  if (gap >= a) return 2 * integral(0, a);
  const double t_star = std::sqrt(a * a - gap * gap);
  return 2 * (integral(0, t_star) + integral(t_star, a));
}

RadialProfile radial_profile(std::span<const double> y, std::span<const double> z, const Tube& tube,
                             double intruder_diameter, double iy, double iz, double bin_width,
                             double core_margin) {
  if (!(bin_width > 0) || !(tube.radius > 0) || !(tube.length > 0))
    throw std::invalid_argument("radial_profile: bin width, radius and length must be positive");
  RadialProfile p;
  const int bins = std::max(1, int(std::ceil(tube.radius / bin_width - 1e-9)));
  for (int k = 0; k <= bins; ++k) p.edges.push_back(std::min(tube.radius, k * bin_width));
  p.core_radius = std::max(0.0, tube.radius - core_margin);
  // Volume inside each edge (the last edge: everything), summed in a fixed order.
  std::vector<double> inside(std::size_t(bins) + 1, 0.0);
  double core = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double s = std::hypot(y[i], z[i]);
    for (int k = 1; k < bins; ++k) inside[std::size_t(k)] += sphere_in_cylinder(0.5, s, p.edges[std::size_t(k)]);
    inside[std::size_t(bins)] += kPi / 6;
    core += sphere_in_cylinder(0.5, s, p.core_radius);
  }
  const double a = 0.5 * intruder_diameter, si = std::hypot(iy, iz);
  auto free_inside = [&](double r) {
    const double v = kPi * r * r * tube.length;
    return intruder_diameter > 0 ? v - sphere_in_cylinder(a, si, r) : v;
  };
  for (int k = 0; k < bins; ++k) {
    const double lo = p.edges[std::size_t(k)], hi = p.edges[std::size_t(k) + 1];
    const double shell = free_inside(hi) - free_inside(lo);
    p.phi.push_back((inside[std::size_t(k) + 1] - inside[std::size_t(k)]) / shell);
  }
  p.phi_all = inside[std::size_t(bins)] / free_inside(tube.radius);
  p.phi_core = p.core_radius > 0 ? core / free_inside(p.core_radius) : 0.0;
  return p;
}

namespace {
constexpr int kL = 6;
using Harmonics = std::array<std::complex<double>, kL + 1>;  // m = 0..6; -m by symmetry

// Y_6m of the bond's direction for m >= 0 (theta from the x axis).
Harmonics harmonics(double dx, double dy, double dz) {
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double theta = std::acos(std::clamp(dx / r, -1.0, 1.0)), phi = std::atan2(dz, dy);
  Harmonics h;
  for (int m = 0; m <= kL; ++m) h[std::size_t(m)] = std::sph_legendre(kL, unsigned(m), theta) * std::polar(1.0, m * phi);
  return h;
}

// sum over m = -6..6 of a_m conj(b_m), real for a and b of real bonds (a_-m = (-1)^m conj(a_m)).
double dot(const Harmonics& a, const Harmonics& b) {
  double s = (a[0] * std::conj(b[0])).real();
  for (int m = 1; m <= kL; ++m) s += 2 * (a[std::size_t(m)] * std::conj(b[std::size_t(m)])).real();
  return s;
}

double q_of(const Harmonics& q) { return std::sqrt(4 * kPi / (2 * kL + 1) * dot(q, q)); }
}  // namespace

BondOrder bond_order(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                     const Tube& tube, double cutoff) {
  const std::size_t n = x.size();
  BondOrder b;
  if (n == 0) return b;
  // Slabs along x at least `cutoff` wide: a bond joins a slab to itself or to the next.
  const int slabs = std::max(1, int(std::floor(tube.length / cutoff)));
  std::vector<std::vector<std::size_t>> in(static_cast<std::size_t>(slabs));
  for (std::size_t i = 0; i < n; ++i) {
    const double w = x[i] - tube.length * std::floor(x[i] / tube.length);
    in[std::size_t(std::min(slabs - 1, int(w / tube.length * slabs)))].push_back(i);
  }
  std::vector<Harmonics> q(n, Harmonics{});
  std::vector<int> bonds(n, 0);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  Harmonics total{};
  const double c2 = cutoff * cutoff;
  auto visit = [&](std::size_t i, std::size_t j) {
    double dx = x[j] - x[i];
    dx -= tube.length * std::nearbyint(dx / tube.length);
    const double dy = y[j] - y[i], dz = z[j] - z[i];
    if (dx * dx + dy * dy + dz * dz >= c2) return;
    const Harmonics h = harmonics(dx, dy, dz);  // Y_6m(-r) = Y_6m(r): l is even
    for (int m = 0; m <= kL; ++m) {
      q[i][std::size_t(m)] += h[std::size_t(m)];
      q[j][std::size_t(m)] += h[std::size_t(m)];
      total[std::size_t(m)] += h[std::size_t(m)];
    }
    ++bonds[i];
    ++bonds[j];
    pairs.emplace_back(i, j);
  };
  // Each slab with itself and with the next; with two slabs the pair (0, 1) once, with one
  // slab itself alone: every pair is tried once.
  for (int s = 0; s < slabs; ++s) {
    const auto& a = in[std::size_t(s)];
    for (std::size_t u = 0; u < a.size(); ++u)
      for (std::size_t v = u + 1; v < a.size(); ++v) visit(a[u], a[v]);
    const int next = (s + 1) % slabs;
    if (slabs < 3 && next <= s) continue;
    for (std::size_t i : a)
      for (std::size_t j : in[std::size_t(next)]) visit(i, j);
  }
  const double nb = double(pairs.size());
  if (nb == 0) return b;
  for (auto& t : total) t /= nb;
  b.q6_global = q_of(total);
  b.bonds_per_grain = 2 * nb / double(n);
  double qsum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (bonds[i] == 0) continue;
    for (auto& t : q[i]) t /= double(bonds[i]);
    qsum += q_of(q[i]);
  }
  b.q6_mean = qsum / double(n);
  // Solid-like bonds: normalised d6 > 0.7.
  std::vector<int> solid(n, 0);
  for (auto [i, j] : pairs) {
    const double ni = dot(q[i], q[i]), nj = dot(q[j], q[j]);
    if (ni > 0 && nj > 0 && dot(q[i], q[j]) / std::sqrt(ni * nj) > 0.7) {
      ++solid[i];
      ++solid[j];
    }
  }
  b.crystal_fraction = double(std::count_if(solid.begin(), solid.end(), [](int k) { return k >= 7; })) / double(n);
  return b;
}

}  // namespace gd
