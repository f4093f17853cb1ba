// The frame: FrameRenderer::render from top to bottom -- set-up, projectors, the draws and
// their tile program, drawing tile by tile (each tile resolved and packed into the image).
#include "glint/render/render_frame.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "glint/core/error.h"
#include "glint/core/stopwatch.h"
#include "glint/highlight/projector.h"
#include "glint/highlight/projector_set.h"
#include "glint/highlight/restriction.h"
#include "glint/image/row_stores.h"
#include "glint/raster/fixed_point.h"
#include "glint/render/camera.h"
#include "glint/render/frame_inputs.h"
#include "glint/shading/highlight_shaders.h"
#include "glint/shading/surface_shaders.h"
#include "render/frame_stages.h"

namespace glint::render {

namespace {

using Clock = std::chrono::steady_clock;

// The largest mesh whose specular-point search may run beside the base draw's vertex stage
// (render): up to the raster's fused vertex-and-setup run's size (raster/renderer.cpp's
// kMaxFusedVertexChunks, 32 chunks of 256 vertices). A larger mesh's search is worth its pool.
constexpr int32_t kSearchBesideVertices = 8192;

}  // namespace

struct FrameRenderer::Buffers {
  // The frame's specular points, one list per highlight light, and the pool of one thread the
  // projectors are made on beside the base draw's vertex stage (render: the draws' pool is in
  // that run).
  std::vector<std::vector<highlight::SpecularPoint>> points;
  ThreadPool serial{1};
  // The last frame's point count (render: where its search runs; SIZE_MAX before the first).
  size_t last_points = SIZE_MAX;
  highlight::RestrictionWorkspaces walks;
  // Where the highlight texture can paint (made once, from the prepared scene's texture).
  std::optional<shading::HighlightTextureSupport> support;
  // The highlight draw (collect_highlight_geometry): #V scratch (vertex slots; each vertex's
  // eq. 9 (u, v) under the current projector and its outcode against the texture's support,
  // valid where uv_stamp is stamp), its vertex buffer, triangles and per-projector
  // projections.
  std::vector<int32_t> vertex_slot;
  std::vector<glm::vec2> uv;
  std::vector<uint8_t> outcode;
  std::vector<uint32_t> uv_stamp;
  uint32_t stamp = 0;
  std::vector<shading::HighlightVertex> highlight_vertices;
  std::vector<std::array<int32_t, 3>> highlight_triangles;
  std::vector<shading::HighlightProjection> projections;
  // The frame's draws and the tile program that runs them (raster::Renderer::draw_tiles).
  std::vector<raster::DrawCall> calls;
  std::vector<raster::TileCommand> program;
  std::vector<raster::DrawStats> call_stats;
  std::vector<int64_t> first_bad;  // the first non-finite value per output tile
};

FrameRenderer::FrameRenderer(const scene::Scene& scene, const PreparedScene& prepared,
                             ThreadPool& pool)
    : scene_(scene), prepared_(prepared), pool_(pool), renderer_(pool), buffers_(new Buffers) {
  if (prepared.highlights) buffers_->support.emplace(prepared.highlights->texture);
}

FrameRenderer::~FrameRenderer() { delete buffers_; }

void FrameRenderer::find_points(const FrameInputs& inputs, ThreadPool& pool) {
  FrameResult& result = result_;
  highlight::FrameProjectorStats stats;
  highlight::frame_specular_points(projector_input(inputs, prepared_), pool, &buffers_->points,
                                   &stats);
  result.times.specular_points += stats.specular_points_ms;
  result.times.halfway += stats.halfway_ms;
  result.times.point_search += stats.point_search_ms;
}

void FrameRenderer::make_projectors(const FrameInputs& inputs, ThreadPool& pool) {
  FrameResult& result = result_;
  highlight::FrameProjectorStats stats;
  highlight::projectors_from_points(projector_input(inputs, prepared_), buffers_->points, pool,
                                    buffers_->walks, &result.projectors, &stats);
  result.times.projectors += stats.projectors_ms;
  result.triangles_visited += stats.triangles_visited;
}

bool FrameRenderer::collect_highlight_geometry(const shading::SurfaceUniforms& uniforms) {
  const scene::HighlightDesc& desc = *scene_.highlights;
  const mesh::TriangleMesh& mesh = prepared_.mesh;
  Buffers& buf = *buffers_;
  const shading::HighlightTextureSupport& support = *buf.support;
  // One draw for all projectors (shading/highlight_shaders.h): per projector, in order, the
  // vertices of its kept triangles (each once) and then those triangles. Of the restriction's
  // triangles, only those whose (u, v) reach the texture's support: the others' fragments all
  // sample zero alpha and write nothing, and a traced box's corners hold many of them.
  const size_t nv = size_t(mesh.vertex_count());
  buf.vertex_slot.assign(nv, 0);
  buf.uv.resize(nv);
  buf.outcode.resize(nv);
  buf.uv_stamp.resize(nv, 0);
  buf.highlight_vertices.clear();
  buf.highlight_triangles.clear();
  buf.projections.clear();
  for (const highlight::HighlightProjector& hp : result_.projectors) {
    if (hp.triangles.empty()) continue;
    const int32_t projector = int32_t(buf.projections.size());
    const glm::dmat4 clip_from_object = highlight::projector_clip_from_object(hp.projector);
    if (++buf.stamp == 0) {  // wrapped: forget every old stamp
      std::fill(buf.uv_stamp.begin(), buf.uv_stamp.end(), 0u);
      buf.stamp = 1;
    }
    auto outcode_of = [&](int32_t v) {  // and (u, v), in buf.uv
      if (buf.uv_stamp[size_t(v)] != buf.stamp) {
        buf.uv_stamp[size_t(v)] = buf.stamp;
        const glm::vec2 uv =
            glm::vec2(highlight::projector_texcoord(clip_from_object, mesh.positions[size_t(v)]));
        buf.uv[size_t(v)] = uv;
        buf.outcode[size_t(v)] = support.outcode(uv);
      }
      return buf.outcode[size_t(v)];
    };
    const size_t first_vertex = buf.highlight_vertices.size();
    for (int32_t t : hp.triangles) {
      const std::array<int32_t, 3>& tri = mesh.triangles[size_t(t)];
      if (!support.may_paint(outcode_of(tri[0]), outcode_of(tri[1]), outcode_of(tri[2]))) continue;
      std::array<int32_t, 3> local{};
      for (int k = 0; k < 3; ++k) {
        const int32_t v = tri[size_t(k)];
        int32_t& slot = buf.vertex_slot[size_t(v)];  // index + 1 within this projector's
        if (slot == 0) {
          buf.highlight_vertices.push_back({v, projector, buf.uv[size_t(v)]});
          slot = int32_t(buf.highlight_vertices.size() - first_vertex);
        }
        local[size_t(k)] = int32_t(first_vertex) + slot - 1;
      }
      buf.highlight_triangles.push_back(local);
    }
    if (buf.highlight_vertices.size() == first_vertex) continue;  // paints nothing
    for (size_t i = first_vertex; i < buf.highlight_vertices.size(); ++i)
      buf.vertex_slot[size_t(buf.highlight_vertices[i].vertex)] = 0;
    const glm::vec3 tint = desc.color * uniforms.lights[size_t(hp.light)].color * desc.intensity;
    buf.projections.push_back({tint});
  }
  return !buf.highlight_triangles.empty();
}

raster::DrawCall FrameRenderer::highlight_call(const shading::HighlightVertexShader& vs,
                                               const shading::HighlightPixelShader& ps,
                                               raster::BlendMode blend) {
  raster::DrawCall call;
  call.vertex_shader = &vs;
  call.pixel_shader = &ps;
  call.vertex_count = 0;  // until set_highlight_geometry
  call.triangle_count = 0;
  call.state.depth_test = raster::DepthTest::kLessEqual;
  call.state.depth_write = false;
  call.state.blend = blend;
  return call;
}

void FrameRenderer::set_highlight_geometry(raster::DrawCall& call) const {
  const Buffers& buf = *buffers_;
  call.vertex_count = int32_t(buf.highlight_vertices.size());
  call.triangles = buf.highlight_triangles.data();
  call.triangle_count = int32_t(buf.highlight_triangles.size());
}

FrameResult render_frame(const scene::Scene& scene, const PreparedScene& prepared,
                         const FrameRequest& request, ThreadPool& pool) {
  FrameRenderer renderer(scene, prepared, pool);
  return renderer.render(request);
}

const FrameResult& FrameRenderer::render(const FrameRequest& request) {
  const scene::Scene& scene = scene_;
  const PreparedScene& prepared = prepared_;
  Buffers& buf = *buffers_;
  const auto t_frame = Clock::now();
  const int width = request.width > 0 ? request.width : scene.image.width;
  const int height = request.height > 0 ? request.height : scene.image.height;
  const int ss = scene.image.samples;
  // The supersampled target is what the rasterizer draws (fixed-point bounds, fixed_point.h).
  if (int64_t(width) * ss > raster::kMaxTargetSize || int64_t(height) * ss > raster::kMaxTargetSize)
    throw InputError(scene.path.string(), "image.samples",
                     std::to_string(width) + " x " + std::to_string(height) + " pixels at " +
                         std::to_string(ss) + " x " + std::to_string(ss) +
                         " samples: the supersampled target exceeds " +
                         std::to_string(raster::kMaxTargetSize) + " a side");

  // Frame set-up: camera, object placement, lights (host side, double precision).
  const FrameInputs inputs = frame_inputs(scene, prepared, request.frame, width, height);
  shading::SurfaceUniforms uniforms;
  uniforms.world_from_object = inputs.world_from_object;
  uniforms.clip_from_world = inputs.camera.clip_from_world;
  uniforms.material = scene.material;
  uniforms.lights = shading::to_shader_lights(scene.lights);
  uniforms.view = inputs.camera.view_point;
  uniforms.isa = renderer_.isa();
  FrameResult& result = result_;
  result.times = {};
  result.stats = {};
  result.highlight_stats = {};
  result.triangles_visited = 0;
  renderer_.reset_stats();
  highlight::recycle_projectors(&result.projectors, buf.walks);

  // Specular points and projectors in object space: they need only the geometry. The points'
  // projectors run side by side on the pool, here; a frame of one point (whose one task a pool
  // run would run inline, on this thread alone) makes it beside the base draw's vertex stage
  // instead (below), when it draws. On a small mesh whose last frame had at most one point,
  // the search goes there too, on this thread alone: its two pool runs bought nothing there
  // (the 128 x 128 sphere's 25 us on one thread or two), and beside it the worker shades the
  // base draw's vertices and sets up its triangles (raster::VertexStageBeside::fuse_setup).
  // Which of the two a frame does is scheduling alone: the points are the same bits on any
  // pool (highlight/specular_points.h), and a frame that finds more than one point there makes
  // its projectors on this thread (the next frame searches on the pool again).
  size_t points = 0;
  const bool search_beside = request.draw && scene.highlights && buf.last_points <= 1 &&
                             prepared.mesh.vertex_count() <= kSearchBesideVertices;
  if (scene.highlights && !search_beside) {
    find_points(inputs, pool_);
    for (const std::vector<highlight::SpecularPoint>& light_points : buf.points)
      points += light_points.size();
    buf.last_points = points;
  }
  const bool projector_beside = request.draw && (search_beside || points <= 1);
  if (scene.highlights && !projector_beside) make_projectors(inputs, pool_);
  if (!request.draw) {
    result.image = image::Image();
    result.times.total = ms_since(t_frame);
    return result;
  }

  // Shaders and draws, in order: the base pass (it clears each tile first), the highlight
  // pass (one draw for every projector), then the AOVs' passes over the base pass's depth.
  // Each draw has its tile command; every tile runs the program in order. The highlight draw
  // and its coverage pass get their geometry once the projectors are made (below).
  const raster::TargetClear base_clear{scene.image.background, 1.0f};
  const shading::BaseShading base(prepared.mesh, uniforms);
  raster::DrawCall base_call;
  base_call.vertex_shader = &base.vertex_shader();
  base_call.pixel_shader = &base.pixel_shader();
  base_call.vertex_count = prepared.mesh.vertex_count();
  base_call.triangles = prepared.mesh.triangles.data();
  base_call.triangle_count = prepared.mesh.triangle_count();
  base_call.clear_first = &base_clear;
  std::vector<raster::DrawCall>& calls = buf.calls;
  std::vector<raster::TileCommand>& program = buf.program;
  calls.assign(1, base_call);
  program.assign(1, raster::TileCommand::draw(0, kColourTarget));
  std::optional<shading::HighlightVertexShader> highlight_vs;
  std::optional<shading::HighlightPixelShader> highlight_ps;
  int32_t highlight = -1;  // the highlight draw's index in calls
  if (scene.highlights) {
    highlight_vs.emplace(prepared.mesh, buf.highlight_vertices, buf.projections,
                         uniforms.world_from_object, uniforms.clip_from_world);
    highlight_ps.emplace(prepared.highlights->texture);
    highlight = int32_t(calls.size());
    calls.push_back(highlight_call(*highlight_vs, *highlight_ps, scene.highlights->blend));
    program.push_back(raster::TileCommand::draw(highlight, kColourTarget));
  }
  AovPasses aov_passes(inputs, prepared, uniforms, base.surface_vertex_shader(), request.aovs);
  const int32_t coverage =
      aov_passes.append(highlight >= 0 ? &calls[size_t(highlight)] : nullptr, calls, program);

  // The highlight draw's geometry (collect_highlight_geometry), and a one-point frame's
  // projector, beside the base draw's vertex stage, which needs neither
  // (raster::VertexStageBeside): the projector on a pool of one thread, since the draws' pool is
  // in that run. A frame without highlight geometry draws the highlight draw empty, which changes
  // no pixel.
  const int32_t late[2] = {highlight, coverage};
  auto projectors_and_geometry = [&] {
    if (search_beside) {
      find_points(inputs, buf.serial);
      buf.last_points = 0;
      for (const std::vector<highlight::SpecularPoint>& light_points : buf.points)
        buf.last_points += light_points.size();
    }
    if (projector_beside) make_projectors(inputs, buf.serial);
    if (!collect_highlight_geometry(uniforms)) return;
    set_highlight_geometry(calls[size_t(highlight)]);
    if (coverage >= 0) set_highlight_geometry(calls[size_t(coverage)]);
  };
  raster::VertexStageBeside beside;
  if (highlight >= 0) {
    beside.task = projectors_and_geometry;
    beside.late = std::span<const int32_t>(late, coverage >= 0 ? 2 : 1);
  }

  // Every pass tile by tile, in a tile-sized buffer per target, and each finished tile
  // straight into the image. A frame of ss x ss samples per pixel draws its tiles in groups
  // of ss x ss (ss * kTileSize samples a side: whole output pixels, an output tile), each
  // resolved into the image as it is finished, with the AOVs' channels; an RGBA frame of one
  // sample per pixel is only copied.
  auto t0 = Clock::now();
  image::Image& image = result.image;
  image.width = width;
  image.height = height;
  image.channels = image_channels(request.aovs);
  image.pixels.resize(size_t(width) * height * image.channels.size());
  const int tiles_x = (width + raster::kTileSize - 1) / raster::kTileSize;
  const int tiles_y = (height + raster::kTileSize - 1) / raster::kTileSize;
  buf.first_bad.assign(size_t(tiles_x) * tiles_y, -1);
  buf.call_stats.resize(calls.size());
  if (request.aovs.empty() && ss == 1)
    renderer_.draw_tiles(calls.data(), int(calls.size()), width, height,
                         ImageTileSink(image, buf.first_bad, renderer_.isa(),
                                       image::row_stores_for(image.pixels.size() * sizeof(float))),
                         buf.call_stats.data(), program, 1, beside);
  else
    renderer_.draw_tiles(
        calls.data(), int(calls.size()), width * ss, height * ss,
        ResolveTileSink(scene, request.aovs, image, buf.first_bad, renderer_.isa(),
                        image::row_stores_for(image.pixels.size() * sizeof(float))),
        buf.call_stats.data(), program, ss, beside);
  result.stats = buf.call_stats[0];
  if (highlight >= 0 && !buf.highlight_triangles.empty())
    result.highlight_stats = buf.call_stats[size_t(highlight)];
  result.times.base_pass = ms_since(t0);

  // The image's NaN and infinity check (no NaN reaches an output): the tiles' first bad
  // values, the smallest of them named.
  t0 = Clock::now();
  throw_if_nonfinite(buf.first_bad, image, scene.path);
  result.times.resolve = ms_since(t0);
  result.times.total = ms_since(t_frame);
  return result;
}

}  // namespace glint::render
