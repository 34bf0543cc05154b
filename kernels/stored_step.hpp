// kernels/stored_step.hpp: the time step of the `full` (default) and `half-stored`
// strategies in two parallel passes over the grains instead of one per kernel:
//
//   pass 1: kick_drift() of integrate.hpp with the packed state of pair_kernel.hpp;
//   (serial: list rebuild if needed, the intruder's contacts)
//   pass 2: pair forces (`full`: each grain's row in registers; `half-stored`: stored per
//           pair, then summed per grain), the wall, the intruder's push, and the closing
//           v += h f.
//
// Each thread owns the same blocks of grains in both passes (grain_share()) and, for
// `half-stored`, the pairs of their rows, so a grain's data stays in the cache of the core
// that updates it. The wall and intruder sums are those of wall_forces() and
// intruder_forces(), in the same order: the forces are bitwise those of the separate
// kernels (pair_forces_full/pair_forces_stored are this pass without wall, intruder and
// kick), for any thread count.
#pragma once
#include <span>

#include "aligned.hpp"
#include "contact.hpp"
#include "forces.hpp"
#include "geometry.hpp"
#include "neighbor_list.hpp"
#include "particles.hpp"

namespace gd {

// Pass 2. Reads pf.packed (written by pass 1 or pack_state) and the intruder's push
// (intruder_push() of forces.hpp). Overwrites the grain forces; with kick, then v += h f.
void forces_stored(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                   std::span<const int> wall_near, std::span<const int> intruder_near,
                   const IntruderPush& push, bool kick, double h, PairForces& pf, Grains& g);

}  // namespace gd
