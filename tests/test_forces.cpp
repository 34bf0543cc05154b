// Every force strategy, with the wall and the intruder, against a plain O(N^2)
// double-precision loop that writes the law of SPEC.md out again.
//
// Tolerance: each force component is a sum of terms of both signs, so its rounding
// error scales with the sum of the magnitudes of its terms, not with the result (which
// may cancel to near zero). We require |f - f_ref| <= 1e-12 * sum_j |f_ij|: a few
// hundred ulps of the largest term, far above rounding (about 1e-15) and far below
// any error in the law (which would be of order one).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support.hpp"

namespace gd {
namespace {

struct Reference {
  std::vector<double> fx, fy, fz, scale;  // by grain id (index id - 1)
  double ix = 0, iy = 0, iz = 0, iscale = 0;
};

Reference reference_forces(const EngineParams& p, const Grains& g, const Intruder& in) {
  const std::size_t n = g.size();
  const double k = p.law.k, zeta = p.law.zeta, R = p.cylinder.radius, L = p.cylinder.length;
  Reference r;
  r.fx.assign(n, 0), r.fy.assign(n, 0), r.fz.assign(n, 0), r.scale.assign(n, 0);
  auto add = [&](std::size_t i, double fx, double fy, double fz) {
    const int a = g.id[i] - 1;
    r.fx[a] += fx, r.fy[a] += fy, r.fz[a] += fz;
    r.scale[a] += std::sqrt(fx * fx + fy * fy + fz * fz);
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double dx = g.x[i] - g.x[j];
      dx -= L * std::round(dx / L);
      const double dy = g.y[i] - g.y[j], dz = g.z[i] - g.z[j];
      const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double delta = 1.0 - dist;
      if (delta <= 0) continue;
      const double nx = dx / dist, ny = dy / dist, nz = dz / dist;
      const double vn = (g.vx[i] - g.vx[j]) * nx + (g.vy[i] - g.vy[j]) * ny + (g.vz[i] - g.vz[j]) * nz;
      const double f = k * delta - zeta * vn;
      add(i, f * nx, f * ny, f * nz);
      add(j, -f * nx, -f * ny, -f * nz);
    }
  for (std::size_t i = 0; i < n; ++i) {  // wall
    const double rho = std::hypot(g.y[i], g.z[i]);
    const double delta = rho + 0.5 - R;
    if (delta <= 0) continue;
    const double ny = -g.y[i] / rho, nz = -g.z[i] / rho;
    const double f = k * delta - zeta * (g.vy[i] * ny + g.vz[i] * nz);
    add(i, 0, f * ny, f * nz);
  }
  r.ix = p.external_force;
  const double dij = 0.5 * (in.diameter + 1.0);
  for (std::size_t j = 0; j < n; ++j) {  // intruder
    double dx = in.x - g.x[j];
    dx -= L * std::round(dx / L);
    const double dy = in.y - g.y[j], dz = in.z - g.z[j];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double delta = dij - dist;
    if (delta <= 0) continue;
    const double nx = dx / dist, ny = dy / dist, nz = dz / dist;
    const double vn = (in.vx - g.vx[j]) * nx + (in.vy - g.vy[j]) * ny + (in.vz - g.vz[j]) * nz;
    const double f = k * delta - zeta * vn;
    r.ix += f * nx, r.iy += f * ny, r.iz += f * nz;
    r.iscale += std::abs(f);
    add(j, -f * nx, -f * ny, -f * nz);
  }
  return r;
}

class ForcesVsReference : public ::testing::TestWithParam<ForceStrategy> {};

TEST_P(ForcesVsReference, EveryGrainAndTheIntruder) {
  EngineParams p;
  p.cylinder = Cylinder{4.0, 10.0};
  p.law = ContactLaw{1.0, 0.3};
  p.external_force = 0.25;
  p.strategy = GetParam();
  Grains g = test::random_grains(p.cylinder, 650, 0.5, 11);
  // Grains pressed into the wall, one with its centre beyond the wall.
  for (int i = 0; i < 4; ++i) g.y[i] = p.cylinder.radius - 0.3 + 0.2 * i, g.z[i] = 0.1 * i;
  Intruder in = test::make_intruder(3.0, 0.4, 0.5, -0.3);  // straddles the periodic boundary
  in.vx = 0.2, in.vy = -0.1;
  System s(p, std::move(g), in);

  const Reference r = reference_forces(p, s.grains(), s.intruder());
  const Grains& sg = s.grains();
  int touched = 0;
  for (std::size_t i = 0; i < sg.size(); ++i) {
    const int a = sg.id[i] - 1;
    const double tol = 1e-12 * r.scale[a];
    EXPECT_NEAR(sg.fx[i], r.fx[a], tol) << "grain id " << sg.id[i];
    EXPECT_NEAR(sg.fy[i], r.fy[a], tol) << "grain id " << sg.id[i];
    EXPECT_NEAR(sg.fz[i], r.fz[a], tol) << "grain id " << sg.id[i];
    touched += r.scale[a] > 0;
  }
  EXPECT_GT(touched, 600);
  const double itol = 1e-12 * (r.iscale + std::abs(p.external_force));
  EXPECT_GT(s.intruder_near().size(), 20u);
  EXPECT_NEAR(s.intruder().fx, r.ix, itol);
  EXPECT_NEAR(s.intruder().fy, r.iy, itol);
  EXPECT_NEAR(s.intruder().fz, r.iz, itol);
}

INSTANTIATE_TEST_SUITE_P(Strategies, ForcesVsReference,
                         ::testing::Values(ForceStrategy::FullList, ForceStrategy::HalfListBuffers,
                                           ForceStrategy::HalfListStored),
                         [](const ::testing::TestParamInfo<ForceStrategy>& param) {
                           std::string n = strategy_name(param.param);
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(WallForce, SpringDashpotAgainstAnInfiniteMass) {
  // One grain overlapping the wall by delta, moving outward at speed u along the normal.
  EngineParams p;
  p.cylinder = Cylinder{5.0, 12.0};
  p.law = ContactLaw{2.0, 0.7};
  const double delta = 0.05, u = 0.3, angle = 0.6;
  const double rho = p.cylinder.radius - 0.5 + delta;
  Grains g = test::make_grains({{3.0, rho * std::cos(angle), rho * std::sin(angle),
                                 0.1, u * std::cos(angle), u * std::sin(angle)}});
  System s(p, std::move(g), test::make_intruder(1.0, 9.0));
  // Inward normal n = -(cos, sin); v . n = -u; f = (k delta - zeta (v . n)) n.
  const double f = p.law.k * delta + p.law.zeta * u;
  EXPECT_NEAR(s.grains().fy[0], -f * std::cos(angle), 1e-15);
  EXPECT_NEAR(s.grains().fz[0], -f * std::sin(angle), 1e-15);
  EXPECT_EQ(s.grains().fx[0], 0.0);  // smooth: no axial force
}

}  // namespace
}  // namespace gd
