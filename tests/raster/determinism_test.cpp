// Bit-identical output for any thread count.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>

#include "glint/raster/fixed_point.h"
#include "test_shaders.h"

using namespace glint;
using namespace glint::raster;
using namespace glint::raster::test;

namespace {

// Colour from the varyings, non-linearly, and discards some fragments.
class WavyShader : public PixelShader {
 public:
  void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
    for (int i = 0; i < in.count; ++i) {
      const float* v = in.varyings + i * kMaxVaryings;
      const float a = 0.25f + 0.5f * std::abs(std::sin(v[0] * 7.0f + v[1]));
      color[i] = glm::vec4(v[0] * a, v[1] * a, v[2] * in.depth[i] * a, a);
      keep[i] = std::fmod(std::abs(v[2]) * 13.0f, 1.0f) > 0.1f;
    }
  }
};

// Thousands of random triangles: small and large, crossing the near and far planes and the
// guard band, w from 0.3 to 3, with perspective, no-perspective and flat varyings.
struct RandomScene {
  ArrayVertexShader vs;
  std::vector<std::array<int32_t, 3>> tris;
  explicit RandomScene(int count = 4000) {
    std::mt19937 rng(2006);
    std::uniform_real_distribution<float> pos(-1.3f, 1.3f), depth(-0.2f, 1.1f), wv(0.3f, 3.0f),
        val(0.0f, 1.0f), size(0.005f, 0.3f);
    vs.layout.count = 3;
    vs.layout.modes[0] = Interpolation::kPerspective;
    vs.layout.modes[1] = Interpolation::kNoPerspective;
    vs.layout.modes[2] = Interpolation::kFlat;
    for (int t = 0; t < count; ++t) {
      const float cx = pos(rng), cy = pos(rng), s = t % 50 == 0 ? 3.0f : size(rng);
      for (int k = 0; k < 3; ++k) {
        const float w = wv(rng);
        vs.clip.push_back(
            glm::vec4((cx + s * pos(rng)) * w, (cy + s * pos(rng)) * w, depth(rng) * w, w));
        vs.values.insert(vs.values.end(), {val(rng), val(rng), val(rng)});
      }
      tris.push_back({3 * t, 3 * t + 1, 3 * t + 2});
    }
  }
};

// Two draws into one target: the first half of the triangles blended over with LESS_EQUAL,
// the second half added with ALWAYS and back-face culling (order-dependent blends, scratch
// reused between draws).
Framebuffer render_scene(const RandomScene& scene, const PixelShader& ps, int threads,
                         VectorIsa isa, DrawStats* stats) {
  ThreadPool pool(threads);
  Renderer renderer(pool);
  renderer.set_isa(isa);
  Framebuffer fb(300, 200, glm::vec4(0.1f, 0.2f, 0.3f, 1));
  DrawCall call = make_call(scene.vs, ps, scene.tris, int32_t(scene.vs.clip.size()));
  call.state.cull = CullMode::kNone;
  call.state.blend = BlendMode::kPremultipliedOver;
  call.state.depth_test = DepthTest::kLessEqual;
  call.triangle_count = 2000;
  renderer.draw(call, fb);
  call.triangles = scene.tris.data() + 2000;
  call.state.depth_test = DepthTest::kAlways;
  call.state.blend = BlendMode::kAdd;
  call.state.cull = CullMode::kBack;
  renderer.draw(call, fb);
  *stats = renderer.stats();
  return fb;
}

bool same_bits(const Framebuffer& a, const Framebuffer& b) {
  return std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0 &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

// WavyShader reading the SoA varyings.
class WavySoaShader : public PixelShader {
 public:
  VaryingStorage varying_storage() const override { return VaryingStorage::kSoA; }
  void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
    const float* v = in.varyings_soa;
    for (int i = 0; i < in.count; ++i) {
      const float v0 = v[i], v1 = v[kFragmentBatch + i], v2 = v[2 * kFragmentBatch + i];
      const float a = 0.25f + 0.5f * std::abs(std::sin(v0 * 7.0f + v1));
      color[i] = glm::vec4(v0 * a, v1 * a, v2 * in.depth[i] * a, a);
      keep[i] = std::fmod(std::abs(v2) * 13.0f, 1.0f) > 0.1f;
    }
  }
};

// Colour from the varyings (AoS or SoA), the depth, and the fragment's primitive (plus
// `first`, the index of the draw's first triangle in the scene) and facing; discards some
// fragments.
class PrimitiveShader : public PixelShader {
 public:
  PrimitiveShader(bool soa, int32_t first) : soa_(soa), first_(first) {}
  VaryingStorage varying_storage() const override {
    return soa_ ? VaryingStorage::kSoA : VaryingStorage::kAoS;
  }
  void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
    for (int i = 0; i < in.count; ++i) {
      float v[3];
      for (int k = 0; k < 3; ++k)
        v[k] = soa_ ? in.varyings_soa[k * kFragmentBatch + i] : in.varyings[i * kMaxVaryings + k];
      const float a = 0.25f + 0.5f * std::abs(std::sin(v[0] * 7.0f + v[1]));
      color[i] = glm::vec4(v[0] * a + float(first_ + in.primitive[i]), v[1] * a,
                           v[2] * in.depth[i] * a + (in.front_facing[i] ? 2.0f : 0.0f), a);
      keep[i] = std::fmod(std::abs(v[2]) * 13.0f, 1.0f) > 0.1f;
    }
  }

 private:
  bool soa_;
  int32_t first_;
};

}  // namespace

TEST_CASE("determinism: thousands of random triangles, thread counts 1, 2, 3, 8") {
  const RandomScene scene;
  WavyShader ps;
  std::vector<Framebuffer> results;
  std::vector<DrawStats> stats;
  for (int threads : {1, 2, 3, 8}) {
    DrawStats st;
    results.push_back(render_scene(scene, ps, threads, best_vector_isa(), &st));
    stats.push_back(st);
  }
  CHECK(stats[0].triangles_clipped > 10);
  CHECK(stats[0].fragments_shaded > 10000);
  for (size_t i = 1; i < results.size(); ++i) {
    CHECK(same_bits(results[i], results[0]));
    CHECK(stats[i].fragments_shaded == stats[0].fragments_shaded);
    CHECK(stats[i].triangles_rasterized == stats[0].triangles_rasterized);
  }
}

