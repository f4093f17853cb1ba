// glint/core/vector_isa.h -- which instruction set the per-pixel loops run with.
#pragma once

#include <cstdint>

namespace glint {

// The instruction set of the loops that run once per fragment or pixel: the rasterizer's
// batch loops, a pixel shader's lane kernels (raster::FragmentBatch::isa), the sampler's
// batch, and the image rows' copy and fill. Both give the same bits (each lane does the scalar
// loop's IEEE operations, no FMA; a copy or fill moves the same bits); kAvx2 runs them eight
// lanes wide. Only where the CPU has AVX2 (x86-64).
enum class VectorIsa : uint8_t { kBaseline, kAvx2 };

// The best VectorIsa this CPU and build offer.
VectorIsa best_vector_isa();

}  // namespace glint

// GLINT_AVX2_BEGIN ... GLINT_AVX2_END: every function defined between them (those of files
// included there too) is compiled for AVX2, for a block of lane helpers and kernels that one
// attribute a function would repeat. GCC's target pragma; clang ignores that pragma, so there
// its attribute is pushed onto each function (tools/fuzz.sh builds with clang: ctest "build:
// the AVX2 blocks compile with clang" holds both spellings to the same code). Callers check
// best_vector_isa() before they run such code.
#if defined(__clang__)
#define GLINT_AVX2_BEGIN \
  _Pragma("clang attribute push(__attribute__((target(\"avx2\"))), apply_to = function)")
#define GLINT_AVX2_END _Pragma("clang attribute pop")
#elif defined(__GNUC__)
#define GLINT_AVX2_BEGIN _Pragma("GCC push_options") _Pragma("GCC target(\"avx2\")")
#define GLINT_AVX2_END _Pragma("GCC pop_options")
#endif
