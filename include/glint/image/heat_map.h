// glint/image/heat_map.h -- a false-colour picture of a scalar field (the per-pixel error of
// glint diff), and a labelled colour bar to put under it.
//
// Values are divided by `scale`, clamped to [0, 1] and looked up in a perceptually uniform
// colour map, black at 0 and yellow-white at 1:
//  - "inferno" (the default): OpenImageIO 2.4's, its 17 knots and its interpolation redone
//    here to the bit (heat_map.cpp), without OpenImageIO: what glint diff's heat maps and the
//    reports have always been drawn with;
//  - "magma": matplotlib's 256 entries, the entry nearest to 255 t (round half up), as the
//    FLIP reference implementation draws its error maps (colour_map_magma.inc).
// The colour maps' values are display-referred, so the result is written with
// PngEncoding::kDisplay.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "glint/image/image.h"

namespace glint::image {

// values: height * width, row 0 = top, finite (NaN/Inf are drawn as 1, the map's top).
// scale > 0: the value drawn at the top of the map. Returns an R, G, B image. map_name must
// be "inferno" or "magma" (std::invalid_argument otherwise).
Image heat_map(const std::vector<float>& values, int width, int height, double scale,
               const std::string& map_name = "inferno");

// `heat` (an R, G, B heat map) with a colour bar under it: a strip of the colour map from its
// bottom (left) to its top (right) across the full width, a tick under the bar at each tick's
// position t in [0, 1], and its label under the tick, in a built-in 3 x 5 pixel font drawn
// at twice that size (digits, '.', '-', '+', 'e'; anything else is left blank). A label that
// would overlap the one before it is left out (narrow images). Display-referred, like heat.
Image with_colour_bar(const Image& heat, const std::string& map_name,
                      const std::vector<std::pair<double, std::string>>& ticks);

}  // namespace glint::image