TEST_CASE("determinism: 40,000 triangles set up and binned in groups of chunks, in order") {
  // 157 setup chunks of 256: a draw sets them up and bins them in 53 groups of 3 (at most 64
  // groups), on the pool. Blending over, order-dependent: one draw of all the triangles must
  // give the bits of two draws of 20,000 each (40 groups of 2 each), for any pool.
  const RandomScene scene(40000);
  WavyShader ps;
  std::vector<Framebuffer> results;
  for (int threads : {1, 2, 3}) {
    for (int halves : {1, 2}) {
      ThreadPool pool(threads);
      Renderer renderer(pool);
      Framebuffer fb(300, 200, glm::vec4(0.1f, 0.2f, 0.3f, 1));
      DrawCall call = make_call(scene.vs, ps, scene.tris, int32_t(scene.vs.clip.size()));
      call.state.cull = CullMode::kNone;
      call.state.blend = BlendMode::kPremultipliedOver;
      call.state.depth_test = DepthTest::kAlways;
      call.triangle_count = 40000 / halves;
      for (int h = 0; h < halves; ++h) {
        call.triangles = scene.tris.data() + h * call.triangle_count;
        renderer.draw(call, fb);
      }
      results.push_back(std::move(fb));
    }
  }
  for (size_t i = 1; i < results.size(); ++i) CHECK(same_bits(results[i], results[0]));
}

TEST_CASE("a triangle's vertex index out of range: the draw's first such triangle named") {
  const RandomScene scene(40000);
  WavyShader ps;
  std::vector<std::array<int32_t, 3>> tris = scene.tris;
  tris[35000][1] = -1;                             // a later group (groups of 768)
  tris[30001][2] = int32_t(scene.vs.clip.size());  // the first bad one
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    Renderer renderer(pool);
    Framebuffer fb(64, 64);
    DrawCall call = make_call(scene.vs, ps, tris, int32_t(scene.vs.clip.size()));
    try {
      renderer.draw(call, fb);
      FAIL("no throw");
    } catch (const std::out_of_range& e) {
      CHECK(std::string(e.what()) ==
            "glint::raster::Renderer::draw: triangle 30001 has vertex index 120000 out of range");
    }
  }
}

TEST_CASE("determinism: the baseline (SSE2) and AVX2 batch loops give the same bits") {
  // Perspective, no-perspective and flat varyings, AoS and SoA, all four depth tests' paths
  // through the early test, partial batches: every loop of the rasterizer's flush.
  if (best_vector_isa() != VectorIsa::kAvx2)
    MESSAGE("this CPU has no AVX2: both renders take the baseline loops");
  const RandomScene scene;
  const WavyShader aos;
  const WavySoaShader soa;
  for (const PixelShader* ps :
       {static_cast<const PixelShader*>(&aos), static_cast<const PixelShader*>(&soa)}) {
    DrawStats base_stats, wide_stats;
    const Framebuffer base = render_scene(scene, *ps, 2, VectorIsa::kBaseline, &base_stats);
    const Framebuffer wide = render_scene(scene, *ps, 2, VectorIsa::kAvx2, &wide_stats);
    CHECK(base_stats.fragments_shaded > 10000);
    CHECK(wide_stats.fragments_shaded == base_stats.fragments_shaded);
    CHECK(same_bits(base, wide));
  }
}

// Thousands of triangles of at most 6 x 6 pixels (the size that shares batches: coverage.cpp's
// BatchQueue) on a 64 x 64 target: half cells of a w x h grid (6 x 6; 3 x 6 and 1.5 x 7 for
// boxes of at most four pixels a row, coverage.cpp's scan_packed_box, two to eight rows a
// chunk), walked in order, each followed with probability 1/4 by another triangle over one of
// the three before it (its corners, another depth), so that batches fill with triangles apart
// and some triangles -- among them ones that fill a batch -- meet pixels of the ones before
// them in their batch.
struct TinyPile {
  ArrayVertexShader vs;
  std::vector<std::array<int32_t, 3>> tris;
  static constexpr int kSize = 64;
  explicit TinyPile(int count, float w = 6.0f, float h = 6.0f) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> jitter(-0.4f, 0.4f), depth(0.05f, 0.95f), val(0.0f, 1.0f);
    std::uniform_int_distribution<int> back(1, 3);
    vs.layout.count = 3;
    vs.layout.modes[0] = Interpolation::kPerspective;
    vs.layout.modes[1] = Interpolation::kNoPerspective;
    vs.layout.modes[2] = Interpolation::kFlat;
    std::vector<std::array<glm::vec2, 3>> corners;
    auto add = [&](const std::array<glm::vec2, 3>& c) {
      const float z = depth(rng);
      int32_t v[3];
      for (int k = 0; k < 3; ++k)
        v[k] = vs.add_window(c[k].x, c[k].y, z + 0.01f * jitter(rng), kSize, kSize, 1.0f + val(rng),
                             {val(rng), val(rng), val(rng)});
      tris.push_back({v[0], v[1], v[2]});
      corners.push_back(c);
    };
    const int columns = int(float(kSize - 4) / w), rows = int(float(kSize - 4) / h);
    for (int cell = 0; int(tris.size()) < count; ++cell) {
      const float x = 2.0f + w * float(cell % columns);
      const float y = 2.0f + h * float(cell / columns % rows);
      for (int half = 0; half < 2; ++half) {
        const glm::vec2 a(x + jitter(rng), y + jitter(rng)), b(x + w, y + jitter(rng)),
            c(x + jitter(rng), y + h), d(x + w, y + h);
        add(half == 0 ? std::array<glm::vec2, 3>{a, b, c} : std::array<glm::vec2, 3>{b, d, c});
        if (rng() % 4 == 0 && corners.size() > 3) add(corners[corners.size() - size_t(back(rng))]);
      }
    }
  }
};

