// kernels/lanes.hpp: the arithmetic the pair law is written in, for one lane (double) and,
// in AVX-512 builds, eight lanes (Lanes8), in AVX2 builds four (Lanes4). contact.hpp writes the law once in these
// operations; every loop instantiates it for its lane type.
//
// Why spelled-out multiply-adds: with contraction (GCC's -ffp-contract=fast) the compiler
// may fuse either product of a*b + c*d first, so a scalar loop and a vector loop written
// as plain expressions need not round alike. Named operations fix the rounding: with FMA
// hardware the scalar lane and the vector lanes do the same fused operations in the same
// order and give the same bits; without it the scalar lane rounds each product (no FMA
// to fuse them with), as the compiler would.
#pragma once
#include <cmath>
#if defined(__AVX512F__) || (defined(__AVX2__) && defined(__FMA__))
#include <immintrin.h>
#endif

namespace gd::lanes {

// a * b + c, c - a * b, a * b - c.
inline double fmadd(double a, double b, double c) {
#if defined(__FMA__)
  return std::fma(a, b, c);
#else
  return a * b + c;
#endif
}
inline double fnmadd(double a, double b, double c) {
#if defined(__FMA__)
  return std::fma(-a, b, c);
#else
  return c - a * b;
#endif
}
inline double fmsub(double a, double b, double c) {
#if defined(__FMA__)
  return std::fma(a, b, -c);
#else
  return a * b - c;
#endif
}
inline double splat(double a, double) { return a; }
inline double mul(double a, double b) { return a * b; }
inline double sub(double a, double b) { return a - b; }
inline double div(double a, double b) { return a / b; }
inline double sqrt(double a) { return std::sqrt(a); }
inline double round_to_int(double a) { return std::rint(a); }  // ties to even, as the vector lanes
// a * b where test > 0, else exactly 0 (also where a * b is NaN).
inline double mul_where_positive(double test, double a, double b) { return test > 0.0 ? a * b : 0.0; }

#if defined(__AVX512F__)
struct Lanes8 {
  __m512d v;
};
inline Lanes8 splat(double a, Lanes8) { return {_mm512_set1_pd(a)}; }
inline Lanes8 fmadd(Lanes8 a, Lanes8 b, Lanes8 c) { return {_mm512_fmadd_pd(a.v, b.v, c.v)}; }
inline Lanes8 fnmadd(Lanes8 a, Lanes8 b, Lanes8 c) { return {_mm512_fnmadd_pd(a.v, b.v, c.v)}; }
inline Lanes8 fmsub(Lanes8 a, Lanes8 b, Lanes8 c) { return {_mm512_fmsub_pd(a.v, b.v, c.v)}; }
inline Lanes8 mul(Lanes8 a, Lanes8 b) { return {_mm512_mul_pd(a.v, b.v)}; }
inline Lanes8 sub(Lanes8 a, Lanes8 b) { return {_mm512_sub_pd(a.v, b.v)}; }
inline Lanes8 div(Lanes8 a, Lanes8 b) { return {_mm512_div_pd(a.v, b.v)}; }
inline Lanes8 sqrt(Lanes8 a) { return {_mm512_sqrt_pd(a.v)}; }
inline Lanes8 round_to_int(Lanes8 a) {
  return {_mm512_roundscale_pd(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)};
}
inline Lanes8 mul_where_positive(Lanes8 test, Lanes8 a, Lanes8 b) {
  const __mmask8 m = _mm512_cmp_pd_mask(test.v, _mm512_setzero_pd(), _CMP_GT_OQ);
  return {_mm512_maskz_mul_pd(m, a.v, b.v)};
}
#endif

#if !defined(__AVX512F__) && defined(__AVX2__) && defined(__FMA__)
// Four lanes (AVX2 with FMA): each operation rounds as the scalar lane's.
struct Lanes4 {
  __m256d v;
};
inline Lanes4 splat(double a, Lanes4) { return {_mm256_set1_pd(a)}; }
inline Lanes4 fmadd(Lanes4 a, Lanes4 b, Lanes4 c) { return {_mm256_fmadd_pd(a.v, b.v, c.v)}; }
inline Lanes4 fnmadd(Lanes4 a, Lanes4 b, Lanes4 c) { return {_mm256_fnmadd_pd(a.v, b.v, c.v)}; }
inline Lanes4 fmsub(Lanes4 a, Lanes4 b, Lanes4 c) { return {_mm256_fmsub_pd(a.v, b.v, c.v)}; }
inline Lanes4 mul(Lanes4 a, Lanes4 b) { return {_mm256_mul_pd(a.v, b.v)}; }
inline Lanes4 sub(Lanes4 a, Lanes4 b) { return {_mm256_sub_pd(a.v, b.v)}; }
inline Lanes4 div(Lanes4 a, Lanes4 b) { return {_mm256_div_pd(a.v, b.v)}; }
inline Lanes4 sqrt(Lanes4 a) { return {_mm256_sqrt_pd(a.v)}; }
inline Lanes4 round_to_int(Lanes4 a) {
  return {_mm256_round_pd(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)};
}
inline Lanes4 mul_where_positive(Lanes4 test, Lanes4 a, Lanes4 b) {
  const __m256d m = _mm256_cmp_pd(test.v, _mm256_setzero_pd(), _CMP_GT_OQ);
  return {_mm256_and_pd(m, _mm256_mul_pd(a.v, b.v))};
}
#endif

}  // namespace gd::lanes
