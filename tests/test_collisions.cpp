// Two-body collisions against the damped oscillator of docs/MODEL.md: for reduced mass mu,
// w0 = sqrt(k / mu), g = zeta / (2 mu), contact time t_c = pi / sqrt(w0^2 - g^2) and
// restitution e = exp(-g t_c).
//
// Time step: the dashpot force jumps by zeta v at the start and the end of a contact,
// and velocity Verlet samples it once per step, so the impulse carries an error of
// order zeta v dt: first order in dt, and large relative to the rebound speed e v when
// e is small. Measured for zeta = 1 (e = 0.043): 2.0e-3 at dt = 1e-3, 1.3e-4 at
// dt = 1e-4, 4.6e-5 at dt = 1e-5. So zeta = 1 runs at dt = 1e-4; zeta = 0.1 (e = 0.8)
// passes at the production dt of 1e-3. Contact start and end are located by linear
// interpolation of the overlap between steps (contact-time error below 1e-6).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <functional>

#include "sim/models.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

struct Analytic {
  double contact_time, restitution;
};
Analytic damped_oscillator(double k, double zeta, double mu) {
  const double w0 = std::sqrt(k / mu), g = zeta / (2 * mu), w = std::sqrt(w0 * w0 - g * g);
  return {M_PI / w, std::exp(-g * M_PI / w)};
}

struct Measured {
  double contact_time = 0, restitution = 0;
};

// Steps until the contact is over; `overlap` and `closing` (normal approach speed)
// read the two bodies from the system.
Measured collide(System& s, const std::function<double(const System&)>& overlap,
                 const std::function<double(const System&)>& closing) {
  omp_set_num_threads(1);  // two bodies: threads would only add overhead
  const double dt = s.params().dt;
  const double v_in = closing(s);
  double prev = overlap(s), t_start = -1, t_end = -1;
  for (long k = 1; k < 100000000 && t_end < 0; ++k) {
    s.step();
    const double cur = overlap(s);
    const double t_cross = s.time() - dt + dt * prev / (prev - cur);
    if (t_start < 0 && prev <= 0 && cur > 0) t_start = t_cross;
    if (t_start >= 0 && prev > 0 && cur <= 0) t_end = t_cross;
    prev = cur;
  }
  s.advance(10);  // apart: velocities no longer change
  return {t_end - t_start, -closing(s) / v_in};
}

int slot_of(const System& s, int id) {
  for (std::size_t i = 0; i < s.grains().size(); ++i)
    if (s.grains().id[i] == id) return int(i);
  return -1;
}

void expect_relative(double measured, double expected, const char* what) {
  EXPECT_NEAR(measured / expected, 1.0, 1e-3) << what << ": measured " << measured
                                              << ", analytic " << expected;
}

class GrainGrain : public ::testing::TestWithParam<std::pair<double, double>> {};  // zeta, dt

TEST_P(GrainGrain, RestitutionAndContactTime) {
  const auto [zeta, dt] = GetParam();
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{3.0, 20.0};
  p.law = ContactLaw{1.0, zeta};
  p.dt = dt;
  const double v = 0.1;
  System s(p, test::make_grains({{4.0, 0, 0, v, 0, 0}, {5.01, 0, 0, -v, 0, 0}}),
           test::make_intruder(1.0, 14.0));
  auto dx = [](const System& sys) {
    const Grains& g = sys.grains();
    return g.x[slot_of(sys, 2)] - g.x[slot_of(sys, 1)];
  };
  auto closing = [](const System& sys) {
    const Grains& g = sys.grains();
    return g.vx[slot_of(sys, 1)] - g.vx[slot_of(sys, 2)];
  };
  const Measured m = collide(s, [&](const System& sys) { return 1.0 - dx(sys); }, closing);
  expect_relative(m.contact_time, contact_time(p.law, 0.5), "contact time");
  expect_relative(m.restitution, restitution(p.law, 0.5), "restitution");
}

// docs/MODEL.md: zeta = 0.1 gives e = 0.80, t_c = 2.23; zeta = 1.0 gives e = 0.043.
INSTANTIATE_TEST_SUITE_P(Zeta, GrainGrain,
                         ::testing::Values(std::make_pair(0.1, 1e-3), std::make_pair(1.0, 1e-4)));

