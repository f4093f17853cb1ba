// The scene format's keys and enumerated values (see scene_schema.h). Defaults mirror
// include/glint/scene/scene.h and the structs it holds; scene_schema_test.cpp checks them
// against a parsed scene.
#include "glint/scene/scene_schema.h"

#include <algorithm>
#include <cctype>

namespace glint::scene {

namespace {

using json = nlohmann::json;
using K = SceneKey::Kind;

const char* const kFrameZero =
    "a golden is frame 0, where the animation has turned the object by 0 degrees";

std::vector<SceneKey> make_keys() {
  std::vector<SceneKey> keys = {
      {"/comment", K::kString, {}, nullptr, "free text, ignored by the renderer"},
      {"/image", K::kObject, {}, nullptr, ""},
      {"/camera", K::kObject, {}, nullptr, ""},
      {"/lights", K::kArray, {}, nullptr, ""},
      {"/lights/*/highlight", K::kObject, {}, nullptr, ""},
      {"/material", K::kObject, {}, nullptr, ""},
      {"/material/ramp", K::kObject, {}, nullptr, ""},
      {"/mesh", K::kObject, {}, nullptr, ""},
      {"/transform", K::kObject, {}, nullptr, ""},
      {"/transform/rotate", K::kObject, {}, nullptr, ""},
      {"/animation", K::kObject, {}, nullptr, kFrameZero},
      {"/highlights", K::kObject, {}, nullptr, ""},
      {"/highlights/curvature", K::kObject, {}, nullptr, ""},
      {"/image/width", K::kInteger, {}, 512, ""},
      {"/image/height", K::kInteger, {}, 512, ""},
      {"/image/samples", K::kInteger, {}, 1, ""},
      {"/image/background", K::kColor, {}, json::array({0, 0, 0, 1}), ""},
      {"/camera/projection", K::kChoice, {"perspective", "orthographic"}, "perspective", ""},
      {"/camera/position", K::kVector, {}, json::array({0, 0, 4}), ""},
      {"/camera/target", K::kVector, {}, json::array({0, 0, 0}), ""},
      {"/camera/up", K::kVector, {}, json::array({0, 1, 0}), ""},
      {"/camera/fov", K::kNumber, {}, 45, ""},
      {"/camera/height", K::kNumber, {}, 3, ""},
      {"/camera/near", K::kNumber, {}, 0.1, ""},
      {"/camera/far", K::kNumber, {}, 100, ""},
      {"/lights/*/type", K::kChoice, {"directional", "point"}, "directional", ""},
      {"/lights/*/direction", K::kVector, {}, json::array({1, 1, 1}), ""},
      {"/lights/*/position", K::kVector, {}, json::array({0, 5, 5}), ""},
      {"/lights/*/color", K::kColor, {}, json::array({1, 1, 1}), ""},
      {"/lights/*/highlight/threshold", K::kNumber, {}, nullptr, ""},
      {"/lights/*/highlight/rotate", K::kNumber, {}, nullptr, ""},
      {"/lights/*/highlight/translate", K::kNumbers, {}, nullptr, ""},
      {"/lights/*/highlight/scale", K::kNumbers, {}, nullptr, ""},
      {"/lights/*/highlight/up", K::kChoice, {"e_min", "e_max"}, nullptr, ""},
      {"/lights/*/highlight/radius_bound", K::kNumber, {}, nullptr, ""},
      {"/lights/*/highlight/depth_scale", K::kNumber, {}, nullptr, ""},
      {"/lights/*/highlight/footprint", K::kChoice, {"paper", "traced"}, nullptr, ""},
      {"/lights/*/highlight/footprint_rays", K::kInteger, {}, nullptr, ""},
      {"/lights/*/highlight/enabled", K::kBoolean, {}, true, ""},
      {"/material/shading", K::kChoice, {"phong", "gouraud", "cartoon"}, "phong", ""},
      {"/material/albedo", K::kColor, {}, json::array({0.8, 0.3, 0.2}), ""},
      {"/material/ka", K::kNumber, {}, 0.1, ""},
      {"/material/kd", K::kNumber, {}, 0.7, ""},
      {"/material/ks", K::kNumber, {}, 0.5, ""},
      {"/material/shininess", K::kNumber, {}, 40, ""},
      {"/material/ramp/thresholds", K::kNumbers, {}, json::array({0.15, 0.6}), ""},
      {"/material/ramp/levels", K::kNumbers, {}, json::array({0.25, 0.6, 1.0}), ""},
      {"/material/cartoon_specular", K::kBoolean, {}, false, ""},
      {"/mesh/file", K::kString, {}, nullptr, ""},
      {"/mesh/procedural",
       K::kChoice,
       {"sphere", "icosphere", "ellipsoid", "torus", "cylinder", "plane", "saddle", "torus_knot"},
       nullptr,
       ""},
      {"/mesh/radius", K::kNumber, {}, nullptr, ""},
      {"/mesh/radii", K::kVector, {}, nullptr, ""},
      {"/mesh/major_radius", K::kNumber, {}, nullptr, ""},
      {"/mesh/minor_radius", K::kNumber, {}, nullptr, ""},
      {"/mesh/height", K::kNumber, {}, nullptr, ""},
      {"/mesh/size", K::kNumber, {}, nullptr, ""},
      {"/mesh/saddle_scale", K::kNumber, {}, nullptr, ""},
      {"/mesh/p", K::kInteger, {}, nullptr, ""},
      {"/mesh/q", K::kInteger, {}, nullptr, ""},
      {"/mesh/tube_radius", K::kNumber, {}, nullptr, ""},
      {"/mesh/resolution_u", K::kInteger, {}, nullptr, ""},
      {"/mesh/resolution_v", K::kInteger, {}, nullptr, ""},
      {"/mesh/subdivisions", K::kInteger, {}, nullptr, ""},
      {"/mesh/jitter", K::kNumber, {}, 0, ""},
      {"/transform/translate", K::kVector, {}, json::array({0, 0, 0}), ""},
      {"/transform/rotate/axis", K::kVector, {}, json::array({0, 1, 0}), ""},
      {"/transform/rotate/degrees", K::kNumber, {}, 0, ""},
      {"/transform/scale", K::kNumber, {}, 1, ""},
      {"/animation/axis", K::kVector, {}, json::array({0, 1, 0}), kFrameZero},
      {"/animation/degrees_per_frame", K::kNumber, {}, 0, kFrameZero},
      {"/animation/frames", K::kInteger, {}, 1, kFrameZero},
      {"/highlights/texture", K::kChoice, {"circle", "exclamation", "<file>"}, "circle", ""},
      {"/highlights/texture_size", K::kInteger, {}, 256, ""},
      {"/highlights/color", K::kColor, {}, json::array({1, 1, 1}), ""},
      {"/highlights/intensity", K::kNumber, {}, 1, ""},
      {"/highlights/blend", K::kChoice, {"over", "add"}, "over", ""},
      {"/highlights/threshold", K::kNumber, {}, 0.9, ""},
      {"/highlights/radius_bound", K::kChoice, {"mesh", "ball", "<number>"}, "mesh", ""},
      {"/highlights/up", K::kChoice, {"e_min", "e_max"}, "e_min", ""},
      {"/highlights/rotate", K::kNumber, {}, 0, ""},
      {"/highlights/translate", K::kNumbers, {}, json::array({0, 0}), ""},
      {"/highlights/scale", K::kNumbers, {}, json::array({1, 1}), ""},
      {"/highlights/depth_scale", K::kNumber, {}, 1, ""},
      {"/highlights/footprint", K::kChoice, {"paper", "traced"}, "paper", ""},
      {"/highlights/footprint_rays", K::kInteger, {}, 16, ""},
      {"/highlights/solve", K::kChoice, {"linear", "exact"}, "linear", ""},
      {"/highlights/barycentric_eps", K::kNumber, {}, 0.05, ""},
      {"/highlights/max_relative_residual", K::kNumber, {}, 0.25, ""},
      {"/highlights/merge_tolerance", K::kNumber, {}, 0.5, ""},
      {"/highlights/ridges", K::kBoolean, {}, false, ""},
      {"/highlights/newton_iterations", K::kInteger, {}, 12, ""},
      {"/highlights/one_per_region", K::kBoolean, {}, false, ""},
      {"/highlights/facing_threshold", K::kNumber, {}, 0, ""},
      {"/highlights/box_test", K::kChoice, {"sat", "bbox"}, "sat", ""},
      {"/highlights/curvature/radius", K::kNumber, {}, 0, ""},
      {"/highlights/curvature/radius_factor", K::kNumber, {}, 1.5, ""},
      {"/highlights/curvature/ball", K::kChoice, {"balanced", "exact", "paper"}, "balanced", ""},
      // The older spelling of "ball" (exact or paper): no default, "ball"'s stands without it.
      {"/highlights/curvature/exact", K::kBoolean, {}, nullptr, ""},
      {"/highlights/curvature/unsigned", K::kBoolean, {}, false, ""},
      {"/highlights/curvature/fallback_reference", K::kVector, {}, nullptr, ""},
  };
  return keys;
}

}  // namespace

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = make_keys();
  return keys;
}

const SceneKey* find_scene_key(const std::string& pattern) {
  const auto& keys = scene_keys();
  const auto it = std::find_if(keys.begin(), keys.end(),
                               [&](const SceneKey& k) { return k.pointer == pattern; });
  return it == keys.end() ? nullptr : &*it;
}

std::string key_pattern(const std::string& pointer) {
  std::string out;
  size_t i = 0;
  while (i < pointer.size()) {
    const size_t next = pointer.find('/', i + 1);
    const std::string token =
        pointer.substr(i + 1, (next == std::string::npos ? pointer.size() : next) - i - 1);
    const bool index = !token.empty() && std::all_of(token.begin(), token.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    });
    out += "/" + (index ? std::string("*") : token);
    if (next == std::string::npos) break;
    i = next;
  }
  return out;
}

std::vector<std::string> value_names(const SceneKey& key) {
  std::vector<std::string> names;
  for (const auto& v : key.values)
    if (v.empty() || v.front() != '<') names.push_back(v);
  return names;
}

}  // namespace glint::scene
