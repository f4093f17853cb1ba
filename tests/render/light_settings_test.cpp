// Per-light projector parameters (scene.h, HighlightDesc) as the frame's projectors show them.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

using namespace glint;

// A light's own radius bound stands whatever the scene chose: the scene's "mesh" (the
// default) or "ball" replaced it, so "radius_bound" in a light's "highlight" did nothing.
// half_right = sqrt(1 - s_t^2) * min(1 / |kappa_max|, r) (projector.h, up = e_min): r = 0.3
// for light 0, the scene's bound for light 1.
TEST_CASE("a light's own radius bound stands, the other lights get the scene's") {
  for (const std::string bound : {"\"mesh\"", "\"ball\"", "2"}) {
    const std::string text = R"({"image": {"width": 16, "height": 16},
      "camera": {"position": [0, 0, 4]},
      "lights": [{"direction": [0.3, 0.2, 1], "highlight": {"radius_bound": 0.3, "threshold": 0.8}},
                 {"direction": [-0.3, 0.2, 1], "highlight": {"threshold": 0.7}}],
      "mesh": {"procedural": "sphere", "resolution_u": 32, "resolution_v": 16},
      "highlights": {"radius_bound": )" +
                             bound + "}}";
    INFO("scene-wide radius_bound " << bound);
    const scene::Scene scene = scene::parse_scene(text, "scenes/light_settings.json");
    ThreadPool pool(1);
    const render::PreparedScene prepared = render::prepare_scene(scene, pool);
    const double scene_bound = bound == "\"mesh\""   ? prepared.highlights->mesh_radius
                               : bound == "\"ball\"" ? prepared.highlights->curvature.radius_used
                                                     : 2.0;
    render::FrameRequest request;
    request.draw = false;
    const auto projectors = render::render_frame(scene, prepared, request, pool).projectors;
    int seen[2] = {0, 0};
    for (const auto& hp : projectors) {
      REQUIRE((hp.light == 0 || hp.light == 1));
      ++seen[hp.light];
      const double s_t = hp.light == 0 ? 0.8 : 0.7, r = hp.light == 0 ? 0.3 : scene_bound;
      const double rho = std::min(1 / std::abs(hp.point.kappa_max), r);
      CHECK(hp.projector.half_right == doctest::Approx(std::sqrt(1 - s_t * s_t) * rho));
    }
    CHECK(seen[0] >= 1);
    CHECK(seen[1] >= 1);
  }
}
