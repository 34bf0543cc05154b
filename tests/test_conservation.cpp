// Conservation laws in a dense periodic cylinder: energy without dissipation, and the
// axial momentum balance with a pulled intruder (the smooth wall exerts no axial force).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/observables.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

TEST(Conservation, EnergyWithoutDissipation) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 16.0};
  p.law = ContactLaw{1.0, 0.0};
  System s = test::relaxed_system(p, 0.62, 2.0, 0.2, 7);
  const double e0 = energies(s).total();
  ASSERT_GT(energies(s).kinetic, 0);
  // Velocity Verlet conserves a shadow energy: E oscillates by O((w dt)^2) around it and
  // does not drift. The drift is measured as the change in the mean energy between the
  // first and the last tenth of 1e5 steps, so the bounded oscillation does not count.
  const long steps = 100000, tenth = steps / 10, every = 100;
  double first = 0, last = 0, worst = 0;
  int nf = 0, nl = 0;
  for (long k = 0; k < steps; k += every) {
    s.advance(every);
    const double e = energies(s).total();
    worst = std::max(worst, std::abs(e - e0) / e0);
    if (k < tenth) first += e, ++nf;
    if (k >= steps - tenth) last += e, ++nl;
  }
  const double drift = std::abs(last / nl - first / nf) / e0;
  std::printf("energy: relative drift %.3e, largest excursion %.3e, %d contacts\n", drift,
              worst, grain_contacts(s));
  EXPECT_LT(drift, 1e-6);
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(grain_contacts(s), 100);
}

TEST(Conservation, AxialMomentumChangesByTheExternalImpulse) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 16.0};
  p.law = ContactLaw{1.0, 0.1};
  p.external_force = 0.05;
  System s = test::relaxed_system(p, 0.6, 2.0, 0.1, 9);
  const double p0 = momentum(s)[0];
  const long steps = 20000;
  s.advance(steps);
  const double impulse = p.external_force * s.time();
  // Pair forces are exactly antisymmetric; what is left is rounding in the velocity
  // updates: about sqrt(steps * N) * 1e-16 * |v|, below 1e-12 here.
  EXPECT_NEAR(momentum(s)[0] - p0, impulse, 1e-10) << "impulse " << impulse;
  EXPECT_GT(std::abs(s.intruder().vx), 0.0);
}

}  // namespace
}  // namespace gd
