// kernels/pair_kernel.hpp: the inner loops of the step's passes (step.hpp): the
// frictionless pair forces of the full list (the row loop, row_loop.hpp, one grain per
// vector lane) and the fused kicks and drift, reading and writing a packed copy of the
// grain state.
//
// Why packed: the rows of a Verlet list address grains at random, so reading them from
// the structure-of-arrays store takes six gathers per side. On the AMD cores measured
// here a gather of eight doubles costs about as much as eight loads, and the gathers were
// most of the kernel (bench/LOG.md). Packed, one grain's position and velocity are
// one 64-byte line: eight vector loads and a transpose give eight pairs' inputs.
#pragma once
#include "kernels/aligned.hpp"
#include "kernels/contact.hpp"
#include "kernels/geometry.hpp"
#include "kernels/particles.hpp"
#include "kernels/rows.hpp"

namespace gd {

// packed[8 i + c] = (x, y, z, 0, vx, vy, vz, 0)[c] of grain slot i, for i < n; row n is
// a sentinel far outside the cylinder, in contact with nothing (the padding of the
// blocked full list points to it). packed_doubles(n) is the size.
void pack_state(const Grains& g, Doubles& packed);
inline std::size_t packed_doubles(std::size_t n) { return kPackedWidth * (n + 1); }
// Sizes a packed state for n grains; its sentinel row is written when the size changes
// (no kernel writes row n, so it stays).
void size_packed(Doubles& packed, std::size_t n);
// The positions and velocities of a packed state back into the grain arrays.
void unpack_state(const Doubles& packed, Grains& g);

// The frictionless rows: the row loop (row_loop.hpp) with the normal law alone. For the
// grains i of `range` (range.first a whole block), f_i = the sum over its row of the
// blocked list (NeighborList::block_start/block_index), in row order, stored at
// out.fx[i - range.first] (and fy, fz). Each grain's sum is its own, so the result does not
// depend on the thread count; f_ji is computed as exactly -f_ij (every operation is odd in
// r_ij and v_ij), so momentum is conserved to the last bit.
void full_block_forces(const ContactLaw& law, const RowsView& rows, GrainRange range,
                       const ChunkForces& out);

// How far ahead of its own rows the row loop prefetches, for a list whose sweep
// touches grains up to `reach` slots ahead (NeighborList::reach()): just beyond that
// leading edge, so that every row arrives before its first use. Where the grains are in
// slabs the edge runs about two slabs ahead and moves through memory in order, but the
// cell-to-cell jumps of the order inside a slab defeat the hardware's stream detection:
// once the state is out of cache, those first touches were each a memory round trip.
// Beyond kMaxAhead (3-D Morton order, where the edge jumps about) no prefetch: 0.
inline constexpr int kMaxAhead = 16384;
inline int prefetch_ahead(int reach) { return reach <= kMaxAhead ? reach + 64 : 0; }

// The end of a fused pass (step.hpp): the packed state `cur` in, `next` out, and the
// positions (x0, y0, z0) of the last list build to measure the displacements from.
struct DriftRows {
  const double* cur;
  double* next;
  const double *x0, *y0, *z0;
  double h, dt;
  // Whole rows to memory past the caches (non-temporal stores, AVX-512 builds; the others
  // ignore it): where the state outgrows the caches that saves reading each line before
  // it is overwritten. The values are the same either way.
  bool stream;
};
// For the grains of `range` with the forces `f`: v' = (v + h f) + h f and x' = x + dt v'
// from the rows of d.cur to those of d.next. Returns the largest squared() displacement
// of x' from (x0, y0, z0)[i]. Eight grains per vector where the rows allow.
double kick_kick_drift_rows(const DriftRows& d, const ChunkForces& f, GrainRange range);

// Which inner loop this build runs ("avx512", "avx2" or "portable"), for benchmark reports.
const char* pair_kernel_isa();

}  // namespace gd
