// The traced footprint (issue 28, highlight/traced_footprint.h) against the truth it stands
// for: the thresholded Blinn-Phong region ("mask" AOV), as intersection over union of the
// pixels, and the footprint's centre against the region's centroid. The scenes are the
// error-against-time study's footprint part (studies/error_vs_time/footprint.py: orthographic
// camera from +z, light (0.5, 0.6, 1), 256 x 256, the surfaces at their default tessellation),
// whose run measures these figures (docs/error-vs-time.md); the bounds here are the issue's goals,
// below the measured values.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "footprint_scene.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {

const char* const kSphere = R"({"procedural": "sphere", "resolution_u": 96, "resolution_v": 48})";
const char* const kEllipsoid =
    R"({"procedural": "ellipsoid", "radii": [1.3, 0.9, 0.7], "resolution_u": 96, "resolution_v": 48})";
const char* const kTorus =
    R"({"procedural": "torus", "major_radius": 1.0, "minor_radius": 0.45, "resolution_u": 96, "resolution_v": 48})";

struct Measured {
  double iou = 0;
  int64_t mask = 0, highlight = 0;
  // The visible region's centroid in the tangent plane at the front projector's point, minus
  // the footprint's centre, in mean edge lengths; and the centroid's distance from the point.
  double centre_error_edges = 0, centroid_offset_edges = 0;
  highlight::FootprintTrace trace;
};

// `view_height` and `top` as footprint_scene's; the centre is measured only without `top`
// (object space = world space).
Measured measure(const std::string& mesh_json, double threshold, const std::string& footprint,
                 double view_height = 3.2, const std::string& top = "") {
  const scene::Scene scene = render::test::footprint_scene(
      mesh_json, threshold, R"(, "footprint": ")" + footprint + R"(")", view_height, top);
  ThreadPool pool(2);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  render::FrameRequest request;
  request.aovs = {render::Aov::kMask, render::Aov::kHighlight, render::Aov::kZ, render::Aov::kN};
  const render::FrameResult r = render::render_frame(scene, prepared, request, pool);
  const image::Image& im = r.image;
  const int m = im.channel_index("mask"), h = im.channel_index("highlight"),
            z = im.channel_index("Z"), nx = im.channel_index("N.x");
  REQUIRE((m >= 0 && h >= 0 && z >= 0 && nx >= 0));
  // The projector nearest the camera (the torus has one on the far side, hidden).
  REQUIRE(!r.projectors.empty());
  const highlight::HighlightProjector* front = &r.projectors[0];
  for (const auto& hp : r.projectors)
    if (hp.point.position.z > front->point.position.z) front = &hp;
  const glm::dvec3 p = front->point.position, n_p = front->point.normal;
  const glm::dvec3 e_max =
      glm::normalize(front->point.e_max - glm::dot(front->point.e_max, n_p) * n_p);
  const glm::dvec3 e_min = glm::cross(n_p, e_max);
  Measured out;
  out.trace = front->trace;
  int64_t both = 0, either = 0;
  double w_sum = 0, cu = 0, cv = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const bool in_mask = im.at(x, y, m) > 0.5f, in_hl = im.at(x, y, h) > 0.5f;
      both += in_mask && in_hl;
      either += in_mask || in_hl;
      out.mask += in_mask;
      out.highlight += in_hl;
      if (!in_mask || !top.empty()) continue;
      // The pixel's surface point (orthographic camera at z = 6 looking down -z, object
      // space = world space), weighted by the area its surface patch projects to on the
      // tangent plane: |n . N_p| / |n . V|.
      const double hv = view_height / 2;
      const glm::dvec3 xw((x + 0.5) / im.width * view_height - hv,
                          hv - (y + 0.5) / im.height * view_height, 6.0 - im.at(x, y, z));
      const glm::dvec3 n(im.at(x, y, nx), im.at(x, y, nx + 1), im.at(x, y, nx + 2));
      if (glm::dot(xw - p, n_p) < -0.5) continue;  // another part of the mesh
      const double w = std::abs(glm::dot(n, n_p)) / std::max(1e-6, std::abs(n.z));
      w_sum += w;
      cu += w * glm::dot(xw - p, e_max);
      cv += w * glm::dot(xw - p, e_min);
    }
  out.iou = either ? double(both) / double(either) : 0.0;
  if (!top.empty()) {
    std::printf("footprint %s %s s_t %.2f: IoU %.3f (mask %lld px, highlight %lld px)\n",
                footprint.c_str(), mesh_json.c_str(), threshold, out.iou, (long long)out.mask,
                (long long)out.highlight);
    return out;
  }
  REQUIRE(w_sum > 0);
  cu /= w_sum;
  cv /= w_sum;
  const double edge = prepared.highlights->curvature.mean_edge_length;
  const glm::dvec3 c = front->projector.centre - p;
  out.centre_error_edges = std::hypot(cu - glm::dot(c, e_max), cv - glm::dot(c, e_min)) / edge;
  out.centroid_offset_edges = std::hypot(cu, cv) / edge;
  std::printf(
      "footprint %s %s s_t %.2f: IoU %.3f (mask %lld px, highlight %lld px), centre "
      "%.3f edges from the region's centroid, which is %.3f edges from the point\n",
      footprint.c_str(), mesh_json.c_str(), threshold, out.iou, (long long)out.mask,
      (long long)out.highlight, out.centre_error_edges, out.centroid_offset_edges);
  return out;
}

}  // namespace

