// Grain counts of SPEC.md and the random placement and relaxation of initial states.
#include <gtest/gtest.h>

#include <cmath>

#include "observables.hpp"
#include "support.hpp"

namespace gd {
namespace {

TEST(GrainCount, MatchesThePapersTableWhereItIsNotMisprinted) {
  // Entries of Table 1 as SPEC.md reads them: the 3x3 block (phi 0.600, 0.620, 0.635 by
  // D 1, 3, 5) is printed transposed, so its diagonal is where it belongs and the
  // off-diagonal entries swap.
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

TEST(Relaxation, RemovesTheLargeOverlapsOfARandomPlacement) {
  const Cylinder cyl{4.0, 16};
  auto [g, in] = random_placement(cyl, grain_count(0.55, 4.0, 16, 2.0), 2.0, 5);
  const RelaxReport r = relax_damped(cyl, g, in, 5000, 1e-5);
  EXPECT_LT(r.max_force, 1e-5);  // below jamming the damped relaxation converges
  EXPECT_LT(r.max_overlap, 1e-3);
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g.vx[i], 0.0);
}

}  // namespace
}  // namespace gd
