// The Direct3D 11 top-left fill rule: shared edges are drawn exactly once, no gaps.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "test_shaders.h"

using namespace glint;
using namespace glint::raster;
using namespace glint::raster::test;

namespace {

struct Counts {
  int zero = 0, one = 0, more = 0;
};

Counts count(const Framebuffer& fb, int x0, int y0, int x1, int y1) {
  Counts c;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float v = fb.at(x, y).r;
      if (v == 0.0f)
        ++c.zero;
      else if (v == 1.0f)
        ++c.one;
      else
        ++c.more;
    }
  return c;
}

}  // namespace

TEST_CASE("fill rule: a fan of many triangles around one point covers every pixel once") {
  ThreadPool pool(2);
  Renderer renderer(pool);
  const int W = 128, H = 128;
  for (const float centre : {64.0f, 64.5f, 63.75f}) {  // centre on a corner, a pixel centre
    Framebuffer fb(W, H);
    ArrayVertexShader vs;
    const int c = vs.add_window(centre, centre, 0.5f, W, H);
    const int n = 97;
    const float r = 60.0f;
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * i / n;
      // Round the rim to half-integers: edges through exact pixel centres.
      vs.add_window(std::round(float(centre + r * std::cos(a)) - 0.5f) + 0.5f,
                    std::round(float(centre + r * std::sin(a)) - 0.5f) + 0.5f, 0.5f, W, H);
    }
    std::vector<std::array<int32_t, 3>> tris;
    for (int i = 0; i < n; ++i) tris.push_back({c, 1 + i, 1 + (i + 1) % n});
    ConstantPixelShader ps(glm::vec4(1));
    DrawCall call = make_call(vs, ps, tris, int32_t(vs.clip.size()));
    call.state = counting_state();
    renderer.draw(call, fb);
    const Counts all = count(fb, 0, 0, W - 1, H - 1);
    CHECK(all.more == 0);
    // Inside a radius safely within the rim, every pixel exactly once.
    int inside = 0, inside_one = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (std::hypot(x + 0.5f - centre, y + 0.5f - centre) < r - 3.0f) {
          ++inside;
          inside_one += fb.at(x, y).r == 1.0f;
        }
    CHECK(inside > 9000);
    CHECK(inside_one == inside);
  }
}

TEST_CASE("fill rule: a jittered grid of quads covering the screen draws every pixel once") {
  ThreadPool pool(3);
  Renderer renderer(pool);
  const int W = 100, H = 90, cells = 12;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> jitter(-2, 2);
  for (int trial = 0; trial < 3; ++trial) {
    Framebuffer fb(W, H);
    ArrayVertexShader vs;
    // Grid points at half-integers (on pixel centres), the border ones on the screen edge and
    // beyond it, so that the whole screen is covered.
    std::vector<int> idx((cells + 1) * (cells + 1));
    for (int j = 0; j <= cells; ++j)
      for (int i = 0; i <= cells; ++i) {
        float x = float(i * W) / cells, y = float(j * H) / cells;
        if (i == 0)
          x = -3;
        else if (i == cells)
          x = W + 3;
        else
          x = std::floor(x) + 0.5f + float(jitter(rng));
        if (j == 0)
          y = -3;
        else if (j == cells)
          y = H + 3;
        else
          y = std::floor(y) + 0.5f + float(jitter(rng));
        idx[j * (cells + 1) + i] = vs.add_window(x, y, 0.5f, W, H);
      }
    std::vector<std::array<int32_t, 3>> tris;
    for (int j = 0; j < cells; ++j)
      for (int i = 0; i < cells; ++i) {
        const int a = idx[j * (cells + 1) + i], b = idx[j * (cells + 1) + i + 1];
        const int c = idx[(j + 1) * (cells + 1) + i], d = idx[(j + 1) * (cells + 1) + i + 1];
        if ((i + j + trial) % 2) {  // both diagonals, both windings
          tris.push_back({a, b, d});
          tris.push_back({a, c, d});
        } else {
          tris.push_back({a, b, c});
          tris.push_back({b, d, c});
        }
      }
    ConstantPixelShader ps(glm::vec4(1));
    DrawCall call = make_call(vs, ps, tris, int32_t(vs.clip.size()));
    call.state = counting_state();
    renderer.draw(call, fb);
    const Counts all = count(fb, 0, 0, W - 1, H - 1);
    CHECK(all.zero == 0);
    CHECK(all.more == 0);
    CHECK(all.one == W * H);
  }
}

