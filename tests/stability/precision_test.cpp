// Precision of the reference itself (docs/stability.md, "Precision"): for three scenes, the
// base pass with the reference's float per-fragment arithmetic against the same pass in
// double (GLINT_BASE_PASS_DOUBLE, shading/surface_shaders.h). Their distance bounds how far
// the float reference is from exact arithmetic in its shading; it must stay below the port
// tier's threshold (docs/porting.md: fail 1e-3, warn 1e-4).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "base_pass.h"
#include "support.h"

using namespace glint;
using namespace glint::stability;

namespace {

void compare(const char* name) {
  const std::filesystem::path path = std::filesystem::path(GLINT_SOURCE_DIR) / "scenes" / name;
  const scene::Scene scene = scene::load_scene(path);
  REQUIRE(scene.material.model == shading::ShadingModel::kPhong);
  ThreadPool pool(2);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  const raster::Framebuffer f = base_pass_float(scene, prepared, pool);
  const raster::Framebuffer d = base_pass_double(scene, prepared, pool);
  // The harness's float pass is the reference's: the frame's colour, bit for bit.
  if (!scene.highlights) {
    const render::FrameResult r =
        render::render_frame(scene, prepared, render::FrameRequest{}, pool);
    int64_t differ = 0;
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x)
        for (int k = 0; k < 4; ++k) differ += r.image.at(x, y, k) != f.at(x, y)[k];
    CHECK(differ == 0);
  }
  double worst = 0, sum = 0;
  int64_t lit = 0, over_warn = 0;
  for (size_t i = 0; i < f.color.size(); ++i) {
    double m = 0;
    for (int k = 0; k < 3; ++k) {
      REQUIRE(std::isfinite(d.color[i][k]));
      m = std::max(m, std::abs(double(f.color[i][k]) - double(d.color[i][k])));
    }
    worst = std::max(worst, m);
    if (f.depth[i] < 1.0f) sum += m, ++lit;
    over_warn += m > 1e-4;
  }
  STABILITY_FIGURE(
      "precision %s: float vs double base pass, max %.3g, mean %.3g over %lld "
      "object pixels, %lld over 1e-4",
      name, worst, lit ? sum / double(lit) : 0.0, (long long)lit, (long long)over_warn);
  CHECK(lit > 1000);
  CHECK(worst < 1e-4);  // the port tier's warn level; its fail level is 1e-3
}

}  // namespace

TEST_CASE("precision: sphere_phong, float base pass within 1e-4 of double") {
  compare("sphere_phong.json");
}

TEST_CASE("precision: head_phong, float base pass within 1e-4 of double") {
  compare("head_phong.json");
}

TEST_CASE("precision: mannequin_phong, float base pass within 1e-4 of double") {
  compare("mannequin_phong.json");
}
