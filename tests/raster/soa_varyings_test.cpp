// The SoA varying path (PixelShader::varying_storage() == kSoA): FragmentBatch::varyings_soa
// holds exactly the values the AoS path gives, for every interpolation mode, and the AoS
// pointer is null there (and the SoA one null on the AoS path).
#include <doctest/doctest.h>

#include <cstring>
#include <random>

#include "test_shaders.h"

using namespace glint;
using namespace glint::raster;
using namespace glint::raster::test;

namespace {

// Writes varyings 0..3 from the SoA view as RGBA; counts batches that had the wrong pointers.
class SoaVaryingPixelShader : public PixelShader {
 public:
  VaryingStorage varying_storage() const override { return VaryingStorage::kSoA; }
  void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
    if (in.varyings != nullptr || in.varyings_soa == nullptr) {
      for (int i = 0; i < in.count; ++i) keep[i] = 0;
      return;
    }
    for (int i = 0; i < in.count; ++i) {
      for (int k = 0; k < 4; ++k) color[i][k] = in.varyings_soa[k * kFragmentBatch + i];
      keep[i] = 1;
    }
  }
};

class AosNullCheckShader : public VaryingPixelShader {
 public:
  AosNullCheckShader() : VaryingPixelShader(4) {}
  void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const override {
    VaryingPixelShader::shade_pixels(in, color, keep);
    if (in.varyings_soa != nullptr)
      for (int i = 0; i < in.count; ++i) keep[i] = 0;
  }
};

}  // namespace

TEST_CASE("soa varyings: bit-identical to the AoS path for perspective, no-perspective, flat") {
  constexpr int kW = 200, kH = 150;
  ArrayVertexShader vs;
  vs.layout.count = 4;
  vs.layout.modes[0] = Interpolation::kPerspective;
  vs.layout.modes[1] = Interpolation::kNoPerspective;
  vs.layout.modes[2] = Interpolation::kFlat;
  vs.layout.modes[3] = Interpolation::kPerspective;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-20.0f, 220.0f), depth(0.0f, 1.0f), w(0.5f, 4.0f),
      val(-3.0f, 3.0f);
  std::vector<std::array<int32_t, 3>> tris;
  for (int t = 0; t < 60; ++t) {
    std::array<int32_t, 3> tri;
    for (int i = 0; i < 3; ++i)
      tri[i] = vs.add_window(pos(rng), pos(rng), depth(rng), kW, kH, w(rng),
                             {val(rng), val(rng), val(rng), i == 0 ? 1.0f : val(rng)});
    tris.push_back(tri);
  }
  ThreadPool pool(2);
  Renderer renderer(pool);
  AosNullCheckShader aos;
  SoaVaryingPixelShader soa;
  Framebuffer a(kW, kH, glm::vec4(-7)), b(kW, kH, glm::vec4(-7));
  DrawCall call = make_call(vs, aos, tris, int32_t(vs.clip.size()));
  call.state.cull = CullMode::kNone;
  renderer.draw(call, a);
  call.pixel_shader = &soa;
  renderer.draw(call, b);
  int drawn = 0;
  for (size_t p = 0; p < a.color.size(); ++p) drawn += a.color[p].x != -7.0f;
  CHECK(drawn > 5000);  // the test covers many batches, full and partial
  CHECK(std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0);
  CHECK(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0);
}
