#include "analysis/drag_fit.hpp"

#include <fmt/core.h>

// GCC 12 warns "may be used uninitialized" inside its own AVX-512 intrinsics when it
// inlines Eigen's vectorised 2x2 products (a known false positive); silence it here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#pragma GCC diagnostic pop
#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>

#include "io/h5.hpp"

namespace gd {

namespace {

constexpr const char* kLogNote =
    "a and c of F = a + b ln(c V) are not separately identifiable (F = (a + b ln c) + b ln V): "
    "A = a + b ln c and b are fitted; a = A - b ln c is given at the fixed c";

struct Lsq {
  Eigen::Vector2d p = Eigen::Vector2d::Constant(NAN);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Constant(NAN);
  double chi2 = NAN;
  bool converged = false;
};

// Weighted least squares for F = p0 g0(V) + p1 g1(V) with errors on V only, by the
// effective variance sigma_F,i = |dF/dV(V_i)| sigma_V,i, iterated to a fixed point.
// `basis(V)` gives (g0, g1), `dbasis(V)` (g0', g1'); `slope0` the first guess of dF/dV.
template <class Basis, class DBasis>
Lsq effective_variance_fit(const std::vector<double>& V, const std::vector<double>& sV,
                           const std::vector<double>& F, Basis basis, DBasis dbasis,
                           std::vector<double> slope) {
  const Eigen::Index n = Eigen::Index(V.size());
  Eigen::MatrixXd X(n, 2), dX(n, 2);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    X.row(i) = basis(V[i]).transpose();
    dX.row(i) = dbasis(V[i]).transpose();
    y(i) = F[i];
  }
  Lsq r;
  Eigen::VectorXd w(n);
  for (int it = 0; it < 200; ++it) {
    double smax = 0;
    for (double s : slope) smax = std::max(smax, std::abs(s));
    for (Eigen::Index i = 0; i < n; ++i) {
      const double s =
          std::max(std::abs(slope[std::size_t(i)]), 1e-9 * smax);  // never a zero variance
      w(i) = 1.0 / (s * s * sV[std::size_t(i)] * sV[std::size_t(i)]);
    }
    // Columns scaled to unit norm for conditioning (V and V^2 differ by orders of magnitude).
    Eigen::MatrixXd Xw = w.cwiseSqrt().asDiagonal() * X;
    const Eigen::Vector2d scale(Xw.col(0).norm(), Xw.col(1).norm());
    Xw = Xw * scale.cwiseInverse().asDiagonal();
    const Eigen::VectorXd yw = w.cwiseSqrt().asDiagonal() * y;
    const Eigen::Vector2d q = Xw.colPivHouseholderQr().solve(yw);
    const Eigen::Vector2d p = q.cwiseQuotient(scale);
    const Eigen::Matrix2d M = Xw.transpose() * Xw;
    const Eigen::Matrix2d cov =
        scale.cwiseInverse().asDiagonal() * M.inverse() * scale.cwiseInverse().asDiagonal();
    const Eigen::Vector2d old = r.p;
    r.p = p;
    r.cov = cov;
    r.chi2 = (w.array() * (y - X * p).array().square()).sum();
    bool done = it > 0;
    for (int j = 0; j < 2; ++j)
      done = done &&
             std::abs(p(j) - old(j)) <= 1e-10 * (std::abs(p(j)) + std::sqrt(std::abs(cov(j, j))));
    if (done) {
      r.converged = true;
      break;
    }
    const Eigen::VectorXd sl = dX * p;
    for (Eigen::Index i = 0; i < n; ++i) slope[std::size_t(i)] = sl(i);
  }
  return r;
}

// The least squares of what was measured: V_i against the model's speed v(F_i; p) at the
// set force, weights 1 / V_err_i^2, minimised by Levenberg-Marquardt from `start` (the
// effective-variance fit). `model(F, p, grad)` returns v and fills dv/dp; it returns NaN
// where p admits no speed at F. This removes the effective variance's bias of order
// V_err^2 / (spread of V)^2 (regression dilution); the covariance is (J^T W J)^-1.
template <class Model>
Lsq refine_in_V(const std::vector<double>& V, const std::vector<double>& sV,
                const std::vector<double>& F, Model model, const Lsq& start) {
  const Eigen::Index n = Eigen::Index(V.size());
  auto evaluate = [&](const Eigen::Vector2d& p, Eigen::MatrixXd* J, Eigen::VectorXd* r) {
    double chi2 = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Vector2d g;
      const double v = model(F[std::size_t(i)], p, g);
      if (!std::isfinite(v) || !g.allFinite()) return double(NAN);
      const double ri = (V[std::size_t(i)] - v) / sV[std::size_t(i)];
      chi2 += ri * ri;
      if (J) J->row(i) = g.transpose() / sV[std::size_t(i)];
      if (r) (*r)(i) = ri;
    }
    return chi2;
  };
  Eigen::MatrixXd J(n, 2);
  Eigen::VectorXd r(n);
  Eigen::Vector2d p = start.p;
  double chi2 = evaluate(p, &J, &r);
  if (!std::isfinite(chi2)) return start;  // the start admits no speed at some F: keep it
  double lambda = 1e-3;
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    const Eigen::Matrix2d M = J.transpose() * J;
    const Eigen::Vector2d g = J.transpose() * r;
    Eigen::Matrix2d Ml = M;
    Ml.diagonal() *= 1 + lambda;
    const Eigen::Vector2d d = Ml.fullPivLu().solve(g);
    Eigen::MatrixXd Jn(n, 2);
    Eigen::VectorXd rn(n);
    const double chi2n = evaluate(p + d, &Jn, &rn);
    if (std::isfinite(chi2n) && chi2n <= chi2) {
      const Eigen::Matrix2d cov = M.inverse();
      converged = true;
      for (int j = 0; j < 2; ++j)
        converged = converged && std::abs(d(j)) <= 1e-9 * std::sqrt(std::abs(cov(j, j)));
      p += d, chi2 = chi2n, J = Jn, r = rn;
      lambda = std::max(lambda / 10, 1e-12);
    } else {
      lambda *= 10;
      if (lambda > 1e12) break;  // no step lowers chi^2: at the minimum to rounding
    }
  }
  Lsq out;
  out.p = p;
  out.chi2 = chi2;
  // Covariance with columns scaled to unit norm for conditioning.
  const Eigen::Vector2d scale(J.col(0).norm(), J.col(1).norm());
  const Eigen::MatrixXd Js = J * scale.cwiseInverse().asDiagonal();
  out.cov = scale.cwiseInverse().asDiagonal() * (Js.transpose() * Js).inverse() *
            scale.cwiseInverse().asDiagonal();
  out.converged = start.converged && (converged || lambda > 1e12);
  return out;
}

