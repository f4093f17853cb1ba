// glint/port/limits.h -- what every GPU port of glint has in common and refuses by name: the
// scene features its shaders and compute search do not carry (port::Unsupported, exit 2),
// checked before any device work, so that no port draws such a scene silently otherwise.
//  - lights and cartoon thresholds: the shaders' uniforms are fixed arrays;
//  - the highlight blend: premultiplied over or add (a switch over the closed set);
//  - the point search, unless the port uses glint's (cpu_points): the ports' compute shader
//    (include/glint/port/glsl/point_search.glsl) is the paper's linear solve, without ridges.
#pragma once

#include "glint/port/frame_uniforms.h"
#include "glint/scene/scene.h"

namespace glint::port {

struct ShaderLimits {
  int max_lights = kMaxLights;                   // the kit's FrameUniforms
  int max_ramp_thresholds = kMaxRampThresholds;  // the cartoon ramp's levels are one more
};

// Throws port::Unsupported ("<scene>: the port does not support <feature>") for the first
// feature of `scene` outside `limits` or the ports' compute search (unless cpu_points).
void check_limits(const scene::Scene& scene, const ShaderLimits& limits, bool cpu_points);

}  // namespace glint::port
