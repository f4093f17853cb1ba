// glint/image/row_stores.h -- how the image rows' copy and fill (nonfinite.h, fill_pixels.h)
// store their pixels: through the caches, or streamed to memory.
//
// Either way the same bits land in the same places; only the memory traffic differs. An
// ordinary store to a line that is not in the caches reads the line from memory first (a read
// for ownership) and leaves it in the caches; a streaming (non-temporal) store writes whole
// lines to memory without reading them or keeping them. Streaming stores are weakly ordered:
// a thread that streamed rows calls store_fence() before another thread may read them (the
// tile sink does, once a tile, before its task ends and the pool's join publishes it).
#pragma once

#include <cstddef>

namespace glint::image {

enum class RowStores : unsigned char { kCached, kStreaming };

// Images of at least this many bytes are written with streaming stores (row_stores_for).
// Measured on the 2-core VM glint is timed on (issue 27, docs/performance.md, session 20): the
// 16 MiB float RGBA image of a 1024 x 1024 frame is no longer in the caches when the next frame
// writes it, so every ordinary store waited for its line's read (the untouched tiles' fill of
// knot1.off's frame 0.8-1.1 ms on-CPU, streamed 0.36-0.43 ms); the 4 MiB image of a 512 x 512
// frame stays in the caches, and streaming it saved nothing measurable there.
constexpr size_t kStreamingImageBytes = size_t(8) << 20;

// kStreaming for an image of `bytes` bytes at or above kStreamingImageBytes, else kCached.
constexpr RowStores row_stores_for(size_t bytes) {
  return bytes >= kStreamingImageBytes ? RowStores::kStreaming : RowStores::kCached;
}

// Orders this thread's streaming stores before its later stores (an sfence on x86-64; a full
// fence elsewhere, where no store streams).
void store_fence();

}  // namespace glint::image
