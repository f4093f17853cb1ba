// The intrinsics of the image rows' copy and fill (nonfinite.cpp, fill_pixels.cpp), and
// GLINT_IMAGE_AVX2 where their AVX2 builds exist (GCC or Clang on x86-64).
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define GLINT_IMAGE_AVX2 1
#endif
