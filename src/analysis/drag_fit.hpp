// src/analysis/drag_fit.hpp: fits along each (phi, D) curve F(V) of a drag table: the
// local exponent, the crossover between the V^2 and V regimes, and the logarithmic law.
// Owns the fitting (Eigen, in the .cpp), the /fits groups of the table's HDF5 file and
// their text form.
//
// The data: F = F_ex is set exactly, V is measured with error V_err (the table's), so
// the noise is in the abscissa of F(V). Each law is linear in its parameters,
// F = p0 g0(V) + p1 g1(V), and is first fitted by weighted least squares with the
// weights propagated from V_err by the effective variance (Orear, Am. J. Phys. 50, 912,
// 1982): sigma_F,i = |dF/dV(V_i)| V_err,i, recomputed from the current parameters until
// they stop changing. That estimate carries the errors-in-variables bias (regression
// dilution, of relative size V_err^2 / spread(V)^2: a quarter of an error bar for the
// paper's log window at 5% errors), so it is then refined, from there, to the least
// squares of what was measured: sum_i (V_i - v(F_i; p))^2 / V_err,i^2, with v(F; p) the
// law solved for the speed at the set force (Levenberg-Marquardt). The two agree to
// first order in V_err. The covariance is (J^T W J)^-1 at the solution, from the stated
// V_err alone (not scaled by chi^2 / ndof, which is reported beside it: much above
// ndof, the law or the errors are wrong; the status then says "poor fit" when
// chi^2 > ndof + 4 sqrt(2 ndof)).
//
// - Local exponent d ln F / d ln V, the curve sorted by V: the centred difference
//   (ln F_{i+1} - ln F_{i-1}) / (ln V_{i+1} - ln V_{i-1}) inside, one-sided at the two
//   ends; exact for a power law. Its error from the V_err of the two points used,
//   sigma(ln V) = V_err / V. NaN where V or F <= 0 or two V coincide.
// - Crossover, the paper's shape (quadratic at low V, linear at high V, phi <= 0.60):
//   F = V^2 / (alpha + beta V) over every point, i.e. 1 / F = alpha / V^2 + beta / V, the
//   two regimes added like resistances in series. Its asymptotes are F = B V^2 at low V
//   (B = 1 / alpha) and F = A V at high V (A = 1 / beta); they meet at V_c = A / B =
//   alpha / beta, where the local exponent is 1.5 and F is half of either. sigma^2(V_c) =
//   V_c^2 (s_A^2 / A^2 + s_B^2 / B^2 - 2 cov_AB / (A B)). Meaningless when B <= 0 (no V^2
//   regime) or A <= 0 (no linear regime); extrapolated when V_c lies outside the measured
//   range. Needs 3 points.
// - Logarithmic law F = a + b ln(c V) over a window of V (default the paper's
//   10^-2.5 <= V <= 10^-1.5). a and c are not separately identifiable: the law is
//   (a + b ln c) + b ln V. So F = A + b ln V is fitted, A and b reported with their
//   covariance, and a = A - b ln c given for a c the user fixes (default the paper's
//   c = 0.80), with sigma^2(a) = s_A^2 + ln^2 c s_b^2 - 2 ln c cov_Ab. Needs 2 points in
//   the window (with 2 it is exact and chi^2 says nothing).
#pragma once
#include <hdf5.h>

#include <cmath>
#include <string>
#include <vector>

#include "analysis/drag_table.hpp"

namespace gd {

// One curve of the table: its rows at one (phi, D) [and (k, zeta) when the table mixes
// contact laws], in table order (F_ex ascending).
struct DragCurve {
  std::string name;  // "phi0.6_D5" [+ "_k1_zeta0.1"]
  double phi = 0, D = 0, k = 0, zeta = 0;
  std::vector<std::size_t> rows;    // indices into DragTable::rows
  std::vector<double> V, V_err, F;  // of those rows
};
std::vector<DragCurve> drag_curves(const DragTable& t);

struct LocalExponent {
  std::vector<double> value, error;  // aligned with the input points
};
// Points in any order; they are sorted by V inside.
LocalExponent local_exponent(const std::vector<double>& V, const std::vector<double>& V_err,
                             const std::vector<double>& F);

struct CrossoverFit {
  bool fitted = false;      // A and B computed
  bool meaningful = false;  // A > 0 and B > 0: V_c exists
  std::string status;       // "ok", or why not / what to beware of
  int n = 0;
  double alpha = NAN, beta = NAN;  // 1 / F = alpha / V^2 + beta / V
  double A = NAN, A_err = NAN, B = NAN, B_err = NAN, cov_AB = NAN;  // F -> A V, F -> B V^2
  double V_c = NAN, V_c_err = NAN;
  double chi2 = NAN;
  int ndof = 0;
};
CrossoverFit fit_crossover(const std::vector<double>& V, const std::vector<double>& V_err,
                           const std::vector<double>& F);

struct LogFit {
  bool fitted = false;
  std::string status;
  double V_min = 0, V_max = 0;  // the window
  int n = 0;                    // points in it
  double A = NAN, A_err = NAN, b = NAN, b_err = NAN, cov_Ab = NAN;
  double c = NAN, a = NAN, a_err = NAN;  // a = A - b ln c at the fixed c
  double chi2 = NAN;
  int ndof = 0;
};
LogFit fit_log_law(const std::vector<double>& V, const std::vector<double>& V_err,
                   const std::vector<double>& F, double V_min, double V_max, double c);

struct FitOptions {
  double log_V_min = std::pow(10.0, -2.5), log_V_max = std::pow(10.0, -1.5);  // the paper's window
  double log_c = 0.80;                                                        // the paper's c
};

struct CurveFit {
  DragCurve curve;
  LocalExponent exponent;  // aligned with curve.rows
  CrossoverFit crossover;
  LogFit log;             // F = F_ex, the raw force (the paper's text)
  LogFit log_normalised;  // F = F_ex / (m_r (D + 1)^2 phi), the axis of its Fig. 3
};
std::vector<CurveFit> fit_curves(const DragTable& t, const FitOptions& opt = {});

// /fits/<curve name>/{rows, V, F, local_exponent, local_exponent_err} and the fits as
// attributes: crossover_{V, V_err, A, A_err, B, B_err, cov_AB, chi2, ndof, status},
// log_{A, A_err, b, b_err, cov_Ab, a_at_c, a_at_c_err, c, V_min, V_max, n, chi2, ndof,
// status, note}, and the same as log_norm_* for the normalised drag.
void write_fits(hid_t file, const std::vector<CurveFit>& fits);
std::string fits_text(const std::vector<CurveFit>& fits);

}  // namespace gd
