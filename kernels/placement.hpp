// kernels/placement.hpp: which cores the threads of a team run on.
//
// A team that owns every core the process may use (threads == the CPUs of its affinity
// mask, the default `run.threads = 0` on a workstation, or a Slurm job's cpuset) has each
// thread pinned to one core. Unpinned, the kernel may wake two threads of the team on one
// core while another process keeps the other busy (even at nice 19: it is not idle), and
// then every barrier costs one thread a time slice: beside two niced single-thread runs
// on two cores, 3 of 15 two-thread runs ran 10-100x slower (bench/LOG.md 2026-12-19).
// Pinning does not touch the arithmetic: the bits depend on the thread count only.
//
// A smaller team is left to the scheduler (two 1-thread runs side by side must not share
// a core), a larger one too; and so is any team when OMP_PROC_BIND, OMP_PLACES or
// GOMP_CPU_AFFINITY is set: then OpenMP places the threads as the user asked.
#pragma once

namespace gd {

// Pins or unpins the threads of a team of nt as above; a no-op when the team was already
// placed for nt, and where the system has no affinity calls.
void place_team(int nt);

// Whether OMP_PROC_BIND, OMP_PLACES or GOMP_CPU_AFFINITY is set (read once): OpenMP
// places the threads then.
bool user_places_threads();

// The CPUs the process was started on (its affinity mask at first use): 0 where unknown.
int owned_cpus();

}  // namespace gd
