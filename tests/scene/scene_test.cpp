#include <doctest/doctest.h>

#include "glint/core/error.h"
#include "glint/scene/json_reader.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {
std::string error_of(const std::string& text) {
  try {
    scene::parse_scene(text, "scenes/test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("a scene with only a mesh gets the documented defaults") {
  const scene::Scene s =
      scene::parse_scene(R"({"mesh": {"procedural": "sphere"}})", "scenes/a.json");
  CHECK(s.image.width == 512);
  CHECK(s.image.height == 512);
  CHECK(s.image.samples == 1);
  CHECK(s.camera.projection == scene::Projection::kPerspective);
  CHECK(s.camera.position.z == 4.0);
  CHECK(s.camera.fov_y_degrees == 45.0);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].kind == shading::LightKind::kDirectional);
  CHECK(s.material.model == shading::ShadingModel::kPhong);
  REQUIRE(s.mesh.procedural.has_value());
  CHECK(s.mesh.procedural->kind == mesh::SurfaceKind::kSphereUV);
  CHECK(s.animation.frames == 1);
}

TEST_CASE("every section is read") {
  const scene::Scene s = scene::parse_scene(R"({
    "image": {"width": 64, "height": 32, "samples": 2, "background": [0.1, 0.2, 0.3]},
    "camera": {"projection": "orthographic", "position": [0, 0, 9], "height": 4, "near": 1, "far": 20},
    "lights": [{"type": "point", "position": [1, 2, 3], "color": [0.5, 0.5, 0.5]},
               {"direction": [0, 2, 0]}],
    "material": {"shading": "cartoon", "ks": 0.25, "shininess": 10,
                 "ramp": {"thresholds": [0.5], "levels": [0.2, 1.0]}},
    "mesh": {"procedural": "torus", "major_radius": 2, "minor_radius": 0.5, "resolution_u": 12},
    "transform": {"translate": [1, 0, 0], "scale": 2, "rotate": {"axis": [1, 0, 0], "degrees": 90}},
    "animation": {"degrees_per_frame": 3, "frames": 120}
  })",
                                            "scenes/b.json");
  CHECK(s.image.width == 64);
  CHECK(s.image.samples == 2);
  CHECK(s.image.background.g == doctest::Approx(0.2));
  CHECK(s.image.background.a == 1.0f);
  CHECK(s.camera.projection == scene::Projection::kOrthographic);
  CHECK(s.camera.ortho_height == 4.0);
  REQUIRE(s.lights.size() == 2);
  CHECK(s.lights[0].kind == shading::LightKind::kPoint);
  CHECK(s.lights[0].position.y == 2.0);
  CHECK(s.lights[1].direction.y == doctest::Approx(1.0));  // normalised
  CHECK(s.material.model == shading::ShadingModel::kCartoon);
  CHECK(s.material.ramp.levels.size() == 2);
  CHECK(s.mesh.procedural->major_radius == 2.0);
  CHECK(s.mesh.procedural->resolution_u == 12);
  CHECK(s.transform.scale == 2.0);
  CHECK(s.transform.rotate_degrees == 90.0);
  CHECK(s.animation.frames == 120);
}

TEST_CASE("mesh files resolve against the scene's folder") {
  const scene::Scene s =
      scene::parse_scene(R"({"mesh": {"file": "../meshes/head.off"}})", "scenes/c.json");
  CHECK(s.mesh.file == std::filesystem::path("scenes/../meshes/head.off"));
  CHECK_FALSE(s.mesh.procedural.has_value());
}

TEST_CASE("an unknown key names its JSON pointer and the nearest known key") {
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "lights": [{"colour": [1, 1, 1]}]})") ==
        "scenes/test.json: /lights/0/colour: unknown key (did you mean \"color\"?)");
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "camra": {}})") ==
        "scenes/test.json: /camra: unknown key (did you mean \"camera\"?)");
  // Far from every known key: no suggestion.
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "zzzzzzzz": 1})") ==
        "scenes/test.json: /zzzzzzzz: unknown key");
}

TEST_CASE("bad values name their place") {
  CHECK(error_of(R"({})") == "scenes/test.json: /mesh: missing: a scene needs a mesh");
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "image": {"width": 0}})") ==
        "scenes/test.json: /image/width: must be an integer in [1, 16384], got 0");
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "image": {"width": "big"}})") ==
        "scenes/test.json: /image/width: expected an integer");
  CHECK(error_of(R"({"mesh": {"procedural": "blob"}})")
            .find("/mesh/procedural: \"blob\" is not one of") != std::string::npos);
  CHECK(error_of(R"({"mesh": {"procedural": "sphere", "file": "x.off"}})")
            .find("give exactly one of") != std::string::npos);
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "camera": {"near": 5, "far": 1}})") ==
        "scenes/test.json: /camera/far: must be greater than near");
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "camera": {"up": [0, 0, 0]}})") ==
        "scenes/test.json: /camera/up: must be a non-zero vector");
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "lights": []})") ==
        "scenes/test.json: /lights: an empty list: give at least one light");
  CHECK(
      error_of(
          R"({"mesh": {"procedural": "sphere"}, "material": {"ramp": {"thresholds": [0.5], "levels": [1]}}})") ==
      "scenes/test.json: /material/ramp/levels: needs one more entry than thresholds");
  CHECK(error_of(R"({"mesh": {"procedural": "sphere"}, "camera": {"position": [0, 1]}})") ==
        "scenes/test.json: /camera/position: expected 3 numbers [x, y, z]");
}

