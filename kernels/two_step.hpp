// kernels/two_step.hpp: two fused steps (stored_step.hpp's forces_kick_drift()) in one
// sweep over the grains, for the full list.
//
// Why: once the grains outgrow the caches, a fused step streams the whole state, the
// list and the reference positions from memory (about 270 bytes per grain), and one
// core's bandwidth, not its arithmetic, sets the pace. Here a second sweep trails the
// first by a few slabs: it computes step t + 2 from the rows of step t + 1 while they
// are still in cache, and reads the list and the reference positions the first sweep
// has just brought in. The state of t + 1 is still written out whole, as the step after
// it may find the list expired and need it.
//
// Order: each thread sweeps its share for step t + 1 (state A -> B) and, behind it,
// step t + 2 (B -> A) on every block b whose neighbours lie in blocks its own first
// sweep has finished (NeighborList::block_low/high(b) inside its share, high(b)
// already swept). As the list holds each pair twice, the same blocks are all those that
// read b's row of A in the first sweep, so overwriting it is safe. Blocks with a
// neighbour in another share or across the periodic seam are done at the end of a first
// sweep: a thread's own blocks that reach into the next share, and the next thread's
// that reach back into its own, once that thread's progress mark (SweepMark) says the
// rows they read are written; no barrier. The intruder's push on a grain at t + 1 depends on that grain
// and the intruder alone, so it is computed where the grain's block is (the intruder's
// own force, their sum, is left to the caller). The second step is computed whether or
// not the list outlives the first: the caller keeps it or falls back on B. Every block
// of either sweep is computed by the same instructions from the same inputs as in
// forces_kick_drift(), so the trajectory is bitwise that of two single fused steps.
#pragma once
#include <span>

#include "aligned.hpp"
#include "contact.hpp"
#include "forces.hpp"
#include "geometry.hpp"
#include "grain_shares.hpp"
#include "neighbor_list.hpp"

namespace gd {

// Two steps of forces_kick_drift() (full list) from pf.packed: the first with the
// intruder's push `push`, the second with the push of the intruder `next_in` (its state
// at t + 1) on the grains of state t + 1, which replaces `push` (add_push_to_intruder()
// then gives the intruder's force at t + 1). Afterwards pf.next holds state t + 1 and
// pf.packed state t + 2; worst1 and worst2 are their largest squared displacements from
// (rx, ry, rz). With `stream`, state t + 2 goes to memory past the caches
// (kick_kick_drift_rows()); state t + 1, which the second sweep reads, never does.
void forces_kick_drift_twice(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                             std::span<const int> wall_near, std::span<const int> intruder_near,
                             IntruderPush& push, const Intruder& next_in, double h, double dt,
                             const Doubles& rx, const Doubles& ry, const Doubles& rz, int n,
                             GrainShares& shares, PairForces& pf, double& worst1,
                             double& worst2, bool stream = false);

}  // namespace gd
