// kernels/avx512.hpp: the AVX-512 intrinsics, for the kernels written with them.
// GCC 12 warns that the intrinsics' own placeholder vectors (_mm512_undefined_pd) "are" or
// "may be used" uninitialized, a false positive reported where they are inlined: the
// warnings are silenced for the rest of the file that includes this (include it first).
#pragma once
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#if defined(__AVX512F__)
#include <immintrin.h>
#endif
