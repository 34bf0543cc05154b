// The packing's frame (src/analysis/frame.hpp, observables.hpp): the grains' centre of
// mass obeys the momentum balance exactly, also across periodic wraps; the
// momentum-conserving drive keeps it at rest; the two drives are the same physics in the
// packing's frame once F_ex is rescaled by N / (N + m0); an old record's centre is
// reconstructed exactly; and V is measured relative to the grains on a planted drift.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/frame.hpp"
#include "sim/observables.hpp"
#include "analysis/summary.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

EngineParams driven(double force, bool counterforce) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 16.0};
  p.law = ContactLaw{1.0, 0.1};
  p.external_force = force;
  p.counterforce = counterforce;
  return p;
}

// Sum of m x along the axis (grains' centre times N plus the intruder) and of m v.
struct Axial {
  double mx, mv;
};
Axial axial(const System& s) {
  const CentreOfMass c = grains_centre_of_mass(s);
  const double n = double(s.grains().size()), m0 = s.intruder().mass;
  return {n * c.position[0] + m0 * s.intruder_unwrapped_x(), n * c.velocity[0] + m0 * s.intruder().vx};
}

// With total force F on the system and velocity Verlet, sum m x = X0 + P0 t + F t^2 / 2
// and sum m v = P0 + F t exactly, up to rounding. Checked every 1,000 steps over a run in
// which the packing drifts by several grain diameters, so hundreds of grains wrap.
void expect_momentum_balance(double force, bool counterforce) {
  System s = test::relaxed_system(driven(force, counterforce), 0.6, 2.0, 0.05, 9);
  const double total_force = counterforce ? 0.0 : force;
  const Axial a0 = axial(s);
  double worst_x = 0, worst_v = 0;
  for (int k = 0; k < 60; ++k) {
    s.advance(1000);
    const double t = s.time();
    const Axial a = axial(s);
    worst_x = std::max(worst_x, std::abs(a.mx - (a0.mx + a0.mv * t + 0.5 * total_force * t * t)));
    worst_v = std::max(worst_v, std::abs(a.mv - (a0.mv + total_force * t)));
  }
  // Rounding: ~N = 900 terms of size up to Lx = 16 per sum, 6e4 steps of velocity rounding.
  EXPECT_LT(worst_x, 1e-8);
  EXPECT_LT(worst_v, 1e-10);
  std::printf("counterforce %d: net wraps %lld, |sum m x - balance| %.2e, |sum m v - balance| %.2e\n",
              int(counterforce), (long long)s.grain_images(), worst_x, worst_v);
  if (!counterforce) {
    EXPECT_GT(s.grain_images(), 20);  // the drift wrapped grains, net
  }
}

TEST(Frame, CentreOfMassFollowsTheMomentumBalance) { expect_momentum_balance(0.5, false); }

TEST(Frame, CounterforceKeepsThePackingAtRest) { expect_momentum_balance(0.5, true); }

// In the frame of the whole system's centre of mass (acceleration F / (N + m0)) the plain
// drive puts F N / (N + m0) on the intruder and -F / (N + m0) on each grain: the
// counterforce drive at F N / (N + m0). From rest, the intruder's track relative to the
// grains is then the same in both, up to rounding amplified by the dynamics.
TEST(Frame, TheTwoDrivesAgreeInThePackingFrame) {
  const double F = 0.5;
  System plain = test::relaxed_system(driven(F, false), 0.6, 2.0, 0.0, 5);
  const double n = double(plain.grains().size()), m0 = plain.intruder().mass;
  const double Fc = F * n / (n + m0);
  System counter = test::relaxed_system(driven(Fc, true), 0.6, 2.0, 0.0, 5);
  System unscaled = test::relaxed_system(driven(F, true), 0.6, 2.0, 0.0, 5);
  auto relative = [](const System& s) {
    return s.intruder_unwrapped_x() - grains_centre_of_mass(s).position[0];
  };
  const double r0 = relative(plain);
  ASSERT_EQ(r0, relative(counter));
  for (System* s : {&plain, &counter, &unscaled}) s->advance(5000);
  const double travel = relative(plain) - r0;
  EXPECT_GT(travel, 0.05);
  EXPECT_NEAR(relative(counter) - r0, travel, 1e-9);
  // The lab frames differ by the packing's drift, F t^2 / (2 (N + m0)) ~ 7e-3 here, and
  // the unscaled counterforce by its larger force on the intruder: both far above 1e-9.
  EXPECT_GT(std::abs(plain.intruder_unwrapped_x() - counter.intruder_unwrapped_x()), 1e-3);
  EXPECT_GT(std::abs(relative(unscaled) - relative(plain)), 1e-4);
}

