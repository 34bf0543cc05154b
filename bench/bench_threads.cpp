// bench/bench_threads.cpp: what the machine charges for threads working together, for
// the 2-thread analysis in bench/LOG.md (fifth round):
//
//   BM_LineRoundTrip  one cache line handed from one thread to the other and back
//   BM_ForkJoin       an empty `#pragma omp parallel`
//   BM_TeamPass       an empty run_team() (kernels/team.hpp): what a pass of a step costs
//                     besides its work
//
// Run with as many threads as the passes use, e.g.
//   OMP_NUM_THREADS=2 build/release/bench/bench_threads
// BM_LineRoundTrip puts its two threads on the first two processors the process may use
// (taskset the process to choose others).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <string>
#include <thread>

#include "kernels/team.hpp"

namespace gd {
namespace {

// The k-th processor the process may run on (-1 if none).
int allowed_cpu(int k) {
  cpu_set_t s;
  if (sched_getaffinity(0, sizeof s, &s) != 0) return -1;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &s) && k-- == 0) return c;
  return -1;
}

void pin_to(int cpu) {
  cpu_set_t s;
  CPU_ZERO(&s);
  CPU_SET(cpu, &s);
  pthread_setaffinity_np(pthread_self(), sizeof s, &s);
}

void BM_LineRoundTrip(benchmark::State& st) {
  const int here = allowed_cpu(0), there = allowed_cpu(1);
  if (there < 0) {
    st.SkipWithError("needs two processors");
    return;
  }
  cpu_set_t before;
  pthread_getaffinity_np(pthread_self(), sizeof before, &before);
  pin_to(here);
  alignas(64) std::atomic<long> line{0};
  std::atomic<bool> stop{false};
  std::thread echo([&] {
    pin_to(there);
    long seen = 0;
    while (!stop.load(std::memory_order_relaxed)) {
      const long v = line.load(std::memory_order_acquire);
      if (v != seen && (v & 1)) {
        line.store(v + 1, std::memory_order_release);
        seen = v + 1;
      }
    }
  });
  long v = 0;
  for (auto _ : st) {
    line.store(++v, std::memory_order_release);  // odd: the other thread's turn
    ++v;
    while (line.load(std::memory_order_acquire) != v) {
    }
  }
  stop = true;
  echo.join();
  pthread_setaffinity_np(pthread_self(), sizeof before, &before);
  st.SetLabel("cpu " + std::to_string(here) + " to " + std::to_string(there) + " and back");
}
BENCHMARK(BM_LineRoundTrip)->UseRealTime();

void BM_ForkJoin(benchmark::State& st) {
  const int nt = omp_get_max_threads();
  for (auto _ : st) {
#pragma omp parallel num_threads(nt)
    {
      int t = omp_get_thread_num();
      benchmark::DoNotOptimize(t);
    }
  }
  st.counters["threads"] = nt;
}
BENCHMARK(BM_ForkJoin)->UseRealTime();

void BM_TeamPass(benchmark::State& st) {
  const int nt = omp_get_max_threads();
  for (auto _ : st) run_team(nt, [](int t) { benchmark::DoNotOptimize(t); });
  st.counters["threads"] = nt;
}
BENCHMARK(BM_TeamPass)->UseRealTime();

}  // namespace
}  // namespace gd

BENCHMARK_MAIN();
