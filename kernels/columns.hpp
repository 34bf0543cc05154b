// kernels/columns.hpp: rows of a packed array read as columns, one grain per lane: what the
// models of the row loop (row_loop.hpp) load, in the lane types of lanes.hpp. Every lane
// type reads the same values; only the shuffles differ.
#pragma once
#include <cstddef>

#include "kernels/lanes.hpp"
#include "kernels/rows.hpp"

namespace gd {

// Columns 0, 1, 2 of the rows base + stride ids[l], lane l.
inline void columns3(const double* base, std::size_t stride, const int* ids, double out[3]) {
  const double* r = base + stride * std::size_t(ids[0]);
  out[0] = r[0], out[1] = r[1], out[2] = r[2];
}

#if defined(__AVX2__)
// Four rows (32-byte aligned) by a 4x4 transpose; column 3 is never formed.
inline void load_columns4(const double* base, std::size_t stride, const int* ids, __m256d& a,
                          __m256d& b, __m256d& c) {
  __m256d r[4];
  for (int l = 0; l < 4; ++l) r[l] = _mm256_load_pd(base + stride * std::size_t(ids[l]));
  const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]), t1 = _mm256_unpackhi_pd(r[0], r[1]);
  const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]), t3 = _mm256_unpackhi_pd(r[2], r[3]);
  a = _mm256_permute2f128_pd(t0, t2, 0x20);  // r0[0] r1[0] r2[0] r3[0]
  b = _mm256_permute2f128_pd(t1, t3, 0x20);  // column 1
  c = _mm256_permute2f128_pd(t0, t2, 0x31);  // column 2
}
#endif

#if !defined(__AVX512F__) && defined(__AVX2__) && defined(__FMA__)
inline void columns3(const double* base, std::size_t stride, const int* ids, lanes::Lanes4 out[3]) {
  load_columns4(base, stride, ids, out[0].v, out[1].v, out[2].v);
}
#endif

#if defined(__AVX512F__)
// Eight rows: two 4x4 transposes.
inline void columns3(const double* base, std::size_t stride, const int* ids, lanes::Lanes8 out[3]) {
  __m256d lo[3], hi[3];
  load_columns4(base, stride, ids, lo[0], lo[1], lo[2]);
  load_columns4(base, stride, ids + 4, hi[0], hi[1], hi[2]);
  for (int c = 0; c < 3; ++c) out[c].v = _mm512_insertf64x4(_mm512_castpd256_pd512(lo[c]), hi[c], 1);
}
#endif

// Position and velocity of grains ids[l] of a packed state (pair_kernel.hpp), lane l.
template <class V>
struct GrainColumns {
  V x[3], v[3];
};
template <class V>
inline GrainColumns<V> load_grains(const double* packed, const int* ids) {
  GrainColumns<V> c;
  columns3(packed, kPackedWidth, ids, c.x);
  columns3(packed + 4, kPackedWidth, ids, c.v);
  return c;
}

#if defined(__AVX512F__)
// In place 8x8 transpose of eight rows: rows to columns and back; 24 shuffles, of which
// the compiler drops those of outputs never read.
inline void transpose8(__m512d r[8]) {
  // t0 = (r0[0] r1[0] | r0[2] r1[2] | r0[4] r1[4] | r0[6] r1[6]), t1 the odd columns;
  // then 0x88 takes 128-bit lanes 0 and 2 of each source, 0xDD lanes 1 and 3.
  const __m512d t0 = _mm512_unpacklo_pd(r[0], r[1]), t1 = _mm512_unpackhi_pd(r[0], r[1]);
  const __m512d t2 = _mm512_unpacklo_pd(r[2], r[3]), t3 = _mm512_unpackhi_pd(r[2], r[3]);
  const __m512d t4 = _mm512_unpacklo_pd(r[4], r[5]), t5 = _mm512_unpackhi_pd(r[4], r[5]);
  const __m512d t6 = _mm512_unpacklo_pd(r[6], r[7]), t7 = _mm512_unpackhi_pd(r[6], r[7]);
  const __m512d u0 = _mm512_shuffle_f64x2(t0, t2, 0x88), u4 = _mm512_shuffle_f64x2(t4, t6, 0x88);
  const __m512d u1 = _mm512_shuffle_f64x2(t1, t3, 0x88), u5 = _mm512_shuffle_f64x2(t5, t7, 0x88);
  const __m512d u2 = _mm512_shuffle_f64x2(t0, t2, 0xDD), u6 = _mm512_shuffle_f64x2(t4, t6, 0xDD);
  const __m512d u3 = _mm512_shuffle_f64x2(t1, t3, 0xDD), u7 = _mm512_shuffle_f64x2(t5, t7, 0xDD);
  r[0] = _mm512_shuffle_f64x2(u0, u4, 0x88), r[4] = _mm512_shuffle_f64x2(u0, u4, 0xDD);
  r[1] = _mm512_shuffle_f64x2(u1, u5, 0x88), r[5] = _mm512_shuffle_f64x2(u1, u5, 0xDD);
  r[2] = _mm512_shuffle_f64x2(u2, u6, 0x88), r[6] = _mm512_shuffle_f64x2(u2, u6, 0xDD);
  r[3] = _mm512_shuffle_f64x2(u3, u7, 0x88), r[7] = _mm512_shuffle_f64x2(u3, u7, 0xDD);
}

// Eight whole rows by one transpose; the two padding columns are never read, so 20
// shuffles (two calls of columns3 would take 8 more loads and 34 shuffles and inserts).
template <>
inline GrainColumns<lanes::Lanes8> load_grains(const double* packed, const int* ids) {
  __m512d r[8];
  for (int l = 0; l < 8; ++l) r[l] = _mm512_load_pd(packed + kPackedWidth * std::size_t(ids[l]));
  transpose8(r);
  return {{{r[0]}, {r[1]}, {r[2]}}, {{r[4]}, {r[5]}, {r[6]}}};
}
#endif

}  // namespace gd
