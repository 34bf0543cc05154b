// Gravity and the bumpy wall: the momentum balance with a weight along the axis (the smooth
// wall takes none of it), the bumpy wall's lattice, and the bumpy wall holding a packing
// that the same pull slides along the smooth wall.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/bumpy_wall.hpp"
#include "sim/observables.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

TEST(Gravity, AxialMomentumGrowsByTheWeightAndTheDrive) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 12.0};
  p.external_force = 0.05;
  p.gravity = {2e-4, -1e-4, 0.0};
  System s = test::relaxed_system(p, 0.6, 2.0, 0.05, 31);
  const double p0 = momentum(s)[0];
  s.advance(10000);
  const double mass = double(s.grains().size()) + s.intruder().mass;
  const double impulse = (p.external_force + mass * p.gravity[0]) * s.time();
  // As Conservation.AxialMomentumChangesByTheExternalImpulse: rounding only.
  EXPECT_NEAR(momentum(s)[0] - p0, impulse, 1e-10) << "impulse " << impulse;
}

TEST(BumpyWall, ALatticeOfTouchingGrainsOnTheCylinder) {
  const Cylinder cyl{7.5, 60.0};
  const BumpyWall w = make_bumpy_wall(cyl);
  EXPECT_EQ(w.rings % 2, 0);  // alternate rings are turned: an even count keeps x periodic
  EXPECT_NEAR(w.ring_spacing * w.rings, cyl.length, 1e-12);
  EXPECT_NEAR(w.ring_spacing, std::sqrt(3.0) / 2, 0.05);
  double nearest = 1e9, farthest_nearest = 0;
  for (std::size_t a = 0; a < w.size(); ++a) {
    EXPECT_NEAR(std::hypot(w.y[a], w.z[a]), cyl.radius + 0.5, 1e-12);
    double mine = 1e9;
    for (std::size_t b = 0; b < w.size(); ++b)
      if (b != a)
        mine = std::min(mine, std::sqrt(squared(cyl.min_image(w.x[a] - w.x[b]), w.y[a] - w.y[b], w.z[a] - w.z[b])));
    nearest = std::min(nearest, mine);
    farthest_nearest = std::max(farthest_nearest, mine);
  }
  // Neighbours about a diameter apart everywhere: no hole a grain could slip through
  // (a gap between three wall grains a diameter apart admits a sphere of radius 0.077).
  EXPECT_GT(nearest, 0.95);
  EXPECT_LT(farthest_nearest, 1.05);
}

// The bump list holds every wall grain within range, as the O(N M) search finds them.
TEST(BumpyWall, BumpListAgainstAllPairs) {
  const Cylinder cyl{4.0, 12.0};
  const BumpyWall w = make_bumpy_wall(cyl);
  Grains g = test::random_grains(cyl, 400, 0.0, 41);
  std::vector<int> near;
  build_wall_list(cyl.radius - 1.5, g, near);
  BumpList list;
  build_bump_list(w, cyl, g, near, 1.2, list);
  const std::vector<int>&start = list.start, &index = list.index;
  for (std::size_t k = 0; k < near.size(); ++k) {
    const int i = near[k];
    std::vector<int> want;
    for (int b = 0; b < int(w.size()); ++b)
      if (squared(cyl.min_image(g.x[i] - w.x[b]), g.y[i] - w.y[b], g.z[i] - w.z[b]) < 1.44) want.push_back(b);
    std::vector<int> got(index.begin() + start[k], index.begin() + start[k + 1]);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want) << "grain slot " << i;
  }
}

// The same small axial weight on a jammed packing (made against its own wall): along the
// smooth wall the packing's centre of mass accelerates at g (nothing holds it); the bumpy
// wall holds it.
TEST(BumpyWall, HoldsAPackingThatTheSmoothWallLetsSlide) {
  for (auto wall : {EngineParams::Wall::Smooth, EngineParams::Wall::Bumpy}) {
    EngineParams p = test::default_engine();
    p.cylinder = Cylinder{4.0, 12.0};
    p.law = ContactLaw{1.0, 0.5};
    p.dt = 0.005;
    p.wall = wall;
    p.gravity = {1e-4, 0.0, 0.0};
    auto [g, in] = random_placement(p.cylinder, grain_count(0.64, 4.0, 12.0, 2.0), 2.0, 43);
    FireParams fp;
    fp.force_tolerance = 1e-5;
    fp.max_iterations = 20000;
    fp.wall = wall;
    fire_minimize(p.cylinder, g, in, fp);
    System s(p, std::move(g), in);
    s.advance(20000);  // t = 100
    const double v = grains_centre_of_mass(s).velocity[0], free_fall = p.gravity[0] * s.time();
    std::printf("%s wall: centre of mass v_x %.3e after t = %.0f (g t = %.3e)\n",
                wall == EngineParams::Wall::Bumpy ? "bumpy" : "smooth", v, s.time(), free_fall);
    if (wall == EngineParams::Wall::Smooth)
      EXPECT_NEAR(v, free_fall, 1e-3 * free_fall);
    else
      EXPECT_LT(std::abs(v), 0.02 * free_fall);
  }
}

}  // namespace
}  // namespace gd
