// The engine's step against the plain one of tests/reference_step.hpp (O(N^2) forces, id
// order, no lists, no packed state, no threads): the same trajectory to rounding, through
// list rebuilds, periodic wraps, the wall, the intruder and the counterforce.
//
// Tolerance: the two sum each force in a different order, so they part at the last bits
// (about 1e-16 of a force) and the difference grows with the steps; over 360 steps of
// dt 1e-3 (a few collision times) in a dense packing it was measured at
// 2e-14 in x and 3e-15 in v (360 steps, 10 rebuilds). 1e-11 leaves room for the amplification of rounding, and none for
// a wrong force, a missed contact, a stale list or a wrong order of kick and drift (each
// of which moves a grain by at least dt^2 f, 1e-7 here).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "reference_step.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

struct Worst {
  double x = 0, v = 0;
};

Worst compare(const System& s, const test::ReferenceState& r) {
  const Cylinder& cyl = s.params().cylinder;
  const Grains& g = s.grains();
  Worst w;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::size_t k = std::size_t(g.id[i] - 1);
    w.x = std::max({w.x, std::abs(cyl.min_image(g.x[i] - r.g.x[k])), std::abs(g.y[i] - r.g.y[k]),
                    std::abs(g.z[i] - r.g.z[k])});
    w.v = std::max({w.v, std::abs(g.vx[i] - r.g.vx[k]), std::abs(g.vy[i] - r.g.vy[k]),
                    std::abs(g.vz[i] - r.g.vz[k])});
  }
  const Intruder& in = s.intruder();
  w.x = std::max({w.x, std::abs(cyl.min_image(in.x - r.in.x)), std::abs(in.y - r.in.y),
                  std::abs(in.z - r.in.z)});
  w.v = std::max({w.v, std::abs(in.vx - r.in.vx), std::abs(in.vy - r.in.vy), std::abs(in.vz - r.in.vz)});
  return w;
}

TEST(StepVsReference, SameTrajectoryThroughRebuildsAndWraps) {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    EngineParams p = test::default_engine();
    p.cylinder = Cylinder{3.5, 10.0};
    p.law = ContactLaw{1.0, 0.3};
    p.external_force = 2.0;
    p.counterforce = true;
    System s = test::relaxed_system(p, 0.6, 2.0, 0.5, 5);
    test::ReferenceState r = test::reference_start(s);
    const long built = s.rebuilds();
    Worst w;
    for (int piece = 0; piece < 6; ++piece) {  // calls of different lengths: fused passes
      const long k = piece % 2 ? 1 : 119;
      s.advance(k);
      for (long j = 0; j < k; ++j) test::reference_step(p, r);
      const Worst now = compare(s, r);
      w.x = std::max(w.x, now.x), w.v = std::max(w.v, now.v);
    }
    std::printf("%d thread(s): %ld steps, %ld rebuilds; largest difference |x| %.1e, |v| %.1e\n",
                threads, s.steps(), s.rebuilds() - built, w.x, w.v);
    EXPECT_GT(s.rebuilds() - built, 3) << "the lists were not rebuilt: the test misses that path";
    EXPECT_LT(w.x, 1e-11);
    EXPECT_LT(w.v, 1e-11);
  }
}

// The same with the intruder held in place (packing preparation) and a grain's path
// across the periodic seam.
TEST(StepVsReference, HeldIntruder) {
  omp_set_num_threads(2);
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{3.5, 10.0};
  p.hold_intruder = true;
  System s = test::relaxed_system(p, 0.58, 2.0, 0.8, 7);
  test::ReferenceState r = test::reference_start(s);
  const Intruder start = s.intruder();
  s.advance(300);
  for (int j = 0; j < 300; ++j) test::reference_step(p, r);
  const Worst w = compare(s, r);
  EXPECT_EQ(s.intruder().x, start.x);
  EXPECT_EQ(s.intruder().vx, start.vx);
  EXPECT_LT(w.x, 1e-11);
  EXPECT_LT(w.v, 1e-11);
}

}  // namespace
}  // namespace gd
