// kernels/columns4.hpp: four rows of a packed array (4 doubles each, 32-byte aligned) as
// three columns, by a 4x4 transpose: the loads of the AVX2 loops (pair_kernel.cpp's
// frictionless rows, friction.cpp's frictional ones). AVX2 builds only.
#pragma once
#if defined(__AVX2__)
#include <immintrin.h>

#include <cstddef>

namespace gd {

// Columns 0, 1, 2 of rows base + stride ids[l] (l = 0..3); column 3 is never formed.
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

}  // namespace gd
#endif
