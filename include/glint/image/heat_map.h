// glint/image/heat_map.h -- a false-colour picture of a scalar field (the per-pixel error of
// glint diff): OpenImageIO 2.4's "inferno" colour map, its 17 knots and its interpolation
// redone here to the bit (heat_map.cpp), without OpenImageIO.
//
// Values are divided by `scale`, clamped to [0, 1] and looked up in a perceptually uniform
// colour map ("inferno" by default: black at 0, yellow-white at 1). The colour map's values
// are display-referred, so the result is written with PngEncoding::kDisplay.
#pragma once

#include <string>
#include <vector>

#include "glint/image/image.h"

namespace glint::image {

// values: height * width, row 0 = top, finite (NaN/Inf are drawn as 1, the map's top).
// scale > 0: the value drawn at the top of the map. Returns an R, G, B image. map_name must
// be "inferno" (std::invalid_argument otherwise).
Image heat_map(const std::vector<float>& values, int width, int height, double scale,
               const std::string& map_name = "inferno");

}  // namespace glint::image