TEST_CASE("batches of several triangles: the bits of a draw a triangle, folds included") {
  // A batch holds the fragments of consecutive small triangles; under a depth test with a depth
  // write, a triangle that meets a pixel its batch holds already moves to a batch of its own.
  // Four scenes: 1,500 overlapping random triangles of every size over a 300 x 200 target, and
  // three piles of 3,000 of at most 6 x 6 pixels on one patch, one of them of boxes at most
  // four pixels wide and one of at most two (nearly every triangle meets the ones before it,
  // some as their batch fills). Under LESS_EQUAL with a depth write, then under ALWAYS adding,
  // with a shader that discards some fragments and reads each fragment's own primitive and
  // facing, one draw gives the bits of a draw for each triangle in turn, for both builds of the
  // batch loops, AoS and SoA.
  const RandomScene random(1500);
  const TinyPile pile(3000), narrow(3000, 3.0f, 6.0f), thin(3000, 1.5f, 7.0f);
  struct Case {
    const ArrayVertexShader& vs;
    const std::vector<std::array<int32_t, 3>>& tris;
    int width, height;
  };
  for (const Case& scene : {Case{random.vs, random.tris, 300, 200},
                            Case{pile.vs, pile.tris, TinyPile::kSize, TinyPile::kSize},
                            Case{narrow.vs, narrow.tris, TinyPile::kSize, TinyPile::kSize},
                            Case{thin.vs, thin.tris, TinyPile::kSize, TinyPile::kSize}}) {
    const int32_t nv = int32_t(scene.vs.clip.size());
    for (bool soa : {false, true}) {
      const PrimitiveShader ps(soa, 0);
      for (VectorIsa isa : {VectorIsa::kBaseline, best_vector_isa()}) {
        for (DepthTest test : {DepthTest::kLessEqual, DepthTest::kAlways}) {
          CAPTURE(scene.width);
          CAPTURE(soa);
          CAPTURE(int(isa));
          CAPTURE(int(test));
          ThreadPool pool(2);
          Renderer r(pool);
          r.set_isa(isa);
          DrawCall call = make_call(scene.vs, ps, scene.tris, nv);
          call.state.cull = CullMode::kNone;
          call.state.depth_test = test;
          call.state.blend = test == DepthTest::kAlways ? BlendMode::kAdd : BlendMode::kReplace;
          Framebuffer one(scene.width, scene.height, glm::vec4(0.1f, 0.2f, 0.3f, 1)), each = one;
          r.draw(call, one);
          const int64_t shaded_one = r.stats().fragments_shaded;
          r.reset_stats();
          for (int32_t k = 0; k < int32_t(scene.tris.size()); ++k) {
            const PrimitiveShader ps_k(soa, k);
            DrawCall single = call;
            single.pixel_shader = &ps_k;
            single.triangles = scene.tris.data() + k;
            single.triangle_count = 1;
            r.draw(single, each);
          }
          CHECK(shaded_one > 2000);
          CHECK(r.stats().fragments_shaded == shaded_one);
          CHECK(same_bits(one, each));
        }
      }
    }
  }
}

TEST_CASE("determinism: the baseline and AVX2 vertex loops give the same outcodes and windows") {
  // The vertex stage's outcodes and window positions (setup.cpp's window_vertices, four lanes a
  // time with AVX2) on hostile clip positions: components on and beside every clip plane (the
  // guard band's included), w at and below kMinClipW, zero and negative, signed zeros, NaN and
  // infinities, and window positions at snapping's rounding ties; 4,003 vertices, so the loop's
  // scalar tail runs too. Any outcode that differs changes which triangles are culled and
  // clipped (the stats), and any window position the image.
  if (best_vector_isa() != VectorIsa::kAvx2)
    MESSAGE("this CPU has no AVX2: both renders take the baseline loop");
  const int W = 256, H = 192;
  const GuardBand g = guard_band(W, H);
  std::mt19937 rng(1977);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), depth(0.0f, 1.0f), val(0.0f, 1.0f);
  std::uniform_int_distribution<int> pick(0, 11), tie(0, 65535);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  auto component = [&](float w, float guard) {  // x or y for this w
    switch (pick(rng)) {
      case 0:
        return guard * w;  // on the guard plane
      case 1:
        return -guard * w;
      case 2:
        return std::nextafter(guard * w, inf);  // beside it
      case 3:
        return std::nextafter(-guard * w, -inf);
      case 4:
        return (float(tie(rng)) + 0.5f) / 32768.0f - 1.0f;  // a snapping tie at w = 1
      case 5:
        return pick(rng) < 6 ? nan : (pick(rng) < 6 ? inf : -inf);
      case 6:
        return -0.0f;
      default:
        return unit(rng) * w;
    }
  };
  ArrayVertexShader vs;
  vs.layout.count = 2;
  for (int v = 0; v < 4003; ++v) {
    float w = 1.0f;
    switch (pick(rng)) {
      case 0:
        w = kMinClipW;
        break;
      case 1:
        w = std::nextafter(kMinClipW, 0.0f);
        break;
      case 2:
        w = 0.0f;
        break;
      case 3:
        w = -0.5f;
        break;
      case 4:
        w = 0.25f + 2.0f * val(rng);
        break;
      default:
        break;  // 1: the ties of case 4 below are ties at w = 1
    }
    float z = depth(rng) * w;
    switch (pick(rng)) {
      case 0:
        z = 0.0f;
        break;
      case 1:
        z = w;
        break;
      case 2:
        z = -0.0f;
        break;
      case 3:
        z = std::nextafter(0.0f, -1.0f);
        break;
      case 4:
        z = std::nextafter(w, inf);
        break;
      default:
        break;
    }
    vs.clip.emplace_back(component(w, g.x), component(w, g.y), z, w);
    vs.values.insert(vs.values.end(), {val(rng), val(rng)});
  }
  std::vector<std::array<int32_t, 3>> tris;
  std::uniform_int_distribution<int32_t> vertex(0, 4002);
  for (int t = 0; t < 6000; ++t) tris.push_back({vertex(rng), vertex(rng), vertex(rng)});
  const VaryingPixelShader ps(2);
  auto render = [&](VectorIsa isa, DrawStats& stats) {
    ThreadPool pool(2);
    Renderer renderer(pool);
    renderer.set_isa(isa);
    Framebuffer fb(W, H, glm::vec4(0, 0, 0, 1));
    DrawCall call = make_call(vs, ps, tris, int32_t(vs.clip.size()));
    call.state.cull = CullMode::kNone;
    call.state.depth_test = DepthTest::kLessEqual;
    call.state.blend = BlendMode::kAdd;
    renderer.draw(call, fb);
    stats = renderer.stats();
    return fb;
  };
  DrawStats base_stats, wide_stats;
  const Framebuffer base = render(VectorIsa::kBaseline, base_stats);
  const Framebuffer wide = render(VectorIsa::kAvx2, wide_stats);
  CHECK(base_stats.triangles_clipped > 1000);  // the planes are reached
  CHECK(base_stats.triangles_rasterized > 1000);
  CHECK(wide_stats.triangles_culled == base_stats.triangles_culled);
  CHECK(wide_stats.triangles_clipped == base_stats.triangles_clipped);
  CHECK(wide_stats.triangles_rasterized == base_stats.triangles_rasterized);
  CHECK(wide_stats.fragments_shaded == base_stats.fragments_shaded);
  CHECK(same_bits(base, wide));
}

