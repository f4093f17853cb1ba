// render::frame_inputs, the one place a frame's inputs are resolved, as a port reads them.
#include <doctest/doctest.h>

#include <glm/geometric.hpp>

#include "glint/render/frame_inputs.h"
#include "glint/scene/scene.h"

using namespace glint;

TEST_CASE("frame inputs: object space, both light kinds, the radius bound resolved") {
  const scene::Scene scene = scene::parse_scene(R"({
    "image": {"width": 40, "height": 20},
    "camera": {"projection": "orthographic", "position": [0, 1, 6], "height": 3},
    "lights": [{"direction": [0, 0, 1]},
               {"type": "point", "position": [2, 0, 0], "highlight": {"threshold": 0.7}},
               {"direction": [1, 0, 0], "highlight": {"enabled": false}}],
    "mesh": {"procedural": "sphere", "resolution_u": 16, "resolution_v": 8},
    "transform": {"translate": [1, 0, 0], "rotate": {"axis": [0, 1, 0], "degrees": 90}},
    "highlights": {"radius_bound": "ball"}})",
                                                "sphere.json");
  ThreadPool pool(1);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  const render::FrameInputs in = render::frame_inputs(scene, prepared, 0, 40, 20);
  CHECK(in.width == 40);
  REQUIRE(in.lights.size() == 3);
  // Object space: the world is the object turned 90 degrees about y and moved by +x.
  CHECK(glm::distance(in.lights[0].object.direction, glm::dvec3(-1, 0, 0)) < 1e-12);
  CHECK(in.lights[1].object.kind == highlight::LightKind::kPoint);
  CHECK(glm::distance(in.lights[1].object.position, glm::dvec3(0, 0, 1)) < 1e-12);
  CHECK(in.eye.orthographic);
  CHECK(glm::length(in.eye.direction) == doctest::Approx(1.0));
  // Settings per light: its own threshold; the ball's radius as the bound; the disabled one
  // gets no projectors.
  CHECK(in.lights[1].settings.projector.threshold == 0.7);
  CHECK(in.lights[0].settings.projector.radius_bound == prepared.highlights->curvature.radius_used);
  REQUIRE(in.highlight_lights.size() == 2);
  CHECK(in.highlight_lights[1].index == 1);
  CHECK_FALSE(in.lights[2].highlights);
  REQUIRE(in.camera_reference);
  CHECK(glm::distance(*in.camera_reference, in.camera_right) == 0.0);
}
