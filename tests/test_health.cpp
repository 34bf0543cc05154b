// The full energy balance E(t) - E(0) = W_drive - D(t) against the reference loops, to the
// integrator's accuracy; and the run's check of src/sim/health.hpp: it holds, with the
// drive's work counted, at the time step the config allows, and a time step too large for
// the contacts breaks it before anything becomes non-finite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/health.hpp"
#include "sim/observables.hpp"
#include "reference.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

TEST(EnergyBalance, TheDrivesWorkIsTheOnlySource) {
  // An intruder alone with a grain far away, pulled by F: no contact, no dissipation,
  // so E(t) - E(0) = F (x(t) - x(0)) up to Verlet's error (exact here: constant force).
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{6.0, 40.0};
  p.external_force = 0.3;
  System s(p, test::make_grains({{30.0, 0, 0, 0, 0, 0}}), test::make_intruder(3.0, 5.0));
  const double e0 = energies(s).total(), x0 = s.intruder_unwrapped_x();
  const EnergyBalance balance(s);
  s.advance(4000);
  const double work = p.external_force * (s.intruder_unwrapped_x() - x0);
  EXPECT_GT(work, 1e-3);
  EXPECT_NEAR(energies(s).total() - e0, work, 1e-12 * work);
  EXPECT_EQ(balance.check(s), "");
}

// E(t) - E(0) - W_drive + D(t) on a driven dense packing, everything computed by the
// reference loops of tests/reference.hpp from the state after each step: E kinetic plus
// elastic, W the drive's work F_ex times the intruder's travel (less F_ex times the grains'
// centre's travel with the counterforce), D the trapezoidal integral of the dissipation
// rate sum zeta vn^2. Returns the largest |residual| over the run (checked every 0.01 time
// units), with D and W at its end.
struct Balance {
  double worst = 0, dissipated = 0, work = 0;
};
Balance energy_balance(bool counterforce, double dt, double duration) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{3.5, 12.0};
  p.external_force = 1.0;
  p.counterforce = counterforce;
  p.dt = dt;
  System s = test::relaxed_system(p, 0.62, 3.0, 0.05, 5);
  const double e0 = test::reference_energy(p, s.grains(), s.intruder());
  const double x0 = s.intruder_unwrapped_x(), c0 = grains_centre_of_mass(s).position[0];
  double rate = test::reference_dissipation_rate(p, s.grains(), s.intruder());
  Balance b;
  const long steps = std::lround(duration / dt);
  for (long n = 1; n <= steps; ++n) {
    s.step();
    const double next = test::reference_dissipation_rate(p, s.grains(), s.intruder());
    b.dissipated += 0.5 * dt * (rate + next);
    rate = next;
    double travel = s.intruder_unwrapped_x() - x0;
    if (counterforce) travel -= grains_centre_of_mass(s).position[0] - c0;
    b.work = p.external_force * travel;
    if (n % std::lround(0.01 / dt) != 0) continue;
    const double e = test::reference_energy(p, s.grains(), s.intruder());
    b.worst = std::max(b.worst, std::abs(e - e0 - b.work + b.dissipated));
  }
  return b;
}

// The residual is the integrator's error: velocity Verlet samples a dashpot force that
// switches on at a contact's start with a jump zeta vn, so each contact's dissipation is off
// by O(zeta vn^2 dt) and the balance converges at first order (measured: 4.4e-5 at dt 1e-3,
// 8.8e-5 at 2e-3, with D = 0.21 and W = 0.12 over 3 time units; 2.3e-5 at 5e-4 over 4). A dashpot, spring or drive
// wrong by even 1% would leave a residual of order 1e-3 that does not shrink with dt.
TEST(EnergyBalance, DriveWorkLessTheDashpotsDissipation) {
  const Balance fine = energy_balance(false, 1e-3, 3.0), coarse = energy_balance(false, 2e-3, 3.0);
  std::printf("plain drive: W %.6g, D %.6g; worst residual %.3g at dt 1e-3, %.3g at dt 2e-3\n",
              fine.work, fine.dissipated, fine.worst, coarse.worst);
  EXPECT_GT(fine.work, 0.1);
  EXPECT_GT(fine.dissipated, 0.1);
  EXPECT_LT(fine.worst, 1e-3 * fine.dissipated);
  EXPECT_GT(coarse.worst, 1.5 * fine.worst) << "the residual does not shrink with dt";
}

TEST(EnergyBalance, WithTheCounterforceItsWorkCounts) {
  // Half the counterforce would leave a residual of 3e-4 here (measured).
  const Balance b = energy_balance(true, 1e-3, 3.0);
  std::printf("counterforce: W %.6g, D %.6g; worst residual %.3g at dt 1e-3\n", b.work, b.dissipated,
              b.worst);
  EXPECT_GT(b.work, 0.1);
  EXPECT_LT(b.worst, 1e-3 * b.dissipated);
}

TEST(EnergyBalance, HoldsInADrivenDensePacking) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 16.0};
  p.external_force = 0.5;
  System s = test::relaxed_system(p, 0.62, 3.0, 0.05, 5);
  const EnergyBalance balance(s);
  for (int k = 0; k < 40; ++k) {
    s.advance(100);
    ASSERT_EQ(balance.check(s), "") << "after " << s.steps() << " steps";
  }
}

TEST(EnergyBalance, ATimeStepTooLargeIsCaughtWhileFinite) {
  // Contacts of k = 1 between unit masses oscillate at omega = sqrt(2); with several
  // contacts per grain the stiffest mode is a few times stiffer, and Verlet is unstable
  // for omega dt > 2. dt = 0.9 is 8 times the largest the config accepts.
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 16.0};
  p.external_force = 0.5;
  System s = test::relaxed_system(p, 0.64, 3.0, 0.05, 5);
  s.set_dt(0.9);
  const EnergyBalance balance(s);
  std::string fault;
  long steps = 0;
  while (fault.empty() && steps < 2000) {
    s.advance(10);
    steps += 10;
    fault = balance.check(s);
    if (fault.empty()) {
      ASSERT_EQ(health_fault(s, 1e9), "") << "a non-finite state came first";
    }
  }
  ASSERT_NE(fault, "") << "no energy growth in " << steps << " steps";
  EXPECT_NE(fault.find("lower run.dt"), std::string::npos) << fault;
  EXPECT_NE(fault.find("step "), std::string::npos) << fault;
}

}  // namespace
}  // namespace gd
