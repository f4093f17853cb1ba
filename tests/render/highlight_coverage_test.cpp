// The projected circle against the truth it stands for: the thresholded Blinn-Phong region
// N.H >= s_t ("mask" AOV), measured as intersection over union of the pixels, on a sphere,
// an ellipsoid and a torus. The bounds are the measured values minus a margin, recorded in
// docs/highlights.md ("Circle against the thresholded Phong region").
#include <doctest/doctest.h>

#include <cstdio>

#include "footprint_scene.h"
#include "glint/highlight/projector.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"
#include "glint/shading/highlight_shaders.h"

using namespace glint;

namespace {

struct Coverage {
  double iou = 0;
  int64_t mask = 0, highlight = 0;
};

Coverage measure(const std::string& mesh_json, double threshold, const std::string& extra = "") {
  const scene::Scene scene = render::test::footprint_scene(mesh_json, threshold, extra);
  ThreadPool pool(2);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  render::FrameRequest request;
  request.aovs = {render::Aov::kMask, render::Aov::kHighlight};
  const render::FrameResult r = render::render_frame(scene, prepared, request, pool);
  const int m = r.image.channel_index("mask"), h = r.image.channel_index("highlight");
  REQUIRE(m >= 0);
  REQUIRE(h >= 0);
  Coverage c;
  int64_t both = 0, either = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) {
      const bool in_mask = r.image.at(x, y, m) > 0.5f, in_hl = r.image.at(x, y, h) > 0.5f;
      both += in_mask && in_hl;
      either += in_mask || in_hl;
      c.mask += in_mask;
      c.highlight += in_hl;
    }
  c.iou = either ? double(both) / double(either) : 0.0;
  std::printf("coverage %s s=%.2f %s: IoU %.3f (mask %lld px, circle %lld px)\n", mesh_json.c_str(),
              threshold, extra.c_str(), c.iou, (long long)c.mask, (long long)c.highlight);
  return c;
}

}  // namespace

TEST_CASE("circle highlight covers the thresholded Phong region: sphere") {
  const std::string sphere = R"({"procedural": "sphere", "resolution_u": 96, "resolution_v": 48})";
  // The paper's ball at 3 mean edges overestimates curvature by about 6 % here
  // (docs/curvature.md), so the circle comes out about 12 % too small in area: IoU 0.78.
  const Coverage paper =
      measure(sphere, 0.9, R"(, "curvature": {"ball": "paper", "radius_factor": 3})");
  CHECK(paper.mask > 500);
  CHECK(paper.iou > 0.75);
  CHECK(paper.highlight < paper.mask);
  // With the default (the balanced ball at 1.5 mean edges, docs/error-vs-time.md) or the exact
  // ball the curvature is within ~1 % and the circle matches the cap.
  const Coverage balanced = measure(sphere, 0.9);
  CHECK(balanced.iou > paper.iou);
  CHECK(balanced.iou > 0.95);
  const Coverage exact =
      measure(sphere, 0.9, R"(, "curvature": {"ball": "exact", "radius_factor": 3})");
  CHECK(exact.iou > 0.95);
}

TEST_CASE("circle highlight covers the thresholded Phong region: ellipsoid") {
  const Coverage c = measure(
      R"({"procedural": "ellipsoid", "radii": [1.3, 0.9, 0.7], "resolution_u": 96, "resolution_v": 48})",
      0.9, R"(, "curvature": {"ball": "paper", "radius_factor": 3})");  // docs/highlights.md's row
  CHECK(c.mask > 300);
  CHECK(c.iou > 0.58);
}

TEST_CASE("circle highlight covers the thresholded Phong region: torus") {
  const Coverage c = measure(
      R"({"procedural": "torus", "major_radius": 1.0, "minor_radius": 0.45, "resolution_u": 96, "resolution_v": 48})",
      0.9, R"(, "curvature": {"ball": "paper", "radius_factor": 3})");  // docs/highlights.md's row
  CHECK(c.mask > 200);
  CHECK(c.iou > 0.8);
}

TEST_CASE("a scene without highlights computes no curvature and draws no highlight") {
  const scene::Scene scene = scene::parse_scene(
      R"({"mesh": {"procedural": "sphere"}, "image": {"width": 32, "height": 32}})", "plain.json");
  ThreadPool pool(1);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  CHECK_FALSE(prepared.highlights.has_value());
  CHECK(prepared.preprocess_ms == 0.0);
  const render::FrameResult r = render::render_frame(scene, prepared, render::FrameRequest{}, pool);
  CHECK(r.projectors.empty());
  CHECK(r.times.highlight_passes == 0.0);
}

TEST_CASE("the highlight draw leaves out the kept triangles whose (u, v) miss the texture") {
  // The restriction keeps every triangle that overlaps a projector's box; those whose eq. 9
  // coordinates cannot reach a texel of the circle (the box's corners, beyond its square) are
  // not drawn. The traced ellipsoid's box is the case the change was made for. Which
  // triangles are drawn is recomputed here from the projectors; that leaving them out
  // changes no fragment is shading's test of HighlightTextureSupport and every golden image.
  const scene::Scene scene = render::test::footprint_scene(
      R"({"procedural": "ellipsoid", "radii": [1.3, 0.9, 0.7], "resolution_u": 96, "resolution_v": 48})",
      0.9, R"(, "footprint": "traced")");
  ThreadPool pool(2);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  const render::FrameResult r = render::render_frame(scene, prepared, {}, pool);
  const shading::HighlightTextureSupport support(prepared.highlights->texture);
  int64_t kept = 0, may_paint = 0;
  for (const highlight::HighlightProjector& hp : r.projectors) {
    const glm::dmat4 m = highlight::projector_clip_from_object(hp.projector);
    for (int32_t t : hp.triangles) {
      glm::vec2 uv[3];
      for (int k = 0; k < 3; ++k)
        uv[k] = glm::vec2(highlight::projector_texcoord(
            m, prepared.mesh.positions[size_t(prepared.mesh.triangles[size_t(t)][size_t(k)])]));
      may_paint += support.triangle_may_paint(uv);
      ++kept;
    }
  }
  MESSAGE(kept, " kept by the restriction, ", may_paint, " drawn");
  CHECK(r.highlight_stats.triangles_in == may_paint);
  CHECK(may_paint > 0);
  CHECK(may_paint < kept);
}
