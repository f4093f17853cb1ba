// src/raster/setup.h -- triangle setup: primitive assembly, clipping in homogeneous clip
// space, viewport transform, snapping to 16.8, culling. Internal to the raster module.
//
// Input: the vertex stage's SoA output (clip positions, varyings) and its per-vertex window
// data (PostVertices). Output: SetupTriangles in submission order, each ready for the
// rasterizer: snapped, oriented so that twice its signed area (in window space, y down) is
// positive, with its bounding box clamped to the target. Setup does not bin or rasterize.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "glint/core/vector_isa.h"
#include "glint/raster/fixed_point.h"
#include "glint/raster/pipeline.h"

namespace glint::raster::detail {

// Outcode bits: which clip planes a vertex is outside of.
enum : uint8_t {
  kOutNear = 1,    // z < 0
  kOutFar = 2,     // z > w
  kOutW = 4,       // w < kMinClipW
  kOutLeft = 8,    // x < -G_x w
  kOutRight = 16,  // x > G_x w
  kOutTop = 32,    // y > G_y w (NDC y up: the top of the screen)
  kOutBottom = 64  // y < -G_y w
};

// Per-vertex window-space data, SoA, [vertex_count] each; valid where outcode == 0.
struct PostVertices {
  std::vector<int32_t> X, Y;  // snapped 16.8 window position
  std::vector<float> z;       // z / w in [0, 1]
  std::vector<float> inv_w;   // 1 / w
  std::vector<uint8_t> outcode;
  void resize(size_t n) {
    X.resize(n), Y.resize(n), z.resize(n), inv_w.resize(n), outcode.resize(n);
  }
};

// A small triangle: its vertices span at most kSmallSpan pixels on each axis, so that every
// edge value the rasterizer's int32 lanes compute near its box fits them (coverage.cpp's
// small_box_fits has the bound). Setup tells, from the box it computes anyway.
inline constexpr int32_t kSmallSpan = 48;

// A triangle ready to rasterize. Its constructor leaves the fields unset on purpose: setup
// appends records in place and writes every field (a zeroing constructor cost a rep stos of
// the whole record per triangle).
struct SetupTriangle {
  SetupTriangle() {}    // NOLINT: deliberately not "= default" (that would zero on emplace_back)
  int32_t X[3], Y[3];   // snapped 16.8 window positions, area2 > 0
  int64_t area2;        // twice the signed area in 16.16 units (y down)
  float z[3];           // z / w
  float inv_w[3];       // 1 / w
  const float* var[3];  // [layout.count] varyings of each vertex
  const float* flat;    // [layout.count] varyings of the provoking vertex
  int32_t bbox[4];      // inclusive pixel bounds x0, y0, x1, y1, inside the target
  int32_t primitive;    // index in the draw's triangle list
  bool front_facing;
  bool small;  // both spans of X and Y at most kSmallSpan pixels
};

// One setup chunk's output. Clipped triangles' new vertices keep their varyings here.
// Cache-line aligned: the chunks of a draw lie side by side in one array and the pool's
// threads set up neighbouring chunks at once, each growing its own vectors (their end
// pointers are written a triangle); unaligned, two chunks shared a line.
struct alignas(64) SetupChunk {
  std::vector<SetupTriangle> triangles;
  std::vector<float> clip_varyings;  // [n * kMaxVaryings]
  // (triangle * 3 + corner, offset in clip_varyings): patched into SetupTriangle::var once
  // the chunk is complete, because clip_varyings may reallocate while it grows.
  std::vector<std::pair<int64_t, int64_t>> fixups;
  int64_t culled = 0, clipped = 0;
};

struct SetupContext {
  int width = 0, height = 0;
  GuardBand guard;
  PipelineState state;
  VaryingLayout layout;
  int32_t vertex_count = 0;         // the draw's; setup_triangles checks each index against it
  const glm::vec4* clip = nullptr;  // [vertex_count]
  const float* varyings = nullptr;  // [vertex_count * layout.count] (VertexShader's rows)
  const PostVertices* post = nullptr;
};

// Window position, snapped, of a clip-space point inside the guard band (w >= kMinClipW).
// The float operations, in this order: inv_w = 1 / w; x_w = (x inv_w * 0.5 + 0.5) width;
// y_w = (0.5 - y inv_w * 0.5) height; X = round_even(x_w * 256), clamped to +-kMaxFixed.
void to_window(const glm::vec4& clip, int width, int height, int32_t& X, int32_t& Y, float& z,
               float& inv_w);

uint8_t outcode(const glm::vec4& clip, GuardBand guard);

// outcode, and to_window where it is 0, of vertices [begin, end) of `clip` into `post`: the
// vertex stage's loop, beside the two so that they are inlined into it (the 128 x 128
// sphere's vertex stage 3 % faster than with a call each per vertex). With kAvx2, four
// vertices a time, the same outcodes and, where the outcode is 0, the same window data; where
// it is not, the window data is left unspecified (the baseline leaves it untouched).
void window_vertices(const glm::vec4* clip, int64_t begin, int64_t end, GuardBand guard, int width,
                     int height, PostVertices& post, VectorIsa isa = VectorIsa::kBaseline);

// Sets up triangles [begin, end) of the draw into `out` (cleared first). A triangle's vertex
// index outside [0, vertex_count) throws std::out_of_range naming the triangle and the index
// (the first in [begin, end) and in corner order), before anything reads that vertex.
void setup_triangles(const SetupContext& ctx, const std::array<int32_t, 3>* triangles,
                     int32_t begin, int32_t end, SetupChunk& out);

}  // namespace glint::raster::detail
