// Bit-identical output for any thread count.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>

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

}  // namespace

TEST_CASE("determinism: thousands of random triangles, thread counts 1, 2, 3, 8") {
  std::mt19937 rng(2006);
  std::uniform_real_distribution<float> pos(-1.3f, 1.3f), depth(-0.2f, 1.1f), wv(0.3f, 3.0f),
      val(0.0f, 1.0f), size(0.005f, 0.3f);
  ArrayVertexShader vs;
  vs.layout.count = 3;
  vs.layout.modes[0] = Interpolation::kPerspective;
  vs.layout.modes[1] = Interpolation::kNoPerspective;
  vs.layout.modes[2] = Interpolation::kFlat;
  std::vector<std::array<int32_t, 3>> tris;
  for (int t = 0; t < 4000; ++t) {
    const float cx = pos(rng), cy = pos(rng), s = t % 50 == 0 ? 3.0f : size(rng);
    for (int k = 0; k < 3; ++k) {
      const float w = wv(rng);
      vs.clip.push_back(
          glm::vec4((cx + s * pos(rng)) * w, (cy + s * pos(rng)) * w, depth(rng) * w, w));
      vs.values.insert(vs.values.end(), {val(rng), val(rng), val(rng)});
    }
    tris.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  WavyShader ps;
  std::vector<Framebuffer> results;
  std::vector<DrawStats> stats;
  for (int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    Renderer renderer(pool);
    Framebuffer fb(300, 200, glm::vec4(0.1f, 0.2f, 0.3f, 1));
    DrawCall call = make_call(vs, ps, tris, int32_t(vs.clip.size()));
    call.state.cull = CullMode::kNone;
    call.state.blend = BlendMode::kPremultipliedOver;  // order-dependent
    call.state.depth_test = DepthTest::kLessEqual;
    // Two draws: the second half of the triangles with another state, reusing scratch.
    call.triangle_count = 2000;
    renderer.draw(call, fb);
    call.triangles = tris.data() + 2000;
    call.state.depth_test = DepthTest::kAlways;
    call.state.blend = BlendMode::kAdd;
    call.state.cull = CullMode::kBack;
    renderer.draw(call, fb);
    results.push_back(std::move(fb));
    stats.push_back(renderer.stats());
  }
  CHECK(stats[0].triangles_clipped > 10);
  CHECK(stats[0].fragments_shaded > 10000);
  for (size_t i = 1; i < results.size(); ++i) {
    CHECK(std::memcmp(results[i].color.data(), results[0].color.data(),
                      results[0].color.size() * sizeof(glm::vec4)) == 0);
    CHECK(std::memcmp(results[i].depth.data(), results[0].depth.data(),
                      results[0].depth.size() * sizeof(float)) == 0);
    CHECK(stats[i].fragments_shaded == stats[0].fragments_shaded);
    CHECK(stats[i].triangles_rasterized == stats[0].triangles_rasterized);
  }
}
