// A System rebuilt from its restart state continues bit for bit: the final state hash
// equals that of an uninterrupted run.
#include <gtest/gtest.h>
#include <omp.h>

#include "sim/observables.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

EngineParams small_params() {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{3.5, 12};
  p.external_force = 0.3;
  return p;
}

TEST(Restart, ContinuesBitForBit) {
  const EngineParams p = small_params();
  System whole = test::relaxed_system(p, 0.6, 2.0, 0.05, 11);
  System first = whole;
  const long at_start = whole.rebuilds();  // the build at construction
  whole.advance(3000);
  first.advance(1234);  // stop between two list builds
  const RestartState saved = first.restart_state();
  System resumed(p, saved);
  EXPECT_EQ(resumed.hash(), first.hash());
  EXPECT_EQ(resumed.steps(), 1234);
  const long before = first.rebuilds();
  resumed.advance(3000 - 1234);
  // The lists were rebuilt on both sides of the restart.
  EXPECT_GT(before, at_start) << "no rebuild before the restart";
  EXPECT_GT(resumed.rebuilds(), before) << "no rebuild after the restart";
  EXPECT_EQ(resumed.rebuilds(), whole.rebuilds());
  EXPECT_EQ(resumed.hash(), whole.hash());
  // The grains' wraps travel with the state, so their centre of mass continues exactly.
  EXPECT_EQ(resumed.grain_images(), whole.grain_images());
  EXPECT_EQ(grains_centre_of_mass(resumed).position, grains_centre_of_mass(whole).position);
}


// The README's promise for the default path: a run stopped at one thread count and resumed
// at another ends on the same bits as the run made in one go at either.
TEST(Restart, AtAnotherThreadCountTheDefaultPathContinuesBitForBit) {
  {
    const EngineParams p = small_params();
    omp_set_num_threads(1);
    System whole = test::relaxed_system(p, 0.6, 2.0, 0.05, 11);
    System first = whole;
    whole.advance(3000);
    first.advance(1234);
    omp_set_num_threads(2);
    System resumed(p, first.restart_state());
    resumed.advance(3000 - 1234);
    EXPECT_EQ(resumed.hash(), whole.hash()) << "1 thread, then 2";
    System back(p, resumed.restart_state());  // and the other way: from 2 threads to 1
    omp_set_num_threads(1);
    back.advance(500);
    whole.advance(500);
    EXPECT_EQ(back.hash(), whole.hash()) << "2 threads, then 1";
  }
}

TEST(Restart, RejectsAStateWhoseReferencePositionsDoNotMatch) {
  const EngineParams p = small_params();
  System s = test::relaxed_system(p, 0.6, 2.0, 0.05, 3);
  RestartState r = s.restart_state();
  r.ref_x.pop_back();
  EXPECT_THROW(System(p, r), std::invalid_argument);
}

}  // namespace
}  // namespace gd
