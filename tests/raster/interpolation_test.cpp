// Interpolation: perspective-correct varyings against an analytic plane, screen-linear depth
// and no-perspective varyings, flat varyings from the provoking vertex.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "test_shaders.h"

using namespace glint;
using namespace glint::raster;
using namespace glint::raster::test;

namespace {

constexpr int kW = 128, kH = 128;
constexpr double kNear = 0.5, kFar = 100.0;

// Direct3D-style right-handed perspective, 90 degree field of view, aspect 1: the camera at
// the origin looking down -z; z_clip / w = 0 at the near plane and 1 at the far plane.
glm::vec4 project(double x, double y, double z) {
  const double a = kFar / (kNear - kFar), b = kNear * kFar / (kNear - kFar);
  return glm::vec4(float(x), float(y), float(a * z + b), float(-z));
}

// The ground quad y = -1, x in [-4, 4], z in [-32, -2], varyings (x, z). Its corners project
// to window positions that are exact in 16.8 (w = 2 and 32 make x / w and y / w dyadic), so
// the snapped triangles are the analytic ones and the tolerance can be tight.
void ground(ArrayVertexShader& vs, std::vector<std::array<int32_t, 3>>& tris, Interpolation mode) {
  vs.layout.count = 2;
  vs.layout.modes[0] = vs.layout.modes[1] = mode;
  const double corners[4][2] = {{-4, -2}, {4, -2}, {4, -32}, {-4, -32}};
  for (const auto& c : corners) {
    vs.clip.push_back(project(c[0], -1, c[1]));
    vs.values.push_back(float(c[0]));
    vs.values.push_back(float(c[1]));
  }
  tris = {{0, 1, 2}, {0, 2, 3}};
}

Framebuffer render(const ArrayVertexShader& vs, const std::vector<std::array<int32_t, 3>>& tris,
                   int threads = 2) {
  ThreadPool pool(threads);
  Renderer renderer(pool);
  VaryingPixelShader ps(vs.layout.count);
  DrawCall call = make_call(vs, ps, tris, int32_t(vs.clip.size()));
  call.state.cull = CullMode::kNone;
  Framebuffer fb(kW, kH, glm::vec4(-1000));
  renderer.draw(call, fb);
  return fb;
}

}  // namespace

TEST_CASE("interpolation: perspective-correct varyings and depth match ray-plane intersection") {
  ArrayVertexShader vs;
  std::vector<std::array<int32_t, 3>> tris;
  ground(vs, tris, Interpolation::kPerspective);
  const Framebuffer fb = render(vs, tris);
  int tested = 0;
  double worst_uv = 0, worst_depth = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double nx = (x + 0.5) / kW * 2 - 1, ny = 1 - (y + 0.5) / kH * 2;
      if (ny >= 0) continue;
      // The ray through the pixel centre, (nx, ny, -1) t, meets y = -1 at t = -1 / ny.
      const double t = -1.0 / ny, u = nx * t, v = -t;
      if (std::abs(u) > 4 - 0.05 || v > -2 - 0.05 || v < -32 + 0.5) continue;  // inside only
      ++tested;
      const glm::vec4& c = fb.at(x, y);
      // Float interpolation: a few ulps of the magnitudes involved (measured worst 3e-7).
      const double err_u = std::abs(c.r - u), err_v = std::abs(c.g - v) / std::abs(v);
      worst_uv = std::max({worst_uv, err_u, err_v});
      CHECK_MESSAGE(err_u < 1e-5, "pixel " << x << "," << y << " u " << c.r << " vs " << u);
      CHECK_MESSAGE(err_v < 2e-6, "pixel " << x << "," << y << " v " << c.g << " vs " << v);
      const double a = kFar / (kNear - kFar), b = kNear * kFar / (kNear - kFar);
      const double depth = (a * v + b) / -v;
      const double err_d = std::abs(fb.depth[size_t(y) * kW + x] - depth);
      worst_depth = std::max(worst_depth, err_d);
      CHECK(err_d < 5e-7);
    }
  CHECK(tested > 2000);
  MESSAGE("worst relative uv error " << worst_uv << ", depth error " << worst_depth);
}

