// Bitwise reproducibility: same inputs and thread count give the same state hash, and so
// do other thread counts and other ways of cutting a run into calls.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kernels/state_hash.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

System start() {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 16.0};
  p.external_force = 0.2;
  return test::relaxed_system(p, 0.62, 3.0, 0.05, 21);
}

std::uint64_t run(int threads) {
  omp_set_num_threads(threads);
  System s = start();
  s.advance(3000);
  EXPECT_GT(s.rebuilds(), 2);
  return s.hash();
}

TEST(Determinism, SameInputsSameThreadsSameHash) {
  EXPECT_EQ(run(2), run(2));
  EXPECT_EQ(run(1), run(1));
}

// Every grain sums its own row and every sum across grains is in a fixed order, so the
// thread count changes the speed, never the bits (3 threads: shares that are not halves).
TEST(Determinism, OneTwoAndThreeThreads) {
  const std::uint64_t a = run(1), b = run(2), c = run(3);
  std::printf("1 thread %s, 2 threads %s, 3 threads %s\n", hash_hex(a).c_str(),
              hash_hex(b).c_str(), hash_hex(c).c_str());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

// advance(k) runs its inner steps as one fused pass each (step.hpp) and step() as two:
// the trajectory must not depend on how a run is cut into calls.
TEST(Determinism, OneCallOrManyCalls) {
  omp_set_num_threads(2);
  System one = start(), many = start();
  one.advance(3000);
  const long pieces[] = {1, 2, 1, 7, 500, 1, 0, 1288, 3, 197};
  long done = 0;
  for (long k : pieces) many.advance(k), done += k;
  while (done < 3000) many.step(), ++done;
  EXPECT_EQ(many.steps(), one.steps());
  EXPECT_EQ(many.rebuilds(), one.rebuilds());
  EXPECT_EQ(hash_hex(many.hash()), hash_hex(one.hash()));
}

// Streamed stores of the next state (kick_kick_drift_rows(), AVX-512 builds) against
// cached ones, 1 and 2 threads: the same bits.
TEST(StreamedStores, SameTrajectoryAsCached) {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    EngineParams p = test::default_engine();
    p.cylinder = Cylinder{4.0, 16.0};
    p.external_force = 3.0;
    std::vector<std::string> hashes;
    for (const auto stores : {EngineParams::Stores::Cached, EngineParams::Stores::Streamed}) {
      p.stores = stores;
      System s = test::relaxed_system(p, 0.62, 3.0, 0.05, 21);
      s.advance(1500);
      EXPECT_EQ(s.streamed_steps() > 0, stores == EngineParams::Stores::Streamed);
      hashes.push_back(hash_hex(s.hash()));
    }
    for (const std::string& h : hashes) EXPECT_EQ(h, hashes[0]) << threads << " threads";
  }
}

TEST(StateHash, IndependentOfMemoryOrder) {
  const Cylinder cyl{4.0, 10.0};
  Grains g = test::random_grains(cyl, 200, 0.1, 4);
  const Intruder in = test::make_intruder(2.0, 5.0);
  const auto h = state_hash(cyl, g, in);
  Grains r = g;
  std::vector<int> rev(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) rev[i] = int(g.size() - 1 - i);
  Doubles sc;
  Ints isc;
  r.permute(rev, sc, isc);
  EXPECT_EQ(state_hash(cyl, r, in), h);
  r.vx[7] = std::nextafter(r.vx[7], 1.0);  // one ulp anywhere changes it
  EXPECT_NE(state_hash(cyl, r, in), h);
}

}  // namespace
}  // namespace gd
