// The fits along a drag curve (src/analysis/drag_fit.hpp) on synthetic data with planted
// parameters: F is set exactly, V is "measured" with Gaussian noise of known sigma. The
// fits must recover the parameters within their errors, and the errors must be right:
// over many replicates the spread of the estimates matches the reported errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/drag_fit.hpp"
#include "setup/rng.hpp"

namespace gd {
namespace {

std::vector<double> logspace(double lo, double hi, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = std::pow(10.0, lo + (hi - lo) * i / (n - 1));
  return v;
}

struct Stats {
  double mean = 0, sd = 0;
};
Stats stats(const std::vector<double>& x) {
  Stats s;
  for (double v : x) s.mean += v;
  s.mean /= double(x.size());
  for (double v : x) s.sd += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(s.sd / double(x.size() - 1));
  return s;
}
double mean_of(const std::vector<double>& x) { return stats(x).mean; }

TEST(LocalExponent, OfAPurePowerLawIsItsExponentAtEveryPointInAnyOrder) {
  std::vector<double> V = logspace(-3, 0, 9);
  std::reverse(V.begin(), V.end());
  std::swap(V[2], V[6]);
  for (double p : {1.0, 1.7, 2.0}) {
    std::vector<double> F, err(V.size(), 0.0);
    for (double v : V) F.push_back(3.0 * std::pow(v, p));
    const LocalExponent e = local_exponent(V, err, F);
    ASSERT_EQ(e.value.size(), V.size());
    for (std::size_t i = 0; i < V.size(); ++i) {
      EXPECT_NEAR(e.value[i], p, 1e-12) << "V = " << V[i];
      EXPECT_EQ(e.error[i], 0.0);
    }
  }
}

TEST(LocalExponent, ErrorFollowsFromTheTwoPointsUsed) {
  // Three points of F = V^2; the middle one uses its neighbours, the ends one-sided.
  const std::vector<double> V{0.01, 0.02, 0.04}, err{0.001, 0.001, 0.002};
  const std::vector<double> F{1e-4, 4e-4, 16e-4};
  const LocalExponent e = local_exponent(V, err, F);
  const double s01 = 2.0 / std::log(2.0) * std::hypot(0.1, 0.05);
  const double s02 = 2.0 / std::log(4.0) * std::hypot(0.1, 0.05);
  const double s12 = 2.0 / std::log(2.0) * std::hypot(0.05, 0.05);
  EXPECT_NEAR(e.error[0], s01, 1e-12);
  EXPECT_NEAR(e.error[1], s02, 1e-12);
  EXPECT_NEAR(e.error[2], s12, 1e-12);
  // V <= 0 or a single point: undefined.
  EXPECT_TRUE(std::isnan(local_exponent({0.0, 0.1}, {0.01, 0.01}, {1, 2}).value[0]));
  EXPECT_TRUE(std::isnan(local_exponent({0.1}, {0.01}, {1}).value[0]));
}

// The paper's shape: F = V^2 / (1 / B + V / A), B V^2 at low V and A V at high V.
double crossover_law(double A, double B, double V) { return V * V / (1.0 / B + V / A); }

TEST(CrossoverFit, RecoversPlantedAandBWithTheRightErrors) {
  const double A = 0.5, B = 2.0;  // V_c = 0.25
  const std::vector<double> Vtrue = logspace(-2, 0.3, 12);
  std::vector<double> F, sigma;
  for (double v : Vtrue) F.push_back(crossover_law(A, B, v)), sigma.push_back(0.03 * v);
  Rng rng(11);
  std::vector<double> a, b, vc, a_err, b_err, vc_err, pull_a;
  const int R = 500;
  for (int r = 0; r < R; ++r) {
    std::vector<double> V(Vtrue.size());
    for (std::size_t i = 0; i < V.size(); ++i) V[i] = Vtrue[i] + sigma[i] * rng.gaussian();
    const CrossoverFit f = fit_crossover(V, sigma, F);
    ASSERT_TRUE(f.fitted && f.meaningful) << f.status;
    a.push_back(f.A), b.push_back(f.B), vc.push_back(f.V_c);
    a_err.push_back(f.A_err), b_err.push_back(f.B_err), vc_err.push_back(f.V_c_err);
    if (r == 0) {
      EXPECT_EQ(f.status, "ok");
      EXPECT_EQ(f.ndof, 10);
      EXPECT_LT(std::abs(f.A - A), 3 * f.A_err);
      EXPECT_LT(std::abs(f.B - B), 3 * f.B_err);
      EXPECT_LT(std::abs(f.V_c - A / B), 3 * f.V_c_err);
      std::printf(
          "one replicate: A = %.5f +- %.5f (planted %.3f), B = %.5f +- %.5f (planted %.3f), "
          "V_c = %.5f +- %.5f (planted %.3f), chi2/ndof = %.2f/%d\n",
          f.A, f.A_err, A, f.B, f.B_err, B, f.V_c, f.V_c_err, A / B, f.chi2, f.ndof);
    }
  }
  const Stats sa = stats(a), sb = stats(b), sv = stats(vc);
  std::printf(
      "%d replicates: A %.5f, spread %.5f vs error %.5f; B %.5f, spread %.5f vs error %.5f; "
      "V_c %.5f, spread %.5f vs error %.5f\n",
      R, sa.mean, sa.sd, mean_of(a_err), sb.mean, sb.sd, mean_of(b_err), sv.mean, sv.sd,
      mean_of(vc_err));
  // Unbiased to well within one error (the mean of R replicates is known to sd / sqrt(R)).
  EXPECT_LT(std::abs(sa.mean - A), 4 * sa.sd / std::sqrt(R) + 0.05 * sa.sd);
  EXPECT_LT(std::abs(sb.mean - B), 4 * sb.sd / std::sqrt(R) + 0.05 * sb.sd);
  EXPECT_NEAR(sa.sd / mean_of(a_err), 1.0, 0.2);
  EXPECT_NEAR(sb.sd / mean_of(b_err), 1.0, 0.2);
  EXPECT_NEAR(sv.sd / mean_of(vc_err), 1.0, 0.2);
}

// The paper's case phi 0.60, D 5 on the force grid of runs/sweeps/fig2.yaml: the
// collision model's B = (1 + e) m_r (D + 1)^2 phi (e = 0.80) below the crossover, the
// linear law's A = zeta / (1 - e) m_r (D + 1)^2 phi above it, V_c = A / B = 0.28, V with
// 3% errors. The fit must find V_c within its error and to better than 30%, and the
// local exponent must fall through 1.5 where the fit puts V_c.
TEST(CrossoverFit, FindsThePapersShapeOnTheFigure2ForceGrid) {
  const double e = 0.80, mr = 125.0 / 126.0, norm = mr * 36.0 * 0.6;
  const double B = (1 + e) * norm, A = 0.1 / (1 - e) * norm;
  const std::vector<double> Fnorm{0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0};
  std::vector<double> F, V, sigma;
  Rng rng(5);
  for (double fn : Fnorm) {
    const double f = fn * norm;
    // Invert the law: V^2 - (f / A) V - f / B = 0.
    const double v = 0.5 * (f / A + std::sqrt(f * f / (A * A) + 4 * f / B));
    ASSERT_NEAR(crossover_law(A, B, v), f, 1e-12 * f);
    F.push_back(f);
    sigma.push_back(0.03 * v);
    V.push_back(v + sigma.back() * rng.gaussian());
  }
  const CrossoverFit c = fit_crossover(V, sigma, F);
  ASSERT_TRUE(c.meaningful) << c.status;
  std::printf("V_c = %.4f +- %.4f (planted %.4f), chi2/ndof %.2f/%d\n", c.V_c, c.V_c_err, A / B,
              c.chi2, c.ndof);
  EXPECT_LT(std::abs(c.V_c - A / B), 3 * c.V_c_err);
  EXPECT_LT(c.V_c_err, 0.3 * c.V_c);
  const LocalExponent x = local_exponent(V, sigma, F);
  for (std::size_t i = 0; i < V.size(); ++i) {
    if (V[i] < 0.3 * c.V_c) {
      EXPECT_GT(x.value[i], 1.6) << V[i];
    }
    if (V[i] > 3 * c.V_c) {
      EXPECT_LT(x.value[i], 1.4) << V[i];
    }
  }
  EXPECT_LT(c.chi2, c.ndof + 4 * std::sqrt(2.0 * c.ndof));
}

TEST(CrossoverFit, SaysWhenTheFitIsMeaningless) {
  const std::vector<double> V = logspace(-2, 0, 6);
  std::vector<double> err, noquad, nolin;
  for (double v : V) {
    err.push_back(0.01 * v);
    nolin.push_back(v * v / (1.0 - 0.3 * v));    // beta < 0: no linear regime
    noquad.push_back(v * v / (-0.002 + v));      // alpha < 0: no V^2 regime
  }
  const CrossoverFit c = fit_crossover(V, err, nolin);
  EXPECT_TRUE(c.fitted);
  EXPECT_FALSE(c.meaningful);
  EXPECT_TRUE(std::isnan(c.V_c));
  EXPECT_NE(c.status.find("A = 1 / beta"), std::string::npos) << c.status;
  EXPECT_NEAR(c.beta, -0.3, 1e-9);
  const CrossoverFit q = fit_crossover(V, err, noquad);
  EXPECT_FALSE(q.meaningful);
  EXPECT_NE(q.status.find("B = 1 / alpha"), std::string::npos) << q.status;
  EXPECT_NEAR(q.alpha, -0.002, 1e-12);
  // V_c = 10 beyond the data (V <= 1): extrapolated.
  std::vector<double> far;
  for (double v : V) far.push_back(crossover_law(1.0, 0.1, v));
  const CrossoverFit x = fit_crossover(V, err, far);
  EXPECT_TRUE(x.meaningful);
  EXPECT_NEAR(x.V_c, 10.0, 1e-6);
  EXPECT_NE(x.status.find("extrapolated"), std::string::npos) << x.status;
  // Too few points, or an error that cannot weight a point.
  EXPECT_FALSE(fit_crossover({0.1, 0.2}, {0.01, 0.01}, {1, 2}).fitted);
  std::vector<double> zero = err;
  zero[2] = 0;
  EXPECT_FALSE(fit_crossover(V, zero, far).fitted);
}

TEST(LogLawFit, RecoversPlantedAandBWithTheRightErrorsAndTheirCovariance) {
  // The paper's law F = a + b ln(c V), a = 0.021, b = 0.0020, c = 0.80: A = a + b ln c.
  const double a = 0.021, b = 0.0020, c = 0.80, A = a + b * std::log(c);
  const double lo = std::pow(10.0, -2.5), hi = std::pow(10.0, -1.5);
  std::vector<double> Vtrue = logspace(-2.4, -1.6, 8), F;
  for (double v : Vtrue) F.push_back(A + b * std::log(v));
  // Points outside the window, off the law: they must be left out.
  Vtrue.push_back(1e-4), F.push_back(1e-3);
  Vtrue.push_back(0.3), F.push_back(0.5);
  std::vector<double> sigma;
  for (double v : Vtrue) sigma.push_back(0.05 * v);
  Rng rng(5);
  std::vector<double> As, bs, as, A_err, b_err, a_err, cov;
  const int R = 500;
  for (int r = 0; r < R; ++r) {
    std::vector<double> V(Vtrue.size());
    for (std::size_t i = 0; i < V.size(); ++i) V[i] = Vtrue[i] + sigma[i] * rng.gaussian();
    const LogFit f = fit_log_law(V, sigma, F, lo, hi, c);
    ASSERT_TRUE(f.fitted) << f.status;
    ASSERT_EQ(f.n, 8);
    As.push_back(f.A), bs.push_back(f.b), as.push_back(f.a);
    A_err.push_back(f.A_err), b_err.push_back(f.b_err), a_err.push_back(f.a_err),
        cov.push_back(f.cov_Ab);
    if (r == 0) {
      EXPECT_EQ(f.status, "ok");
      EXPECT_LT(std::abs(f.A - A), 3 * f.A_err);
      EXPECT_LT(std::abs(f.b - b), 3 * f.b_err);
      EXPECT_LT(std::abs(f.a - a), 3 * f.a_err);
      std::printf(
          "one replicate: A = %.6f +- %.6f (planted %.6f), b = %.6f +- %.6f (planted %.4f), "
          "a at c = 0.8: %.6f +- %.6f (planted %.3f), chi2/ndof = %.2f/%d\n",
          f.A, f.A_err, A, f.b, f.b_err, b, f.a, f.a_err, a, f.chi2, f.ndof);
      // a and c are degenerate: another c changes a by b ln(c / c') and nothing else.
      const LogFit g = fit_log_law(V, sigma, F, lo, hi, 1.6);
      EXPECT_EQ(g.A, f.A);
      EXPECT_EQ(g.b, f.b);
      EXPECT_NEAR(g.a, f.a - f.b * std::log(2.0), 1e-15);
    }
  }
  const Stats sA = stats(As), sb = stats(bs), sa = stats(as);
  double c_emp = 0;
  for (int r = 0; r < R; ++r) c_emp += (As[r] - sA.mean) * (bs[r] - sb.mean);
  c_emp /= R - 1;
  std::printf(
      "%d replicates: A %.6f, spread %.6f vs error %.6f; b %.6f, spread %.6f vs error %.6f; "
      "a %.6f, spread %.6f vs error %.6f; corr(A, b) %.4f vs reported %.4f\n",
      R, sA.mean, sA.sd, mean_of(A_err), sb.mean, sb.sd, mean_of(b_err), sa.mean, sa.sd,
      mean_of(a_err), c_emp / (sA.sd * sb.sd), mean_of(cov) / (mean_of(A_err) * mean_of(b_err)));
  EXPECT_LT(std::abs(sA.mean - A), 4 * sA.sd / std::sqrt(R) + 0.05 * sA.sd);
  EXPECT_LT(std::abs(sb.mean - b), 4 * sb.sd / std::sqrt(R) + 0.05 * sb.sd);
  EXPECT_LT(std::abs(sa.mean - a), 4 * sa.sd / std::sqrt(R) + 0.05 * sa.sd);
  EXPECT_NEAR(sA.sd / mean_of(A_err), 1.0, 0.2);
  EXPECT_NEAR(sb.sd / mean_of(b_err), 1.0, 0.2);
  EXPECT_NEAR(sa.sd / mean_of(a_err), 1.0, 0.2);
  EXPECT_NEAR(c_emp / mean_of(cov), 1.0, 0.2);
}

TEST(LogLawFit, NeedsTwoPointsInTheWindow) {
  const LogFit f = fit_log_law({1e-4, 0.02, 0.5}, {1e-5, 1e-3, 1e-2}, {1, 2, 3}, 1e-3, 0.1, 0.8);
  EXPECT_FALSE(f.fitted);
  EXPECT_EQ(f.n, 1);
  const LogFit g = fit_log_law({0.01, 0.02}, {1e-3, 1e-3}, {1, 2}, 1e-3, 0.1, 0.8);
  EXPECT_TRUE(g.fitted);
  EXPECT_NEAR(g.b, 1.0 / std::log(2.0), 1e-12);
  EXPECT_NE(g.status.find("exact"), std::string::npos);
  // A power law F = V^2 is no log law at 1% errors: said so.
  const std::vector<double> V = logspace(-2.5, -1.5, 6);
  std::vector<double> F, err;
  for (double v : V) F.push_back(v * v), err.push_back(0.01 * v);
  const LogFit p = fit_log_law(V, err, F, 1e-3, 0.1, 0.8);
  EXPECT_TRUE(p.fitted);
  EXPECT_NE(p.status.find("poor fit"), std::string::npos) << p.status;
}

}  // namespace
}  // namespace gd