namespace {

// Collects draw_tiles' tiles into a framebuffer, counting the calls per tile and the tiles
// handed over as uniform (a clear colour instead of pixels).
class CollectingSink : public TileSink {
 public:
  CollectingSink(Framebuffer& out, std::vector<int>& calls, std::vector<int>* uniform = nullptr)
      : out_(out), calls_(calls), uniform_(uniform) {}
  void tile_done(const TileView& t) const override {
    const size_t tile =
        size_t(t.y0 / kTileSize) * size_t((out_.width + kTileSize - 1) / kTileSize) +
        size_t(t.x0 / kTileSize);
    for (int32_t y = t.y0; y < t.y1; ++y)
      for (int32_t x = t.x0; x < t.x1; ++x) {
        const size_t i = size_t(y - t.y0) * t.stride + size_t(x - t.x0);
        out_.at(x, y) = t.uniform ? t.uniform->color : t.color[i];
        out_.depth[size_t(y) * out_.width + x] = t.uniform ? t.uniform->depth : t.depth[i];
      }
    ++calls_[tile];
    if (uniform_) (*uniform_)[tile] = t.uniform != nullptr;
  }

 private:
  Framebuffer& out_;
  std::vector<int>& calls_;
  std::vector<int>* uniform_;
};

}  // namespace

TEST_CASE("draw_tiles: the same pixels as the draws into a framebuffer, every tile once") {
  // render_scene's two draws (over with LESS_EQUAL, then add with ALWAYS and culling) into a
  // target that is never stored whole; the first call clears each tile to the colour the
  // framebuffer starts with.
  const RandomScene scene;
  const WavySoaShader ps;
  DrawStats st;
  const Framebuffer want = render_scene(scene, ps, 2, best_vector_isa(), &st);
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    Renderer renderer(pool);
    const TargetClear clear{glm::vec4(0.1f, 0.2f, 0.3f, 1), 1.0f};
    DrawCall calls[2];
    calls[0] = make_call(scene.vs, ps, scene.tris, int32_t(scene.vs.clip.size()));
    calls[0].clear_first = &clear;
    calls[0].state.cull = CullMode::kNone;
    calls[0].state.blend = BlendMode::kPremultipliedOver;
    calls[0].state.depth_test = DepthTest::kLessEqual;
    calls[0].triangle_count = 2000;
    calls[1] = calls[0];
    calls[1].clear_first = nullptr;
    calls[1].triangles = scene.tris.data() + 2000;
    calls[1].state.depth_test = DepthTest::kAlways;
    calls[1].state.blend = BlendMode::kAdd;
    calls[1].state.cull = CullMode::kBack;
    Framebuffer got(300, 200, glm::vec4(-7.0f), -7.0f);  // every pixel must be overwritten
    std::vector<int> tile_calls(
        size_t(((300 + kTileSize - 1) / kTileSize) * ((200 + kTileSize - 1) / kTileSize)), 0);
    DrawStats per_call[2];
    renderer.draw_tiles(calls, 2, 300, 200, CollectingSink(got, tile_calls), per_call);
    CHECK(same_bits(got, want));
    for (int n : tile_calls) CHECK(n == 1);
    CHECK(per_call[0].fragments_shaded + per_call[1].fragments_shaded == st.fragments_shaded);
    CHECK(per_call[1].fragments_shaded > 1000);
  }
}

