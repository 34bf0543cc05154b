// kernels/lanes.hpp: the arithmetic the contact laws are written in, for one lane (double)
// and, in AVX-512 builds, eight lanes (Lanes8), in AVX2 builds with FMA four (Lanes4). contact.hpp
// writes the frictionless law in the named operations (fmadd, mul, ...); friction.cpp
// writes the frictional one in the operators and masks below (+ - * /, select, less, ...),
// compiled without contraction so that each is one IEEE operation. Every loop
// instantiates its law for its lane type.
//
// Why spelled-out multiply-adds: with contraction (GCC's -ffp-contract=fast) the compiler
// may fuse either product of a*b + c*d first, so a scalar loop and a vector loop written
// as plain expressions need not round alike. Named operations fix the rounding: with FMA
// hardware the scalar lane and the vector lanes do the same fused operations in the same
// order and give the same bits; without it the scalar lane rounds each product (no FMA
// to fuse them with), as the compiler would.
#pragma once
#include <cmath>
#include <cstdint>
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

// Masks and selections. One lane's mask is a bool; eight lanes' a bit mask (Mask8); four
// lanes' all-ones lanes of a Lanes4.
inline double select(bool m, double a, double b) { return m ? a : b; }
inline bool less(double a, double b) { return a < b; }
inline bool greater(double a, double b) { return a > b; }
inline bool nonzero(double a) { return a != 0.0; }
inline bool both(bool a, bool b) { return a && b; }
inline bool none(bool m) { return !m; }
inline bool any(bool m) { return m; }
inline double absolute(double a) { return std::abs(a); }
inline double load(const double* a, double) { return *a; }
inline void store(double* a, double x) { *a = x; }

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
inline Lanes8 operator+(Lanes8 a, Lanes8 b) { return {_mm512_add_pd(a.v, b.v)}; }
inline Lanes8 operator-(Lanes8 a, Lanes8 b) { return {_mm512_sub_pd(a.v, b.v)}; }
inline Lanes8 operator*(Lanes8 a, Lanes8 b) { return {_mm512_mul_pd(a.v, b.v)}; }
inline Lanes8 operator/(Lanes8 a, Lanes8 b) { return {_mm512_div_pd(a.v, b.v)}; }
inline Lanes8 operator-(Lanes8 a) {  // the sign bit flipped (AVX-512 F alone has no xor_pd)
  return {_mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MIN)))};
}
struct Mask8 {
  __mmask8 m;
};
inline Lanes8 select(Mask8 m, Lanes8 a, Lanes8 b) { return {_mm512_mask_blend_pd(m.m, b.v, a.v)}; }
inline Mask8 less(Lanes8 a, Lanes8 b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
inline Mask8 greater(Lanes8 a, Lanes8 b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)}; }
inline Mask8 nonzero(Lanes8 a) { return {_mm512_cmp_pd_mask(a.v, _mm512_setzero_pd(), _CMP_NEQ_UQ)}; }
inline Mask8 both(Mask8 a, Mask8 b) { return {__mmask8(a.m & b.m)}; }
inline bool none(Mask8 m) { return m.m == 0; }
inline bool any(Mask8 m) { return m.m != 0; }
inline Lanes8 absolute(Lanes8 a) { return {_mm512_abs_pd(a.v)}; }
inline Lanes8 load(const double* a, Lanes8) { return {_mm512_loadu_pd(a)}; }
inline void store(double* a, Lanes8 x) { _mm512_storeu_pd(a, x.v); }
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
inline Lanes4 operator+(Lanes4 a, Lanes4 b) { return {_mm256_add_pd(a.v, b.v)}; }
inline Lanes4 operator-(Lanes4 a, Lanes4 b) { return {_mm256_sub_pd(a.v, b.v)}; }
inline Lanes4 operator*(Lanes4 a, Lanes4 b) { return {_mm256_mul_pd(a.v, b.v)}; }
inline Lanes4 operator/(Lanes4 a, Lanes4 b) { return {_mm256_div_pd(a.v, b.v)}; }
inline Lanes4 operator-(Lanes4 a) { return {_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))}; }
// Four lanes' masks are Lanes4 of all-ones or all-zeros lanes.
inline Lanes4 select(Lanes4 m, Lanes4 a, Lanes4 b) { return {_mm256_blendv_pd(b.v, a.v, m.v)}; }
inline Lanes4 less(Lanes4 a, Lanes4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline Lanes4 greater(Lanes4 a, Lanes4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
inline Lanes4 nonzero(Lanes4 a) { return {_mm256_cmp_pd(a.v, _mm256_setzero_pd(), _CMP_NEQ_UQ)}; }
inline Lanes4 both(Lanes4 a, Lanes4 b) { return {_mm256_and_pd(a.v, b.v)}; }
inline bool none(Lanes4 m) { return _mm256_movemask_pd(m.v) == 0; }
inline bool any(Lanes4 m) { return _mm256_movemask_pd(m.v) != 0; }
inline Lanes4 absolute(Lanes4 a) { return {_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)}; }
inline Lanes4 load(const double* a, Lanes4) { return {_mm256_loadu_pd(a)}; }
inline void store(double* a, Lanes4 x) { _mm256_storeu_pd(a, x.v); }
#endif

// The widest lane type of this build, what the row loop runs (row_loop.hpp), and the
// number of grains a lane type holds.
#if defined(__AVX512F__)
using Wide = Lanes8;
#elif defined(__AVX2__) && defined(__FMA__)
using Wide = Lanes4;
#else
using Wide = double;
#endif
template <class V>
inline constexpr int kWidth = int(sizeof(V) / sizeof(double));

}  // namespace gd::lanes