// The first point whose V_err cannot weight a fit, or -1.
long bad_error(const std::vector<double>& V, const std::vector<double>& sV) {
  for (std::size_t i = 0; i < V.size(); ++i)
    if (!std::isfinite(V[i]) || !std::isfinite(sV[i]) || !(sV[i] > 0)) return long(i);
  return -1;
}

std::string num(double v) { return fmt::format("{:.4g}", v); }

// A remark when chi^2 lies far above its expectation (ndof + 4 sqrt(2 ndof): about a 1%
// tail at one dof, less beyond), else "".
std::string fit_quality(double chi2, int ndof) {
  if (ndof <= 0 || !(chi2 > ndof + 4 * std::sqrt(2.0 * ndof))) return "";
  return fmt::format("; poor fit: chi2 = {:.3g} for {} dof (the law or V_err does not hold here)", chi2,
                     ndof);
}

}  // namespace

std::vector<DragCurve> drag_curves(const DragTable& t) {
  using Key = std::tuple<double, double, double, double, std::string>;
  std::map<Key, DragCurve> m;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const DragRow& r = t.rows[i];
    DragCurve& c = m[Key{r.phi, r.D, r.k, r.zeta, r.variant}];
    if (c.rows.empty()) {
      c.phi = r.phi, c.D = r.D, c.k = r.k, c.zeta = r.zeta;
      c.name = fmt::format("phi{}_D{}", r.phi, r.D);
      if (t.several_laws) c.name += fmt::format("_k{}_zeta{}", r.k, r.zeta);
      // A variant's words as a name: "run.dt=0.002" -> "_run.dt_0.002".
      if (!r.variant.empty()) c.name += '_';
      for (const char ch : r.variant) c.name += ch == ' ' || ch == '=' ? '_' : ch;
    }
    c.rows.push_back(i);
    c.V.push_back(r.V);
    c.V_err.push_back(r.V_err);
    c.F.push_back(r.F_ex);
  }
  std::vector<DragCurve> out;
  for (auto& [key, c] : m) out.push_back(std::move(c));
  return out;
}

