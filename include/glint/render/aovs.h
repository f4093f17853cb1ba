// glint/render/aovs.h -- the arbitrary output variables a frame may add to its RGBA
// (glint render --aov), by name. Their passes and the tile sinks that pack them are
// aovs.cpp's, internal to the module (src/render/frame_stages.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glint::render {

// The AOVs a frame may add to its RGBA, parsed once from their names (parse_aovs):
//  kZ          "Z": view-space depth along -z, scene units (far where nothing is drawn);
//              channel Z
//  kN          "N": world normal, channels N.x N.y N.z (0 where nothing is drawn)
//  kMask       "mask": 1 where the thresholded Blinn-Phong highlight N.H >= s_t of any light
//              is, per pixel (the truth a circle highlight is measured against; s_t is that
//              light's projector threshold); channel mask
//  kHighlight  "highlight": the coverage (alpha) of the highlight passes alone; channel
//              highlight
enum class Aov : uint8_t { kZ, kN, kMask, kHighlight };

// The AOVs named in `names`, in order. Throws InputError("--aov", name, ...) for a name that
// is none of Z, N, mask, highlight.
std::vector<Aov> parse_aovs(const std::vector<std::string>& names);

}  // namespace glint::render