TEST_CASE("numbers that float cannot hold are refused where they would become infinities") {
  // Finite in JSON, infinite as float (colours and ramps are stored as float); float's
  // largest value itself is accepted.
  const struct {
    const char* scene;
    const char* error;
  } cases[] = {
      {R"({"mesh": {"procedural": "sphere"}, "lights": [{"color": [1, -1e39, 1]}]})",
       "scenes/test.json: /lights/0/color/1: expected a number within float's range "
       "(|x| <= 3.4e38)"},
      {R"({"mesh": {"procedural": "sphere"}, "material": {"ramp": {"thresholds": [0.5],
           "levels": [1, 1e39]}}})",
       "scenes/test.json: /material/ramp/levels: entry 1 lies beyond float's range "
       "(|x| <= 3.4e38)"},
      {R"({"mesh": {"procedural": "sphere"}, "material": {"albedo": [3.4e38, 0, 0]}})",
       "(no error)"},
  };
  for (const auto& c : cases) {
    INFO(c.scene);
    CHECK(error_of(c.scene) == c.error);
  }
}

TEST_CASE("malformed JSON gives the line") {
  const std::string e = error_of("{\n  \"mesh\": {\"procedural\": \"sphere\"},\n  oops\n}");
  CHECK(e.rfind("scenes/test.json: line 3: invalid JSON", 0) == 0);
}

TEST_CASE("edit distance") {
  CHECK(scene::edit_distance("colour", "color") == 1);
  CHECK(scene::edit_distance("", "abc") == 3);
  CHECK(scene::edit_distance("same", "same") == 0);
}

TEST_CASE("highlights.curvature.ball names the ball, exact is its older spelling") {
  using curvature::Ball;
  const auto ball = [](const std::string& curvature) {
    const scene::Scene s = scene::parse_scene(
        R"({"mesh": {"procedural": "sphere"}, "highlights": {"curvature": )" + curvature + "}}",
        "scenes/a.json");
    REQUIRE(s.highlights.has_value());
    return s.highlights->curvature.ball;
  };
  CHECK(ball("{}") == curvature::CurvatureOptions{}.ball);
  CHECK(ball(R"({"ball": "paper"})") == Ball::kPaper);
  CHECK(ball(R"({"ball": "exact"})") == Ball::kExact);
  CHECK(ball(R"({"ball": "balanced"})") == Ball::kBalanced);
  CHECK(ball(R"({"exact": false})") == Ball::kPaper);
  CHECK(ball(R"({"exact": true})") == Ball::kExact);
  CHECK(ball(R"({"ball": "exact", "exact": true})") == Ball::kExact);
  CHECK(ball(R"({"ball": "paper", "exact": false})") == Ball::kPaper);
  const auto error = [](const std::string& curvature) {
    return error_of(R"({"mesh": {"procedural": "sphere"}, "highlights": {"curvature": )" +
                    curvature + "}}");
  };
  CHECK(error(R"({"ball": "paper", "exact": true})").find("/highlights/curvature/ball") !=
        std::string::npos);
  CHECK(error(R"({"ball": "balanced", "exact": false})").find("/highlights/curvature/ball") !=
        std::string::npos);
  CHECK(error(R"({"ball": "round"})").find("\"paper\"") != std::string::npos);
}

TEST_CASE("highlights.footprint: paper by default, traced selectable, per light too") {
  const auto parse = [](const std::string& highlights, const std::string& light = "") {
    return scene::parse_scene(R"({"mesh": {"procedural": "sphere"}, "lights": [{"type": )"
                              R"("directional", "direction": [1, 1, 1])" +
                                  light +
                                  R"(}, {"type": "point", "position": [0, 3, 3]}],)"
                                  R"( "highlights": )" +
                                  highlights + "}",
                              "scenes/a.json");
  };
  using highlight::FootprintKind;
  scene::Scene s = parse("{}");
  CHECK(s.highlights->settings.projector.footprint == FootprintKind::kPaper);
  CHECK(s.highlights->settings.projector.footprint_rays == 16);
  s = parse(R"({"footprint": "traced", "footprint_rays": 8})");
  CHECK(s.highlights->settings.projector.footprint == FootprintKind::kTraced);
  CHECK(s.highlights->settings.projector.footprint_rays == 8);
  // A light's own "footprint" overrides the scene's; the other light keeps the scene's.
  s = parse(R"({"footprint": "traced"})", R"(, "highlight": {"footprint": "paper"})");
  REQUIRE(s.highlights->light_projector[0].has_value());
  CHECK(s.highlights->light_projector[0]->footprint == FootprintKind::kPaper);
  CHECK_FALSE(s.highlights->light_projector[1].has_value());
  s = parse("{}", R"(, "highlight": {"footprint": "traced", "footprint_rays": 32})");
  CHECK(s.highlights->light_projector[0]->footprint == FootprintKind::kTraced);
  CHECK(s.highlights->light_projector[0]->footprint_rays == 32);
  const auto error = [](const std::string& highlights) {
    return error_of(R"({"mesh": {"procedural": "sphere"}, "highlights": )" + highlights + "}");
  };
  CHECK(error(R"({"footprint": "walk"})").find("/highlights/footprint") != std::string::npos);
  CHECK(error(R"({"footprint": "walk"})").find("\"traced\"") != std::string::npos);
  CHECK(error(R"({"footprint_rays": 6})").find("multiple of 4") != std::string::npos);
  CHECK(error(R"({"footprint_rays": 64})").find("/highlights/footprint_rays") != std::string::npos);
}
