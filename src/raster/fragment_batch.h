// src/raster/fragment_batch.h -- the fragment batch: up to kFragmentBatch fragments of one
// tile, of one triangle or of several consecutive ones (tile.h, make_tile_job), as the coverage
// scans (coverage.cpp) gather them, and flush, which interpolates, depth-tests, shades and
// merges them (fragment_batch.cpp). Internal to the raster module.
#pragma once

#include <cstdint>

#include "glint/raster/fixed_point.h"
#include "glint/raster/pipeline.h"
#include "raster/setup.h"
#include "raster/tile.h"

namespace glint::raster::detail {

// Fragments gathered for a batch (before the depth test), of one or more triangles of the
// draw in submission order: segment s holds triangle tri[s]'s fragments [begin[s],
// begin[s + 1]) (begin[segments] is c.n, set by flush). Segments are opened by open(); only the
// last may be empty, so there are at most kFragmentBatch + 1. Made zeroed (a tile's BatchQueue
// in coverage.cpp), and every scan writes only integer-valued floats and pixel positions, the
// slack lanes included: so every entry, [c.n, kFragmentBatch + 7) too, always holds a finite
// value, and flush reads its padding lanes without clearing them first.
struct Candidates {
  int n = 0;
  int segments = 0;
  const SetupTriangle* tri[kFragmentBatch + 1];
  int32_t begin[kFragmentBatch + 2];
  // Seven entries of slack after the batch: fragments are appended up to eight at a time.
  int32_t x[kFragmentBatch + 7], y[kFragmentBatch + 7];
  float e[3][kFragmentBatch + 7];  // unbiased edge functions, as float
  // Where the batch must hold each pixel at most once (TileJob::one_per_pixel): its pixels, bit
  // x - tile_x0 of taken[y - tile_y0], for the tile whose top-left pixel is (tile_x0, tile_y0).
  static_assert(kTileSize <= 64, "a tile's row of pixels is one 64-bit word");
  uint64_t taken[kTileSize];
  int32_t tile_x0, tile_y0;
  int32_t taken_lo, taken_hi;  // the rows of taken that may be non-zero: [taken_lo, taken_hi)

  // The fragments appended from here on are t's: a new segment, or the last one when it is
  // still empty.
  void open(const SetupTriangle& t) {
    if (segments == 0 || begin[segments - 1] != n) begin[segments++] = n;
    tri[segments - 1] = &t;
  }
};

// Interpolation, early depth test, pixel shading and merge of c's fragments [0, c.n), segment
// by segment, into job.pixels, in order; c.n and c.segments are reset to 0 and `shaded` grows
// by the fragments given to the shader. Picks the build of the batch loops from job.isa.
void flush(const TileJob& job, Candidates& c, int64_t& shaded);

}  // namespace glint::raster::detail
