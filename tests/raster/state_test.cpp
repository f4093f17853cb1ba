// Fixed-function state: depth tests, depth writes, blending, culling; resolve_box; stats.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>

#include "test_shaders.h"

using namespace glint;
using namespace glint::raster;
using namespace glint::raster::test;

namespace {

constexpr int kW = 32, kH = 32;

// A screen-covering quad at window depth z (w = 1), counter-clockwise to the viewer (front).
void quad(ArrayVertexShader& vs, std::vector<std::array<int32_t, 3>>& tris, float z) {
  const int32_t base = int32_t(vs.clip.size());
  vs.clip.push_back(glm::vec4(-1, -1, z, 1));
  vs.clip.push_back(glm::vec4(1, -1, z, 1));
  vs.clip.push_back(glm::vec4(1, 1, z, 1));
  vs.clip.push_back(glm::vec4(-1, 1, z, 1));
  tris.push_back({base, base + 1, base + 2});
  tris.push_back({base, base + 2, base + 3});
}

void draw(Renderer& r, Framebuffer& fb, float z, glm::vec4 color, PipelineState state) {
  ArrayVertexShader vs;
  std::vector<std::array<int32_t, 3>> tris;
  quad(vs, tris, z);
  ConstantPixelShader ps(color);
  DrawCall call = make_call(vs, ps, tris, 4);
  call.state = state;
  r.draw(call, fb);
}

bool all_color(const Framebuffer& fb, glm::vec4 c) {
  for (const glm::vec4& p : fb.color)
    if (p != c) return false;
  return true;
}

bool all_depth(const Framebuffer& fb, float d) {
  for (float p : fb.depth)
    if (p != d) return false;
  return true;
}

}  // namespace

TEST_CASE("depth: with LESS the nearer surface wins whatever the order") {
  ThreadPool pool(2);
  Renderer r(pool);
  const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1);
  Framebuffer a(kW, kH), b(kW, kH);
  draw(r, a, 0.3f, red, {});
  draw(r, a, 0.6f, green, {});
  draw(r, b, 0.6f, green, {});
  draw(r, b, 0.3f, red, {});
  CHECK(all_color(a, red));
  CHECK(all_color(b, red));
  CHECK(all_depth(a, 0.3f));
  // LESS fails on equal depth; LESS_EQUAL and EQUAL pass on a re-draw of the same geometry.
  PipelineState s;
  draw(r, a, 0.3f, green, s);
  CHECK(all_color(a, red));
  s.depth_test = DepthTest::kLessEqual;
  draw(r, a, 0.3f, green, s);
  CHECK(all_color(a, green));
  s.depth_test = DepthTest::kEqual;
  draw(r, a, 0.3f, red, s);
  CHECK(all_color(a, red));
  draw(r, a, 0.30001f, green, s);  // EQUAL fails elsewhere
  CHECK(all_color(a, red));
  // ALWAYS draws behind and writes its depth.
  s.depth_test = DepthTest::kAlways;
  draw(r, a, 0.9f, green, s);
  CHECK(all_color(a, green));
  CHECK(all_depth(a, 0.9f));
}

TEST_CASE("depth: EQUAL re-draw of the same perspective geometry passes at every pixel") {
  ThreadPool pool(3);
  Renderer r(pool);
  ArrayVertexShader vs;
  vs.clip = {glm::vec4(-2, -1, 0.1f, 1.5f), glm::vec4(3, -2, 2.5f, 3.0f),
             glm::vec4(0.2f, 2.9f, 1.9f, 3.0f), glm::vec4(-0.9f, 0.8f, 0.2f, 1.0f)};
  std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}, {0, 2, 3}};
  ConstantPixelShader p1(glm::vec4(1, 0, 0, 1)), p2(glm::vec4(0, 0, 1, 1));
  Framebuffer fb(61, 47);
  DrawCall call = make_call(vs, p1, tris, 4);
  call.state.cull = CullMode::kNone;
  r.draw(call, fb);
  int first = 0;
  for (const glm::vec4& c : fb.color) first += c.r == 1.0f;
  call.pixel_shader = &p2;
  call.state.depth_test = DepthTest::kEqual;
  r.draw(call, fb);
  int second = 0, red_left = 0;
  for (const glm::vec4& c : fb.color) second += c.b == 1.0f, red_left += c.r == 1.0f;
  CHECK(first > 500);
  CHECK(second == first);
  CHECK(red_left == 0);
}