TEST_CASE("fill rule: top and left edges through pixel centres are in, bottom and right out") {
  ThreadPool pool(1);
  Renderer renderer(pool);
  const int W = 16, H = 16;
  // The square [1.5, 5.5] x [2.5, 7.5]: edges exactly through pixel centres.
  for (int winding = 0; winding < 2; ++winding) {
    for (int diagonal = 0; diagonal < 2; ++diagonal) {
      Framebuffer fb(W, H);
      ArrayVertexShader vs;
      const int a = vs.add_window(1.5f, 2.5f, 0.5f, W, H),
                b = vs.add_window(5.5f, 2.5f, 0.5f, W, H);
      const int c = vs.add_window(1.5f, 7.5f, 0.5f, W, H),
                d = vs.add_window(5.5f, 7.5f, 0.5f, W, H);
      std::vector<std::array<int32_t, 3>> tris;
      if (diagonal)
        tris = {{a, b, d}, {a, d, c}};
      else
        tris = {{a, b, c}, {b, d, c}};
      if (winding)
        for (auto& t : tris) std::swap(t[1], t[2]);
      ConstantPixelShader ps(glm::vec4(1));
      DrawCall call = make_call(vs, ps, tris, 4);
      call.state = counting_state();
      renderer.draw(call, fb);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          // Left column x = 1 (centre 1.5) in, right x = 5 out; top row y = 2 in, bottom 7 out.
          const bool expected = x >= 1 && x <= 4 && y >= 2 && y <= 6;
          CHECK_MESSAGE(fb.at(x, y).r == (expected ? 1.0f : 0.0f),
                        "pixel " << x << "," << y << " winding " << winding);
        }
    }
  }
}

TEST_CASE("fill rule: a single triangle's horizontal bottom and top edges") {
  ThreadPool pool(1);
  Renderer renderer(pool);
  const int W = 16, H = 16;
  // A triangle with a flat top at y = 3.5 (pixel centres of row 3) and one with a flat bottom
  // at y = 3.5: row 3 belongs to the one whose edge is a top edge (the lower triangle).
  Framebuffer fb(W, H);
  ArrayVertexShader vs;
  const int l = vs.add_window(0.5f, 3.5f, 0.5f, W, H), r = vs.add_window(12.5f, 3.5f, 0.5f, W, H);
  const int up = vs.add_window(6.5f, 0.0f, 0.5f, W, H), dn = vs.add_window(6.5f, 9.0f, 0.5f, W, H);
  ConstantPixelShader lower(glm::vec4(1, 0, 0, 0)), upper(glm::vec4(0, 1, 0, 0));
  std::vector<std::array<int32_t, 3>> t_low = {{l, r, dn}}, t_up = {{l, up, r}};
  DrawCall c1 = make_call(vs, lower, t_low, 4), c2 = make_call(vs, upper, t_up, 4);
  c1.state = c2.state = counting_state();
  renderer.draw(c1, fb);
  renderer.draw(c2, fb);
  for (int x = 1; x < 12; ++x) {
    CHECK(fb.at(x, 3).r == 1.0f);
    CHECK(fb.at(x, 3).g == 0.0f);
  }
  CHECK(fb.at(0, 3).r == 1.0f);   // the left vertex's pixel centre: left edges are in
  CHECK(fb.at(12, 3).r == 0.0f);  // the right vertex's: right edges are out
}