LocalExponent local_exponent(const std::vector<double>& V, const std::vector<double>& V_err,
                             const std::vector<double>& F) {
  const std::size_t n = V.size();
  LocalExponent e;
  e.value.assign(n, NAN);
  e.error.assign(n, NAN);
  if (n < 2) return e;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return V[a] < V[b]; });
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = order[k > 0 ? k - 1 : 0], r = order[k + 1 < n ? k + 1 : n - 1];
    if (!(V[l] > 0 && V[r] > 0 && F[l] > 0 && F[r] > 0)) continue;
    const double dx = std::log(V[r]) - std::log(V[l]);
    if (!(dx != 0)) continue;
    const double s = (std::log(F[r]) - std::log(F[l])) / dx;
    const double el = V_err[l] / V[l], er = V_err[r] / V[r];
    e.value[order[k]] = s;
    e.error[order[k]] = std::abs(s) / std::abs(dx) * std::sqrt(el * el + er * er);
  }
  return e;
}

CrossoverFit fit_crossover(const std::vector<double>& V, const std::vector<double>& V_err,
                           const std::vector<double>& F) {
  CrossoverFit c;
  c.n = int(V.size());
  if (c.n < 3) {
    c.status = fmt::format("not fitted: {} point{} (needs 3)", c.n, c.n == 1 ? "" : "s");
    return c;
  }
  if (const long i = bad_error(V, V_err); i >= 0) {
    c.status = fmt::format("not fitted: V_err = {} at V = {} cannot weight the fit",
                           V_err[std::size_t(i)], V[std::size_t(i)]);
    return c;
  }
  // The paper's shape, quadratic at low V and linear at high V: 1 / F = alpha / V^2 +
  // beta / V, linear in (alpha, beta) for G = 1 / F, which is set exactly as F is.
  std::vector<double> G(V.size()), slope0(V.size());
  for (std::size_t i = 0; i < V.size(); ++i) {
    G[i] = 1.0 / F[i];
    slope0[i] = V[i] != 0 ? -2.0 * G[i] / V[i] : 1.0;  // dG/dV of the quadratic regime
  }
  const Lsq ev = effective_variance_fit(
      V, V_err, G, [](double v) { return Eigen::Vector2d(1.0 / (v * v), 1.0 / v); },
      [](double v) { return Eigen::Vector2d(-2.0 / (v * v * v), -1.0 / (v * v)); }, slope0);
  // The speed at force F: v^2 - F beta v - F alpha = 0, v = (F beta + s) / 2 with
  // s = sqrt(F^2 beta^2 + 4 F alpha); dv/dalpha = F / s, dv/dbeta = F v / s.
  const Lsq f = refine_in_V(
      V, V_err, F,
      [](double force, const Eigen::Vector2d& p, Eigen::Vector2d& g) {
        const double disc = force * force * p(1) * p(1) + 4 * force * p(0);
        if (!(disc > 0)) return double(NAN);
        const double s = std::sqrt(disc);
        const double v = 0.5 * (force * p(1) + s);
        if (!(v > 0)) return double(NAN);
        g = Eigen::Vector2d(force / s, force * v / s);
        return v;
      },
      ev);
  c.alpha = f.p(0), c.beta = f.p(1);
  c.fitted = std::isfinite(c.alpha) && std::isfinite(c.beta) && c.alpha != 0 && c.beta != 0;
  c.chi2 = f.chi2;
  c.ndof = c.n - 2;
  if (!c.fitted) {
    c.status = "not fitted: the least-squares problem is singular";
    return c;
  }
  // The asymptotes F = B V^2 (B = 1 / alpha) and F = A V (A = 1 / beta), propagated.
  const double sa = std::sqrt(f.cov(0, 0)), sb = std::sqrt(f.cov(1, 1)), cab = f.cov(0, 1);
  c.B = 1.0 / c.alpha, c.A = 1.0 / c.beta;
  c.B_err = sa * c.B * c.B, c.A_err = sb * c.A * c.A;
  c.cov_AB = cab * c.A * c.A * c.B * c.B;
  const auto [vmin, vmax] = std::minmax_element(V.begin(), V.end());
  if (c.B <= 0) {
    c.status = fmt::format("meaningless: B = 1 / alpha = {} <= 0, no V^2 regime at low V", num(c.B));
  } else if (c.A <= 0) {
    c.status = fmt::format("meaningless: A = 1 / beta = {} <= 0, no linear regime at high V", num(c.A));
  } else {
    c.meaningful = true;
    c.V_c = c.A / c.B;
    const double rel2 = c.A_err * c.A_err / (c.A * c.A) + c.B_err * c.B_err / (c.B * c.B) -
                        2 * c.cov_AB / (c.A * c.B);
    c.V_c_err = c.V_c * std::sqrt(std::max(rel2, 0.0));
    if (c.V_c < *vmin || c.V_c > *vmax)
      c.status = fmt::format("extrapolated: V_c outside the measured range [{}, {}]", num(*vmin),
                             num(*vmax));
    else if (c.V_c_err > c.V_c)
      c.status = "poorly determined: V_c_err > V_c";
    else
      c.status = "ok";
  }
  c.status += fit_quality(c.chi2, c.ndof);
  if (!f.converged) c.status += "; the iteration did not converge";
  return c;
}