TEST_CASE("traced footprint: sphere, IoU at least 0.95 and the paper's circle matched") {
  for (const double s_t : {0.8, 0.9, 0.95}) {
    const Measured traced = measure(kSphere, s_t, "traced");
    const Measured paper = measure(kSphere, s_t, "paper");
    CHECK(traced.mask > 500);
    CHECK(traced.iou >= 0.95);
    // Eq. 8 is exact on a sphere: the two footprints cover the same pixels to within 1 %.
    CHECK(std::abs(double(traced.highlight - paper.highlight)) <= 0.01 * double(paper.highlight));
    CHECK(traced.centre_error_edges <= 0.1);
  }
}

TEST_CASE("traced footprint: ellipsoid, IoU at least 0.9 and the centre within 0.1 edges") {
  for (const double s_t : {0.8, 0.9, 0.95}) {
    const Measured traced = measure(kEllipsoid, s_t, "traced");
    CHECK(traced.iou >= 0.9);
    CHECK(traced.centre_error_edges <= 0.1);
    // The region is off-centre (the flatter side is larger): the paper's centre, p, is not.
    CHECK(traced.centroid_offset_edges > 1.0);
  }
  // The paper's footprint, for the record: eq. 8's circle is far off here.
  CHECK(measure(kEllipsoid, 0.9, "paper").iou < 0.7);
}

TEST_CASE("traced footprint: torus, IoU at least 0.9 and the centre within 0.1 edges") {
  for (const double s_t : {0.8, 0.9, 0.95}) {
    const Measured traced = measure(kTorus, s_t, "traced");
    CHECK(traced.iou >= 0.9);
    CHECK(traced.centre_error_edges <= 0.1);
  }
}

TEST_CASE("traced footprint: CGAL's head, the polished semi-axes' IoU (study: 0.627 at s_t 0.8)") {
  // The study's head (studies/error_vs_time/footprint.py: head.off placed as
  // scenes/table_head.json, view height 2). Its regions are not ellipses (spikes along ridges,
  // flat sides on facets): the moments' ellipse alone reached 0.564 at s_t 0.8; the polish of
  // its semi-axes on the rays' own IoU (traced_footprint.h, step 4) reaches 0.627.
  const char* const kHead = R"({"file": "$GLINT_MESH_DIR/head.off"})";
  const char* const kPlaced =
      R"(, "transform": {"translate": [0, -0.87, 0], "scale": 0.1, "rotate": {"axis": [0, 1, 0], "degrees": -60}})";
  const Measured traced = measure(kHead, 0.8, "traced", 2.0, kPlaced);
  CHECK(traced.mask > 5000);
  CHECK(traced.iou >= 0.6);
}
