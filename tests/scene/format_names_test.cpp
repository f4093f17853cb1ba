// scene::format_name: every value of the closed sets a scene names, read back from its name
// (load_scene.cpp's from_name tries every value, so a new one needs only its name).
#include <doctest/doctest.h>

#include <string>

#include "glint/scene/scene.h"

using namespace glint;

namespace {

scene::Scene with(const std::string& json) { return scene::parse_scene(json, "names.json"); }

}  // namespace

TEST_CASE(
    "scene format names: each value read back from its name, no name for the base pass's blend") {
  for (auto m : {shading::ShadingModel::kPhong, shading::ShadingModel::kGouraud,
                 shading::ShadingModel::kCartoon}) {
    const scene::Scene s =
        with(std::string(R"({"mesh": {"procedural": "sphere"}, "material": {"shading": ")") +
             scene::format_name(m) + "\"}}");
    CHECK(s.material.model == m);
  }
  for (auto p : {scene::Projection::kPerspective, scene::Projection::kOrthographic}) {
    const scene::Scene s =
        with(std::string(R"({"mesh": {"procedural": "sphere"}, "camera": {"projection": ")") +
             scene::format_name(p) + "\"}}");
    CHECK(s.camera.projection == p);
  }
  for (auto k : {shading::LightKind::kDirectional, shading::LightKind::kPoint}) {
    const scene::Scene s =
        with(std::string(R"({"mesh": {"procedural": "sphere"}, "lights": [{"type": ")") +
             scene::format_name(k) + "\"}]}");
    CHECK(s.lights.at(0).kind == k);
  }
  for (auto b : {raster::BlendMode::kPremultipliedOver, raster::BlendMode::kAdd}) {
    const scene::Scene s =
        with(std::string(R"({"mesh": {"procedural": "sphere"}, "highlights": {"blend": ")") +
             scene::format_name(b) + "\"}}");
    CHECK(s.highlights->blend == b);
  }
  CHECK(scene::format_name(raster::BlendMode::kReplace) == nullptr);
}
