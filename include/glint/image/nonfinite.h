// glint/image/nonfinite.h -- the scan that keeps a NaN or an infinity out of every image glint
// writes (a shader bug must fail loudly, not paint).
//
// A float is non-finite when its exponent bits are all ones (IEEE 754 binary32: Inf or any
// NaN, quiet or signalling, either sign). Denormals, signed zeros and FLT_MAX are finite.
#pragma once

#include <cstddef>

#include "glint/core/vector_isa.h"
#include "glint/image/row_stores.h"

namespace glint::image {

// Copies src[0, n) to dst[0, n) (skipped when dst is nullptr; the ranges must not overlap)
// and returns whether any of the n values is non-finite. One branch-free pass, 4 floats at a
// time with SSE2, 8 with isa == kAvx2 (the same copy and answer): the check costs no more
// than the copy. With stores == kStreaming the floats from dst's first 32-byte (SSE2: 16-byte)
// boundary on are streamed to dst (row_stores.h: store_fence() before another thread reads them).
bool copy_and_find_nonfinite(const float* src, float* dst, size_t n,
                             VectorIsa isa = VectorIsa::kBaseline,
                             RowStores stores = RowStores::kCached);

}  // namespace glint::image
