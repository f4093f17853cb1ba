// Clipping: near, far, the eye plane (w <= 0), and enormous triangles in the guard band.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "glint/raster/fixed_point.h"
#include "test_shaders.h"

using namespace glint;
using namespace glint::raster;
using namespace glint::raster::test;

namespace {

// Reference coverage by solving, in double, for the clip-space barycentrics b of the point
// of the triangle that projects onto the pixel centre: sum b_i (x_i - nx w_i) = 0,
// sum b_i (y_i - ny w_i) = 0, sum b_i = 1. The pixel is covered when b >= 0 and the point is
// visible (w > 0, 0 <= z <= w). `margin` > 0 when the point is at least that far inside
// (then the renderer must cover it), < 0 when at least that far outside (it must not).
double coverage_margin(const glm::dvec4* v, double nx, double ny) {
  double m[3][3], rhs[3] = {0, 0, 1};
  for (int i = 0; i < 3; ++i) {
    m[0][i] = v[i].x - nx * v[i].w;
    m[1][i] = v[i].y - ny * v[i].w;
    m[2][i] = 1.0;
  }
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (std::abs(det) < 1e-12) return 0;  // edge-on: undecided
  double b[3];
  for (int c = 0; c < 3; ++c) {
    double a[3][3];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) a[r][k] = k == c ? rhs[r] : m[r][k];
    b[c] = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
            a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
            a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])) /
           det;
  }
  glm::dvec4 p(0);
  for (int i = 0; i < 3; ++i) p += b[i] * v[i];
  double margin = std::min({b[0], b[1], b[2]});
  if (p.w <= 0) return -1;  // the line through the eye meets the plane behind it
  margin = std::min({margin, p.z / p.w, (p.w - p.z) / p.w});
  return margin;
}

struct Result {
  int wrong = 0, covered = 0, expected_covered = 0;
};

// Renders one triangle given in clip space and compares every pixel with the reference.
Result check_triangle(const std::array<glm::vec4, 3>& tri, int W = 64, int H = 64,
                      double margin = 2e-3) {
  ThreadPool pool(2);
  Renderer renderer(pool);
  ArrayVertexShader vs;
  for (const glm::vec4& c : tri) vs.clip.push_back(c);
  ConstantPixelShader ps(glm::vec4(1));
  std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}};
  DrawCall call = make_call(vs, ps, tris, 3);
  call.state = counting_state();
  Framebuffer fb(W, H);
  renderer.draw(call, fb);
  const glm::dvec4 v[3] = {glm::dvec4(tri[0]), glm::dvec4(tri[1]), glm::dvec4(tri[2])};
  Result r;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double nx = (x + 0.5) / W * 2 - 1, ny = 1 - (y + 0.5) / H * 2;
      const double m = coverage_margin(v, nx, ny);
      const float got = fb.at(x, y).r;
      r.covered += got == 1.0f;
      if (got != 0.0f && got != 1.0f) ++r.wrong;  // drawn twice
      if (m > margin) {
        ++r.expected_covered;
        if (got != 1.0f) ++r.wrong;
      } else if (m < -margin && got != 0.0f) {
        ++r.wrong;
      }
      const float d = fb.depth[size_t(y) * W + x];
      if (!(d >= 0.0f && d <= 1.0f)) ++r.wrong;
    }
  return r;
}

}  // namespace

TEST_CASE("clipping: a triangle through the near plane (orthographic w)") {
  const Result r = check_triangle({glm::vec4(-0.5f, -0.5f, 0.5f, 1),
                                   glm::vec4(0.5f, -0.5f, 0.5f, 1), glm::vec4(0, 0.5f, -1, 1)});
  CHECK(r.wrong == 0);
  CHECK(r.expected_covered > 100);
  // Only the part with z >= 0 (below NDC y = -1/6) is drawn: fewer pixels than the whole.
  CHECK(r.covered < 0.5 * 64 * 64 * 0.5);
}

TEST_CASE("clipping: a triangle through the eye plane (one vertex with w < 0)") {
  // In front: w = 1, 2; behind: w = -1. Without clipping the projection of the vertex behind
  // the eye lands on the wrong side and the wrong pixels are drawn.
  const Result r =
      check_triangle({glm::vec4(-0.8f, -0.6f, 0.3f, 1), glm::vec4(0.9f, -0.2f, 1.0f, 2),
                      glm::vec4(0.3f, 0.6f, -0.2f, -1)});
  CHECK(r.wrong == 0);
  CHECK(r.expected_covered > 100);
}

TEST_CASE("clipping: a triangle entirely behind the camera draws nothing") {
  // w < 0 everywhere, and z / w, x / w, y / w all look visible: only clipping rejects it.
  const Result r =
      check_triangle({glm::vec4(0.5f, 0.5f, -0.5f, -1), glm::vec4(-0.5f, 0.5f, -0.5f, -1),
                      glm::vec4(0, -0.5f, -0.5f, -1)});
  CHECK(r.covered == 0);
  CHECK(r.wrong == 0);
  // And one with w = 0 at a vertex and w < 0 at the others.
  const Result r0 = check_triangle(
      {glm::vec4(0, 0, 0, 0), glm::vec4(-0.5f, 0.5f, -0.5f, -1), glm::vec4(0.5f, 0.5f, -0.5f, -1)});
  CHECK(r0.covered == 0);
}

