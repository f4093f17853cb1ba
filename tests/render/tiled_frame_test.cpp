// Every frame is drawn tile by tile (Renderer::draw_tiles). A frame with no AOV and one sample
// per pixel goes from the tiles straight into the image; with an AOV, the AOVs' passes run in
// tile targets of their own and every target is copied into frame-sized buffers for the
// pack. The RGBA channels must be the same bits either way, on every shading model, with and
// without highlights, over and add blending, perspective and orthographic cameras.
#include <doctest/doctest.h>

#include <cstring>
#include <string>

#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {

void check_same_rgba(const std::string& text, int frames) {
  const scene::Scene scene = scene::parse_scene(text, "tiled.json");
  ThreadPool pool(2);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  render::FrameRenderer tiled(scene, prepared, pool), full(scene, prepared, pool);
  for (int f = 0; f < frames; ++f) {
    render::FrameRequest plain;
    plain.frame = f;
    render::FrameRequest with_aov = plain;
    with_aov.aovs = {render::Aov::kZ, render::Aov::kN, render::Aov::kMask, render::Aov::kHighlight};
    const render::FrameResult& a = tiled.render(plain);
    const render::FrameResult& b = full.render(with_aov);
    REQUIRE(a.image.channels.size() == 4);
    REQUIRE(b.image.channels.size() == 10);
    REQUIRE(a.image.width == b.image.width);
    int64_t differ = 0, painted = 0;
    for (int y = 0; y < a.image.height; ++y)
      for (int x = 0; x < a.image.width; ++x)
        for (int c = 0; c < 4; ++c) {
          const float u = a.image.at(x, y, c), v = b.image.at(x, y, c);
          differ += std::memcmp(&u, &v, sizeof u) != 0;
          painted += c == 3 && u > 0.0f;
        }
    INFO(text);
    CHECK(differ == 0);
    CHECK(painted > 100);
    // The same counts: both paths shade the same fragments.
    CHECK(a.stats.fragments_shaded == b.stats.fragments_shaded);
    CHECK(a.highlight_stats.fragments_shaded == b.highlight_stats.fragments_shaded);
    if (scene.highlights) CHECK(a.highlight_stats.fragments_shaded > 100);
  }
}

std::string scene_text(const std::string& material, const std::string& highlights,
                       const std::string& camera) {
  return R"({"image": {"width": 200, "height": 150, "background": [0.1, 0.2, 0.3, 1]},
    "camera": )" +
         camera + R"(,
    "lights": [{"type": "directional", "direction": [0.5, 0.6, 1.0]},
               {"type": "point", "position": [-2, 1, 3], "color": [0.5, 0.4, 0.3]}],
    "material": )" +
         material + R"(,
    "mesh": {"procedural": "torus_knot"},
    "animation": {"frames": 3, "axis": [0, 1, 0], "degrees_per_frame": 20})" +
         highlights + "}";
}

}  // namespace

TEST_CASE("tiled frame: the same RGBA as the full-framebuffer passes") {
  const std::string persp = R"({"position": [0, 0, 4], "fov": 45})";
  const std::string ortho = R"({"projection": "orthographic", "position": [0, 0, 4], "height": 3})";
  check_same_rgba(scene_text(R"({"ks": 0.5})", "", persp), 2);
  check_same_rgba(scene_text(R"({"shading": "gouraud"})", "", ortho), 1);
  check_same_rgba(scene_text(R"({"ks": 0})", R"(, "highlights": {"texture": "circle"})", persp), 3);
  check_same_rgba(
      scene_text(R"({"shading": "cartoon"})",
                 R"(, "highlights": {"texture": "exclamation", "blend": "add"})", ortho),
      2);
}
