// bench/bench_kernels.cpp: the engine's kernels on relaxed packings at phi = 0.62:
//   small: R = 7.5, Lx = 60, D = 5 (the paper's cylinder), N = 12,478
//   large: R = 15, Lx = 120, D = 10 (the paper's D = 10 cylinder), N = 99,820
//   large 2: R = 15, Lx = 1200, D = 1, ~1,004,000 grains (see tiled())
// Arguments: /size (0 small, 1 large, 2 a million)/threads. Counters: ns per particle (per step for
// the step benchmark) and steps/s. Packings are made once per process, seed 1.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "kernels/cell_list.hpp"
#include "kernels/forces.hpp"
#include "kernels/grain_shares.hpp"
#include "kernels/pair_kernel.hpp"
#include "kernels/step.hpp"
#include "kernels/neighbor_list.hpp"
#include "setup/fire.hpp"
#include "setup/packing.hpp"
#include "sim/system.hpp"

namespace gd {
namespace {

struct Packing {
  Cylinder cyl;
  Grains grains;
  Intruder intruder;
};

// size 2: a packing of the large cylinder with a D = 1 intruder, repeated 10 times along
// the periodic axis (Lx = 1200, ~1,004,000 grains): a FIRE packing of a million grains
// takes hours. The intruder is one grain's size, so a grain put in its place in every
// copy but the first leaves the copies as relaxed as the base (a D = 10 intruder's copies
// left holes that the packing fell into, rebuilding the lists every 100 steps).
Packing tiled(const Packing& base, int copies) {
  Packing t = base;
  const std::size_t n = base.grains.size(), m = n + 1;
  const double L = base.cyl.length;
  t.cyl.length = L * copies;
  t.grains.resize(n + (copies - 1) * m);
  auto put = [&](std::size_t s, double x, double y, double z, int id) {
    t.grains.x[s] = x, t.grains.y[s] = y, t.grains.z[s] = z;
    t.grains.vx[s] = t.grains.vy[s] = t.grains.vz[s] = 0.0;
    t.grains.id[s] = id;
  };
  for (int k = 0; k < copies; ++k) {
    const std::size_t first = k == 0 ? 0 : n + (k - 1) * m;
    for (std::size_t i = 0; i < n; ++i)
      put(first + i, base.grains.x[i] + k * L, base.grains.y[i], base.grains.z[i],
          int(first + i));
    if (k > 0) put(first + n, base.intruder.x + k * L, base.intruder.y, base.intruder.z,
                   int(first + n));
  }
  return t;
}

const Packing& packing(int size) {
  static std::map<int, std::unique_ptr<Packing>> cache;
  auto& p = cache[size];
  if (!p && size == 2) p = std::make_unique<Packing>(tiled(packing(3), 10));
  if (!p) {
    const double R = size == 0 ? 7.5 : 15.0, L = size == 0 ? 60.0 : 120.0;
    const double D = size == 0 ? 5 : size == 1 ? 10 : 1;
    p = std::make_unique<Packing>();
    p->cyl = Cylinder{R, L};
    auto [g, in] = random_placement(p->cyl, grain_count(0.62, R, L, D), D, 1);
    FireParams fp;
    fp.force_tolerance = 1e-6;
    fp.max_iterations = 20000;
    fire_minimize(p->cyl, g, in, fp);
    p->grains = std::move(g);
    p->intruder = in;
  }
  return *p;
}

// A packing sorted into cell order with its lists, ready for the kernels.
struct Lists {
  Packing pk;
  CellGrid grid;
  CellList cells;
  NeighborList nl;
  std::vector<int> wall, near;
  Lists(const Packing& p, double skin)
      : pk(p), grid(p.cyl, 1.0 + skin) {
    cells.build(grid, pk.grains);
    Doubles s;
    Ints is;
    pk.grains.permute(cells.order(), s, is);
    nl.build(1.0 + skin, pk.cyl, grid, cells, pk.grains);
    build_wall_list(pk.cyl.radius - 0.5 - skin, pk.grains, wall);
    build_intruder_list(pk.intruder, intruder_contact_distance(pk.intruder.diameter) + skin, pk.cyl,
                        pk.grains, near);
  }
};

void per_particle(benchmark::State& st, std::size_t n) {
  st.counters["ns_per_particle"] = benchmark::Counter(
      double(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["threads"] = omp_get_max_threads();
}

constexpr double kSkin = 0.05;  // the default of engine.skin
constexpr double kDt = 1e-3;    // the default of run.dt
const ContactLaw kLaw{1.0, 0.1};

// The closing pass alone (step.hpp: pair forces, wall, intruder's push), on the packed
// state, without the kick.
void BM_ForcePass(benchmark::State& st) {
  omp_set_num_threads(int(st.range(1)));
  Lists l(packing(int(st.range(0))), kSkin);
  const StepContext ctx{kLaw, l.pk.cyl, l.nl, l.wall, l.near, l.pk.grains.x, l.pk.grains.y,
                        l.pk.grains.z, l.pk.intruder, 1e-3};
  StepBuffers buf;
  IntruderPush push;
  GrainShares shares;
  shares.fit(int(l.pk.grains.size()));
  pack_state(l.pk.grains, buf.packed);
  for (auto _ : st) {
    close_pass(ctx, push, false, shares, buf, l.pk.grains);
    shares.rebalance(l.nl.block_start());
    benchmark::ClobberMemory();
  }
  per_particle(st, l.pk.grains.size());
  st.counters["pairs_per_particle"] = double(l.nl.pairs()) / double(l.pk.grains.size());
  st.counters["reach"] = l.nl.reach();
}

void BM_MortonSort(benchmark::State& st) {
  omp_set_num_threads(int(st.range(1)));
  const Packing& p = packing(int(st.range(0)));
  const CellGrid grid(p.cyl, 1.0 + kSkin);
  Grains g = p.grains;
  CellList cells;
  Doubles s;
  Ints is;
  for (auto _ : st) {
    cells.build(grid, g);
    g.permute(cells.order(), s, is);
    benchmark::ClobberMemory();
  }
  per_particle(st, g.size());
}

void BM_ListBuild(benchmark::State& st) {
  omp_set_num_threads(int(st.range(1)));
  Lists l(packing(int(st.range(0))), kSkin);
  for (auto _ : st) {
    l.nl.build(1.0 + kSkin, l.pk.cyl, l.grid, l.cells, l.pk.grains);
    benchmark::ClobberMemory();
  }
  per_particle(st, l.pk.grains.size());
}

// stores: EngineParams::stores (Auto: streamed where the state outgrows kStreamFloor).
using Stores = EngineParams::Stores;
void BM_Step(benchmark::State& st, Stores stores) {
  omp_set_num_threads(int(st.range(1)));
  const Packing& p = packing(int(st.range(0)));
  EngineParams ep;
  ep.cylinder = p.cyl;
  ep.dt = kDt;
  ep.law = kLaw;
  ep.skin = kSkin;
  // The same force per unit of the intruder's cross-section at every size (0.5 at D = 5):
  // the million grains' D = 1 intruder pulled with 0.5 runs through the packing, and the
  // grains it pushes had the lists rebuilt every ~100 steps where the D = 5 one's last
  // ~1,500 (bench/LOG.md).
  const double d = p.intruder.diameter / 5.0;
  ep.external_force = 0.5 * d * d;
  ep.stores = stores;
  System s(ep, p.grains, p.intruder);
  // An iteration is the stretch between two samples of a run at output.sample_every's
  // default, as `granudrag run` advances it (its inner steps are fused passes).
  constexpr long kStretch = 100;
  for (auto _ : st) s.advance(kStretch);
  per_particle(st, kStretch * (p.grains.size() + 1));
  st.counters["steps_per_s"] =
      benchmark::Counter(double(kStretch), benchmark::Counter::kIsIterationInvariantRate);
  // Rebuilds after the constructor's first build (with none, the steps run: a lower bound).
  st.counters["rebuild_every"] = double(s.steps()) / double(std::max(1L, s.rebuilds() - 1));
  st.counters["bytes_per_grain"] = double(s.memory_bytes()) / double(p.grains.size());
  st.counters["grains"] = double(p.grains.size());
  st.counters["streamed"] = double(s.streamed_steps()) / double(std::max(1L, s.steps()));
}

void sizes_and_threads(benchmark::internal::Benchmark* b) {
  for (int size : {0, 1})
    for (int t : {1, 2}) b->Args({size, t});
  b->ArgNames({"large", "threads"})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

BENCHMARK(BM_ForcePass)->Apply(sizes_and_threads);
BENCHMARK(BM_MortonSort)->Apply(sizes_and_threads);
BENCHMARK(BM_ListBuild)->Apply(sizes_and_threads);
// Steps: the default and each store fixed.
#define GD_STEP_VARIANTS(APPLY)                                  \
  BENCHMARK_CAPTURE(BM_Step, full, Stores::Auto) APPLY;          \
  BENCHMARK_CAPTURE(BM_Step, cached, Stores::Cached) APPLY;      \
  BENCHMARK_CAPTURE(BM_Step, streamed, Stores::Streamed) APPLY
GD_STEP_VARIANTS(->Apply(sizes_and_threads));
// A million grains.
GD_STEP_VARIANTS(->Args({2, 1})->Args({2, 2})->ArgNames({"large", "threads"})
                 ->Unit(benchmark::kMicrosecond)->UseRealTime());
BENCHMARK(BM_ForcePass)->Args({2, 1})->Args({2, 2})->ArgNames({"large", "threads"})
    ->Unit(benchmark::kMicrosecond)->UseRealTime();

// The core's rates, for the limit estimate in bench/LOG.md.
// 1 / sqrt(x) by a sqrt and a division (the pair law's), in full vectors from L1.
void BM_RateSqrtDiv(benchmark::State& st) {
  Doubles a(4096, 1.5);
  for (auto _ : st) {
    double* __restrict v = a.data();
#pragma omp simd
    for (std::size_t i = 0; i < a.size(); ++i) v[i] = 1.0 / std::sqrt(v[i] + 1.0);
    benchmark::ClobberMemory();
  }
  st.counters["ns_per_element"] = benchmark::Counter(
      double(a.size()) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RateSqrtDiv);

// a = b + s c over arrays of range(0) KiB in all (one core): bytes moved per second at
// that working-set size (24 bytes per element: two loads and a store).
void BM_RateTriad(benchmark::State& st) {
  const std::size_t n = std::size_t(st.range(0)) * 1024 / 24;
  Doubles a(n, 0.0), b(n, 1.0), c(n, 2.0);
  for (auto _ : st) {
    double* __restrict pa = a.data();
    const double* __restrict pb = b.data();
    const double* __restrict pc = c.data();
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + 0.5 * pc[i];
    benchmark::ClobberMemory();
  }
  st.counters["bytes_per_s"] =
      benchmark::Counter(double(n) * 24, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RateTriad)->Arg(256)->Arg(2048)->Arg(8192)->Arg(262144)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gd

BENCHMARK_MAIN();
