// The error-against-time study's footprint scene (studies/error_vs_time/footprint.py, scene()): an
// orthographic camera from +z over a view height of 3.2, one directional light (0.5, 0.6, 1),
// no specular term in the base shading, the circle texture, 256 x 256; rendered with the AOVs
// the IoU and the centre are measured on.
#pragma once

#include <string>

#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::render::test {

// `highlights` is appended inside the highlights section after "threshold"; `view_height`
// is the camera's (the study's SURFACES table: 3.2 for the analytic surfaces, 4.4 for the
// knot, 2.0 for the head); `top` is appended at the top level (the head's "transform").
inline scene::Scene footprint_scene(const std::string& mesh_json, double threshold,
                                    const std::string& highlights = "", double view_height = 3.2,
                                    const std::string& top = "") {
  const std::string text = R"({
    "image": {"width": 256, "height": 256},
    "camera": {"projection": "orthographic", "position": [0, 0, 6], "height": )" +
                           std::to_string(view_height) + R"(},
    "lights": [{"type": "directional", "direction": [0.5, 0.6, 1.0]}],
    "material": {"ks": 0},
    "mesh": )" + mesh_json +
                           R"(,
    "highlights": {"texture": "circle", "threshold": )" +
                           std::to_string(threshold) + highlights + "}" + top + "}";
  return scene::parse_scene(text, "footprint.json");
}

}  // namespace glint::render::test
