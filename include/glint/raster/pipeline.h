// glint/raster/pipeline.h -- the emulated GPU: vertex stage, clipping, rasterization,
// interpolation, depth test, pixel stage, output merge.
//
// This header is the contract between the raster module and everything that draws
// (shading/, highlight/, render/): the shader interfaces and the data between the stages,
// the pipeline state, the draw call, the framebuffer and the tile program. What runs it is
// raster/renderer.h (Renderer, renderer.cpp), whose stages live in src/raster/, split as
// llvmpipe splits them: setup (setup.cpp: assembly, clipping, viewport, snapping, culling),
// binning (binning.cpp: tiles), rasterization (coverage.cpp: edge functions, fill rule,
// coverage scans), and the fragment batch (fragment_batch.cpp: interpolation, depth, shading,
// merge).
//
// Conventions (fixed; golden images depend on them)
//  - Clip space is Direct3D/Vulkan style: visible where -w <= x, y <= w and 0 <= z <= w.
//  - Window space: x right, y down, pixel (0,0) top-left, pixel centres at (i + 0.5, j + 0.5).
//    NDC y = +1 maps to the top row.
//  - Positions snap to 16.8 fixed point (raster/fixed_point.h), round to nearest even.
//  - Front faces are counter-clockwise as seen by the viewer (OpenGL's default); culling is
//    decided from the snapped positions.
//  - Fill rule: Direct3D 11 top-left. A pixel centre on an edge shared by two triangles is
//    drawn by exactly one of them.
//  - Depth is z/w, interpolated linearly in screen space, clamped to [0, 1], stored as
//    float32, cleared to 1. The depth test runs before the pixel shader; that is exact (the
//    shader cannot write depth, and a discarded fragment writes nothing), see
//    src/raster/fragment_batch.cpp.
//  - A triangle with a NaN or infinite clip-space coordinate is dropped (never drawn).
//  - Varyings are interpolated perspective-correctly at pixel centres unless declared
//    no-perspective (linear in screen space) or flat (the provoking vertex: the first vertex
//    of the triangle as given in the index list).
//  - Within a draw, and across draws, every pixel sees its primitives in submission order,
//    whatever the thread count: the screen is cut into tiles (raster/fixed_point.h), every
//    tile is shaded whole by one thread, its primitives in order. Output is bit-identical
//    for any ThreadPool size.
//
// What it does not do: it knows nothing of meshes, lights or materials. Shaders are small
// const interfaces called on batches (no virtual call per pixel).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "glint/core/vector_isa.h"

namespace glint::raster {

inline constexpr int kMaxVaryings = 16;
// Fragments handed to a pixel shader per call (at most).
inline constexpr int kFragmentBatch = 64;

enum class Interpolation : uint8_t { kPerspective, kNoPerspective, kFlat };

struct VaryingLayout {
  int count = 0;                                    // 0..kMaxVaryings
  std::array<Interpolation, kMaxVaryings> modes{};  // modes[k] for varying k < count
};

// Vertex stage. shade_vertices is called concurrently on disjoint ranges and must be const
// and free of side effects.
class VertexShader {
 public:
  virtual ~VertexShader() = default;
  virtual VaryingLayout varyings() const = 0;
  // For every vertex i in [begin, end) of the draw's vertex buffer write
  //   clip[i - begin]                              the clip-space position,
  //   varyings[(i - begin) * count + k]            varying k < count = varyings().count
  // (packed: a vertex's varyings follow the one before's, so that the three of a Phong pass
  // take 12 bytes a vertex, not a 64-byte line; setup and the fragment batches read them
  // through pointers, and a frame's 2 threads hand them from one core to the other).
  virtual void shade_vertices(int32_t begin, int32_t end, glm::vec4* clip,
                              float* varyings) const = 0;
};

// Up to kFragmentBatch fragments of one draw, all inside one tile, of one primitive or of
// several (in submission order; which share a batch is not part of the contract).
struct FragmentBatch {
  int count = 0;
  const int32_t* x = nullptr;       // [count] pixel column in the render target
  const int32_t* y = nullptr;       // [count] pixel row in the render target
  const float* depth = nullptr;     // [count] interpolated z/w, in [0, 1]
  const float* varyings = nullptr;  // [count * kMaxVaryings]: varyings[i * kMaxVaryings + k]
  // The same values transposed, for shaders that work on several fragments at once:
  // varyings_soa[k * kFragmentBatch + i]. Only for a shader whose varying_storage() is kSoA;
  // then `varyings` is nullptr (and otherwise this is). Entries i in [count, kFragmentBatch)
  // exist (readable, so a shader may load whole groups of lanes) but hold unspecified values.
  const float* varyings_soa = nullptr;
  const int32_t* primitive = nullptr;     // [count] the triangle's index in the draw's list
  const uint8_t* front_facing = nullptr;  // [count] 1 where the triangle faces the viewer
  // The rasterizer's instruction set (Renderer::isa); a shader with lane kernels may follow
  // it, so that Renderer::set_isa(kBaseline) reaches the whole pixel stage.
  VectorIsa isa = VectorIsa::kBaseline;
};

// How the rasterizer hands varyings to a pixel shader: FragmentBatch::varyings (kAoS, the
// default) or FragmentBatch::varyings_soa (kSoA). Asked once per draw.
enum class VaryingStorage : uint8_t { kAoS, kSoA };

// Pixel stage. shade_pixels is called concurrently for different tiles and must be const.
// Fragment i's outputs must depend on fragment i's inputs only: which fragments share a batch
// is not part of the contract (it differs between Renderer::isa() settings, which drop
// occluded fragments at different points and batch small triangles together or not), so a
// shader that mixed lanes, or read one fragment's primitive or flat varyings for another's,
// would not give the same image on every CPU.
class PixelShader {
 public:
  virtual ~PixelShader() = default;
  virtual VaryingStorage varying_storage() const { return VaryingStorage::kAoS; }
  // Writes color[i] (linear RGBA; premultiplied when the blend mode is kPremultipliedOver)
  // and keep[i] (0 discards the fragment: no depth or colour write) for i < in.count.
  virtual void shade_pixels(const FragmentBatch& in, glm::vec4* color, uint8_t* keep) const = 0;
};

enum class CullMode : uint8_t { kNone, kBack, kFront };
enum class FrontFace : uint8_t { kCounterClockwise, kClockwise };
enum class DepthTest : uint8_t { kLess, kLessEqual, kEqual, kAlways };
// kReplace: dst = src. kAdd: dst += src. kPremultipliedOver: dst = src + (1 - src.a) * dst.
enum class BlendMode : uint8_t { kReplace, kAdd, kPremultipliedOver };

struct PipelineState {
  CullMode cull = CullMode::kBack;
  FrontFace front_face = FrontFace::kCounterClockwise;
  DepthTest depth_test = DepthTest::kLess;
  bool depth_write = true;
  BlendMode blend = BlendMode::kReplace;
};

// Values a draw may clear its target to first (DrawCall::clear_first).
struct TargetClear {
  glm::vec4 color{0.0f};
  float depth = 1.0f;
};

struct DrawCall {
  const VertexShader* vertex_shader = nullptr;
  const PixelShader* pixel_shader = nullptr;
  int32_t vertex_count = 0;
  const std::array<int32_t, 3>* triangles = nullptr;  // [triangle_count] indices < vertex_count
  int32_t triangle_count = 0;
  PipelineState state;
  // When set, every pixel of the target is first set to these values: the same result as
  // Renderer::clear followed by the draw, but each tile is cleared by the thread that then
  // draws it, while it is in cache, instead of in a pass of its own over the whole target.
  const TargetClear* clear_first = nullptr;
};

// A float32 RGBA colour target with a float32 depth buffer, row-major from the top-left.
struct Framebuffer {
  int width = 0, height = 0;
  std::vector<glm::vec4> color;  // [height * width]
  std::vector<float> depth;      // [height * width]