TEST_CASE("depth: each test on hostile stored depths, pixel by pixel, baseline and AVX2") {
  // A slanted, perspective quad (z and w differ at every corner) over several tiles, drawn
  // once with ALWAYS to learn each pixel's z; then every pixel's stored depth is set to one
  // of z, its neighbours one ulp either side, NaN, +-0, 1 and +inf, in a pattern that gives
  // each of the batch's eight lanes every kind, and the quad is drawn again with LESS,
  // LESS_EQUAL and EQUAL. A pixel is written exactly when the IEEE compare of z with its
  // stored depth says so (NaN fails all three), and its depth is then z, else unchanged:
  // the fragment batch's depth test (fragment_batch.cpp), whose AVX2 build gathers the stored
  // depths by offsets from the batch's first pixel, and the scans' occlusion test before it.
  const int W = 150, H = 110;
  ArrayVertexShader vs;
  vs.clip = {glm::vec4(-1.9f, -1.7f, 0.05f, 1.9f), glm::vec4(1.2f, -1.1f, 0.7f, 1.2f),
             glm::vec4(2.6f, 2.4f, 2.3f, 2.7f), glm::vec4(-0.8f, 0.9f, 0.3f, 1.0f)};
  const std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}, {0, 2, 3}};
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = INFINITY;
  for (VectorIsa isa : {VectorIsa::kBaseline, best_vector_isa()}) {
    CAPTURE(int(isa));
    ThreadPool pool(2);
    Renderer r(pool);
    r.set_isa(isa);
    ConstantPixelShader first(glm::vec4(1, 0, 0, 1)), second(glm::vec4(0, 0, 1, 1));
    DrawCall call = make_call(vs, first, tris, 4);
    call.state.cull = CullMode::kNone;
    call.state.depth_test = DepthTest::kAlways;
    Framebuffer z(W, H, glm::vec4(0), 1.0f);
    r.draw(call, z);
    int covered = 0;
    for (const glm::vec4& c : z.color) covered += c.r == 1.0f;
    REQUIRE(covered > W * H / 3);
    for (DepthTest test : {DepthTest::kLess, DepthTest::kLessEqual, DepthTest::kEqual}) {
      CAPTURE(int(test));
      Framebuffer fb = z;
      std::vector<float> stored(fb.depth.size());
      for (size_t p = 0; p < stored.size(); ++p) {
        const float zp = z.depth[p];
        const float kinds[9] = {
            zp, std::nextafter(zp, 2.0f), std::nextafter(zp, -1.0f), nan, 0.0f, -0.0f, 1.0f, inf,
            zp};
        stored[p] = kinds[(p + p / size_t(W) * 4) % 9];
      }
      fb.depth = stored;
      call.pixel_shader = &second;
      call.state.depth_test = test;
      r.draw(call, fb);
      int wrong = 0, passed = 0;
      for (size_t p = 0; p < stored.size(); ++p) {
        if (z.color[p].r != 1.0f) continue;  // not covered by the quad
        const float zp = z.depth[p], d = stored[p];
        const bool pass = test == DepthTest::kLess        ? zp < d
                          : test == DepthTest::kLessEqual ? zp <= d
                                                          : zp == d;
        passed += pass;
        const float want_depth = pass ? zp : d;
        const bool ok = (fb.color[p].b == 1.0f) == pass &&
                        std::memcmp(&fb.depth[p], &want_depth, sizeof(float)) == 0;
        wrong += !ok;
      }
      CHECK(passed > covered / 9);
      CHECK(wrong == 0);
    }
  }
}

TEST_CASE("depth: depth_write off tests but leaves the buffer") {
  ThreadPool pool(1);
  Renderer r(pool);
  Framebuffer fb(kW, kH);
  PipelineState s;
  s.depth_write = false;
  draw(r, fb, 0.5f, glm::vec4(1), s);
  CHECK(all_depth(fb, 1.0f));
  CHECK(all_color(fb, glm::vec4(1)));
  draw(r, fb, 0.7f, glm::vec4(0.5f), {});  // writes 0.7
  draw(r, fb, 0.8f, glm::vec4(0.25f), s);  // fails LESS against 0.7
  CHECK(all_color(fb, glm::vec4(0.5f)));
  CHECK(all_depth(fb, 0.7f));
}

