// Grain counts of docs/MODEL.md and the random placement and relaxation of initial states.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "sim/observables.hpp"
#include "support.hpp"

namespace gd {
namespace {

TEST(GrainCount, MatchesThePapersTableWhereItIsNotMisprinted) {
  // Entries of Table 1 as docs/MODEL.md ("Errata and ambiguities of the paper") reads
  // them: the 3x3 block (phi 0.600, 0.620, 0.635 by D 1, 3, 5) is printed transposed, so
  // its diagonal is where it belongs and the off-diagonal entries swap.
  EXPECT_EQ(grain_count(0.600, 7.5, 60, 1), 12149);   // diagonal
  EXPECT_EQ(grain_count(0.620, 7.5, 60, 3), 12538);   // diagonal
  EXPECT_EQ(grain_count(0.635, 7.5, 60, 1), 12858);   // printed at 0.600 / 5
  EXPECT_EQ(grain_count(0.620, 7.5, 60, 5), 12478);   // printed at 0.635 / 3
  EXPECT_EQ(grain_count(0.635, 15, 120, 10), 102235);
}

TEST(RandomPlacement, InsideTheCylinderOutsideTheIntruder) {
  const Cylinder cyl{7.5, 60};
  auto [g, in] = random_placement(cyl, 5000, 5.0, 42);
  ASSERT_EQ(g.size(), 5000u);
  EXPECT_EQ(in.mass, 125.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_LE(std::hypot(g.y[i], g.z[i]), cyl.radius - 0.5);
    EXPECT_GE(std::hypot(cyl.min_image(g.x[i] - in.x), g.y[i], g.z[i]), 3.0);
    EXPECT_EQ(g.id[i], int(i + 1));
  }
  auto [g2, in2] = random_placement(cyl, 5000, 5.0, 42);
  EXPECT_EQ(g2.x, g.x);  // same seed, same placement
}

TEST(Fire, BelowJammingEndsOverlapFreeAtRest) {
  const Cylinder cyl{4.0, 16};
  auto [g, in] = random_placement(cyl, grain_count(0.55, 4.0, 16, 2.0), 2.0, 5);
  FireParams fp;  // default tolerance 1e-9
  const PackingReport r = fire_minimize(cyl, g, in, fp);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.max_force, fp.force_tolerance);
  EXPECT_LT(r.max_overlap, 1e-6);
  EXPECT_LT(r.energy_per_grain, 1e-12);
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g.vx[i], 0.0);
  // The report of the stored packing agrees with the minimiser's.
  const PackingReport again = packing_report(cyl, g, in);
  EXPECT_DOUBLE_EQ(again.max_overlap, r.max_overlap);
}

PackingSpec spec_of(const Cylinder& cyl, double phi, double d, long seed) {
  PackingSpec s;
  s.cylinder = cyl;
  s.n = grain_count(phi, cyl.radius, cyl.length, d);
  s.phi = phi;
  s.intruder_diameter = d;
  s.seed = seed;
  return s;
}

TEST(MakePacking, HasTheFormulasGrainCountAndPhi) {
  const Cylinder cyl{4.0, 16};
  FireParams fp;
  const Packing p = make_packing(spec_of(cyl, 0.55, 2.0, 5), fp);
  const double n = double(p.grains.size());
  EXPECT_EQ(long(n), grain_count(0.55, 4.0, 16, 2.0));
  // phi of docs/MODEL.md from N: the target to within the rounding of N (half a grain).
  const double free_volume = M_PI * 4.0 * 4.0 * 16 - M_PI / 6 * 2.0 * 2.0 * 2.0;  // pi R^2 Lx - pi D^3 / 6
  const double phi = M_PI / 6 * n / free_volume;
  EXPECT_LE(std::abs(phi - 0.55), M_PI / 6 * 0.5 / free_volume);
  EXPECT_TRUE(p.report.converged);
  EXPECT_LT(p.report.max_overlap, 1e-6);
}

TEST(Fire, AboveJammingEndsJammedWithOverlapsAndBalancedForces) {
  // phi 0.70 is far above jamming: every grain is caged, the energy stays finite.
  const Cylinder cyl{4.0, 12};
  auto [g, in] = random_placement(cyl, grain_count(0.70, 4.0, 12, 2.0), 2.0, 9);
  FireParams fp;
  fp.force_tolerance = 1e-8;
  const PackingReport r = fire_minimize(cyl, g, in, fp);
  EXPECT_TRUE(r.converged) << r.iterations << " iterations, max force " << r.max_force;
  EXPECT_GT(r.max_overlap, 1e-3);
  EXPECT_GT(r.energy_per_grain, 1e-6);
  EXPECT_GT(r.mean_contacts, 6.0);  // isostatic count 2d = 6 is exceeded above jamming
}

TEST(Fire, SameSeedSamePackingAtAnyThreadCount) {
  const Cylinder cyl{3.5, 10};
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    auto [g, in] = random_placement(cyl, grain_count(0.62, 3.5, 10, 1.0), 1.0, 3);
    FireParams fp;
    fp.force_tolerance = 1e-7;
    fire_minimize(cyl, g, in, fp);
    return g;
  };
  const Grains a = run(1), b = run(2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.id, b.id);
}

// The compression protocol ends in the target cylinder with the exact N, every grain inside
// it and off the intruder (overlaps below FIRE's tolerance under jamming), the intruder on
// the axis at Lx / 2, and the same bits at 1 and 2 threads.
TEST(MakePacking, CompressionEndsInTheTargetCylinderDeterministically) {
  const Cylinder cyl{4.0, 12};
  PackingSpec s = spec_of(cyl, 0.55, 2.0, 7);
  s.protocol = PackingSpec::Protocol::Compress;
  s.start_phi = 0.35;
  s.stages = 5;
  FireParams fp;
  fp.force_tolerance = 1e-8;
  auto make = [&](int threads) {
    omp_set_num_threads(threads);
    return make_packing(s, fp);
  };
  const Packing a = make(1), b = make(2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(long(a.grains.size()), s.n);
  EXPECT_EQ(a.cylinder.radius, cyl.radius);
  EXPECT_EQ(a.cylinder.length, cyl.length);
  EXPECT_EQ(a.intruder.x, 0.5 * cyl.length);
  EXPECT_EQ(a.intruder.y, 0.0);
  EXPECT_TRUE(a.report.converged);
  EXPECT_LT(a.report.max_overlap, 1e-6);
  // Five minimisations, each at least one iteration.
  EXPECT_GE(a.report.iterations, 5);
  for (std::size_t i = 0; i < a.grains.size(); ++i)
    EXPECT_LT(std::hypot(a.grains.y[i], a.grains.z[i]) + 0.5, cyl.radius + 1e-6);
  EXPECT_EQ(a.grains.x, b.grains.x);
  EXPECT_EQ(a.grains.y, b.grains.y);
  EXPECT_EQ(a.grains.id, b.grains.id);
  // Not the quench's packing: the protocol is applied, not ignored.
  s.protocol = PackingSpec::Protocol::Quench;
  EXPECT_NE(make_packing(s, fp).grains.x, a.grains.x);
}

}  // namespace
}  // namespace gd
