// kernels/chunk_forces.hpp: the forces of a chunk of consecutive grains, as the passes
// of stored_step.hpp and two_step.hpp compute them: pairs (full list, in registers),
// then the wall, then the intruder's push, in the order of the separate kernels.
#pragma once
#include <algorithm>
#include <cstddef>
#include <span>

#include "contact.hpp"
#include "forces.hpp"
#include "geometry.hpp"
#include "pair_kernel.hpp"

namespace gd {

// Grains a pass takes at a time: their forces stay in L1 until they are finished.
inline constexpr int kChunk = 8 * kGrainBlock;

// The wall's and the intruder's forces on grains [first, last) of `state` added to
// (bx, by, bz)[i - first], and the drive's uniform push.body_fx (0: no loop, so the
// frictionless default keeps its bits). w and c point into the wall and intruder lists at their first
// entries >= first and are left at the first >= last; c0 is the intruder list's start
// (push is indexed by list position).
inline void add_wall_and_push(const ContactLaw& law, const Cylinder& cyl, const double* state,
                              const int*& w, const int* w_end, const int* c0, const int*& c,
                              const int* c_end, const IntruderPush& push, int first, int last,
                              double* bx, double* by, double* bz) {
  for (; w != w_end && *w < last; ++w) {
    const double* a = state + std::size_t(kPackedWidth) * *w;
    wall_contact(law, cyl.radius, 0.5, a[1], a[2], a[5], a[6], by[*w - first], bz[*w - first]);
  }
  for (; c != c_end && *c < last; ++c) {
    const std::size_t k = std::size_t(c - c0);
    bx[*c - first] -= push.fx[k];
    by[*c - first] -= push.fy[k];
    bz[*c - first] -= push.fz[k];
  }
  if (push.body_fx != 0.0)
    for (int i = first; i < last; ++i) bx[i - first] += push.body_fx;
}

// The full list's pair forces on grains [first, last) (first a whole block) of `state`,
// to (bx, by, bz)[i - first].
inline void full_chunk_pairs(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                             const double* state, int n, int ahead, int first, int last,
                             double* bx, double* by, double* bz) {
  full_block_forces(law, cyl, state, nl.block_start().data(), nl.block_index().data(), n,
                    first / kGrainBlock, (last + kGrainBlock - 1) / kGrainBlock, ahead, bx, by,
                    bz);
}

// The forces on grains [first, last) (first a whole block) of `state` with the full list,
// the wall list `wall` and the intruder list `near` (pushes `push`), to (bx, by, bz).
inline void full_chunk_forces(const ContactLaw& law, const Cylinder& cyl, const NeighborList& nl,
                              const double* state, int n, int ahead, std::span<const int> wall,
                              std::span<const int> near, const IntruderPush& push, int first,
                              int last, double* bx, double* by, double* bz) {
  full_chunk_pairs(law, cyl, nl, state, n, ahead, first, last, bx, by, bz);
  const int* w = std::lower_bound(wall.data(), wall.data() + wall.size(), first);
  const int* c = std::lower_bound(near.data(), near.data() + near.size(), first);
  add_wall_and_push(law, cyl, state, w, wall.data() + wall.size(), near.data(), c,
                    near.data() + near.size(), push, first, last, bx, by, bz);
}

// The pushes of intruder_push() for the grains of `near` in [first, last) of `state`,
// computed afresh for the intruder `in` (the other entries are left as they are).
inline void renew_push(const ContactLaw& law, const Cylinder& cyl, const double* state,
                       std::span<const int> near, const Intruder& in, int first, int last,
                       IntruderPush& push) {
  const int* c0 = near.data();
  for (const int* c = std::lower_bound(c0, c0 + near.size(), first);
       c != c0 + near.size() && *c < last; ++c) {
    const double* a = state + std::size_t(kPackedWidth) * *c;
    const double q[6] = {a[0], a[1], a[2], a[4], a[5], a[6]};
    const std::size_t k = std::size_t(c - c0);
    intruder_grain_force(law, cyl, in, q, push.fx[k], push.fy[k], push.fz[k]);
  }
}

}  // namespace gd
