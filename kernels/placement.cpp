// kernels/placement.cpp: see placement.hpp.
#include "kernels/placement.hpp"

#include <omp.h>

#include <cstdlib>

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

namespace gd {
namespace {

#ifdef __linux__
// The mask the process started with, read before any thread is pinned.
const cpu_set_t& start_mask() {
  static const cpu_set_t mask = [] {
    cpu_set_t m;
    CPU_ZERO(&m);
    if (sched_getaffinity(0, sizeof m, &m) != 0) CPU_ZERO(&m);
    return m;
  }();
  return mask;
}

// The k-th CPU of the start mask.
int nth_cpu(int k) {
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &start_mask()) && k-- == 0) return c;
  return -1;
}
#endif

}  // namespace

bool user_places_threads() {
  static const bool set =
      std::getenv("OMP_PROC_BIND") || std::getenv("OMP_PLACES") || std::getenv("GOMP_CPU_AFFINITY");
  return set;
}

int owned_cpus() {
#ifdef __linux__
  return CPU_COUNT(&start_mask());
#else
  return 0;
#endif
}

void place_team(int nt) {
#ifdef __linux__
  static int placed_for = 1;  // a team of one runs where it was started
  if (nt == placed_for || user_places_threads() || owned_cpus() < 2) return;
  const bool pin = nt == owned_cpus();
  // Every thread of the team sets its own mask: one core when pinned, else the start
  // mask back (threads that were pinned for another team size, and threads OpenMP made
  // since, which inherit the pinned mask of the thread that made them).
#pragma omp parallel num_threads(nt)
  {
    cpu_set_t m = start_mask();
    if (pin) {
      CPU_ZERO(&m);
      CPU_SET(nth_cpu(omp_get_thread_num()), &m);
    }
    pthread_setaffinity_np(pthread_self(), sizeof m, &m);
  }
  placed_for = nt;
#else
  (void)nt;
#endif
}

}  // namespace gd