// gd::restitution and gd::contact_time, the functions the drag models and the reports use,
// against the values docs/MODEL.md quotes and the closed form above, including the overdamped
// pair: zeta >= 2 sqrt(k mu) (1.414 for a grain pair) never rebounds.
TEST(SpecValues, ProductionFormulasAsQuoted) {
  const ContactLaw z01{1.0, 0.1}, z1{1.0, 1.0}, z10{1.0, 10.0};
  EXPECT_NEAR(restitution(z01, 0.5), 0.80, 0.005);
  EXPECT_NEAR(contact_time(z01, 0.5), 2.23, 0.005);
  EXPECT_NEAR(restitution(z1, 0.5), 0.043, 0.0005);
  EXPECT_NEAR(restitution(z01, 125.0 / 126.0), 0.85, 0.005);  // intruder-grain, D = 5
  for (double zeta : {0.1, 1.0, 1.4}) {
    for (double mu : {0.5, 8.0 / 9.0, 125.0 / 126.0}) {
      const Analytic a = damped_oscillator(1.0, zeta, mu);
      EXPECT_NEAR(restitution({1.0, zeta}, mu), a.restitution, 1e-14 + 1e-12 * a.restitution);
      EXPECT_NEAR(contact_time({1.0, zeta}, mu), a.contact_time, 1e-12 * a.contact_time);
    }
  }
  // k = 4, mu = 1/2: w0^2 = 8, g = zeta; zeta = 2 gives w = 2, t_c = pi / 2, e = exp(-pi).
  EXPECT_NEAR(contact_time({4.0, 2.0}, 0.5), M_PI / 2, 1e-14);
  EXPECT_NEAR(restitution({4.0, 2.0}, 0.5), std::exp(-M_PI), 1e-15);
  EXPECT_EQ(restitution(z10, 0.5), 0.0);
  EXPECT_TRUE(std::isinf(contact_time(z10, 0.5)));
  EXPECT_EQ(restitution({1.0, 1.5}, 0.5), 0.0);  // just past critical damping
  EXPECT_GT(restitution({1.0, 1.41}, 0.5), 0.0);  // just before it
}

TEST(IntruderGrain, RestitutionAndContactTimeForD5) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{6.0, 30.0};
  p.law = ContactLaw{1.0, 0.1};
  const double D = 5.0, dij = 0.5 * (D + 1.0);
  System s(p, test::make_grains({{10.0 + dij + 0.01, 0, 0, -0.1, 0, 0}}),
           test::make_intruder(D, 10.0));
  auto overlap = [&](const System& sys) { return dij - (sys.grains().x[0] - sys.intruder().x); };
  auto closing = [](const System& sys) { return sys.intruder().vx - sys.grains().vx[0]; };
  const Measured m = collide(s, overlap, closing);
  const double mu = D * D * D / (D * D * D + 1.0);
  expect_relative(m.contact_time, contact_time(p.law, mu), "contact time");
  expect_relative(m.restitution, restitution(p.law, mu), "restitution");
}

TEST(Wall, GrainBouncesAsOffAnInfiniteMass) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{3.0, 12.0};
  p.law = ContactLaw{1.0, 0.1};
  const double R = p.cylinder.radius;
  // Moving outward at 45 degrees in the y-z plane, with an axial velocity that the
  // smooth wall must leave alone.
  const double c = std::sqrt(0.5), rho0 = R - 0.5 - 0.01;
  System s(p, test::make_grains({{2.0, rho0 * c, rho0 * c, 0.03, 0.1 * c, 0.1 * c}}),
           test::make_intruder(1.0, 8.0));
  auto overlap = [R](const System& sys) {
    return std::hypot(sys.grains().y[0], sys.grains().z[0]) + 0.5 - R;
  };
  auto closing = [](const System& sys) {
    const Grains& g = sys.grains();
    return (g.vy[0] * g.y[0] + g.vz[0] * g.z[0]) / std::hypot(g.y[0], g.z[0]);
  };
  const Measured m = collide(s, overlap, closing);
  const Analytic a = damped_oscillator(1.0, 0.1, 1.0);
  expect_relative(m.contact_time, a.contact_time, "contact time");
  expect_relative(m.restitution, a.restitution, "restitution");
  EXPECT_EQ(s.grains().vx[0], 0.03);
}

}  // namespace
}  // namespace gd
