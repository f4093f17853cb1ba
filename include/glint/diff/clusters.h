// glint/diff/clusters.h -- where the failing pixels of a comparison are: 8-connected
// components of a pixel mask, and the per-channel figures of two images.
//
// A pixel-count tolerance ("0.5 % of the pixels may be over 1e-3") cannot tell scattered
// edge pixels from one whole lost highlight; the size of the largest connected group of
// failing pixels can. Conventions:
//  - Masks are height * width bytes, row 0 = top, row-major; nonzero = set.
//  - Two set pixels are connected when they touch by an edge or a corner (8-connectivity):
//    a diagonal one-pixel-wide silhouette line is one component.
//  - Bounding boxes are inclusive pixel coordinates (x0 <= x1, y0 <= y1), -1 when empty.
//  - Deterministic: components are found in row-major order of their first pixel; among
//    components of equal size the first found is "largest".
//  - Bounded memory: one int32 label per pixel and a stack of at most width * height
//    entries; no recursion.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "glint/image/image.h"

namespace glint::diff {

struct PixelCluster {
  int64_t pixels = 0;
  int x0 = -1, y0 = -1, x1 = -1, y1 = -1;
};

struct ClusterSummary {
  int64_t components = 0;  // number of 8-connected components
  int64_t set_pixels = 0;  // pixels set in the mask
  PixelCluster largest;    // the largest component (pixels 0 when the mask is empty)
};

// The 8-connected components of `mask` (width * height bytes).
ClusterSummary find_clusters(const std::vector<uint8_t>& mask, int width, int height);

// Every component, in the order found; with `labels`, each pixel's component index
// (-1 where the mask is not set), width * height entries.
std::vector<PixelCluster> label_clusters(const std::vector<uint8_t>& mask, int width, int height,
                                         std::vector<int32_t>* labels = nullptr);

// The mask of pixels "over" an absolute/relative threshold in any of `channels` (names,
// each present in both images of equal size), with diff_images.h's exact definition of
// "over" (d > abs and, when rel > 0, d / mean magnitude > rel); a NaN or infinity on either
// side is over whatever the thresholds (a non-finite value is never close to anything).
std::vector<uint8_t> over_mask(const image::Image& a, const image::Image& b,
                               const std::vector<std::string>& channels, double abs, double rel);

// Per compared channel, over all pixels (finite value pairs; non-finite ones counted apart):
// mean and maximum of d = |a - b| in double, and where the maximum is.
struct ChannelStats {
  std::string channel;
  double mean_error = 0, max_error = 0;
  int max_x = -1, max_y = -1;
  int64_t nonfinite = 0;
};
std::vector<ChannelStats> channel_stats(const image::Image& a, const image::Image& b,
                                        const std::vector<std::string>& channels);

}  // namespace glint::diff
