// Rasterizer cases of the stability suite (docs/stability.md, "Rasterizer"): clipping at
// w = 1e-30, behind the eye, enormous and far off-screen triangles, sub-pixel triangles, exact
// pixel centres and tile borders, a fan of 10,000 slivers, 1 x 1 and 16384 x 1 targets. Each
// counts how often every pixel is drawn (additive blending, no depth) against a closed form.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <glm/trigonometric.hpp>

#include "glint/raster/fixed_point.h"
#include "raster/test_shaders.h"
#include "support.h"

using namespace glint;
using namespace glint::raster;
using namespace glint::raster::test;

namespace {

struct Count {
  int64_t zero = 0, one = 0, more = 0;
};

Count count(const Framebuffer& fb) {
  Count c;
  for (const glm::vec4& p : fb.color) {
    if (!std::isfinite(p.r) || !std::isfinite(p.g))
      ++c.more;
    else if (p.r == 0.0f)
      ++c.zero;
    else if (p.r == 1.0f)
      ++c.one;
    else
      ++c.more;
  }
  return c;
}

// Draws `tris` over the clip positions in counting mode (additive, no cull, no depth).
Framebuffer draw_counting(const std::vector<glm::vec4>& clip,
                          const std::vector<std::array<int32_t, 3>>& tris, int W, int H,
                          DrawStats* stats = nullptr) {
  ThreadPool pool(2);
  Renderer renderer(pool);
  ArrayVertexShader vs;
  vs.clip = clip;
  ConstantPixelShader ps(glm::vec4(1));
  DrawCall call = make_call(vs, ps, tris, int32_t(clip.size()));
  call.state = counting_state();
  Framebuffer fb(W, H);
  renderer.draw(call, fb);
  if (stats) *stats = renderer.stats();
  return fb;
}

// Clip position of window point (x, y) (pixels, y down) at depth z, scaled by w.
glm::vec4 window(double x, double y, int W, int H, double z = 0.5, double w = 1.0) {
  return glm::vec4(float((x / W * 2 - 1) * w), float((1 - y / H * 2) * w), float(z * w), float(w));
}

}  // namespace

TEST_CASE("raster: a triangle through the near plane with a vertex at w = 1e-30") {
  const int W = 64, H = 64;
  // Two vertices in front (w = 1), one at w = 1e-30 behind the near plane (z = -w): its NDC
  // position (0, 1) is finite, but every clip coordinate is 1e-30.
  const std::array<glm::vec4, 3> tri = {glm::vec4(-0.6f, -0.6f, 0.5f, 1.0f),
                                        glm::vec4(0.7f, -0.5f, 0.4f, 1.0f),
                                        glm::vec4(0.0f, 1e-30f, -1e-30f, 1e-30f)};
  DrawStats stats;
  const Framebuffer fb = draw_counting({tri.begin(), tri.end()}, {{0, 1, 2}}, W, H, &stats);
  // Closed form in double: the triangle clipped by z >= 0 (a quad: the visible part), then
  // also by w >= kMinClipW = 1e-20 (what the rasterizer keeps, fixed_point.h: most of this
  // quad has w < 1e-20), projected to the window. Each cut point is interpolated from the
  // vertex with the smaller |distance|, so that no 1e-30 rounds away.
  auto clip = [](const std::vector<glm::dvec4>& in, auto distance) {
    std::vector<glm::dvec4> out;
    for (size_t i = 0; i < in.size(); ++i) {
      const glm::dvec4 a = in[i], b = in[(i + 1) % in.size()];
      const double da = distance(a), db = distance(b);
      if (da >= 0) out.push_back(a);
      if ((da >= 0) != (db >= 0))
        out.push_back(std::abs(da) < std::abs(db) ? a + (b - a) * (da / (da - db))
                                                  : b + (a - b) * (db / (db - da)));
    }
    return out;
  };
  const std::vector<glm::dvec4> corners = {glm::dvec4(tri[0]), glm::dvec4(tri[1]),
                                           glm::dvec4(tri[2])};
  const auto visible = clip(corners, [](glm::dvec4 p) { return p.z; });
  const auto kept = clip(visible, [](glm::dvec4 p) { return p.w - double(raster::kMinClipW); });
  REQUIRE(visible.size() == 4);
  // Pixel centres inside a polygon by more than 1e-3 pixels (> 0), outside (< 0).
  auto margin_of = [&](const std::vector<glm::dvec4>& poly, glm::dvec2 c) {
    std::vector<glm::dvec2> q;
    for (const glm::dvec4& p : poly)
      q.emplace_back((p.x / p.w + 1) * 0.5 * W, (1 - p.y / p.w) * 0.5 * H);
    double area2 = 0;
    for (size_t i = 0; i < q.size(); ++i)
      area2 += q[i].x * q[(i + 1) % q.size()].y - q[i].y * q[(i + 1) % q.size()].x;
    double margin = q.size() >= 3 ? INFINITY : -INFINITY;
    for (size_t i = 0; i < q.size(); ++i) {
      const glm::dvec2 e = q[(i + 1) % q.size()] - q[i], d = c - q[i];
      const double len = glm::length(e);
      if (len > 0) margin = std::min(margin, (area2 > 0 ? 1 : -1) * (e.x * d.y - e.y * d.x) / len);
    }
    return margin;
  };
  int64_t inside = 0, inside_kept = 0, wrong = 0, outside_drawn = 0, drawn = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const glm::dvec2 c(x + 0.5, y + 0.5);
      const double mv = margin_of(visible, c), mk = margin_of(kept, c);
      const float got = fb.at(x, y).r;
      drawn += got == 1.0f;
      if (got != 0.0f && got != 1.0f) ++wrong;
      inside += mv > 1e-3;
      if (mk > 1e-3) inside_kept += 1, wrong += got != 1.0f;
      if (mk < -1e-3) wrong += got != 0.0f;
      if (mv < -1e-3) outside_drawn += got != 0.0f;  // garbage: outside the visible part
    }
  STABILITY_FIGURE(
      "near plane, w = 1e-30: %lld pixels drawn; visible part %lld, of which "
      "w >= 1e-20 %lld; %lld wrong, %lld outside the visible part",
      (long long)drawn, (long long)inside, (long long)inside_kept, (long long)wrong,
      (long long)outside_drawn);
  CHECK(stats.triangles_clipped == 1);
  CHECK(inside > 300);
  CHECK(outside_drawn == 0);
  CHECK(wrong == 0);
}