TEST_CASE("fill rule: a grid of sub-pixel triangles still covers every pixel once") {
  ThreadPool pool(2);
  Renderer renderer(pool);
  const int W = 12, H = 10, cells = 31;  // cells of about 0.35 pixel, vertices off the grid
  Framebuffer fb(W, H);
  ArrayVertexShader vs;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i)
      vs.add_window(-0.5f + (W + 1.0f) * float(i) / cells, -0.5f + (H + 1.0f) * float(j) / cells,
                    0.5f, W, H);
  std::vector<std::array<int32_t, 3>> tris;
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const int a = j * (cells + 1) + i, b = a + 1, c = a + cells + 1, d = c + 1;
      tris.push_back({a, b, d});
      tris.push_back({a, d, c});
    }
  ConstantPixelShader ps(glm::vec4(1));
  DrawCall call = make_call(vs, ps, tris, int32_t(vs.clip.size()));
  call.state = counting_state();
  renderer.draw(call, fb);
  const Counts all = count(fb, 0, 0, W - 1, H - 1);
  CHECK(all.one == W * H);
  // Most of the tiny triangles contain no pixel centre and are rasterized to nothing.
  CHECK(renderer.stats().fragments_shaded == W * H);
}

TEST_CASE("snapping: window positions round to the nearest 1/256 pixel, ties to even") {
  // A rectangle's edges at window positions s / 256 (s in subpixels, quarters: ties and not)
  // around pixel centres (256 i + 128), in a 256 x 256 target, where every step from the
  // clip position to s is exact in float. Its snapped edge is nearbyint(s), so the pixels it
  // covers in a row (left and top edges in, right and bottom out) tell the rounding apart
  // from truncation (x.25, x.75) and from ties away from zero (x.5 with x even).
  ThreadPool pool(1);
  Renderer renderer(pool);
  const int W = 256, H = 256;
  // Clip x of window x = s / 256 px (w = 1): s / 32768 - 1; clip y = 1 - s / 32768.
  auto clip_of = [](double s) {
    const double c = s / 32768.0 - 1.0;
    REQUIRE(double(float(c)) == c);
    return float(c);
  };
  auto covered = [](double lo, double hi) {  // centres c with nearbyint(lo) <= c < nearbyint(hi)
    int n = 0;
    for (int i = 0; i < 256; ++i) {
      const double c = 256.0 * i + 128.0;
      n += std::nearbyint(lo) <= c && c < std::nearbyint(hi);
    }
    return n;
  };
  const double centre = 256.0 * 10 + 128.0;  // pixel 10's
  for (const double d : {-1.5, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.5, 256.5, 257.5}) {
    for (int edge = 0; edge < 4; ++edge) {
      // axis 0: the edge at centre + d is the rectangle's left (edge 0) or right (1), the
      // other a quarter pixel from any centre; axis 1: its top (2) or bottom (3). Across
      // the edge's axis, pixels 2 to 5 whole.
      const int axis = edge / 2;
      const double near_s = edge % 2 == 0 ? centre + d : centre - 2048.0 + 64.0;
      const double far_s = edge % 2 == 0 ? centre + 2048.0 + 64.0 : centre + d;
      const float a0 = clip_of(near_s), a1 = clip_of(far_s);
      const float b0 = clip_of(2.0 * 256.0), b1 = clip_of(6.0 * 256.0);
      ArrayVertexShader vs;
      auto add = [&](float along, float across) {
        // axis 0: along is x; axis 1: along is y (clip y = -(clip x) for the same s).
        vs.clip.emplace_back(axis == 0 ? along : across, axis == 0 ? -across : -along, 0.5f, 1.0f);
      };
      add(a0, b0), add(a1, b0), add(a0, b1), add(a1, b1);
      const std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}, {1, 3, 2}};
      ConstantPixelShader ps(glm::vec4(1));
      DrawCall call = make_call(vs, ps, tris, 4);
      call.state = counting_state();
      Framebuffer fb(W, H);
      renderer.draw(call, fb);
      int n = 0;  // covered pixels in the row (column) through pixel 3 across
      for (int k = 0; k < 256; ++k) n += (axis == 0 ? fb.at(k, 3) : fb.at(3, k)).r == 1.0f;
      CHECK_MESSAGE(n == covered(near_s, far_s), "edge " << edge << " at centre + " << d);
    }
  }
}
