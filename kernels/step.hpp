// kernels/step.hpp: the passes over the grains that make a time step.
//
// A step is velocity Verlet: kick (v += h f), drift (x += dt v), [list rebuild], forces,
// kick. The grains' part runs as passes, each over every thread's share of the grains
// (grain_shares.hpp):
//
//   opening pass  kick_drift() of integrate.hpp, which also writes the packed state
//                 (pair_kernel.hpp) the force passes read;
//   closing pass  close_pass(): the forces of the packed state (pairs from the full
//                 list, then the wall, then the intruder's push), stored in the grain
//                 arrays, with the closing kick or without;
//   fused pass    close_open_pass(): the closing pass of one step and the opening pass
//                 of the next in one sweep, packed state in, packed state out (with
//                 friction the spin rows too). The grain arrays are not touched: between
//                 two steps nobody reads them, and one sweep moves half the bytes of two
//                 (bench/LOG.md).
//
// Each chunk of grains gets its forces in the same order from the same inputs whichever
// pass or thread computes it, so the trajectory does not depend on which passes ran, and
// every grain sums its own row of the full list (no pair force is shared), so it does
// not depend on the thread count either. No atomics, no per-thread buffers.
#pragma once
#include <span>

#include "kernels/aligned.hpp"
#include "kernels/bumpy_wall.hpp"
#include "kernels/contact.hpp"
#include "kernels/forces.hpp"
#include "kernels/geometry.hpp"
#include "kernels/grain_shares.hpp"
#include "kernels/history.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/particles.hpp"

namespace gd {

// What the force passes read besides the state: the law, the domain, the lists of the
// last rebuild and the positions they were built from, the intruder and the time step.
struct StepContext {
  const ContactLaw& law;
  const Cylinder& cyl;
  const NeighborList& nl;
  std::span<const int> wall_near, intruder_near;
  const Doubles &rx, &ry, &rz;
  const Intruder& intruder;
  double dt;
  // With friction (law.frictional()): the contacts' histories, advanced by the pass where
  // update_history (not in the force evaluation of a starting state). Null without.
  ContactHistory* history = nullptr;
  bool update_history = true;
  // The bumpy wall and its bump list (beside wall_near); null: the smooth wall.
  const BumpyWall* bumps = nullptr;
  std::span<const int> bump_start = {}, bump_index = {};
};

// The packed states a step reads and writes, kept between steps.
struct StepBuffers {
  Doubles packed;  // the state the next force pass reads
  Doubles next;    // the state close_open_pass() writes; then swapped with packed
  Doubles spins;   // with friction: the spins as rows (friction.hpp: pack_spins())
  Doubles spins_next;  // the spins close_open_pass() writes; then swapped with spins
};

// Grains a pass takes at a time: their forces stay in L1 until they are finished.
inline constexpr int kChunk = 8 * kGrainBlock;

// The forces on the grains of buf.packed, stored in g.f; with `kick`, then v += h f on
// g.v (which must hold the packed state's velocities). With friction also the torques,
// in g.t, and with `kick` w += h t / I on g.w. The intruder's contact forces on
// the grains go to `push` (add_push_to_intruder() then gives the intruder's share).
void close_pass(const StepContext& ctx, IntruderPush& push, bool kick, GrainShares& shares,
                StepBuffers& buf, Grains& g);

// The closing pass and the next opening pass of n grains: with the forces f of
// buf.packed, v' = (v + h f) + h f and x' = x + dt v' go to buf.next, which is then
// swapped with buf.packed. Returns the largest squared displacement of x' from the
// reference positions. `push` as in close_pass(). With `stream`, the next state goes to
// memory past the caches (kick_kick_drift_rows()): the same values. With friction the
// spins too: buf.spins (rows of the current spins, pack_spins()) in, w' = (w + h t / I) +
// h t / I out, the operations of close_pass()'s kick and the next opening kick.
double close_open_pass(const StepContext& ctx, IntruderPush& push, int n, GrainShares& shares,
                       StepBuffers& buf, bool stream);

}  // namespace gd
