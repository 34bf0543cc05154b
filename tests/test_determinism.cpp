// Bitwise reproducibility: same inputs and thread count give the same state hash; the
// full-list and stored-pair strategies also give the same bits for 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "state_hash.hpp"
#include "support.hpp"

namespace gd {
namespace {

System start(ForceStrategy st) {
  EngineParams p;
  p.cylinder = Cylinder{4.0, 16.0};
  p.external_force = 0.2;
  p.strategy = st;
  return test::relaxed_system(p, 0.62, 3.0, 0.05, 21);
}

std::uint64_t run(ForceStrategy st, int threads) {
  omp_set_num_threads(threads);
  System s = start(st);
  s.advance(3000);
  EXPECT_GT(s.rebuilds(), 2);
  return s.hash();
}

class Determinism : public ::testing::TestWithParam<ForceStrategy> {};

TEST_P(Determinism, SameInputsSameThreadsSameHash) {
  EXPECT_EQ(run(GetParam(), 2), run(GetParam(), 2));
  EXPECT_EQ(run(GetParam(), 1), run(GetParam(), 1));
}

TEST_P(Determinism, OneAndTwoThreads) {
  const std::uint64_t a = run(GetParam(), 1), b = run(GetParam(), 2);
  std::printf("%s: 1 thread %s, 2 threads %s: %s\n", strategy_name(GetParam()),
              hash_hex(a).c_str(), hash_hex(b).c_str(), a == b ? "identical" : "differ");
  // The per-thread buffers sum in thread order, so only that strategy may differ: there
  // the contract is the same trajectory up to rounding, checked below.
  if (GetParam() != ForceStrategy::HalfListBuffers) {
    EXPECT_EQ(a, b);
  }
}

// half-buffers at 1 and 2 threads: not the same bits, but the same trajectory to rounding
// over a short run (measured: 0 after one step, 1.1e-16 after 3000; the bound leaves room
// for the amplification of rounding by a dense packing, and none for a wrong force).
TEST(Determinism, HalfBuffersOneAndTwoThreadsAgreeToRounding) {
  auto by_id = [](const System& s) {
    std::vector<double> x(s.grains().size());
    for (std::size_t i = 0; i < x.size(); ++i) x[std::size_t(s.grains().id[i] - 1)] = s.grains().x[i];
    return x;
  };
  double worst[2] = {0, 0};
  const long lengths[2] = {1, 3000};
  for (int k = 0; k < 2; ++k) {
    omp_set_num_threads(1);
    System one = start(ForceStrategy::HalfListBuffers);
    one.advance(lengths[k]);
    omp_set_num_threads(2);
    System two = start(ForceStrategy::HalfListBuffers);
    two.advance(lengths[k]);
    const std::vector<double> a = by_id(one), b = by_id(two);
    for (std::size_t i = 0; i < a.size(); ++i) worst[k] = std::max(worst[k], std::abs(a[i] - b[i]));
  }
  std::printf("half-buffers, 1 vs 2 threads: largest |dx| %.2e after 1 step, %.2e after 3000\n", worst[0],
              worst[1]);
  EXPECT_LT(worst[0], 1e-15);
  EXPECT_LT(worst[1], 1e-10);
}

// advance(k) runs its inner steps as one fused pass each (stored_step.hpp) and step() as
// two: the trajectory must not depend on how a run is cut into calls.
TEST_P(Determinism, OneCallOrManyCalls) {
  omp_set_num_threads(2);
  System one = start(GetParam()), many = start(GetParam());
  one.advance(3000);
  const long pieces[] = {1, 2, 1, 7, 500, 1, 0, 1288, 3, 197};
  long done = 0;
  for (long k : pieces) many.advance(k), done += k;
  while (done < 3000) many.step(), ++done;
  EXPECT_EQ(many.steps(), one.steps());
  EXPECT_EQ(many.rebuilds(), one.rebuilds());
  EXPECT_EQ(hash_hex(many.hash()), hash_hex(one.hash()));
}

INSTANTIATE_TEST_SUITE_P(Strategies, Determinism,
                         ::testing::Values(ForceStrategy::FullList, ForceStrategy::HalfListBuffers,
                                           ForceStrategy::HalfListStored));

// Two steps per sweep (kernels/two_step.hpp) against one, at 1, 2 and 3 threads: the
// same bits, with the intruder pulled hard enough that lists expire often, so that some
// paired sweeps are cut short after their first step and fall back on it.
TEST(TwoStepsPerSweep, SameTrajectoryAsOne) {
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    EngineParams p;
    p.cylinder = Cylinder{4.0, 16.0};
    p.external_force = 3.0;
    std::uint64_t hash[2];
    long rebuilds[2];
    for (int per_sweep : {1, 2}) {
      p.steps_per_sweep = per_sweep;
      System s = test::relaxed_system(p, 0.62, 3.0, 0.05, 21);
      s.advance(3000);
      hash[per_sweep - 1] = s.hash();
      rebuilds[per_sweep - 1] = s.rebuilds();
      if (per_sweep == 1) {
        EXPECT_EQ(s.paired_steps(), 0);
      } else {
        EXPECT_GT(s.paired_steps(), 2000) << threads;
        EXPECT_GT(s.pairs_cut_short(), 0) << threads;
      }
    }
    EXPECT_GT(rebuilds[0], 10);
    EXPECT_EQ(rebuilds[1], rebuilds[0]) << threads;
    EXPECT_EQ(hash_hex(hash[1]), hash_hex(hash[0])) << threads << " threads";
  }
}

// Streamed stores of the next state (kick_kick_drift_rows()) against cached ones, one
// and two steps per sweep, 1 and 2 threads: the same bits.
TEST(StreamedStores, SameTrajectoryAsCached) {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    EngineParams p;
    p.cylinder = Cylinder{4.0, 16.0};
    p.external_force = 3.0;
    std::vector<std::string> hashes;
    for (const auto stores : {EngineParams::Stores::Cached, EngineParams::Stores::Streamed})
      for (int per_sweep : {1, 2}) {
        p.stores = stores;
        p.steps_per_sweep = per_sweep;
        System s = test::relaxed_system(p, 0.62, 3.0, 0.05, 21);
        s.advance(1500);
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