TEST_CASE("clipping: a triangle crossing the far plane") {
  const Result r =
      check_triangle({glm::vec4(-0.7f, -0.7f, 0.5f, 1), glm::vec4(0.8f, -0.5f, 0.9f, 1),
                      glm::vec4(0.1f, 0.8f, 2.0f, 1)});
  CHECK(r.wrong == 0);
  CHECK(r.expected_covered > 100);
  CHECK(r.covered < r.expected_covered + 200);
}

TEST_CASE("clipping: perspective triangle through near and far at once, w varying") {
  const Result r = check_triangle(
      {glm::vec4(-3, -1, -0.5f, 2), glm::vec4(2, -1.5f, 5, 4), glm::vec4(0.5f, 2, 1, 3)}, 96, 80);
  CHECK(r.wrong == 0);
  CHECK(r.expected_covered > 100);
}

TEST_CASE("clipping: enormous triangles cover the screen exactly once, without overflow") {
  ThreadPool pool(2);
  Renderer renderer(pool);
  const int W = 80, H = 70;
  for (const float s : {1e6f, 1e30f, 3e38f}) {
    for (const float w : {1.0f, 1e-3f, 1e6f}) {
      if (double(s) * w > 3e38) continue;
      // A quad of two triangles far beyond the guard band; the shared diagonal crosses the
      // screen, so it must be watertight after clipping.
      ArrayVertexShader vs;
      const float sw = float(double(s) * w);  // +-s w: the same NDC whatever w
      vs.clip = {glm::vec4(-sw, -sw, 0.5f * w, w), glm::vec4(sw, -sw, 0.5f * w, w),
                 glm::vec4(sw, sw * 0.5f, 0.5f * w, w), glm::vec4(-sw, sw * 0.5f, 0.5f * w, w)};
      ConstantPixelShader ps(glm::vec4(1));
      std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}, {0, 2, 3}};
      DrawCall call = make_call(vs, ps, tris, 4);
      call.state = counting_state();
      Framebuffer fb(W, H);
      renderer.draw(call, fb);
      int ones = 0;
      for (const glm::vec4& c : fb.color) ones += c.r == 1.0f;
      CHECK_MESSAGE(ones == W * H, "s = " << s << ", w = " << w);
    }
  }
  // A single enormous triangle with wildly different w, vertices behind the eye too.
  // Apex at NDC (0.2, 0.9) with w = 1e30, base far below the screen: a wedge on screen.
  const Result r =
      check_triangle({glm::vec4(-1e30f, -1e30f, 0.5f, 1), glm::vec4(1e30f, -1e30f, 0.5f, 1),
                      glm::vec4(0.2e30f, 0.9e30f, 1e29f, 1e30f)});
  CHECK(r.wrong == 0);
  CHECK(r.expected_covered > 500);
  // The same with the base's vertices behind the eye (w < 0, z < 0).
  const Result rb = check_triangle({glm::vec4(-1e30f, -1e30f, -1e30f, -1e29f),
                                    glm::vec4(1e30f, -1e30f, -1e30f, -1e29f),
                                    glm::vec4(0.2e30f, 0.9e30f, 1e29f, 1e30f)});
  CHECK(rb.wrong == 0);
  CHECK(rb.expected_covered > 5);
}

TEST_CASE("clipping: non-finite clip positions are dropped") {
  const float nan = std::nanf("");
  const Result r = check_triangle({glm::vec4(-0.5f, -0.5f, 0.5f, 1), glm::vec4(0.5f, -0.5f, nan, 1),
                                   glm::vec4(0, 0.5f, 0.5f, 1)});
  CHECK(r.covered == 0);
}

TEST_CASE("stiff: the widest target (guard band = viewport) with an enormous quad") {
  ThreadPool pool(2);
  Renderer renderer(pool);
  for (const auto& [W, H] : {std::pair{kMaxTargetSize, 2}, std::pair{3, kMaxTargetSize}}) {
    ArrayVertexShader vs;
    const float s = 1e20f;
    vs.clip = {glm::vec4(-s, -s, 0.5f, 1), glm::vec4(s, -s, 0.5f, 1), glm::vec4(s, s, 0.5f, 1),
               glm::vec4(-s, s, 0.5f, 1)};
    ConstantPixelShader ps(glm::vec4(1));
    std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}, {0, 2, 3}};
    DrawCall call = make_call(vs, ps, tris, 4);
    call.state = counting_state();
    Framebuffer fb(W, H);
    renderer.draw(call, fb);
    int ones = 0;
    for (const glm::vec4& c : fb.color) ones += c.r == 1.0f;
    CHECK(ones == W * H);
  }
  Framebuffer too_wide(kMaxTargetSize + 1, 1);
  ArrayVertexShader vs;
  ConstantPixelShader ps(glm::vec4(1));
  std::vector<std::array<int32_t, 3>> none;
  CHECK_THROWS_AS(renderer.draw(make_call(vs, ps, none, 0), too_wide), std::logic_error);
}