TEST_CASE("blending: replace, add, premultiplied over") {
  ThreadPool pool(2);
  Renderer r(pool);
  PipelineState s;
  s.depth_test = DepthTest::kAlways;
  s.depth_write = false;
  const glm::vec4 dst(0.2f, 0.4f, 0.6f, 0.8f), src(0.1f, 0.3f, 0.05f, 0.25f);
  Framebuffer fb(kW, kH, dst);
  s.blend = BlendMode::kReplace;
  draw(r, fb, 0.5f, src, s);
  CHECK(all_color(fb, src));
  fb = Framebuffer(kW, kH, dst);
  s.blend = BlendMode::kAdd;
  draw(r, fb, 0.5f, src, s);
  CHECK(all_color(fb, dst + src));
  fb = Framebuffer(kW, kH, dst);
  s.blend = BlendMode::kPremultipliedOver;
  draw(r, fb, 0.5f, src, s);
  const float f = 1.0f - src.a;
  CHECK(all_color(
      fb, glm::vec4(src.r + f * dst.r, src.g + f * dst.g, src.b + f * dst.b, src.a + f * dst.a)));
  CHECK(fb.color[0].g == doctest::Approx(0.3 + 0.75 * 0.4));
}

TEST_CASE("discard: a discarded fragment writes neither colour nor depth") {
  class Checker : public PixelShader {
   public:
    void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
      for (int i = 0; i < in.count; ++i) {
        color[i] = glm::vec4(1);
        keep[i] = (in.x[i] + in.y[i]) % 2;
      }
    }
  };
  ThreadPool pool(2);
  Renderer r(pool);
  ArrayVertexShader vs;
  std::vector<std::array<int32_t, 3>> tris;
  quad(vs, tris, 0.25f);
  Checker ps;
  DrawCall call = make_call(vs, ps, tris, 4);
  Framebuffer fb(kW, kH);
  r.draw(call, fb);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool kept = (x + y) % 2;
      CHECK(fb.at(x, y).r == (kept ? 1.0f : 0.0f));
      CHECK(fb.depth[size_t(y) * kW + x] == (kept ? 0.25f : 1.0f));
    }
  CHECK(r.stats().fragments_shaded == kW * kH);
}

TEST_CASE("culling: CullMode and FrontFace against the winding on screen") {
  ThreadPool pool(1);
  Renderer r(pool);
  // Counter-clockwise to the viewer (NDC y up) ...
  ArrayVertexShader vs;
  vs.clip = {glm::vec4(-0.5f, -0.5f, 0.5f, 1), glm::vec4(0.5f, -0.5f, 0.5f, 1),
             glm::vec4(0, 0.5f, 0.5f, 1)};
  ConstantPixelShader ps(glm::vec4(1));
  struct Case {
    bool ccw;
    CullMode cull;
    FrontFace front;
    bool drawn;
    bool front_facing;
  };
  const Case cases[] = {
      {true, CullMode::kBack, FrontFace::kCounterClockwise, true, true},
      {false, CullMode::kBack, FrontFace::kCounterClockwise, false, false},
      {true, CullMode::kFront, FrontFace::kCounterClockwise, false, true},
      {false, CullMode::kFront, FrontFace::kCounterClockwise, true, false},
      {true, CullMode::kBack, FrontFace::kClockwise, false, false},
      {false, CullMode::kBack, FrontFace::kClockwise, true, true},
      {true, CullMode::kNone, FrontFace::kCounterClockwise, true, true},
      {false, CullMode::kNone, FrontFace::kCounterClockwise, true, false},
  };
  class FacingShader : public PixelShader {
   public:
    void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
      for (int i = 0; i < in.count; ++i)
        color[i] = glm::vec4(1, in.front_facing[i] ? 1.0f : 0.0f, 0, 1), keep[i] = 1;
    }
  } facing;
  for (const Case& c : cases) {
    std::vector<std::array<int32_t, 3>> tris = {c.ccw ? std::array<int32_t, 3>{0, 1, 2}
                                                      : std::array<int32_t, 3>{0, 2, 1}};
    DrawCall call = make_call(vs, facing, tris, 3);
    call.state.cull = c.cull;
    call.state.front_face = c.front;
    Framebuffer fb(kW, kH);
    r.draw(call, fb);
    const glm::vec4 centre = fb.at(kW / 2, kH / 2);
    CHECK(centre.r == (c.drawn ? 1.0f : 0.0f));
    if (c.drawn) CHECK(centre.g == (c.front_facing ? 1.0f : 0.0f));
  }
  (void)ps;
  // Zero area after snapping: dropped and counted as culled.
  r.reset_stats();
  ArrayVertexShader thin;
  thin.clip = {glm::vec4(-0.5f, 0, 0.5f, 1), glm::vec4(0.5f, 0.0001f, 0.5f, 1),
               glm::vec4(0.9f, 0.0002f, 0.5f, 1)};
  std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}};
  DrawCall call = make_call(thin, ps, tris, 3);
  call.state.cull = CullMode::kNone;
  Framebuffer fb(kW, kH);
  r.draw(call, fb);
  CHECK(r.stats().triangles_culled == 1);
  CHECK(r.stats().triangles_rasterized == 0);
  CHECK(all_color(fb, glm::vec4(0)));
}