TEST_CASE("interpolation: no-perspective is linear in screen space and differs from perspective") {
  ArrayVertexShader vs_p, vs_n;
  std::vector<std::array<int32_t, 3>> tris;
  ground(vs_p, tris, Interpolation::kPerspective);
  ground(vs_n, tris, Interpolation::kNoPerspective);
  const Framebuffer fp = render(vs_p, tris), fn = render(vs_n, tris);
  // Window positions of the corners (exact, see ground()).
  glm::dvec2 win[4];
  for (int i = 0; i < 4; ++i) {
    const glm::vec4& c = vs_n.clip[i];
    win[i] = {(c.x / c.w * 0.5 + 0.5) * kW, (0.5 - c.y / c.w * 0.5) * kH};
  }
  int tested = 0, differ = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::dvec2 p(x + 0.5, y + 0.5);
      for (const auto& t : tris) {
        const glm::dvec2 a = win[t[0]], b = win[t[1]], c = win[t[2]];
        auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
        const double area = cross(b - a, c - a);
        const double b1 = cross(p - a, c - a) / area, b2 = cross(b - a, p - a) / area;
        const double b0 = 1 - b1 - b2;
        if (std::min({b0, b1, b2}) < 1e-3) continue;
        ++tested;
        for (int k = 0; k < 2; ++k) {
          const double expected = b0 * vs_n.values[t[0] * 2 + k] + b1 * vs_n.values[t[1] * 2 + k] +
                                  b2 * vs_n.values[t[2] * 2 + k];
          CHECK(std::abs(fn.at(x, y)[k] - expected) < 1e-4);
        }
        if (std::abs(fn.at(x, y).g - fp.at(x, y).g) > 1.0f) ++differ;
      }
    }
  CHECK(tested > 2000);
  CHECK(differ > tested / 4);  // z differs by up to ~10 between the two along the quad
}

TEST_CASE("interpolation: exact at vertices, flat takes the provoking (first) vertex") {
  const int W = 32, H = 32;
  ThreadPool pool(1);
  Renderer renderer(pool);
  ArrayVertexShader vs;
  vs.layout.count = 2;
  vs.layout.modes[0] = Interpolation::kFlat;
  vs.layout.modes[1] = Interpolation::kPerspective;
  // Vertices on pixel centres, so that interpolation at a vertex is observable.
  const int a = vs.add_window(2.5f, 2.5f, 0.5f, W, H, 1.0f, {10.0f, 0.1f});
  const int b = vs.add_window(28.5f, 2.5f, 0.5f, W, H, 3.0f, {20.0f, 0.7f});
  const int c = vs.add_window(6.5f, 27.5f, 0.5f, W, H, 0.5f, {30.0f, 0.3f});
  VaryingPixelShader ps(2);
  for (int rotate = 0; rotate < 3; ++rotate)
    for (int mirror = 0; mirror < 2; ++mirror) {
      std::array<int32_t, 3> t = {a, b, c};
      std::rotate(t.begin(), t.begin() + rotate, t.end());
      if (mirror) std::swap(t[1], t[2]);
      std::vector<std::array<int32_t, 3>> tris = {t};
      DrawCall call = make_call(vs, ps, tris, 3);
      call.state.cull = CullMode::kNone;
      Framebuffer fb(W, H, glm::vec4(-1));
      renderer.draw(call, fb);
      const float provoking = vs.values[t[0] * 2];
      int drawn = 0;
      for (const glm::vec4& px : fb.color)
        if (px.r != -1.0f) {
          ++drawn;
          CHECK(px.r == provoking);
        }
      CHECK(drawn > 200);
      // The top-left vertex a at (2.5, 2.5) is on a left and a top edge: drawn, exactly 0.1.
      CHECK(fb.at(2, 2).g == 0.1f);
    }
  // Flat survives clipping: the provoking vertex behind the near plane still gives its value.
  ArrayVertexShader vc;
  vc.layout.count = 1;
  vc.layout.modes[0] = Interpolation::kFlat;
  vc.clip = {glm::vec4(0, 0.5f, -1, 1), glm::vec4(-0.5f, -0.5f, 0.5f, 1),
             glm::vec4(0.5f, -0.5f, 0.5f, 1)};
  vc.values = {7.0f, 8.0f, 9.0f};
  VaryingPixelShader pc(1);
  std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}};
  DrawCall call = make_call(vc, pc, tris, 3);
  call.state.cull = CullMode::kNone;
  Framebuffer fb(W, H, glm::vec4(-1));
  renderer.draw(call, fb);
  int drawn = 0;
  for (const glm::vec4& px : fb.color)
    if (px.r != -1.0f) {
      ++drawn;
      CHECK(px.r == 7.0f);
    }
  CHECK(drawn > 50);
  CHECK(renderer.stats().triangles_clipped == 1);
}
