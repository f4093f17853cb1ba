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