// A record of a real run from rest, with the centre as recorded and with it removed.
RunRecord record_from_rest(double F, long steps, long every) {
  System s = test::relaxed_system(driven(F, false), 0.6, 2.0, 0.0, 3);
  RunRecord r;
  r.status.force = F;
  r.status.n = long(s.grains().size());
  r.intruder_mass = s.intruder().mass;
  r.has_com = true;
  for (long k = 0; k <= steps; k += every) {
    if (k > 0) s.advance(every);
    const CentreOfMass c = grains_centre_of_mass(s);
    r.step.push_back(s.steps());
    r.time.push_back(s.time());
    r.x.push_back(s.intruder_unwrapped_x());
    r.vx.push_back(s.intruder().vx);
    r.com_x.push_back(c.position[0]);
    r.com_vx.push_back(c.velocity[0]);
  }
  return r;
}

TEST(Frame, AnOldRecordIsReconstructedExactly) {
  const RunRecord rec = record_from_rest(0.5, 20000, 500);
  RunRecord old = rec;
  old.has_com = false;
  old.com_x.clear(), old.com_vx.clear();
  const Frames a = intruder_frames(rec, false);
  const Frames b = intruder_frames(old, false);
  EXPECT_EQ(a.com_source, "recorded");
  EXPECT_EQ(b.com_source, "reconstructed from P_x = F_ex t");
  ASSERT_EQ(a.packing.x.size(), b.packing.x.size());
  double drift = 0;  // how far the frames part: the correction the reconstruction makes
  for (std::size_t i = 0; i < a.packing.x.size(); ++i) {
    // The reconstruction knows X_g up to its value at t = 0.
    EXPECT_NEAR(b.packing.x[i] - b.packing.x[0], a.packing.x[i] - a.packing.x[0], 1e-11) << i;
    EXPECT_NEAR(b.packing.vx[i], a.packing.vx[i], 1e-12) << i;
    drift = std::max(drift, std::abs(a.lab.x[i] - a.packing.x[i] - (a.lab.x[0] - a.packing.x[0])));
  }
  EXPECT_GT(drift, 1e-3);
  // Not from rest at step 0, or with the counterforce: refused.
  RunRecord late = old;
  late.step.erase(late.step.begin()), late.time.erase(late.time.begin());
  late.x.erase(late.x.begin()), late.vx.erase(late.vx.begin());
  EXPECT_THROW(intruder_frames(late, false), FrameError);
  EXPECT_THROW(intruder_frames(old, true), FrameError);
}

// A planted record: the grains' centre accelerates uniformly, the intruder moves at V
// relative to it plus white noise. V must come out as planted, V_lab as V plus the mean
// drift over the steady window.
TEST(Frame, VIsMeasuredRelativeToTheGrains) {
  test::Gauss gauss(4);
  RunRecord r;
  r.status.force = 0.1, r.status.n = 1000, r.status.phi = 0.6, r.status.diameter = 2;
  r.intruder_mass = 8;
  r.has_com = true;
  const double V = 0.02, a = 1e-4, noise = 0.005, dt = 1.0;
  const long n = 4000;
  double rel = 0;
  for (long k = 0; k < n; ++k) {
    const double t = double(k) * dt;
    if (k > 0) rel += (V + noise * gauss()) * dt;
    r.step.push_back(k * 1000);
    r.time.push_back(t);
    r.com_x.push_back(0.5 * a * t * t);
    r.com_vx.push_back(a * t);
    r.x.push_back(rel + 0.5 * a * t * t);
    r.vx.push_back(V + a * t);
    r.fc.push_back(0.0);
  }
  const RunSummary s = summarize(r, intruder_frames(r, false), 1000, 1.0, 0.1);
  // White noise: V's error is noise / sqrt(samples in the window) ~ 8e-5; 5 sigma.
  EXPECT_LT(s.V.error, 2e-4);
  EXPECT_NEAR(s.V.mean, V, 5 * 2e-4);
  const double t0 = s.steady_from_time, t1 = r.time.back();
  const double drift = 0.5 * a * (t0 + t1);  // the centre's mean speed over the window
  EXPECT_GT(drift, 0.1);                      // five times V: a lab reading would be far off
  EXPECT_NEAR(s.V_lab.mean - s.V.mean, drift, 1e-9);
  // The travel up to the cut is in the packing's frame: V t0 give or take the noise's walk.
  EXPECT_NEAR(s.steady_from_travel, V * t0, 5 * noise * std::sqrt(t0 + 1) + 1e-12);
}

}  // namespace
}  // namespace gd
