// kernels/pair_kernel.hpp: the inner loop of the stored-pair strategy, f_p = s_p r_p for
// a range of pairs of a half list, reading a packed copy of the grain state.
//
// Why packed: the pairs of a Verlet list address grains at random, so reading them from
// the structure-of-arrays store takes six gathers per side. On the AMD cores measured
// here a gather of eight doubles costs about as much as eight loads, and the gathers were
// most of the kernel (bench/RESULTS.md). Packed, one grain's position and velocity are
// one 64-byte line: eight vector loads and a transpose give eight pairs' inputs.
#pragma once
#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "aligned.hpp"
#include "contact.hpp"
#include "geometry.hpp"
#include "particles.hpp"

namespace gd {

// Doubles per grain in the packed state: x y z 0 vx vy vz 0.
inline constexpr int kPackedWidth = 8;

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

// Pairs come in blocks of kPairBlock; a thread takes whole blocks, and every pair is
// evaluated by the same instructions whichever block or thread it falls in, so the
// stored forces do not depend on the thread count.
inline constexpr int kPairBlock = 8;

// Pair forces are stored four doubles per pair, (fx, fy, fz, 0), so that a grain sums
// one vector per pair it takes part in. Storage for m pairs: pair_force_doubles(m).
inline constexpr int kForceWidth = 4;
inline std::size_t pair_force_doubles(int m) {
  return std::size_t(kForceWidth) * kPairBlock * ((m + kPairBlock - 1) / kPairBlock);
}

// For the pairs p in blocks [block_begin, block_end) of the m pairs (row[p], idx[p]):
// f[4p .. 4p+2] = contact_scale(...) * r_p, r_p = r_row - r_idx (minimum image). The
// slots of a last, partial block beyond m are written with copies and never read.
void store_pair_forces(const ContactLaw& law, const Cylinder& cyl, const double* packed,
                       const int* row, const int* idx, int m, int block_begin, int block_end,
                       double* f);

// The pair force on grain i: its row's pairs added, then its column's subtracted, in
// list order (a fixed order: the sum does not depend on the thread count).
inline void sum_pair_forces(const double* __restrict f, const int* __restrict start,
                            const int* __restrict cstart, const int* __restrict cpairs, int i,
                            double& fx, double& fy, double& fz) {
#if defined(__AVX__)
  // One 256-bit vector per pair; the same additions, in the same order, as below.
  __m256d s = _mm256_setzero_pd();
  for (int p = start[i]; p < start[i + 1]; ++p)
    s = _mm256_add_pd(s, _mm256_load_pd(f + kForceWidth * p));
  for (int q = cstart[i]; q < cstart[i + 1]; ++q)
    s = _mm256_sub_pd(s, _mm256_load_pd(f + kForceWidth * cpairs[q]));
  alignas(32) double out[kForceWidth];
  _mm256_store_pd(out, s);
  fx = out[0], fy = out[1], fz = out[2];
#else
  double sx = 0, sy = 0, sz = 0;
  for (int p = start[i]; p < start[i + 1]; ++p)
    sx += f[kForceWidth * p], sy += f[kForceWidth * p + 1], sz += f[kForceWidth * p + 2];
  for (int q = cstart[i]; q < cstart[i + 1]; ++q) {
    const double* o = f + kForceWidth * cpairs[q];
    sx -= o[0], sy -= o[1], sz -= o[2];
  }
  fx = sx, fy = sy, fz = sz;
#endif
}

// The full-list kernel on the blocked list (NeighborList::block_start/block_index):
// for the grains of blocks [block_begin, block_end), f_i = sum over its row, in row order,
// one grain per vector lane, stored at fx[i - kGrainBlock * block_begin] (and fy, fz). Each grain's sum is its own, so the result does not depend on
// the thread count; f_ji is computed as exactly -f_ij (every operation is odd in r_ij and
// v_ij), so momentum is conserved to the last bit. With ahead > 0, each block first asks
// for the rows `ahead` slots further on to be brought into cache (see prefetch_ahead()).
void full_block_forces(const ContactLaw& law, const Cylinder& cyl, const double* packed,
                       const int* block_start, const int* block_index, int n, int block_begin,
                       int block_end, int ahead, double* fx, double* fy, double* fz);

// How far ahead of its own rows the full-list kernel prefetches, for a list whose sweep
// touches grains up to `reach` slots ahead (NeighborList::reach()): just beyond that
// leading edge, so that every row arrives before its first use. Where the grains are in
// slabs the edge runs about two slabs ahead and moves through memory in order, but the
// cell-to-cell jumps of the order inside a slab defeat the hardware's stream detection:
// once the state is out of cache, those first touches were each a memory round trip.
// Beyond kMaxAhead (3-D Morton order, where the edge jumps about) no prefetch: 0.
inline constexpr int kMaxAhead = 16384;
inline int prefetch_ahead(int reach) { return reach <= kMaxAhead ? reach + 64 : 0; }

// The end of a fused step (stored_step.hpp) for grains [first, last): with the forces
// fx[i - first] (fy, fz) and the rows of `cur`, v' = (v + h f) + h f and x' = x + dt v'
// go to the rows of `next`. Returns the largest squared() displacement of x' from
// (x0, y0, z0)[i]. Eight grains per vector where the rows allow. With `stream`, whole
// rows go to memory past the caches (non-temporal stores, AVX-512 builds; the others
// ignore it): where the state outgrows the caches that saves reading each line before it
// is overwritten. The values are the same either way.
double kick_kick_drift_rows(const double* cur, const double* fx, const double* fy,
                            const double* fz, int first, int last, double h, double dt,
                            const double* x0, const double* y0, const double* z0, double* next,
                            bool stream);

// Which inner loop this build runs ("avx512" or "portable"), for benchmark reports.
const char* pair_kernel_isa();

}  // namespace gd
