// Binning: each set-up triangle into the bins of the tiles it may cover (see tile.h).
#include <vector>

#include "raster/edge.h"
#include "raster/tile.h"

namespace glint::raster::detail {

void bin_group(const SetupChunk* chunks, int chunk_count, int tiles_x, int tiles_y, BinGroup& out) {
  // Each triangle's tiles, in submission order, then a stable counting sort by tile.
  auto& staged = out.staged;
  staged.clear();
  for (int c = 0; c < chunk_count; ++c) {
    for (const SetupTriangle& t : chunks[c].triangles) {
      const int tx0 = t.bbox[0] >> kTileOrder, tx1 = t.bbox[2] >> kTileOrder;
      const int ty0 = t.bbox[1] >> kTileOrder, ty1 = t.bbox[3] >> kTileOrder;
      if (tx0 == tx1 && ty0 == ty1) {
        staged.emplace_back(ty0 * tiles_x + tx0, &t);
        continue;
      }
      // Several tiles: skip those that some edge excludes entirely. The largest value of an
      // edge function over a tile's pixel centres is at the corner its steps point to.
      Edge e[3];
      for (int i = 0; i < 3; ++i) e[i] = triangle_edge(t, i, 0, 0);  // at the origin
      for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
          bool outside = false;
          for (int i = 0; i < 3 && !outside; ++i) {
            const int32_t cx = tx * kTileSize + (e[i].step_x > 0 ? kTileSize - 1 : 0);
            const int32_t cy = ty * kTileSize + (e[i].step_y > 0 ? kTileSize - 1 : 0);
            const int64_t px = pixel_centre(cx), py = pixel_centre(cy);
            // E at (px, py) from its value at the origin: linear in the position.
            const int64_t v =
                e[i].value + e[i].step_x / kSubpixelScale * px + e[i].step_y / kSubpixelScale * py;
            outside = v < 0;
          }
          if (!outside) staged.emplace_back(ty * tiles_x + tx, &t);
        }
      }
    }
  }
  const size_t tiles = size_t(tiles_x) * size_t(tiles_y);
  out.first.assign(tiles + 1, 0);
  for (const auto& [tile, t] : staged) ++out.first[size_t(tile) + 1];
  for (size_t i = 0; i < tiles; ++i) out.first[i + 1] += out.first[i];
  out.triangles.resize(staged.size());
  // first[tile] serves as the tile's fill cursor: afterwards it holds the tile's end, which is
  // the next tile's start, so shifting the array up by one restores the starts.
  for (const auto& [tile, t] : staged) out.triangles[size_t(out.first[size_t(tile)]++)] = t;
  for (size_t i = tiles; i > 0; --i) out.first[i] = out.first[i - 1];
  out.first[0] = 0;
}

}  // namespace glint::raster::detail