TEST_CASE("draw_tiles: calls without vertices or triangles between others change nothing") {
  // prepare_calls runs every call's vertex chunks in one pool run and every call's setup
  // chunks in the next: an empty call (no vertices, or vertices and no triangles) before,
  // between and after the others must own no chunk of those runs, and the others must still
  // get theirs. Five calls, two of them drawing, against the two drawn one after the other.
  const RandomScene scene;
  const WavySoaShader ps;
  const std::vector<std::array<int32_t, 3>> none;
  const std::vector<std::array<int32_t, 3>> first(scene.tris.begin(), scene.tris.begin() + 2000);
  const std::vector<std::array<int32_t, 3>> second(scene.tris.begin() + 2000, scene.tris.end());
  const int32_t nv = int32_t(scene.vs.clip.size());
  const TargetClear clear{glm::vec4(0.1f, 0.2f, 0.3f, 1), 1.0f};
  for (int threads : {1, 2}) {
    ThreadPool pool(threads);
    Renderer renderer(pool);
    DrawCall calls[5] = {make_call(scene.vs, ps, none, 0), make_call(scene.vs, ps, first, nv),
                         make_call(scene.vs, ps, none, nv), make_call(scene.vs, ps, second, nv),
                         make_call(scene.vs, ps, none, 0)};
    for (DrawCall& c : calls) {
      c.state.cull = CullMode::kNone;
      c.state.depth_test = DepthTest::kLessEqual;
      c.state.blend = BlendMode::kAdd;
    }
    Framebuffer want(300, 200, clear.color, clear.depth);
    renderer.draw(calls[1], want);
    renderer.draw(calls[3], want);
    calls[0].clear_first = &clear;
    Framebuffer got(300, 200, glm::vec4(-7.0f), -7.0f);  // every pixel must be overwritten
    const size_t tiles =
        size_t(((300 + kTileSize - 1) / kTileSize) * ((200 + kTileSize - 1) / kTileSize));
    std::vector<int> tile_calls(tiles, 0);
    DrawStats per_call[5];
    renderer.draw_tiles(calls, 5, 300, 200, CollectingSink(got, tile_calls), per_call);
    CHECK(same_bits(got, want));
    CHECK(per_call[1].fragments_shaded > 1000);
    CHECK(per_call[3].fragments_shaded > 1000);
    CHECK(per_call[0].fragments_shaded + per_call[2].fragments_shaded +
              per_call[4].fragments_shaded ==
          0);
  }
}

namespace {

// calls[0 .. n) drawn by draw_tiles on one thread, the reference the beside tests compare
// with: the pixels (-7 where the sink wrote none), how often the sink got each tile, and each
// call's counters.
struct TilesReference {
  Framebuffer image;
  std::vector<int> tile_calls;
  std::vector<DrawStats> stats;
};

size_t tile_count(int W, int H) {
  return size_t(((W + kTileSize - 1) / kTileSize) * ((H + kTileSize - 1) / kTileSize));
}

TilesReference reference_tiles(const DrawCall* calls, int n, int W, int H,
                               std::span<const TileCommand> program) {
  ThreadPool one(1);
  Renderer reference(one);
  TilesReference r{Framebuffer(W, H, glm::vec4(-7.0f), -7.0f),
                   std::vector<int>(tile_count(W, H), 0), std::vector<DrawStats>(size_t(n))};
  reference.draw_tiles(calls, n, W, H, CollectingSink(r.image, r.tile_calls), r.stats.data(),
                       program);
  return r;
}

}  // namespace

TEST_CASE("draw_tiles: calls completed beside the vertex stage, as the same calls given whole") {
  // Three calls: 0 and 2 given whole, 1 and the copy of it at 3 late (VertexStageBeside): the
  // task gives call 1's vertex shader its vertices and both late calls their counts and
  // triangles, as the frame's highlight draw and its coverage pass get theirs once the
  // projectors are made. Their vertex stage must run after the task and size their scratch from
  // what it set: a second draw with twice the late geometry reuses the first's scratch. The
  // pixels and counts must be those of the four calls given whole, on any pool.
  const RandomScene scene;
  const WavySoaShader ps;
  const int32_t nv = int32_t(scene.vs.clip.size());
  const std::vector<std::array<int32_t, 3>> first(scene.tris.begin(), scene.tris.begin() + 2000);
  const TargetClear clear{glm::vec4(0.1f, 0.2f, 0.3f, 1), 1.0f};
  const TileCommand program[] = {TileCommand::draw(0), TileCommand::draw(1), TileCommand::draw(2),
                                 TileCommand::draw(3)};
  for (const int late_triangles : {1000, 2000}) {
    // The late calls' geometry: triangles [2000, 2000 + late_triangles) of the scene, with
    // their vertices renumbered from 0 in a vertex shader of their own.
    ArrayVertexShader late_vs;
    late_vs.layout = scene.vs.layout;
    std::vector<std::array<int32_t, 3>> late_tris;
    for (int t = 2000; t < 2000 + late_triangles; ++t) {
      std::array<int32_t, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        const int32_t v = scene.tris[size_t(t)][size_t(k)];
        tri[size_t(k)] = int32_t(late_vs.clip.size());
        late_vs.clip.push_back(scene.vs.clip[size_t(v)]);
        for (int j = 0; j < late_vs.layout.count; ++j)
          late_vs.values.push_back(scene.vs.values[size_t(v) * 3 + size_t(j)]);
      }
      late_tris.push_back(tri);
    }
    DrawCall calls[4];
    calls[0] = make_call(scene.vs, ps, first, nv);
    calls[0].clear_first = &clear;
    calls[1] = make_call(late_vs, ps, late_tris, int32_t(late_vs.clip.size()));
    calls[2] = make_call(scene.vs, ps, scene.tris, nv);
    calls[2].triangles = scene.tris.data() + 3000;
    calls[2].triangle_count = 1000;
    for (DrawCall& c : calls) {
      c.state.cull = CullMode::kNone;
      c.state.depth_test = DepthTest::kLessEqual;
    }
    calls[1].state.blend = BlendMode::kAdd;
    calls[2].state.blend = BlendMode::kPremultipliedOver;
    calls[3] = calls[1];
    calls[3].state.blend = BlendMode::kPremultipliedOver;
    calls[3].state.depth_test = DepthTest::kAlways;
    const int W = 300, H = 200;
    const size_t tiles = tile_count(W, H);
    const TilesReference reference = reference_tiles(calls, 4, W, H, program);
    const Framebuffer& want = reference.image;
    const DrawStats* want_stats = reference.stats.data();
    REQUIRE(want_stats[1].fragments_shaded > 1000);
    REQUIRE(want_stats[3].fragments_shaded > 1000);
    for (int threads : {1, 2, 3}) {
      ThreadPool pool(threads, {uint64_t(threads), 20});
      Renderer renderer(pool);
      for (int draw = 0; draw < 2; ++draw) {  // the second reuses the late calls' scratch
        // The late calls as the frame starts them: no geometry, a vertex shader with none yet.
        ArrayVertexShader filled;
        filled.layout = late_vs.layout;
        DrawCall given[4] = {calls[0], calls[1], calls[2], calls[3]};
        for (int c : {1, 3}) {
          given[c].vertex_shader = &filled;
          given[c].vertex_count = 0, given[c].triangle_count = 0, given[c].triangles = nullptr;
        }
        int task_runs = 0;
        auto task = [&] {
          ++task_runs;
          filled.clip = late_vs.clip, filled.values = late_vs.values;
          for (int c : {1, 3}) {
            given[c].vertex_count = calls[c].vertex_count;
            given[c].triangles = calls[c].triangles;
            given[c].triangle_count = calls[c].triangle_count;
          }
        };
        const int32_t late[] = {1, 3};
        VertexStageBeside beside;
        beside.task = task;
        beside.late = late;
        Framebuffer got(W, H, glm::vec4(-7.0f), -7.0f);
        std::vector<int> tile_calls(tiles, 0);
        DrawStats per_call[4];
        renderer.draw_tiles(given, 4, W, H, CollectingSink(got, tile_calls), per_call, program, 1,
                            beside);
        CHECK(task_runs == 1);
        CHECK(same_bits(got, want));
        for (int n : tile_calls) CHECK(n == 1);
        for (int c = 0; c < 4; ++c) {
          CHECK(per_call[c].triangles_in == want_stats[c].triangles_in);
          CHECK(per_call[c].triangles_rasterized == want_stats[c].triangles_rasterized);
          CHECK(per_call[c].fragments_shaded == want_stats[c].fragments_shaded);
        }
      }
    }
  }
}