TEST_CASE("resolve_box: averages N x N blocks") {
  Framebuffer ss(6, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) {
      ss.at(x, y) = glm::vec4(float(x), float(y), float(x * y), 1.0f);
      ss.depth[size_t(y) * 6 + x] = 0.1f * float(x + y);
    }
  const Framebuffer out = resolve_box(ss, 2);
  REQUIRE(out.width == 3);
  REQUIRE(out.height == 2);
  // Block (1, 0) covers x = 2, 3 and y = 0, 1: mean x 2.5, mean y 0.5, mean x y = (0+0+2+3)/4.
  CHECK(out.at(1, 0) == glm::vec4(2.5f, 0.5f, 1.25f, 1.0f));
  CHECK(out.at(2, 1) == glm::vec4(4.5f, 2.5f, (8 + 10 + 12 + 15) / 4.0f, 1.0f));
  CHECK(out.depth[1] == doctest::Approx(0.2f));  // the nearest sample
  const Framebuffer same = resolve_box(ss, 1);
  CHECK(same.color == ss.color);
  Framebuffer three(3, 3, glm::vec4(0));
  three.at(1, 1) = glm::vec4(9);
  CHECK(resolve_box(three, 3).at(0, 0) == glm::vec4(1));
  CHECK_THROWS(resolve_box(ss, 4));  // 6 is not a multiple of 4
}

TEST_CASE("clear: Renderer::clear sets every colour and depth, on any pool size") {
  for (int threads : {1, 3}) {
    ThreadPool pool(threads);
    Renderer renderer(pool);
    Framebuffer fb(301, 257, glm::vec4(5), 0.25f);  // > one chunk, not a multiple of it
    fb.at(300, 256) = glm::vec4(9);
    renderer.clear(fb, glm::vec4(0.5f, -1.0f, 2.0f, 0.75f), 0.875f);
    int wrong = 0;
    for (size_t p = 0; p < fb.color.size(); ++p)
      wrong += fb.color[p] != glm::vec4(0.5f, -1.0f, 2.0f, 0.75f) || fb.depth[p] != 0.875f;
    CHECK(wrong == 0);
  }
}

