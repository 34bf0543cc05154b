// kernels/stored_step.hpp: the time step of the stored-pair strategy (the default) in
// two parallel passes over the grains instead of one per kernel:
//
//   pass 1: v += h f, x += dt v, the packed state of pair_kernel.hpp, the largest
//           displacement since the list build;
//   (serial: list rebuild if needed, the intruder's contacts)
//   pass 2: pair forces stored, then per grain: its pair sum, the wall, the intruder's
//           push, and the closing v += h f.
//
// Each thread owns the same block of grains in both passes and the pairs of their rows,
// so a grain's data stays in the cache of the core that updates it. The sums are the
// ones of pair_forces_stored(), wall_forces() and intruder_forces(), in the same order:
// the forces are bitwise those of the separate kernels, for any thread count.
#pragma once
#include <span>

#include "aligned.hpp"
#include "contact.hpp"
#include "forces.hpp"
#include "geometry.hpp"
#include "neighbor_list.hpp"
#include "particles.hpp"

namespace gd {

// First grain of thread t's share when n grains are shared by nt threads, in whole
// blocks of kGrainBlock.
inline int grain_share(int n, int t, int nt) {
  const int blocks = (n + kGrainBlock - 1) / kGrainBlock;
  const int b = int((long long)blocks * t / nt);
  return b * kGrainBlock < n ? b * kGrainBlock : n;
}

// Pass 1. Returns the largest squared displacement from (rx, ry, rz).
double kick_drift_pack(Grains& g, double h, double dt, const Doubles& rx, const Doubles& ry,
                       const Doubles& rz, Doubles& packed);

// The intruder's contacts with the grains of `near` (serial, list order): the force
// -f_j on each of them goes to (gx, gy, gz)[k] for near[k]; their sum is added to in.f.
struct IntruderPush {
  Doubles fx, fy, fz;
};
void intruder_push(const ContactLaw& law, const Cylinder& cyl, std::span<const int> near,
                   const Grains& g, Intruder& in, IntruderPush& push);

// Pass 2. Reads pf.packed (written by pass 1 or pack_state). Overwrites the grain
// forces; with kick, then v += h f.
void forces_stored(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                   std::span<const int> wall_near, std::span<const int> intruder_near,
                   const IntruderPush& push, bool kick, double h, PairForces& pf, Grains& g);

}  // namespace gd