TEST_CASE("draw_tiles: a small draw's vertices and setup in one run with the task, as in two") {
  // A small draw (VertexStageBeside::fuse_setup: at most 32 chunks of 256 vertices, here two
  // calls of 3,000 vertices, 24 chunks) and a late call: whether its vertex stage and setup
  // share one run with the task, whose setup groups shade the vertex chunks nobody has claimed
  // yet, or run one after the other, the pixels and counts are those of the calls given whole,
  // on any pool and schedule; the fused one opens one run fewer (PoolTrace), so that it is the
  // path taken. A bad vertex index is reported as in two runs, whichever thread meets it.
  const RandomScene scene(1000);
  const WavySoaShader ps;
  const int32_t nv = int32_t(scene.vs.clip.size());
  REQUIRE(nv == 3000);
  const std::vector<std::array<int32_t, 3>> first(scene.tris.begin(), scene.tris.begin() + 600);
  const std::vector<std::array<int32_t, 3>> rest(scene.tris.begin() + 600, scene.tris.end());
  const TargetClear clear{glm::vec4(0.1f, 0.2f, 0.3f, 1), 1.0f};
  const TileCommand program[] = {TileCommand::draw(0), TileCommand::draw(1), TileCommand::draw(2)};
  DrawCall calls[3];
  calls[0] = make_call(scene.vs, ps, first, nv);
  calls[0].clear_first = &clear;
  calls[1] = make_call(scene.vs, ps, rest, nv);  // the late call, once the task has set it
  calls[2] = make_call(scene.vs, ps, rest, nv);
  for (DrawCall& c : calls) {
    c.state.cull = CullMode::kNone;
    c.state.depth_test = DepthTest::kLessEqual;
  }
  calls[1].state.blend = BlendMode::kAdd;
  calls[2].state.blend = BlendMode::kPremultipliedOver;
  const int W = 200, H = 150;
  const size_t tiles = tile_count(W, H);
  const TilesReference reference = reference_tiles(calls, 3, W, H, program);
  const Framebuffer& want = reference.image;
  const DrawStats* want_stats = reference.stats.data();
  REQUIRE(want_stats[0].fragments_shaded > 1000);
  REQUIRE(want_stats[1].fragments_shaded > 1000);
  for (int threads : {2, 3}) {
    for (const int delay : {0, 20}) {
      ThreadPool pool(threads, {uint64_t(threads + delay), delay});
      Renderer renderer(pool);
      int64_t runs[2] = {};
      for (const bool fuse : {true, false}) {
        DrawCall given[3] = {calls[0], calls[1], calls[2]};
        given[1].vertex_count = 0, given[1].triangle_count = 0, given[1].triangles = nullptr;
        int task_runs = 0;
        auto task = [&] {
          ++task_runs;
          given[1].vertex_count = calls[1].vertex_count;
          given[1].triangles = calls[1].triangles;
          given[1].triangle_count = calls[1].triangle_count;
        };
        const int32_t late[] = {1};
        VertexStageBeside beside;
        beside.task = task;
        beside.late = late;
        beside.fuse_setup = fuse;
        PoolTrace trace;
        trace.events.resize(size_t(pool.max_size()));
        pool.set_trace(&trace);
        Framebuffer got(W, H, glm::vec4(-7.0f), -7.0f);
        std::vector<int> tile_calls(tiles, 0);
        DrawStats per_call[3];
        renderer.draw_tiles(given, 3, W, H, CollectingSink(got, tile_calls), per_call, program, 1,
                            beside);
        pool.set_trace(nullptr);
        for (const PoolTrace::Event& e : trace.events[0])
          runs[fuse ? 0 : 1] += e.kind == PoolTrace::Kind::kOpen;
        CHECK(task_runs == 1);
        CHECK(same_bits(got, want));
        for (int n : tile_calls) CHECK(n == 1);
        for (int c = 0; c < 3; ++c) {
          CHECK(per_call[c].triangles_in == want_stats[c].triangles_in);
          CHECK(per_call[c].triangles_rasterized == want_stats[c].triangles_rasterized);
          CHECK(per_call[c].fragments_shaded == want_stats[c].fragments_shaded);
        }
        // A bad index in call 2 (triangle 250) and in call 0 (triangle 500): call 0's is named.
        std::vector<std::array<int32_t, 3>> bad0 = first, bad2 = rest;
        bad0[500][1] = nv + 5;
        bad2[250][2] = -1;
        DrawCall broken[3] = {given[0], given[1], given[2]};
        broken[0].triangles = bad0.data();
        broken[2].triangles = bad2.data();
        auto noop = [] {};
        VertexStageBeside beside_broken;
        beside_broken.task = noop;
        beside_broken.late = late;
        beside_broken.fuse_setup = fuse;
        try {
          renderer.draw_tiles(broken, 3, W, H, CollectingSink(got, tile_calls), nullptr, program, 1,
                              beside_broken);
          FAIL("no error");
        } catch (const std::out_of_range& e) {
          CHECK(std::string(e.what()) ==
                "glint::raster::Renderer::draw: triangle 500 has vertex index 3005 out of range");
        }
      }
      CHECK(runs[0] + 1 == runs[1]);
    }
  }
}

