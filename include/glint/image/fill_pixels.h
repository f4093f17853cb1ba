// glint/image/fill_pixels.h -- one RGBA value into a row of float RGBA pixels.
#pragma once

#include <cstddef>

#include "glint/core/vector_isa.h"
#include "glint/image/row_stores.h"

namespace glint::image {

// Writes rgba[0..3] to each of the pixel_count pixels dst[4 i .. 4 i + 3] (interleaved float
// RGBA, as Image::pixels holds four channels). 16 bytes a store in the baseline build, 32 with
// isa == kAvx2 (the same bits: about twice as fast into the 4 MiB image of a 512 x 512 frame
// on the VM glint is measured on). With stores == kStreaming the pixels from the first 32-byte
// (SSE2: 16-byte) boundary on are streamed (row_stores.h: store_fence() before another thread
// reads them); a row that is not 16-byte aligned is stored through the caches.
void fill_pixels(float* dst, size_t pixel_count, const float (&rgba)[4],
                 VectorIsa isa = VectorIsa::kBaseline, RowStores stores = RowStores::kCached);

}  // namespace glint::image
