// The energy balance of src/sim/health.hpp: it holds, with the drive's work counted, in
// runs at the time step the config allows, and a time step too large for the contacts
// breaks it before anything becomes non-finite.
#include <gtest/gtest.h>

#include "health.hpp"
#include "observables.hpp"
#include "support.hpp"

namespace gd {
namespace {

TEST(EnergyBalance, TheDrivesWorkIsTheOnlySource) {
  // An intruder alone with a grain far away, pulled by F: no contact, no dissipation,
  // so E(t) - E(0) = F (x(t) - x(0)) up to Verlet's error (exact here: constant force).
  EngineParams p;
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

TEST(EnergyBalance, HoldsInADrivenDensePacking) {
  EngineParams p;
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
  EngineParams p;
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