TEST_CASE("draw_tiles: a tile no triangle reaches is handed over as the clear, not drawn") {
  // The random scene's small triangles left of x = 0.2 (NDC, pixel 180) in the first call,
  // right of x = 0.75 (pixel 262) in the second: they reach the three left columns of tiles
  // (first call) and the last one (second); the fourth column must come as uniform tiles of
  // the clear, and the image must still be that of the draws into a cleared framebuffer.
  const RandomScene scene;
  std::vector<std::array<int32_t, 3>> left, right;
  for (size_t t = 0; t < scene.tris.size(); ++t) {
    float lo = 2, hi = -2;
    for (int32_t v : scene.tris[t]) {
      const glm::vec4 p = scene.vs.clip[size_t(v)];
      lo = std::min(lo, p.x / p.w), hi = std::max(hi, p.x / p.w);
    }
    if (hi < 0.2f) left.push_back(scene.tris[t]);
    if (lo > 0.75f) right.push_back(scene.tris[t]);
  }
  REQUIRE(left.size() > 200);
  REQUIRE(right.size() > 50);
  const WavySoaShader ps;
  const TargetClear clear{glm::vec4(0.1f, 0.2f, 0.3f, 1), 1.0f};
  for (int threads : {1, 2}) {
    ThreadPool pool(threads);
    Renderer renderer(pool);
    DrawCall calls[2];
    calls[0] = make_call(scene.vs, ps, left, int32_t(scene.vs.clip.size()));
    calls[0].state.cull = CullMode::kNone;
    calls[0].state.depth_test = DepthTest::kLessEqual;
    calls[1] = make_call(scene.vs, ps, right, int32_t(scene.vs.clip.size()));
    calls[1].state.cull = CullMode::kNone;
    calls[1].state.depth_test = DepthTest::kLessEqual;
    calls[1].state.blend = BlendMode::kAdd;
    Framebuffer want(300, 200, clear.color, clear.depth);
    renderer.draw(calls[0], want);
    renderer.draw(calls[1], want);
    calls[0].clear_first = &clear;
    Framebuffer got(300, 200, glm::vec4(-7.0f), -7.0f);  // every pixel must be overwritten
    const size_t tiles =
        size_t(((300 + kTileSize - 1) / kTileSize) * ((200 + kTileSize - 1) / kTileSize));
    std::vector<int> tile_calls(tiles, 0), uniform(tiles, 0);
    renderer.draw_tiles(calls, 2, 300, 200, CollectingSink(got, tile_calls, &uniform));
    CHECK(same_bits(got, want));
    for (int n : tile_calls) CHECK(n == 1);
    int drawn_by_column[5] = {};
    for (size_t t = 0; t < tiles; ++t) drawn_by_column[t % 5] += uniform[t] == 0;
    CHECK(drawn_by_column[0] > 0);
    CHECK(drawn_by_column[2] > 0);
    CHECK(drawn_by_column[3] == 0);
    CHECK(drawn_by_column[4] > 0);
  }
}

namespace {

// Collects every target of draw_tiles' tiles (all of them drawn) into framebuffers.
class TargetsSink : public TileSink {
 public:
  explicit TargetsSink(std::vector<Framebuffer>& out) : out_(out) {}
  void tile_done(const TileView& t) const override {
    REQUIRE(t.uniform == nullptr);
    REQUIRE(t.target_count == int(out_.size()));
    for (int32_t y = t.y0; y < t.y1; ++y)
      for (int32_t x = t.x0; x < t.x1; ++x) {
        const size_t i = size_t(y - t.y0) * t.stride + size_t(x - t.x0);
        for (size_t k = 0; k < out_.size(); ++k) {
          out_[k].at(x, y) = t.targets[k][i];
          out_[k].depth[size_t(y) * out_[k].width + x] = t.depth[i];
        }
      }
  }

 private:
  std::vector<Framebuffer>& out_;
};

}  // namespace