TEST_CASE("raster: a triangle behind the eye draws nothing") {
  DrawStats stats;
  const Framebuffer fb =
      draw_counting({glm::vec4(0.5f, 0.5f, -0.5f, -1), glm::vec4(-0.5f, 0.5f, -0.5f, -1),
                     glm::vec4(0, -0.5f, -0.5f, -1e-30f)},
                    {{0, 1, 2}}, 64, 64, &stats);
  const Count c = count(fb);
  CHECK(c.zero == 64 * 64);
  CHECK(stats.triangles_culled == 1);
  CHECK(stats.fragments_shaded == 0);
}

TEST_CASE("raster: a triangle 1e30 wide covers the screen exactly once") {
  const int W = 80, H = 60;
  const std::array<glm::vec4, 3> tri = {glm::vec4(-1e30f, -1e30f, 0.5f, 1),
                                        glm::vec4(1e30f, -1e30f, 0.5f, 1),
                                        glm::vec4(0.0f, 1e30f, 0.5f, 1)};
  DrawStats stats;
  const Framebuffer fb = draw_counting({tri.begin(), tri.end()}, {{0, 1, 2}}, W, H, &stats);
  const Count c = count(fb);
  STABILITY_FIGURE("1e30 wide: %lld of %d pixels once, %lld more", (long long)c.one, W * H,
                   (long long)c.more);
  CHECK(c.one == W * H);
  CHECK(stats.triangles_clipped == 1);
}

TEST_CASE("raster: a quad far off-screen that covers the screen: each pixel once") {
  // Every vertex 1e4 pixels off the 64 x 64 screen, the shared diagonal through its pixel
  // centres (x = y): watertight after clipping, and the fill rule still decides the diagonal.
  const int W = 64, H = 64;
  const double f = 1e4;
  const std::vector<glm::vec4> clip = {window(-f, -f, W, H), window(f, -f, W, H),
                                       window(f, f, W, H), window(-f, f, W, H)};
  const Framebuffer fb = draw_counting(clip, {{0, 1, 2}, {0, 2, 3}}, W, H);
  const Count c = count(fb);
  CHECK(c.one == W * H);
  CHECK(c.more == 0);
}

TEST_CASE("raster: sub-pixel triangles covering no pixel centre draw nothing") {
  const int W = 64, H = 64;
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> in(0.55, 0.95);  // away from the centre at 0.5
  std::vector<glm::vec4> clip;
  std::vector<std::array<int32_t, 3>> tris;
  for (int i = 0; i < 2000; ++i) {
    const int px = i % W, py = (i / W) % H;
    const int32_t b = int32_t(clip.size());
    for (int k = 0; k < 3; ++k) clip.push_back(window(px + in(rng), py + in(rng), W, H));
    tris.push_back({b, b + 1, b + 2});
  }
  DrawStats stats;
  const Framebuffer fb = draw_counting(clip, tris, W, H, &stats);
  const Count c = count(fb);
  CHECK(c.zero == W * H);
  CHECK(stats.fragments_shaded == 0);
}

