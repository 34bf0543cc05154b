// The intruder's contact force F_c = sum k delta cos(theta) (docs/MODEL.md) against a hand
// computation, and its place in the intruder's force balance: in a run, F_c plus the
// dashpots' part of the grains' push equals F_ex less the intruder's momentum change.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "sim/observables.hpp"
#include "reference.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

TEST(IntruderContactForce, ElasticPartAlongXByHand) {
  // D = 3 (contact distance 2) at x = 1, k = 2: a grain ahead at 1.9 (delta 0.1, cos 1),
  // one behind across the periodic boundary at 1.95 (delta 0.05, cos -1), one at 1.8 and 60
  // degrees (delta 0.2, cos 1/2), one just out of reach at 2.05. All move, so a dashpot
  // part counted by mistake would show: F_c = 2 (0.1 - 0.05 + 0.2 / 2) = 0.3.
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{6.0, 20.0};
  p.law = ContactLaw{2.0, 0.5};
  const double c60 = 0.5, s60 = std::sqrt(3.0) / 2;
  System s(p,
           test::make_grains({{2.9, 0, 0, -0.3, 0.1, 0},
                              {1.0 - 1.95 + 20.0, 0, 0, 0.2, 0, 0.1},
                              {1.0 + 1.8 * c60, 1.8 * s60, 0, -0.1, -0.2, 0},
                              {1.0, 0, 2.05, 0, 0, -0.4}}),
           test::make_intruder(3.0, 1.0));
  const IntruderContacts c = intruder_contacts(s);
  EXPECT_EQ(c.count, 3);
  EXPECT_NEAR(c.fc, 0.3, 1e-14);
}

TEST(IntruderContactForce, WithTheDashpotsPartBalancesTheDrive) {
  // The intruder's momentum over [t0, t1]: m (v(t1) - v(t0)) = sum of dt f over the steps,
  // f = F_ex - F_c - F_d, where F_d is the dashpots' part of the push against the drive.
  // The engine evaluates the
  // dashpot with the half-step velocities v - dt f / (2 m) of the state after each step,
  // so F_d is computed here from those, by the reference loop (tests/reference.hpp); then the balance is
  // exact but for rounding, and it fails if F_c held a dashpot part, a wrong sign or angle.
  omp_set_num_threads(2);
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 16.0};
  p.external_force = 1.0;
  System s = test::relaxed_system(p, 0.60, 3.0, 0.0, 3);
  s.advance(15000);  // the transient: the intruder reaches its steady speed
  const Intruder& in = s.intruder();
  const double dt = p.dt, m = in.mass;
  const double v0 = in.vx + 0.5 * dt * in.fx / m;  // v_{n+1/2}, before the first step's f
  const long steps = 20000;
  double sum_fc = 0, sum_fd = 0;
  for (long n = 0; n < steps; ++n) {
    s.step();
    Grains half = s.grains();  // the state the dashpots saw: half-step velocities
    for (std::size_t j = 0; j < half.size(); ++j)
      half.vx[j] -= 0.5 * dt * half.fx[j], half.vy[j] -= 0.5 * dt * half.fy[j], half.vz[j] -= 0.5 * dt * half.fz[j];
    Intruder ih = in;
    ih.vx -= 0.5 * dt * in.fx / m, ih.vy -= 0.5 * dt * in.fy / m, ih.vz -= 0.5 * dt * in.fz / m;
    // With the reference's n (from the grain to the intruder) and vn = (v_in - v_g) . n the
    // dashpot pushes the intruder with -zeta vn n: against the drive, zeta vn n_x.
    double fd = 0;
    test::for_each_intruder_contact(p, half, ih, [&](long, long b, const test::RefContact& c) {
      if (b >= 0) fd += p.law.zeta * c.vn * c.nx;
    });
    sum_fd += fd;
    sum_fc += intruder_contacts(s).fc;
  }
  // The steps' forces f_{n+1}..f_{n+N} move the half-step velocity to v_{n+N+1/2}.
  const double v1 = in.vx + 0.5 * dt * in.fx / m;
  const double fc = sum_fc / steps, fd = sum_fd / steps, inertia = m * (v1 - v0) / (steps * dt);
  std::printf("<F_c> %.6f, <F_d> %.6f, m dv/dt %.2e, F_ex %.3f\n", fc, fd, inertia, p.external_force);
  EXPECT_NEAR(fc + fd + inertia, p.external_force, 1e-9);
  EXPECT_GT(fd, 1e-3);  // the dashpots' part (1% of F_ex here) is far above the tolerance
  EXPECT_LT(std::abs(inertia), 0.1 * p.external_force);  // steady
}

}  // namespace
}  // namespace gd
