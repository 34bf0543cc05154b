// kernels/team.hpp: the threads of a stretch of time steps, kept running between its
// passes.
//
// Why: each `#pragma omp parallel` forks and joins its team, 2.3 - 2.5 us with two
// threads on the 2-core test machine, where a cache line takes 0.1 - 0.5 us from one core
// to the other and back (bench/bench_threads, bench/RESULTS.md fifth round); a step at
// 12,478 grains takes ~100 us there. Inside hold(), the other threads wait in a spin loop
// and each pass costs one publication and one count of the threads done (~0.15 us).
//
// The passes do the same work on the same threads either way (thread t runs body(t)), so
// the bits do not depend on whether a pass ran held or not.
#pragma once
#include <omp.h>
#if defined(__linux__)
#include <sched.h>
#endif

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

namespace gd {

// The thread contract of the engine: the passes split their work by omp_get_thread_num()
// over omp_get_max_threads() shares, so every parallel region must get the whole team.
// OpenMP may give fewer threads under OMP_DYNAMIC=true or OMP_THREAD_LIMIT; this turns
// dynamic adjustment off and lowers the count to the limit, so the team is what the
// passes count on. The bits do not change where the force path keeps them at any thread
// count. Returns the team size. Called where the System starts and before each advance().
inline int settle_team() {
  if (omp_get_dynamic()) omp_set_dynamic(0);
  const int limit = omp_get_thread_limit();
  if (omp_get_max_threads() > limit) omp_set_num_threads(limit);
  return omp_get_max_threads();
}

// The largest of values found by the threads of a pass, one cache line per thread (max
// is exact, so the order they are combined in does not matter).
// Up to kInline threads it lives on the stack: passes run every step.
class ThreadMax {
 public:
  explicit ThreadMax(int nt) : n_(nt), heap_(nt > kInline ? nt : 0) {}
  double& operator[](int t) { return slots()[t].v; }
  double value() {
    double m = 0.0;
    for (int t = 0; t < n_; ++t) m = std::max(m, slots()[t].v);
    return m;
  }

 private:
  static constexpr int kInline = 16;
  struct alignas(64) Slot {
    double v = 0.0;
  };
  Slot* slots() { return heap_.empty() ? inline_ : heap_.data(); }
  int n_;
  Slot inline_[kInline];
  std::vector<Slot> heap_;
};

class Team {
 public:
  Team() = default;
  // Scratch: a copy starts idle.
  Team(const Team&) {}
  Team& operator=(const Team&) { return *this; }

  // body(t) for t in [0, nt) on nt threads; returns when all have returned. Inside
  // hold(nt) on its threads; otherwise in a parallel region of its own. A body may use
  // `#pragma omp barrier` (all nt threads run it).
  template <class Body>
  void run(int nt, Body&& body) {
    if (nt == 1) {
      body(0);
      return;
    }
    if (held_ == 0) {
#pragma omp parallel num_threads(nt)
      body(omp_get_thread_num());
      return;
    }
    // Inside a hold, a region of its own would be nested and run on one thread alone.
    if (held_ != nt) throw std::logic_error("Team::run: another thread count inside hold()");
    task_ = [](void* b, int t) { (*static_cast<Body*>(b))(t); };
    body_ = &body;
    done_.v.store(0, std::memory_order_relaxed);
    gen_.v.fetch_add(1, std::memory_order_release);  // publishes task_, body_ and all before
    body(0);
    for (int spins = 0; done_.v.load(std::memory_order_acquire) != unsigned(nt - 1);) wait(spins);
  }

  // The processors this process may run on.
  static int usable_cpus() {
    static const int n = [] {
#if defined(__linux__)
      cpu_set_t set;
      if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
#endif
      return int(std::max(1u, std::thread::hardware_concurrency()));
    }();
    return n;
  }

  // Whether hold(nt) holds threads: two or more, and no more than the processors this
  // process may run on. With more threads than processors a spinning thread would take
  // the processor of the one it waits for; OpenMP's own regions then sleep instead.
  static bool holds(int nt) { return nt >= 2 && nt <= usable_cpus(); }
  // Inside hold(), on the threads it holds.
  bool held() const { return held_ != 0; }

  // driver() on the calling thread as thread 0 of nt, the others held for its run()s
  // (where holds(nt); otherwise driver() alone, its passes in regions of their own);
  // returns (or rethrows) when driver() does. Not to be nested; the driver must not
  // start parallel regions of its own other than through run().
  template <class Driver>
  void hold(int nt, Driver&& driver) {
    if (!holds(nt)) {
      driver();
      return;
    }
    std::exception_ptr error;
    bool ran = false;
    const unsigned start = gen_.v.load(std::memory_order_relaxed);
#pragma omp parallel num_threads(nt)
    {
      const int t = omp_get_thread_num();
      if (omp_get_num_threads() == nt) {
        if (t == 0) {
          held_ = nt;
          try {
            driver();
          } catch (...) {
            error = std::current_exception();
          }
          ran = true;
          held_ = 0;
          task_ = nullptr;
          gen_.v.fetch_add(1, std::memory_order_release);
        } else {
          serve(t, start);
        }
      }
    }
    if (!ran) driver();  // fewer threads than asked for: passes run in regions of their own
    if (error) std::rethrow_exception(error);
  }

 private:
  // One turn of a wait: spin (a pass is at most ~100 us away), and after ~10^4 turns
  // give the processor up each time, should another process be running on it.
  static void wait(int& spins) {
    if (spins < (1 << 14)) {
      ++spins;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }

  // A held thread: each generation after `seen` is a pass to run, or the end (no task).
  void serve(int t, unsigned seen) {
    for (;;) {
      unsigned g;
      for (int spins = 0; (g = gen_.v.load(std::memory_order_acquire)) == seen;) wait(spins);
      seen = g;
      if (!task_) return;
      task_(body_, t);
      done_.v.fetch_add(1, std::memory_order_release);
    }
  }

  struct alignas(64) Line {
    std::atomic<unsigned> v{0};
  };
  Line gen_, done_;  // one cache line each: the master writes one, the others the other
  void (*task_)(void*, int) = nullptr;
  void* body_ = nullptr;
  int held_ = 0;
};

}  // namespace gd