LogFit fit_log_law(const std::vector<double>& V, const std::vector<double>& V_err,
                   const std::vector<double>& F, double V_min, double V_max, double c) {
  LogFit L;
  L.V_min = V_min, L.V_max = V_max, L.c = c;
  std::vector<double> v, s, f;
  for (std::size_t i = 0; i < V.size(); ++i)
    if (V[i] >= V_min && V[i] <= V_max) v.push_back(V[i]), s.push_back(V_err[i]), f.push_back(F[i]);
  L.n = int(v.size());
  if (L.n < 2) {
    L.status =
        fmt::format("not fitted: {} point{} in the window (needs 2)", L.n, L.n == 1 ? "" : "s");
    return L;
  }
  if (const long i = bad_error(v, s); i >= 0) {
    L.status = fmt::format("not fitted: V_err = {} at V = {} cannot weight the fit",
                           s[std::size_t(i)], v[std::size_t(i)]);
    return L;
  }
  std::vector<double> slope0(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    slope0[i] = 1.0 / v[i];  // b / V with b unknown (it cancels)
  const Lsq ev = effective_variance_fit(
      v, s, f, [](double x) { return Eigen::Vector2d(1.0, std::log(x)); },
      [](double x) { return Eigen::Vector2d(0.0, 1.0 / x); }, slope0);
  // The speed at force F: v = exp((F - A) / b); dv/dA = -v / b, dv/dB = -v (F - A) / b^2.
  const Lsq r = refine_in_V(
      v, s, f,
      [](double force, const Eigen::Vector2d& p, Eigen::Vector2d& g) {
        const double u = (force - p(0)) / p(1);
        const double speed = std::exp(u);
        g = Eigen::Vector2d(-speed / p(1), -speed * u / p(1));
        return speed;
      },
      ev);
  L.fitted = std::isfinite(r.p(0)) && std::isfinite(r.p(1));
  L.A = r.p(0), L.b = r.p(1);
  L.A_err = std::sqrt(r.cov(0, 0)), L.b_err = std::sqrt(r.cov(1, 1)), L.cov_Ab = r.cov(0, 1);
  L.chi2 = r.chi2;
  L.ndof = L.n - 2;
  const double lc = std::log(c);
  L.a = L.A - L.b * lc;
  L.a_err =
      std::sqrt(std::max(L.A_err * L.A_err + lc * lc * L.b_err * L.b_err - 2 * lc * L.cov_Ab, 0.0));
  if (!L.fitted)
    L.status = "not fitted: the least-squares problem is singular";
  else if (L.n == 2)
    L.status = "exact: 2 points, nothing checks the law";
  else
    L.status = "ok";
  if (L.fitted && L.b <= 0) L.status += "; b <= 0: F does not grow with V here";
  if (L.fitted) L.status += fit_quality(L.chi2, L.ndof);
  if (!r.converged) L.status += "; the iteration did not converge";
  return L;
}

std::vector<CurveFit> fit_curves(const DragTable& t, const FitOptions& opt) {
  std::vector<CurveFit> out;
  for (DragCurve& c : drag_curves(t)) {
    CurveFit f;
    f.exponent = local_exponent(c.V, c.V_err, c.F);
    f.crossover = fit_crossover(c.V, c.V_err, c.F);
    f.log = fit_log_law(c.V, c.V_err, c.F, opt.log_V_min, opt.log_V_max, opt.log_c);
    std::vector<double> Fn;
    for (double F : c.F) Fn.push_back(normalised_drag(F, c.D, c.phi));
    f.log_normalised = fit_log_law(c.V, c.V_err, Fn, opt.log_V_min, opt.log_V_max, opt.log_c);
    f.curve = std::move(c);
    out.push_back(std::move(f));
  }
  return out;
}

void write_fits(hid_t file, const std::vector<CurveFit>& fits) {
  h5::Handle top = h5::create_group(file, "fits");
  h5::set_attr(
      top, "method",
      std::string(
          "weighted least squares, errors on V only, effective variance "
          "sigma_F = |dF/dV| V_err iterated; covariance from V_err, not scaled by chi2/ndof. "
          "local_exponent: centred differences of ln F vs ln V (one-sided at the ends); "
          "crossover: F = V^2 / (alpha + beta V) (B V^2 at low V, A V at high V), V_c = A / B; log law: F = A + b ln V over "
          "[log_V_min, log_V_max]"));
  h5::set_attr(top, "log_note", std::string(kLogNote));
  for (const CurveFit& f : fits) {
    h5::Handle g = h5::create_group(top, f.curve.name);
    std::vector<std::int64_t> rows(f.curve.rows.begin(), f.curve.rows.end());
    h5::write(g, "rows", rows, false);
    h5::write(g, "V", f.curve.V, false);
    h5::write(g, "F", f.curve.F, false);
    h5::write(g, "local_exponent", f.exponent.value, false);
    h5::write(g, "local_exponent_err", f.exponent.error, false);
    h5::set_attr(g, "phi", f.curve.phi);
    h5::set_attr(g, "D", f.curve.D);
    h5::set_attr(g, "k", f.curve.k);
    h5::set_attr(g, "zeta", f.curve.zeta);
    const CrossoverFit& c = f.crossover;
    h5::set_attr(g, "crossover_V", c.V_c);
    h5::set_attr(g, "crossover_V_err", c.V_c_err);
    h5::set_attr(g, "crossover_A", c.A);
    h5::set_attr(g, "crossover_A_err", c.A_err);
    h5::set_attr(g, "crossover_B", c.B);
    h5::set_attr(g, "crossover_B_err", c.B_err);
    h5::set_attr(g, "crossover_cov_AB", c.cov_AB);
    h5::set_attr(g, "crossover_chi2", c.chi2);
    h5::set_attr(g, "crossover_ndof", std::int64_t(c.ndof));
    h5::set_attr(g, "crossover_status", c.status);
    h5::set_attr(g, "crossover_form", std::string("F = V^2 / (alpha + beta V): B V^2 at low V, A V at "
                                                  "high V, B = 1 / alpha, A = 1 / beta, V_c = A / B"));
    for (const auto& [prefix, L] : {std::pair<std::string, const LogFit&>{"log_", f.log},
                                    std::pair<std::string, const LogFit&>{"log_norm_", f.log_normalised}}) {
      h5::set_attr(g, prefix + "A", L.A);
      h5::set_attr(g, prefix + "A_err", L.A_err);
      h5::set_attr(g, prefix + "b", L.b);
      h5::set_attr(g, prefix + "b_err", L.b_err);
      h5::set_attr(g, prefix + "cov_Ab", L.cov_Ab);
      h5::set_attr(g, prefix + "a_at_c", L.a);
      h5::set_attr(g, prefix + "a_at_c_err", L.a_err);
      h5::set_attr(g, prefix + "c", L.c);
      h5::set_attr(g, prefix + "V_min", L.V_min);
      h5::set_attr(g, prefix + "V_max", L.V_max);
      h5::set_attr(g, prefix + "n", std::int64_t(L.n));
      h5::set_attr(g, prefix + "chi2", L.chi2);
      h5::set_attr(g, prefix + "ndof", std::int64_t(L.ndof));
      h5::set_attr(g, prefix + "status", L.status);
    }
    h5::set_attr(g, "log_norm_reading", std::string("the same law with F the normalised drag F_ex / (m_r (D + 1)^2 phi)"));
    h5::set_attr(g, "log_note", std::string(kLogNote));
  }
}

std::string fits_text(const std::vector<CurveFit>& fits) {
  std::string o;
  auto chi = [](double chi2, int ndof) {
    return ndof > 0 ? fmt::format("chi2/ndof = {:.3g}/{}", chi2, ndof) : std::string("ndof = 0");
  };
  for (const CurveFit& f : fits) {
    const DragCurve& c = f.curve;
    o += fmt::format("\ncurve {}: phi = {}, D = {}, k = {}, zeta = {}, {} point{}\n", c.name, c.phi,
                     c.D, c.k, c.zeta, c.rows.size(), c.rows.size() == 1 ? "" : "s");
    o += "  local exponent d ln F / d ln V:";
    for (std::size_t i = 0; i < c.rows.size(); ++i)
      o += fmt::format("{}V = {:.4g}: {:.3f} +- {:.2g}", i ? ", " : " ", c.V[i],
                       f.exponent.value[i], f.exponent.error[i]);
    o += "\n";
    const CrossoverFit& x = f.crossover;
    o += "  F = V^2 / (1/B + V/A): ";
    if (x.fitted)
      o += fmt::format(
          "A = {} +- {:.2g}, B = {} +- {:.2g}, {}; crossover V_c = A/B = {} +- {:.2g} [{}]\n",
          num(x.A), x.A_err, num(x.B), x.B_err, chi(x.chi2, x.ndof), num(x.V_c), x.V_c_err,
          x.status);
    else
      o += "[" + x.status + "]\n";
    for (const auto& [what, L] : {std::pair<const char*, const LogFit&>{"F_ex", f.log},
                                  std::pair<const char*, const LogFit&>{"F_ex / (m_r (D+1)^2 phi)", f.log_normalised}}) {
      o += fmt::format("  {} = A + b ln V over {:.4g} <= V <= {:.4g} ({} point{}): ", what, L.V_min,
                       L.V_max, L.n, L.n == 1 ? "" : "s");
      if (L.fitted)
        o += fmt::format(
            "A = {} +- {:.2g}, b = {} +- {:.2g}, cov(A, b) = {:.3g}, {} [{}]\n"
            "    a = A - b ln c = {} +- {:.2g} at the fixed c = {} (a and c are not separately "
            "identifiable: only a + b ln c is)\n",
            num(L.A), L.A_err, num(L.b), L.b_err, L.cov_Ab, chi(L.chi2, L.ndof), L.status, num(L.a),
            L.a_err, L.c);
      else
        o += "[" + L.status + "]\n";
    }
  }
  return o;
}

}  // namespace gd