  Framebuffer() = default;
  Framebuffer(int w, int h, glm::vec4 clear_color = glm::vec4(0), float clear_depth = 1.0f)
      : width(w), height(h), color(size_t(w) * h, clear_color), depth(size_t(w) * h, clear_depth) {}
  glm::vec4& at(int x, int y) { return color[size_t(y) * width + x]; }
  const glm::vec4& at(int x, int y) const { return color[size_t(y) * width + x]; }
};

// Colour targets a tile program may address (TileCommand::target): target 0, the draw's
// colour, and up to kMaxTileTargets - 1 more (a frame's AOVs). Each is a tile-sized buffer
// (64 KiB) on the stack of the thread that draws the tile.
inline constexpr int kMaxTileTargets = 6;

// The largest tile group of Renderer::draw_tiles: g x g tiles, for g x g samples per pixel
// (a scene's "samples", 1 .. 8).
inline constexpr int kMaxTileGroup = 8;

// One step of the program Renderer::draw_tiles runs on every tile, in order: the contract
// between the frame's set-up (which calls exist, what each tile does with them) and the
// rasterizer (which runs it on every tile from the calls' bins). Every target of a tile
// shares one depth buffer, which calls[0].clear_first clears and only draws write.
struct TileCommand {
  enum class Op : uint8_t {
    kDraw,   // calls[call] into colour target `target`, against the tile's depth
    kClear,  // colour target `target` set to `color`
    kMax,    // target = glm::max(target, source), channel by channel
  };
  Op op = Op::kDraw;
  int32_t call = 0;       // kDraw
  int32_t target = 0;     // in [0, kMaxTileTargets)
  int32_t source = 0;     // kMax
  glm::vec4 color{0.0f};  // kClear

  static TileCommand draw(int32_t call, int32_t target = 0) {
    TileCommand c;
    c.op = Op::kDraw, c.call = call, c.target = target;
    return c;
  }
  static TileCommand clear(int32_t target, glm::vec4 color) {
    TileCommand c;
    c.op = Op::kClear, c.target = target, c.color = color;
    return c;
  }
  static TileCommand max(int32_t target, int32_t source) {
    TileCommand c;
    c.op = Op::kMax, c.target = target, c.source = source;
    return c;
  }
};

// A tile of the target after the program of Renderer::draw_tiles: pixels [x0, x1) x
// [y0, y1), pixel (x, y) of colour target k at targets[k][(y - y0) * stride + (x - x0)] (and
// the same in depth, shared by every target); color is targets[0]. A frame of one target
// (target_count 1) draws no tile that no call's triangle reaches: `uniform` is then the clear
// every pixel of it holds (colour and depth), and color, targets and depth are null. With
// tile groups (draw_tiles' `group` g > 1) the view is a whole group: g x g tiles, g *
// kTileSize pixels a side (cut at the target's right and bottom edges).
struct TileView {
  int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  const glm::vec4* color = nullptr;
  const float* depth = nullptr;
  size_t stride = 0;
  const TargetClear* uniform = nullptr;
  std::array<const glm::vec4*, kMaxTileTargets> targets{};  // [target_count]
  int target_count = 1;
};

// Receives the tiles of Renderer::draw_tiles. tile_done is called once per tile, concurrently
// for different tiles (from the thread that drew it), and must be const.
class TileSink {
 public:
  virtual ~TileSink() = default;
  virtual void tile_done(const TileView& tile) const = 0;
};

}  // namespace glint::raster
