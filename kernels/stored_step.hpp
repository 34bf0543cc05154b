// kernels/stored_step.hpp: the time step of the `full` (default) and `half-stored`
// strategies as parallel passes over the grains instead of one per kernel:
//
//   pass 1: kick_drift() of integrate.hpp with the packed state of pair_kernel.hpp;
//   (serial: list rebuild if needed, the intruder's contacts; fused passes compute the
//   latter themselves, see forces_kick_drift())
//   pass 2: forces_stored(): pair forces (`full`: each grain's row in registers;
//           `half-stored`: stored per pair, then summed per grain), the wall, the
//           intruder's push, and the closing v += h f.
//
// Between two steps whose full-step velocities nobody reads, pass 2 and the next pass 1
// run as one: forces_kick_drift() reads the packed state, never the grain arrays, and
// writes the next packed state. That halves the bytes a step moves (bench/RESULTS.md);
// System::advance() decides when it applies.
//
// Each thread owns the same blocks of grains in every pass (grain_shares.hpp; both
// passes record their threads' times there) and, for
// `half-stored`, the pairs of their rows, so a grain's data stays in the cache of the core
// that updates it. The wall and intruder sums are those of wall_forces() and
// intruder_forces(), in the same order: the forces are bitwise those of the separate
// kernels (pair_forces_full/pair_forces_stored are pass 2 without wall, intruder and
// kick), for any thread count, and forces_kick_drift() does the operations of pass 2 and
// pass 1 in their order, so the trajectory does not depend on which passes ran.
#pragma once
#include <span>

#include "aligned.hpp"
#include "contact.hpp"
#include "forces.hpp"
#include "geometry.hpp"
#include "grain_shares.hpp"
#include "neighbor_list.hpp"
#include "particles.hpp"

namespace gd {

// Pass 2. Reads pf.packed (written by pass 1 or pack_state) and the intruder's push
// (intruder_push() of forces.hpp). Overwrites the grain forces; with kick, then v += h f.
void forces_stored(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                   std::span<const int> wall_near, std::span<const int> intruder_near,
                   IntruderPush& push, bool kick, double h, GrainShares& shares,
                   PairForces& pf, Grains& g);

// Pass 2 and the next pass 1 of n grains. pf.packed holds positions x and half-step
// velocities v; with the forces f of that state: v' = (v + h f) + h f, x' = x + dt v',
// written to pf.next, which is then swapped with pf.packed. Returns the largest squared
// displacement of x' from (rx, ry, rz). The grain arrays are not touched. With `renew`
// (the intruder), the grains' pushes are computed in the pass, each where its chunk is,
// as intruder_push() would (add_push_to_intruder() then gives the intruder's force);
// without, `push` is read as it is. With `stream`, the next state goes to memory past
// the caches (kick_kick_drift_rows()): the same values.
double forces_kick_drift(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                         std::span<const int> wall_near, std::span<const int> intruder_near,
                         IntruderPush& push, const Intruder* renew, double h, double dt, const Doubles& rx,
                         const Doubles& ry, const Doubles& rz, int n, GrainShares& shares,
                         PairForces& pf, bool stream = false);

}  // namespace gd
