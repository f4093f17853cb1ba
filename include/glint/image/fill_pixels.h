// glint/image/fill_pixels.h -- one RGBA value into a row of float RGBA pixels.
#pragma once

#include <cstddef>

#include "glint/core/vector_isa.h"

namespace glint::image {

// Writes rgba[0..3] to each of the pixel_count pixels dst[4 i .. 4 i + 3] (interleaved float
// RGBA, as Image::pixels holds four channels). 16 bytes a store in the baseline build, 32 with
// isa == kAvx2 (the same bits: about twice as fast into the 4 MiB image of a 512 x 512 frame
// on the VM glint is measured on).
void fill_pixels(float* dst, size_t pixel_count, const float (&rgba)[4],
                 VectorIsa isa = VectorIsa::kBaseline);

}  // namespace glint::image
