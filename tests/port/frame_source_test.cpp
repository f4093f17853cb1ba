// port::FrameSource: a port's frames, with glint's point search or the port's own through
// the PointSearch hook, whose candidates glint finishes as it finishes its own.
#include <doctest/doctest.h>

#include <algorithm>

#include <glm/geometric.hpp>

#include "glint/port/frame_source.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {

const char* const kScene = R"({
  "image": {"width": 64, "height": 64}, "camera": {"position": [0, 0, 5.2]},
  "lights": [{"direction": [1, 1, 1]}, {"type": "point", "position": [-3, 1, 4]}],
  "mesh": {"procedural": "torus_knot"},
  "animation": {"degrees_per_frame": 4, "frames": 90},
  "highlights": {"threshold": 0.88}})";

// Hands over fixed candidates, and counts its calls.
class FixedSearch final : public port::PointSearch {
 public:
  std::vector<std::vector<highlight::PointCandidate>> per_light;
  int calls = 0;
  void find_candidates(const highlight::ObjectLight&, const highlight::ObjectEye&,
                       const highlight::SpecularPointOptions&,
                       std::vector<highlight::PointCandidate>& out) override {
    const auto& c = per_light[size_t(calls++) % per_light.size()];
    out.insert(out.end(), c.begin(), c.end());
  }
};

}  // namespace

TEST_CASE("frame source: a port's point search goes in at the seam, glint finishes it") {
  const scene::Scene scene = scene::parse_scene(kScene, "knot.json");
  ThreadPool pool(2);
  port::FrameSource source(scene, pool);
  const int frame = 13;
  const std::vector<highlight::HighlightProjector> cpu = source.frame(frame, 64, 64).projectors;
  REQUIRE(cpu.size() >= 4);
  REQUIRE(source.frame(frame, 64, 64).inputs.highlight_lights.size() == 2);
  CHECK_FALSE(source.own_points());

  // glint's own points handed back as a port's candidates give glint's projectors again.
  FixedSearch search;
  search.per_light.resize(2);
  for (const auto& hp : cpu)
    search.per_light[size_t(hp.light)].push_back(
        {hp.point.triangle, hp.point.alpha, hp.point.beta, hp.point.relative_residual, false});
  source.use_point_search(&search);
  CHECK(source.own_points());
  const std::vector<highlight::HighlightProjector>& own = source.frame(frame, 64, 64).projectors;
  CHECK(search.calls == 2);
  REQUIRE(own.size() == cpu.size());
  for (size_t k = 0; k < own.size(); ++k) {
    CHECK(own[k].light == cpu[k].light);
    CHECK(own[k].point.triangle == cpu[k].point.triangle);
    CHECK(glm::distance(own[k].point.position, cpu[k].point.position) == 0.0);
    CHECK(glm::distance(own[k].point.e_max, cpu[k].point.e_max) == 0.0);
    CHECK(own[k].triangles == cpu[k].triangles);
  }

  // A search that finds nothing: no projectors, though glint's own would find some.
  FixedSearch none;
  none.per_light.resize(1);
  source.use_point_search(&none);
  CHECK(source.frame(frame, 64, 64).projectors.empty());
  CHECK(none.calls == 2);
}

TEST_CASE("frame source: its projectors are the ones glint's renderer draws") {
  const scene::Scene scene = scene::parse_scene(kScene, "knot.json");
  ThreadPool pool(2);
  port::FrameSource source(scene, pool);
  render::FrameRequest request;
  request.frame = 40;
  request.draw = false;
  const render::FrameResult glints = render::render_frame(scene, source.prepared(), request, pool);
  const port::Frame& frame = source.frame(40, 64, 64);
  REQUIRE(frame.projectors.size() == glints.projectors.size());
  for (size_t k = 0; k < frame.projectors.size(); ++k) {
    const highlight::Projector &a = frame.projectors[k].projector,
                               &b = glints.projectors[k].projector;
    CHECK(frame.projectors[k].point.triangle == glints.projectors[k].point.triangle);
    CHECK(glm::distance(a.centre, b.centre) < 1e-12);
    CHECK(glm::distance(a.up, b.up) < 1e-12);
    CHECK(a.half_right == doctest::Approx(b.half_right).epsilon(1e-12));
    CHECK(frame.projectors[k].triangles == glints.projectors[k].triangles);
  }
}
