// glint/raster/vector_isa.h -- which instruction set the per-fragment loops run with.
#pragma once

#include <cstdint>

namespace glint::raster {

// The instruction set the per-fragment batch loops run with: the rasterizer's, a pixel
// shader's that has lane kernels (FragmentBatch::isa), and the sampler's batch. Both give the
// same bits (each lane does the scalar loop's IEEE operations, no FMA); kAvx2 runs them eight
// lanes wide. Only where the CPU has AVX2 (x86-64).
enum class VectorIsa : uint8_t { kBaseline, kAvx2 };

// The best VectorIsa this CPU and build offer.
VectorIsa best_vector_isa();

}  // namespace glint::raster
