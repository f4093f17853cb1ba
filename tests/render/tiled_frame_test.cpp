// Every frame is drawn tile by tile (Renderer::draw_tiles). A frame with no AOV and one sample
// per pixel goes from the tiles straight into the image; with an AOV, the AOVs' passes run in
// tile targets of their own, resolved and packed into the image tile by tile. The RGBA
// channels must be the same bits either way, on every shading model, with and without
// highlights, over and add blending, perspective and orthographic cameras. A supersampled
// frame (s x s samples, drawn in groups of s x s tiles, each resolved as it is finished)
// must be the box resolve (raster::resolve_box) of the same frame drawn at s times the size
// with one sample per pixel.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "glint/image/row_stores.h"
#include "glint/raster/pipeline.h"
#include "glint/raster/renderer.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

using namespace glint;

namespace {

// width, height: the frames' size (0: the scene's).
void check_same_rgba(const std::string& text, int frames, int width = 0, int height = 0) {
  const scene::Scene scene = scene::parse_scene(text, "tiled.json");
  ThreadPool pool(2);
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  render::FrameRenderer tiled(scene, prepared, pool), full(scene, prepared, pool);
  for (int f = 0; f < frames; ++f) {
    render::FrameRequest plain;
    plain.frame = f;
    plain.width = width, plain.height = height;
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

TEST_CASE("tiled frame: an image of kStreamingImageBytes and more, streamed, the same RGBA") {
  // 1024 x 768 float RGBA is 12 MiB: its tiles' rows and the untouched tiles' fill are streamed
  // into the image (image::row_stores_for), the AOV frame's resolve stores them through the
  // caches.
  REQUIRE(image::row_stores_for(size_t(1024) * 768 * 4 * sizeof(float)) ==
          image::RowStores::kStreaming);
  const std::string persp = R"({"position": [0, 0, 4], "fov": 45})";
  check_same_rgba(scene_text(R"({"ks": 0.5})", "", persp), 2, 1024, 768);
  check_same_rgba(scene_text(R"({"ks": 0})", R"(, "highlights": {"texture": "circle"})", persp), 1,
                  1024, 768);
}

namespace {

// The frame at `samples` x `samples` samples against the box resolve of the same frame at
// `samples` times the size and one sample: RGBA and the AOVs N, mask, highlight bit for bit,
// Z (the mean of the samples' view depths, in double) to float rounding.
void check_supersampled(const std::string& material, const std::string& highlights, int samples) {
  const std::string big_text =
      scene_text(material, highlights, R"({"position": [0, 0, 4], "fov": 45})");
  std::string ss_text = big_text;
  const std::string size = R"("height": 150,)";
  REQUIRE(ss_text.find(size) != std::string::npos);
  ss_text.replace(ss_text.find(size), size.size(),
                  size + R"( "samples": )" + std::to_string(samples) + ",");
  const scene::Scene ss_scene = scene::parse_scene(ss_text, "ss.json");
  const scene::Scene big_scene = scene::parse_scene(big_text, "big.json");
  REQUIRE(ss_scene.image.samples == samples);
  ThreadPool pool(3);
  const render::PreparedScene prepared = render::prepare_scene(big_scene, pool);
  render::FrameRenderer ss_frame(ss_scene, prepared, pool), big_frame(big_scene, prepared, pool);
  const std::vector<render::Aov> aovs = {render::Aov::kN, render::Aov::kMask,
                                         render::Aov::kHighlight, render::Aov::kZ};
  for (const bool with_aovs : {false, true}) {
    render::FrameRequest request;
    request.frame = 1;
    if (with_aovs) request.aovs = aovs;
    const image::Image got = ss_frame.render(request).image;
    request.width = 200 * samples, request.height = 150 * samples;
    const image::Image& big = big_frame.render(request).image;
    REQUIRE(got.width == 200);
    REQUIRE(got.channels == big.channels);
    // Channels c0 .. c0 + 3 of the big image (those that exist) as a framebuffer, resolved.
    auto resolved = [&](int c0, int count) {
      raster::Framebuffer fb(big.width, big.height);
      for (int y = 0; y < big.height; ++y)
        for (int x = 0; x < big.width; ++x)
          for (int k = 0; k < count; ++k) fb.at(x, y)[k] = big.at(x, y, c0 + k);
      return raster::resolve_box(fb, samples);
    };
    int64_t differ = 0, z_off = 0, painted = 0;  // painted: pixels of mixed samples
    const raster::Framebuffer rgba = resolved(0, 4);
    const raster::Framebuffer n = with_aovs ? resolved(4, 3) : raster::Framebuffer();
    const raster::Framebuffer mask = with_aovs ? resolved(7, 1) : raster::Framebuffer();
    const raster::Framebuffer cover = with_aovs ? resolved(8, 1) : raster::Framebuffer();
    auto same = [](float u, float v) { return std::memcmp(&u, &v, sizeof u) == 0; };
    for (int y = 0; y < got.height; ++y)
      for (int x = 0; x < got.width; ++x) {
        for (int c = 0; c < 4; ++c) differ += !same(got.at(x, y, c), rgba.at(x, y)[c]);
        bool mixed = false;  // samples that differ: the resolve averages here
        for (int q = 1; q < samples * samples; ++q)
          mixed = mixed || big.at(x * samples + q % samples, y * samples + q / samples, 0) !=
                               big.at(x * samples, y * samples, 0);
        painted += mixed;
        if (!with_aovs) continue;
        for (int c = 0; c < 3; ++c) differ += !same(got.at(x, y, 4 + c), n.at(x, y)[c]);
        differ += !same(got.at(x, y, 7), mask.at(x, y)[0]);
        differ += !same(got.at(x, y, 8), cover.at(x, y)[0]);
        double z = 0;  // the mean of the big frame's view depths, each already a float
        for (int sy = 0; sy < samples; ++sy)
          for (int sx = 0; sx < samples; ++sx) z += big.at(x * samples + sx, y * samples + sy, 9);
        z /= samples * samples;
        z_off += std::abs(got.at(x, y, 9) - z) > 1e-6 * std::abs(z);
      }
    INFO(ss_text);
    INFO("with AOVs: " << with_aovs);
    CHECK(differ == 0);
    CHECK(z_off == 0);
    CHECK(painted > 50);
  }
}

}  // namespace

TEST_CASE(
    "supersampled frame: resolved tile by tile, the box resolve of the frame at s times the size") {
  check_supersampled(R"({"ks": 0.5})", "", 3);
  check_supersampled(R"({"ks": 0})", R"(, "highlights": {"texture": "circle"})", 2);
  check_supersampled(R"({"shading": "cartoon"})",
                     R"(, "highlights": {"texture": "circle", "blend": "add"})", 5);
}