TEST_CASE("clear_first: a draw that clears first equals Renderer::clear then the draw") {
  // A small triangle (so that most tiles have an empty bin and must still be cleared) on a
  // target whose size is not a multiple of the tile size, over stale contents: widths whose
  // last tile is an even (22) and an odd (3) number of pixels, since the AVX2 clear stores two
  // colours and eight depths at a time, then the rest.
  const TargetClear clear{glm::vec4(0.25f, -0.5f, 1.5f, 1.0f), 0.75f};
  for (const auto& [width, height, isa] :
       {std::tuple{150, 97, VectorIsa::kAvx2}, std::tuple{131, 67, VectorIsa::kAvx2},
        std::tuple{131, 67, VectorIsa::kBaseline}})
    for (int threads : {1, 2, 3}) {
      CAPTURE(width);
      CAPTURE(int(isa));
      ThreadPool pool(threads);
      Renderer renderer(pool);
      renderer.set_isa(isa);
      ArrayVertexShader vs;
      vs.clip = {glm::vec4(-0.2f, -0.2f, 0.5f, 1), glm::vec4(0.3f, -0.2f, 0.5f, 1),
                 glm::vec4(0.0f, 0.4f, 0.5f, 1)};
      const std::vector<std::array<int32_t, 3>> tris = {{0, 1, 2}};
      ConstantPixelShader ps(glm::vec4(0, 1, 0, 1));
      Framebuffer expected(width, height, glm::vec4(7), 0.1f),
          actual(width, height, glm::vec4(7), 0.1f);
      renderer.clear(expected, clear.color, clear.depth);
      renderer.draw(make_call(vs, ps, tris, 3), expected);
      DrawCall call = make_call(vs, ps, tris, 3);
      call.clear_first = &clear;
      renderer.draw(call, actual);
      CHECK(actual.color == expected.color);
      CHECK(actual.depth == expected.depth);
      int drawn = 0;
      for (const glm::vec4& p : actual.color) drawn += p == glm::vec4(0, 1, 0, 1);
      CHECK(drawn > 100);  // the triangle is there, on a cleared background
      CHECK(actual.color.front() == clear.color);
      CHECK(actual.color.back() == clear.color);
    }
}

TEST_CASE("order: one draw merges overlapping triangles as one draw each would, small and large") {
  // In one 32 x 32 tile, in this order: a small triangle; a large one over it (more than a
  // batch of fragments: a full batch flushed mid-scan, holding the first one's pixels, while
  // the first one's batch may still be waiting); a small one apart; and a small one
  // behind that (its occlusion test runs while the one before is still to be merged). Under
  // LESS at equal depths the first drawn wins, so any reordering of the batches shows. The
  // reference draws each triangle in a draw of its own, one after another.
  ArrayVertexShader vs;
  vs.layout.count = 1;
  std::vector<std::array<int32_t, 3>> tris;
  auto add = [&](glm::vec2 a, glm::vec2 b, glm::vec2 c, float z, float value) {
    const int32_t i = vs.add_window(a.x, a.y, z, kW, kH, 1.0f, {value});
    vs.add_window(b.x, b.y, z, kW, kH, 1.0f, {value});
    vs.add_window(c.x, c.y, z, kW, kH, 1.0f, {value});
    tris.push_back({i, i + 1, i + 2});
  };
  add({4.2f, 1.6f}, {4.3f, 7.7f}, {9.6f, 1.7f}, 0.5f, 0.25f);        // small, in the first batch
  add({1.1f, 1.3f}, {1.2f, 24.8f}, {24.7f, 1.4f}, 0.5f, 0.5f);       // large, over it
  add({22.2f, 22.1f}, {22.3f, 29.7f}, {29.6f, 22.4f}, 0.5f, 0.75f);  // small, apart
  add({21.1f, 21.3f}, {21.2f, 30.8f}, {30.7f, 21.4f}, 0.7f, 1.0f);   // behind the one before
  VaryingPixelShader ps(1);
  const int32_t nv = int32_t(vs.clip.size());
  for (VectorIsa isa : {VectorIsa::kBaseline, VectorIsa::kAvx2}) {
    for (int threads : {1, 2}) {
      CAPTURE(int(isa));
      CAPTURE(threads);
      ThreadPool pool(threads);
      Renderer r(pool);
      r.set_isa(isa);
      Framebuffer one(kW, kH), each(kW, kH);
      r.draw(make_call(vs, ps, tris, nv), one);
      const int64_t shaded_one = r.stats().fragments_shaded;
      r.reset_stats();
      for (const std::array<int32_t, 3>& t : tris) {
        const std::vector<std::array<int32_t, 3>> single = {t};
        r.draw(make_call(vs, ps, single, nv), each);
      }
      CHECK(one.color == each.color);
      CHECK(one.depth == each.depth);
      CHECK(shaded_one == r.stats().fragments_shaded);
      int first = 0, large = 0, behind = 0;
      for (const glm::vec4& p : one.color) {
        first += p.r == 0.25f, large += p.r == 0.5f, behind += p.r == 1.0f;
      }
      CHECK(first > 10);   // the first triangle keeps its pixels under the large one
      CHECK(large > 200);  // the large one is drawn, a few batches
      CHECK(behind > 0);   // the one behind shows only outside the one in front of it
    }
  }
}
