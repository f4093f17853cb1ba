// The scene schema (glint/scene/scene_schema.h) against the reader and the page: the reader
// reads every key the schema lists and accepts exactly its enumerated values, the schema's
// defaults are the page's, and docs/scene-format.md names every key (as "key" or `key`).
#include <doctest/doctest.h>

#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "glint/core/error.h"
#include "glint/mesh/procedural.h"
#include "glint/scene/scene.h"
#include "glint/scene/scene_schema.h"

using namespace glint;
using json = nlohmann::json;
using K = scene::SceneKey::Kind;

namespace {

// A value the reader accepts for a key without a default.
json example(const scene::SceneKey& key) {
  if (!key.fallback.is_null()) return key.fallback;
  static const std::map<std::string, json> examples = {
      {"/comment", "a note"},
      {"/mesh/file", "$GLINT_MESH_DIR/head.off"},
      {"/mesh/procedural", "torus"},
      {"/mesh/radii", json::array({1, 1, 1})},
      {"/mesh/saddle_scale", 1},
      {"/mesh/p", 2},
      {"/mesh/q", 3},
      {"/mesh/resolution_u", 8},
      {"/mesh/resolution_v", 8},
      {"/mesh/subdivisions", 1},
      {"/lights/*/highlight/threshold", 0.8},
      {"/lights/*/highlight/translate", json::array({0.1, 0})},
      {"/lights/*/highlight/scale", json::array({1, 2})},
      {"/lights/*/highlight/up", "e_max"},
      {"/lights/*/highlight/footprint", "traced"},
      {"/lights/*/highlight/footprint_rays", 8},
      {"/highlights/curvature/fallback_reference", json::array({0, 1, 0})},
      {"/highlights/curvature/exact", false},
  };
  if (auto it = examples.find(key.pointer); it != examples.end()) return it->second;
  if (key.kind == K::kVector) return json::array({1, 0, 0});
  if (key.kind == K::kInteger) return 2;
  return 0.5;  // the remaining numbers: radii, heights, sizes, angles
}

// A minimal scene with `value` at `key`'s place (an array element: the first light).
json scene_with(const scene::SceneKey& key, const json& value) {
  json scene = {{"mesh", {{"procedural", "sphere"}}}};
  if (key.pointer.rfind("/mesh/file", 0) == 0) scene["mesh"] = json::object();
  if (key.pointer.rfind("/lights/*/highlight", 0) == 0) scene["highlights"] = json::object();
  std::string p = key.pointer;
  for (size_t at; (at = p.find("/*")) != std::string::npos;) p.replace(at, 2, "/0");
  scene[json::json_pointer(p)] = value;
  // Keys that need another: a light's position is a point light's; a ramp has both lists.
  if (key.pointer == "/lights/*/position") scene["lights"][0]["type"] = "point";
  if (key.pointer.rfind("/material/ramp/", 0) == 0)
    for (const char* k : {"thresholds", "levels"})
      if (!scene["material"]["ramp"].contains(k))
        scene["material"]["ramp"][k] =
            scene::find_scene_key(std::string("/material/ramp/") + k)->fallback;
  return scene;
}

std::string parse_error(const json& scene) {
  try {
    scene::parse_scene(scene.dump(), "scenes/schema.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string leaf(const std::string& pointer) { return pointer.substr(pointer.rfind('/') + 1); }

}  // namespace

TEST_CASE("scene schema: the reader reads every key it lists") {
  int leaves = 0;
  for (const auto& key : scene::scene_keys()) {
    if (key.kind == K::kObject || key.kind == K::kArray) continue;
    ++leaves;
    const json scene = scene_with(key, example(key));
    INFO(key.pointer << " = " << example(key).dump() << " in " << scene.dump());
    CHECK(parse_error(scene) == "");
  }
  CHECK(leaves > 80);
}

TEST_CASE("scene schema: the reader accepts exactly the enumerated values") {
  for (const auto& key : scene::scene_keys()) {
    if (key.kind != K::kChoice) continue;
    const std::vector<std::string> names = scene::value_names(key);
    REQUIRE(!names.empty());
    for (const auto& v : names) {
      INFO(key.pointer << " = " << v);
      CHECK(parse_error(scene_with(key, v)) == "");
    }
    // A value not listed is refused, and the message lists the values, in the schema's order.
    std::string list;
    for (const auto& v : names) list += (list.empty() ? "\"" : ", \"") + v + "\"";
    const std::string error = parse_error(scene_with(key, "no_such_value"));
    INFO(key.pointer << ": " << error);
    if (key.pointer == "/highlights/texture")
      CHECK(error.empty());  // any other name is a texture file, read when the scene renders
    else
      CHECK(error.find("\"no_such_value\" is not one of " + list) != std::string::npos);
  }
  // The procedural kinds are mesh::parse_surface_kind's: every listed one parses.
  for (const auto& v : scene::value_names(*scene::find_scene_key("/mesh/procedural"))) {
    mesh::SurfaceKind kind{};
    CHECK(mesh::parse_surface_kind(v, &kind));
  }
}

// Each enumerated value reads as a value of its own: a value added to the schema that the
// reader does not handle would read as another (every choice maps by comparison).
TEST_CASE("scene schema: the enumerated values of a key read as distinct settings") {
  using S = scene::Scene;
  const std::map<std::string, std::function<int(const S&)>> setting = {
      {"/camera/projection", [](const S& s) { return int(s.camera.projection); }},
      {"/lights/*/type", [](const S& s) { return int(s.lights[0].kind); }},
      {"/lights/*/highlight/up",
       [](const S& s) { return int(s.highlights->light_projector[0]->up); }},
      {"/material/shading", [](const S& s) { return int(s.material.model); }},
      {"/mesh/procedural", [](const S& s) { return int(s.mesh.procedural->kind); }},
      {"/highlights/texture", [](const S& s) { return int(s.highlights->texture.kind); }},
      {"/highlights/blend", [](const S& s) { return int(s.highlights->blend); }},
      {"/highlights/radius_bound", [](const S& s) { return int(s.highlights->radius_bound); }},
      {"/highlights/up", [](const S& s) { return int(s.highlights->settings.projector.up); }},
      {"/highlights/footprint",
       [](const S& s) { return int(s.highlights->settings.projector.footprint); }},
      {"/lights/*/highlight/footprint",
       [](const S& s) { return int(s.highlights->light_projector[0]->footprint); }},
      {"/highlights/solve", [](const S& s) { return int(s.highlights->settings.points.solve); }},
      {"/highlights/box_test",
       [](const S& s) { return int(s.highlights->settings.restriction.box_test); }},
      {"/highlights/curvature/ball", [](const S& s) { return int(s.highlights->curvature.ball); }},
  };
  for (const auto& key : scene::scene_keys()) {
    if (key.kind != K::kChoice) continue;
    INFO(key.pointer);
    const auto it = setting.find(key.pointer);
    REQUIRE_MESSAGE(it != setting.end(), "a choice without a setting here: add one");
    std::set<int> seen;
    for (const auto& v : scene::value_names(key)) {
      json scene = scene_with(key, v);
      if (key.pointer.rfind("/highlights/", 0) == 0 && !scene.contains("highlights"))
        scene["highlights"] = json::object();
      CHECK(seen.insert(it->second(scene::parse_scene(scene.dump(), "scenes/schema.json"))).second);
    }
  }
}

TEST_CASE("scene schema: a key the schema lacks cannot be read") {
  // key_pattern, which the reader's check uses, and the check itself on a listed key.
  CHECK(scene::key_pattern("/lights/12/highlight") == "/lights/*/highlight");
  CHECK(scene::key_pattern("") == "");
  CHECK(scene::find_scene_key("/lights/*/highlight/enabled") != nullptr);
  CHECK(scene::find_scene_key("/lights/*/colour") == nullptr);
  // An unknown key in a scene is the scene's error (InputError), not the reader's.
  CHECK(parse_error(json::parse(R"({"mesh": {"procedural": "sphere"}, "camera": {"fob": 3}})"))
            .find("/camera/fob: unknown key (did you mean \"fov\"?)") != std::string::npos);
}

TEST_CASE("scene schema: docs/scene-format.md names every key, with the schema's defaults") {
  std::ifstream in(std::string(GLINT_SOURCE_DIR) + "/docs/scene-format.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  for (const auto& key : scene::scene_keys()) {
    INFO(key.pointer);
    CHECK((page.find("\"" + leaf(key.pointer) + "\"") != std::string::npos ||
           page.find("`" + leaf(key.pointer) + "`") != std::string::npos));
  }
  // The page's complete example (its first json block, // notes removed): every key it gives
  // at the place the schema has a default holds that default, unless marked "(not a default)".
  const size_t a = page.find("```json\n"), b = page.find("```", a + 8);
  REQUIRE(a != std::string::npos);
  std::string block;
  std::istringstream lines(page.substr(a + 8, b - a - 8));
  for (std::string line; std::getline(lines, line);) {
    if (line.find("(not a default)") != std::string::npos) continue;
    const size_t note = line.find("//");
    block += (note == std::string::npos ? line : line.substr(0, note)) + "\n";
  }
  block = std::regex_replace(block, std::regex(",(\\s*[\\]}])"), "$1");  // a dropped last line
  const json example = json::parse(block);
  int compared = 0;
  for (const auto& key : scene::scene_keys()) {
    if (key.fallback.is_null() || key.pointer.find('*') != std::string::npos) continue;
    const json::json_pointer p(key.pointer);
    if (!example.contains(p)) continue;
    INFO(key.pointer);
    CHECK(example[p] == key.fallback);
    ++compared;
  }
  CHECK(compared >= 28);  // every top-level default the example shows
}
