// HighlightDesc::one_per_region: projectors of one light never share a kept triangle, and
// the survivors are a subset of the projectors found without the option.
#include <doctest/doctest.h>

#include <algorithm>

#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {
std::vector<highlight::HighlightProjector> projectors(bool one_per_region, int frame) {
  const std::string text = std::string(R"({
    "image": {"width": 64, "height": 64}, "camera": {"position": [0, 0, 5.2]},
    "lights": [{"direction": [1, 1, 1]}, {"direction": [-1, 0.3, 0.6]}],
    "mesh": {"procedural": "torus_knot"},
    "animation": {"degrees_per_frame": 4, "frames": 90},
    "highlights": {"threshold": 0.88, "one_per_region": )") +
                           (one_per_region ? "true" : "false") + "}}";
  const scene::Scene scene = scene::parse_scene(text, "knot.json");
  ThreadPool pool(2);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  render::FrameRequest request;
  request.frame = frame;
  request.draw = false;
  return render::render_frame(scene, prepared, request, pool).projectors;
}

bool share_a_triangle(const std::vector<int32_t>& a, const std::vector<int32_t>& b) {
  std::vector<int32_t> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  return !both.empty();
}
}  // namespace

TEST_CASE("one projector per highlight region") {
  int overlapping_without = 0;
  for (int frame : {0, 13, 40}) {
    const auto all = projectors(false, frame), kept = projectors(true, frame);
    CHECK(kept.size() <= all.size());
    for (size_t i = 0; i < kept.size(); ++i) {
      for (size_t j = i + 1; j < kept.size(); ++j)
        if (kept[i].light == kept[j].light)
          CHECK_FALSE(share_a_triangle(kept[i].triangles, kept[j].triangles));
      // Every survivor is one of the projectors found without the option, with the same
      // kept triangles (never emptied).
      CHECK(std::any_of(all.begin(), all.end(), [&](const highlight::HighlightProjector& p) {
        return p.light == kept[i].light && p.point.triangle == kept[i].point.triangle &&
               p.triangles == kept[i].triangles;
      }));
    }
    for (size_t i = 0; i < all.size(); ++i)
      for (size_t j = i + 1; j < all.size(); ++j)
        overlapping_without +=
            all[i].light == all[j].light && share_a_triangle(all[i].triangles, all[j].triangles);
  }
  // The knot does have overlapping projectors without the option (else this tests nothing).
  CHECK(overlapping_without > 0);
}