TEST_CASE("raster: vertices exactly on pixel centres and tile borders: each pixel once") {
  // A grid whose lines fall on tile borders (multiples of kTileSize), pixel centres (+0.5)
  // and pixel corners, two triangles a cell, covering a 150 x 140 target (three tiles wide).
  const int W = 150, H = 140;
  const std::vector<double> xs = {0, 0.5, 7.5, 63.5, 64, 64.5, 100, 127.5, 128, 149.5, 150};
  const std::vector<double> ys = {0, 3.5, 64, 64.5, 90.5, 128, 128.5, 139.5, 140};
  std::vector<glm::vec4> clip;
  for (double y : ys)
    for (double x : xs) clip.push_back(window(x, y, W, H));
  std::vector<std::array<int32_t, 3>> tris;
  const int32_t nx = int32_t(xs.size());
  for (int32_t j = 0; j + 1 < int32_t(ys.size()); ++j)
    for (int32_t i = 0; i + 1 < nx; ++i) {
      const int32_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      tris.push_back({a, b, d});
      tris.push_back({a, d, c});
    }
  REQUIRE(raster::kTileSize == 64);
  const Framebuffer fb = draw_counting(clip, tris, W, H);
  const Count c = count(fb);
  CHECK(c.one == W * H);
  CHECK(c.more == 0);
}

TEST_CASE("raster: a fan of 10,000 slivers around one pixel centre: each pixel once") {
  const int W = 64, H = 64;
  const int n = 10000;
  const double cx = 32.5, cy = 32.5, r = 30;  // the apex on a pixel centre
  std::vector<glm::vec4> clip = {window(cx, cy, W, H)};
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    clip.push_back(window(cx + r * std::cos(a), cy + r * std::sin(a), W, H));
  }
  std::vector<std::array<int32_t, 3>> tris;
  for (int i = 0; i < n; ++i) tris.push_back({0, 1 + i, 1 + (i + 1) % n});
  const Framebuffer fb = draw_counting(clip, tris, W, H);
  int64_t inside = 0, inside_once = 0, more = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float v = fb.at(x, y).r;
      more += v != 0.0f && v != 1.0f;
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) < r - 1) ++inside, inside_once += v == 1.0f;
    }
  STABILITY_FIGURE("10,000-sliver fan: %lld of %lld pixels inside once, %lld drawn twice or more",
                   (long long)inside_once, (long long)inside, (long long)more);
  CHECK(fb.at(32, 32).r == 1.0f);  // the apex pixel: 10,000 triangles meet at its centre
  CHECK(inside_once == inside);
  CHECK(more == 0);
}

TEST_CASE("raster: images 1 x 1 and 16384 x 1: every pixel once, a scene finite") {
  for (const auto& [W, H] : {std::pair{1, 1}, std::pair{16384, 1}}) {
    const Framebuffer fb = draw_counting(
        {glm::vec4(-3, -3, 0.5f, 1), glm::vec4(3, -3, 0.5f, 1), glm::vec4(0, 3, 0.5f, 1)},
        {{0, 1, 2}}, W, H);
    CHECK(count(fb).one == int64_t(W) * H);
  }
  // A 0.01 degree field of view: the one row is 7e-4 units tall at the sphere, the 16384
  // columns 11.4 units wide.
  const std::string scene = R"({"mesh": {"procedural": "sphere"}, "camera": {"fov": 0.01},
    "image": {"width": %W, "height": 1}, "highlights": {}})";
  int64_t lit[2] = {0, 0};
  int k = 0;
  for (const int W : {1, 16384}) {
    std::string text = scene;
    text.replace(text.find("%W"), 2, std::to_string(W));
    const stability::Rendered r = stability::render_text(text, {"N"});
    REQUIRE(stability::image_finite(r.result.image));
    const image::Image& im = r.result.image;
    for (int x = 0; x < im.width; ++x) lit[k] += im.at(x, 0, 0) > 0.0f;
    ++k;
  }
  // Closed form: column x's centre ray leaves the eye (4 from the unit sphere's centre) at
  // tan(theta) = (2 (x + 0.5) / W - 1) W tan(fov / 2); it meets the sphere when
  // sin(theta) < 1/4, i.e. |tan(theta)| < 1 / sqrt(15).
  int64_t expected = 0;
  for (int x = 0; x < 16384; ++x)
    expected += std::abs((2 * (x + 0.5) / 16384 - 1) * 16384 * std::tan(glm::radians(0.005))) <
                1 / std::sqrt(15.0);
  STABILITY_FIGURE("16384 x 1: %lld columns see the sphere, %lld by the closed form",
                   (long long)lit[1], (long long)expected);
  CHECK(lit[0] == 1);
  CHECK(std::abs(lit[1] - expected) <= 2);  // the silhouette's triangles are chords
}
