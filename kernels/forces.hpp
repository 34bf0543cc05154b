// kernels/forces.hpp: the force kernels. Every kernel evaluates contact_scale() from
// contact.hpp; none uses atomics. Pair kernels overwrite the grain forces; the wall
// and intruder kernels add to them, so the order of a force evaluation is
// pairs -> wall -> intruder.
#pragma once
#include <atomic>
#include <memory>
#include <span>
#include <vector>

#include "aligned.hpp"
#include "contact.hpp"
#include "geometry.hpp"
#include "neighbor_list.hpp"
#include "particles.hpp"
#include "team.hpp"

namespace gd {

struct PairForces;

// How far a thread's first sweep of two_step.hpp has got: the first block it has not
// finished. One cache line each, so that a thread's updates do not stall the others.
struct alignas(64) SweepMark {
  std::atomic<int> next{0};
};
// One mark per thread, kept between steps. Scratch: a copy starts without any.
class SweepMarks {
 public:
  SweepMarks() = default;
  SweepMarks(const SweepMarks&) {}
  SweepMarks& operator=(const SweepMarks&) { return *this; }
  SweepMark* get(int threads) {
    if (size_ < threads) marks_ = std::make_unique<SweepMark[]>(size_ = threads);
    return marks_.get();
  }

 private:
  std::unique_ptr<SweepMark[]> marks_;
  int size_ = 0;
};

// Full list: thread owns rows i and writes only f_i, eight grains per vector
// (pair_kernel.hpp: full_block_forces). Bitwise the same for any thread count. Uses
// pf.packed as scratch. The pair part of forces_stored() (stored_step.hpp), alone.
void pair_forces_full(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                      PairForces& pf, Grains& g);

// Per-thread force buffers for the half-list kernel, reused between steps.
struct ThreadForces {
  std::vector<Doubles> fx, fy, fz;
};

// Half list: each pair once; thread t accumulates into its own buffer, then the buffers
// are summed slot by slot in thread order. Bitwise the same for a fixed thread count.
void pair_forces_half(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                      ThreadForces& buf, Grains& g);

// Per-pair force storage for the stored-pair kernel, reused between steps.
struct PairForces {
  Doubles f;       // (fx, fy, fz, 0) per pair, pair_kernel.hpp
  Doubles packed;  // the grain state as pair_kernel.hpp reads it
  Doubles next;    // the state forces_kick_drift() writes (stored_step.hpp)
  SweepMarks marks;  // two_step.hpp
  Team team;         // the threads the passes run on (team.hpp)
};

// Half list, pair-parallel: one vectorised loop over all pairs stores f_ij, then each
// grain gathers its row (+) and its column (-) in a fixed order. Bitwise the same for
// any thread count; each pair is evaluated once. Needs the list's transpose.
void pair_forces_stored(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                        PairForces& pf, Grains& g);

enum class ForceStrategy {
  FullList,         // pair_forces_full
  HalfListBuffers,  // pair_forces_half
  HalfListStored,   // pair_forces_stored
};

// The list each strategy reads.
inline ListKind list_kind(ForceStrategy s) {
  return s == ForceStrategy::FullList ? ListKind::Full : ListKind::Half;
}

// Scratch of the strategies that need it, kept between steps.
struct ForceWorkspace {
  ThreadForces threads;
  PairForces pairs;
};

// Pair forces by the chosen strategy (overwrites the grain forces).
void pair_forces(ForceStrategy s, const ContactLaw& law, const Cylinder& cyl,
                 const NeighborList& nl, ForceWorkspace& ws, Grains& g);

// Smooth cylindrical wall, an infinite-mass partner at radius R. A particle of radius a
// at distance rho from the axis overlaps it by rho + a - R; the wall pushes back however
// deep the overlap. `near` lists the grains that can touch the wall.
void wall_forces(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near, Grains& g);
void wall_force_intruder(const ContactLaw& law, const Cylinder& cyl, Intruder& in);

// The intruder's contacts with the grains of `near` (serial, list order): the force
// -f_j on each of them goes to (gx, gy, gz)[k] for near[k]; their sum is added to in.f.
struct IntruderPush {
  Doubles fx, fy, fz;
  // A uniform axial force on every grain, added with the pushes: the reaction of the
  // momentum-conserving drive (EngineParams::counterforce), 0 otherwise.
  double body_fx = 0.0;
};
void intruder_push(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                   const Grains& g, Intruder& in, IntruderPush& push);
// The same, reading the grains from a packed state (pair_kernel.hpp).
void intruder_push(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                   const Doubles& packed, Intruder& in, IntruderPush& push);
// intruder_push() is these two: each grain's contact force on the intruder (q: the
// grain's x y z vx vy vz), then their sum in list order added to in.f. Out of line, so
// that every caller computes the force by the same instructions.
void intruder_grain_force(const ContactLaw& law, const Cylinder& cyl, const Intruder& in,
                          const double* q, double& fx, double& fy, double& fz);
void add_push_to_intruder(const IntruderPush& push, Intruder& in);
// Room for the pushes of m grains.
void size_push(IntruderPush& push, std::size_t m);

// Intruder-grain contacts over the grains in `near` (serial, in list order). Adds -f to
// each grain and the sum of f to the intruder's force, and push.body_fx to every grain;
// `push` is scratch.
void intruder_forces(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                     Grains& g, Intruder& in, IntruderPush& push);

}  // namespace gd
