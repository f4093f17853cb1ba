// src/raster/fragment_batch.h -- the fragment batch: up to kFragmentBatch fragments of one
// triangle in one tile, as the coverage scans (coverage.cpp) gather them, and flush, which
// interpolates, depth-tests, shades and merges them (fragment_batch.cpp). Internal to the
// raster module.
#pragma once

#include <cstdint>

#include "glint/raster/pipeline.h"
#include "raster/setup.h"
#include "raster/tile.h"

namespace glint::raster::detail {

// Fragments of one triangle gathered for a batch (before the depth test). Made zeroed (a
// tile's BatchQueue in coverage.cpp), and every scan writes only integer-valued floats and pixel
// positions, the slack lanes included: so every entry, [c.n, kFragmentBatch + 7) too, always holds
// a finite value, and flush reads its padding lanes without clearing them first.
struct Candidates {
  int n = 0;
  // Seven entries of slack after the batch: fragments are appended up to eight at a time.
  int32_t x[kFragmentBatch + 7], y[kFragmentBatch + 7];
  float e[3][kFragmentBatch + 7];  // unbiased edge functions, as float
};

// Interpolation, early depth test, pixel shading and merge of c's fragments [0, c.n) of
// triangle t into job.pixels, in order; c.n is reset to 0 and `shaded` grows by the fragments
// given to the shader. Picks the build of the batch loops from job.isa.
void flush(const TileJob& job, const SetupTriangle& t, Candidates& c, int64_t& shaded);

}  // namespace glint::raster::detail