TEST_CASE("draw_tiles: a tile program over three targets, as the same steps on framebuffers") {
  // Target 0: the first 2000 triangles, clearing first, with a depth test and depth writes.
  // Target 1: cleared to grey, then the rest added over target 0's depth (LESS_EQUAL, no
  // depth write). Target 2: cleared to zero, every triangle drawn with ALWAYS, then the
  // per-channel maximum with target 1. The same steps on framebuffers that each start from
  // target 0's depth must give the same bits, on any pool.
  const RandomScene scene;
  const WavySoaShader ps;
  const int32_t nv = int32_t(scene.vs.clip.size());
  const TargetClear clear{glm::vec4(0.1f, 0.2f, 0.3f, 1), 1.0f};
  DrawCall calls[3];
  calls[0] = make_call(scene.vs, ps, scene.tris, nv);
  calls[0].state.cull = CullMode::kNone;
  calls[0].state.depth_test = DepthTest::kLessEqual;
  calls[0].triangle_count = 2000;
  calls[1] = calls[0];
  calls[1].triangles = scene.tris.data() + 2000;
  calls[1].triangle_count = int32_t(scene.tris.size()) - 2000;
  calls[1].state.depth_write = false;
  calls[1].state.blend = BlendMode::kAdd;
  calls[2] = make_call(scene.vs, ps, scene.tris, nv);
  calls[2].state.cull = CullMode::kNone;
  calls[2].state.depth_test = DepthTest::kAlways;
  calls[2].state.depth_write = false;
  const glm::vec4 grey(0.5f);
  const TileCommand program[] = {TileCommand::draw(0, 0), TileCommand::clear(1, grey),
                                 TileCommand::draw(1, 1), TileCommand::clear(2, glm::vec4(0)),
                                 TileCommand::draw(2, 2), TileCommand::max(2, 1)};
  ThreadPool one(1);
  Renderer reference(one);
  std::vector<Framebuffer> want(3, Framebuffer(300, 200, clear.color, clear.depth));
  reference.draw(calls[0], want[0]);
  want[1] = Framebuffer(300, 200, grey), want[1].depth = want[0].depth;
  reference.draw(calls[1], want[1]);
  want[2] = Framebuffer(300, 200, glm::vec4(0)), want[2].depth = want[0].depth;
  reference.draw(calls[2], want[2]);
  for (size_t i = 0; i < want[2].color.size(); ++i)
    want[2].color[i] = glm::max(want[2].color[i], want[1].color[i]);
  want[1].depth = want[2].depth = want[0].depth;  // the shared depth, for the comparison
  int64_t differs_from_clear = 0;
  for (size_t i = 0; i < want[2].color.size(); ++i) differs_from_clear += want[2].color[i] != grey;
  CHECK(differs_from_clear > 1000);  // the maximum is not just target 1
  calls[0].clear_first = &clear;
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    Renderer renderer(pool);
    std::vector<Framebuffer> got(3, Framebuffer(300, 200, glm::vec4(-7.0f), -7.0f));
    DrawStats per_call[3];
    renderer.draw_tiles(calls, 3, 300, 200, TargetsSink(got), per_call, program);
    for (int k = 0; k < 3; ++k) CHECK(same_bits(got[size_t(k)], want[size_t(k)]));
    CHECK(per_call[1].fragments_shaded > 1000);
  }
}

namespace {

// Collects draw_tiles' views of tile groups (g x g tiles) into a framebuffer of target 0,
// checking that each is one whole group and counting the views and the uniform ones.
class GroupSink : public TileSink {
 public:
  GroupSink(Framebuffer& out, int group, std::vector<int>& views, int& uniform)
      : out_(out), group_(group), views_(views), uniform_(uniform) {}
  void tile_done(const TileView& t) const override {
    const int edge = group_ * kTileSize;
    REQUIRE(t.x0 % edge == 0);
    REQUIRE(t.y0 % edge == 0);
    REQUIRE(t.x1 == std::min(t.x0 + edge, out_.width));
    REQUIRE(t.y1 == std::min(t.y0 + edge, out_.height));
    for (int32_t y = t.y0; y < t.y1; ++y)
      for (int32_t x = t.x0; x < t.x1; ++x) {
        const size_t i = size_t(y - t.y0) * t.stride + size_t(x - t.x0);
        out_.at(x, y) = t.uniform ? t.uniform->color : t.color[i];
        out_.depth[size_t(y) * out_.width + x] = t.uniform ? t.uniform->depth : t.depth[i];
      }
    const int groups_x = (out_.width + edge - 1) / edge;
    ++views_[size_t(t.y0 / edge) * size_t(groups_x) + size_t(t.x0 / edge)];
    if (t.uniform) ++uniform_;
  }

 private:
  Framebuffer& out_;
  int group_;
  std::vector<int>& views_;
  int& uniform_;
};

}  // namespace

TEST_CASE("draw_tiles: tile groups, one view per group of g x g tiles, the same pixels") {
  // The supersampled frame's road (render/render_frame.cpp: g = the scene's samples): every group
  // whole by one thread, in a group-sized buffer. Triangles in the left half only, so that
  // the one-target frame hands groups no triangle reaches over as the clear.
  const RandomScene scene;
  const WavySoaShader ps;
  std::vector<std::array<int32_t, 3>> left;
  for (const auto& t : scene.tris) {
    bool inside = true;
    for (int32_t v : t)
      inside = inside && scene.vs.clip[size_t(v)].x < -0.2f * scene.vs.clip[size_t(v)].w;
    if (inside) left.push_back(t);
  }
  REQUIRE(left.size() > 100);
  const TargetClear clear{glm::vec4(0.1f, 0.2f, 0.3f, 1), 1.0f};
  DrawCall call = make_call(scene.vs, ps, left, int32_t(scene.vs.clip.size()));
  call.state.cull = CullMode::kNone;
  call.state.depth_test = DepthTest::kLessEqual;
  const int W = 700, H = 450;
  ThreadPool one(1);
  Renderer reference(one);
  Framebuffer want(W, H, clear.color, clear.depth);
  reference.draw(call, want);
  call.clear_first = &clear;
  for (int group : {2, 3, 5}) {
    for (int threads : {1, 3}) {
      ThreadPool pool(threads);
      Renderer renderer(pool);
      Framebuffer got(W, H, glm::vec4(-7.0f), -7.0f);
      const int edge = group * kTileSize;
      std::vector<int> views(size_t(((W + edge - 1) / edge) * ((H + edge - 1) / edge)), 0);
      int uniform = 0;
      renderer.draw_tiles(&call, 1, W, H, GroupSink(got, group, views, uniform), nullptr, {},
                          group);
      CHECK(same_bits(got, want));
      for (int n : views) CHECK(n == 1);
      CHECK(uniform > 0);
      CHECK(uniform < int(views.size()));
    }
  }
}
