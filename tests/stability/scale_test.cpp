// Scale and position cases of the stability suite (docs/stability.md, "Scale and position"):
// a scene scaled by 1e-6 and 1e6 (object, camera and light together) against the unscaled
// one; translated by 1e4 (the precision lost, within the bound) and by 1e7 (refused with a
// message, render/precision.h, rather than drawn).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "base_pass.h"
#include "glint/core/error.h"
#include "glint/render/precision.h"
#include "support.h"

using namespace glint;
using namespace glint::stability;

namespace {

// A Phong sphere with highlights, a point light and a perspective camera, every length times
// `s` and every position moved by `t` (world space).
std::string scene_text(double s, double t) {
  char text[1024];
  std::snprintf(text, sizeof text, R"({"image": {"width": 96, "height": 96},
    "camera": {"position": [%.17g, %.17g, %.17g], "target": [%.17g, %.17g, %.17g],
               "near": %.17g, "far": %.17g},
    "lights": [{"type": "point", "position": [%.17g, %.17g, %.17g]}],
    "material": {"ks": 0.5},
    "mesh": {"procedural": "sphere", "radius": %.17g, "resolution_u": 48, "resolution_v": 24},
    "transform": {"translate": [%.17g, %.17g, %.17g]},
    "highlights": {}})",
                t, t, t + 4 * s, t, t, t, 0.1 * s, 100 * s, t + 2 * s, t + 3 * s, t + 4 * s, s, t,
                t, t);
  return text;
}

struct Difference {
  double max = 0;
  int64_t over = 0;  // pixels with a channel more than 1e-3 off
};

Difference difference(const image::Image& a, const image::Image& b) {
  Difference d;
  REQUIRE(a.pixels.size() == b.pixels.size());
  for (size_t p = 0; p < a.pixels.size() / 4; ++p) {
    double m = 0;
    for (int k = 0; k < 4; ++k)
      m = std::max(m, std::abs(double(a.pixels[4 * p + k]) - double(b.pixels[4 * p + k])));
    d.max = std::max(d.max, m);
    d.over += m > 1e-3;
  }
  return d;
}

}  // namespace

TEST_CASE("scale: scaled by 1e-6 and 1e6: the same image and projectors within the bounds") {
  const Rendered one = render_text(scene_text(1, 0));
  REQUIRE(one.result.projectors.size() == 1);
  const highlight::HighlightProjector& p1 = one.result.projectors[0];
  for (const double s : {1e-6, 1e6}) {
    const Rendered r = render_text(scene_text(s, 0));
    REQUIRE(image_finite(r.result.image));
    REQUIRE(r.result.projectors.size() == 1);
    const highlight::HighlightProjector& ps = r.result.projectors[0];
    const Difference d = difference(one.result.image, r.result.image);
    const double position = glm::distance(ps.point.position / s, p1.point.position);
    const double half =
        std::max(std::abs(ps.projector.half_right / s / p1.projector.half_right - 1),
                 std::abs(ps.projector.half_up / s / p1.projector.half_up - 1));
    STABILITY_FIGURE(
        "scale %.0e: image max difference %.3g (%lld px over 1e-3); projector "
        "point %.3g, half sizes %.3g relative; kept triangles %s",
        s, d.max, (long long)d.over, position, half,
        ps.triangles == p1.triangles ? "identical" : "differ");
    CHECK(d.max < 1e-4);
    CHECK(position < 1e-12);
    CHECK(half < 1e-12);
    CHECK(ps.triangles == p1.triangles);
  }
}

TEST_CASE("position: translated by 1e4: the precision lost stays within the bound") {
  const Rendered at_origin = render_text(scene_text(1, 0));
  const Rendered moved = render_text(scene_text(1, 1e4));
  REQUIRE(image_finite(moved.result.image));
  const render::FloatPrecision f = render::float_precision(
      moved.scene, mesh::make_procedural(*moved.scene.mesh.procedural).mesh);
  const Difference d = difference(at_origin.result.image, moved.result.image);
  STABILITY_FIGURE(
      "translated 1e4: float spacing %.3g = %.2g of the size (bound %.0e); image max "
      "difference %.3g, %lld px over 1e-3",
      f.spacing, f.relative, render::kMaxRelativeSpacing, d.max, (long long)d.over);
  CHECK(f.relative <= render::kMaxRelativeSpacing);
  CHECK(d.max < 2e-3);
  CHECK(d.over < 20);
}

TEST_CASE("position: translated by 1e7: refused with a message instead of drawing garbage") {
  const std::string text = scene_text(1, 1e7);
  CHECK_THROWS_WITH_AS(render_text(text), doctest::Contains("/transform/translate"), InputError);
  CHECK_THROWS_WITH_AS(render_text(text), doctest::Contains("float world positions are 1 apart"),
                       InputError);
  // What it would have drawn: the base pass alone, past the check, against the sphere at the
  // origin.
  const scene::Scene far = scene::parse_scene(text, "far.json"),
                     near = scene::parse_scene(scene_text(1, 0), "near.json");
  render::PreparedScene pf, pn;
  pf.mesh = mesh::make_procedural(*far.mesh.procedural).mesh;
  pn.mesh = mesh::make_procedural(*near.mesh.procedural).mesh;
  ThreadPool pool(2);
  const raster::Framebuffer a = base_pass_float(far, pf, pool), b = base_pass_float(near, pn, pool);
  double worst = 0;
  for (size_t i = 0; i < a.color.size(); ++i)
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, double(std::abs(a.color[i][k] - b.color[i][k])));
  const render::FloatPrecision f = render::float_precision(far, pf.mesh);
  STABILITY_FIGURE(
      "translated 1e7: spacing %.3g = %.2g of the size; the refused image would be "
      "%.3g off",
      f.spacing, f.relative, worst);
  CHECK(f.relative > render::kMaxRelativeSpacing);
  CHECK(worst > 0.05);  // garbage indeed: the check refuses a visibly wrong image
}
