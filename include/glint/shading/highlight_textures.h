// glint/shading/highlight_textures.h -- the built-in highlight shapes (paper Fig. 4, 6).
//
// Conventions
//  - Linear RGBA, premultiplied alpha, white: the highlight pass tints them. Stored as
//    raster::Texture::gray (one float per texel, all four channels equal): a 256 x 256 shape
//    is 256 KiB instead of 1 MiB, which the highlight pass's scattered taps feel.
//  - Texture (u, v) as the sampler's: v = 0 is the top row, which the projector maps to its
//    +up direction (highlight/projector.h), so the exclamation mark's dot is at the bottom.
//  - Edges are anti-aliased analytically (coverage by a one-texel linear ramp across the
//    shape's signed distance), so a magnified highlight has no stair-steps.
//  - circle: a disc of radius 0.5 (it fills the projector's box, which is the specular
//    region's extent N.H >= s_t: the circle stands in for the thresholded Phong highlight).
//  - exclamation: a vertical bar with rounded ends over a dot; not symmetric top to bottom,
//    so the projector's up direction shows.
#pragma once

#include <string>

#include "glint/raster/sampler.h"

namespace glint::shading {

enum class BuiltinTexture { kCircle, kExclamation };

// size x size texels, size >= 8.
raster::Texture make_builtin_texture(BuiltinTexture shape, int size = 256);

}  // namespace glint::shading
