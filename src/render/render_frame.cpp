#include "glint/render/render_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>

#include <glm/matrix.hpp>

#include "glint/core/error.h"
#include "glint/curvature/principal_frame.h"
#include "glint/highlight/projector.h"
#include "glint/highlight/projector_set.h"
#include "glint/highlight/restriction.h"
#include "glint/highlight/specular_points.h"
#include "glint/image/fill_pixels.h"
#include "glint/image/load_texture.h"
#include "glint/image/nonfinite.h"
#include "glint/mesh/procedural.h"
#include "glint/raster/fixed_point.h"
#include "glint/render/camera.h"
#include "glint/render/precision.h"
#include "glint/shading/highlight_shaders.h"
#include "glint/shading/highlight_textures.h"
#include "glint/shading/surface_shaders.h"

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Sizes `fb` (allocating only when the size changes) and clears it on the pool.
void clear_framebuffer(raster::Renderer& renderer, raster::Framebuffer& fb, int width, int height,
                       glm::vec4 color, float depth) {
  const size_t n = size_t(width) * height;
  fb.width = width;
  fb.height = height;
  fb.color.resize(n);
  fb.depth.resize(n);
  renderer.clear(fb, color, depth);
}

raster::DrawCall surface_draw(const TriangleMesh& mesh, const raster::VertexShader& vs,
                              const raster::PixelShader& ps) {
  raster::DrawCall call;
  call.vertex_shader = &vs;
  call.pixel_shader = &ps;
  call.vertex_count = mesh.vertex_count();
  call.triangles = mesh.triangles.data();
  call.triangle_count = mesh.triangle_count();
  return call;
}

// Re-draws the surface with `ps` into a target that holds the base pass's depth, with
// DepthTest::kEqual and no depth write: identical geometry gives identical depth, so every
// visible pixel (and only those) is shaded again, exactly.
void aov_pass(raster::Renderer& renderer, const TriangleMesh& mesh, const raster::VertexShader& vs,
              const raster::PixelShader& ps, const raster::Framebuffer& base, glm::vec4 clear,
              raster::Framebuffer& target) {
  clear_framebuffer(renderer, target, base.width, base.height, clear, 1.0f);
  std::copy(base.depth.begin(), base.depth.end(), target.depth.begin());
  raster::DrawCall call = surface_draw(mesh, vs, ps);
  call.state.depth_test = raster::DepthTest::kEqual;
  call.state.depth_write = false;
  renderer.draw(call, target);
}

}  // namespace

// The fallback reference for umbilic and flat points (curvature_tensor.h): unless the scene
// names one, the camera's right in object space at frame 0. The fallback sets e_max, and the
// projector's up is e_min = normal x e_max, so on a sphere the highlight's up is the camera's
// up: a directional texture stands upright where curvature cannot orient it.
glm::dvec3 default_fallback_reference(const Scene& scene) {
  const CameraDesc& c = scene.camera;
  const glm::dvec3 right = glm::normalize(glm::cross(c.target - c.position, c.up));
  const glm::dmat3 object_from_world =
      glm::inverse(glm::dmat3(world_from_object(scene.transform, scene.animation, 0)));
  return glm::normalize(object_from_world * right);
}

HighlightResources prepare_highlights(const Scene& scene, const TriangleMesh& mesh,
                                      ThreadPool& pool) {
  const HighlightDesc& desc = *scene.highlights;
  HighlightResources h;
  auto t0 = Clock::now();
  h.adjacency = build_adjacency(mesh);
  h.adjacency_ms = ms_since(t0);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const glm::dvec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  for (const glm::dvec3& p : mesh.positions)
    h.mesh_radius = std::max(h.mesh_radius, glm::length(p - 0.5 * (lo + hi)));

  t0 = Clock::now();
  CurvatureOptions options = desc.curvature;
  if (!desc.fallback_reference_given)
    options.fallback_reference = default_fallback_reference(scene);
  h.curvature = compute_curvature(mesh, h.adjacency, options, pool);
  h.frames.normal = h.curvature.normal;
  h.frames.e_max = h.curvature.e_max;
  h.frames.e_min = h.curvature.e_min;
  h.frames.kappa_max = h.curvature.kappa_max;
  h.frames.kappa_min = h.curvature.kappa_min;
  h.curvature_ms = ms_since(t0);

  t0 = Clock::now();
  switch (desc.texture.kind) {
    case HighlightTextureDesc::Kind::kCircle:
      h.texture = make_builtin_texture(BuiltinTexture::kCircle, desc.texture.size);
      break;
    case HighlightTextureDesc::Kind::kExclamation:
      h.texture = make_builtin_texture(BuiltinTexture::kExclamation, desc.texture.size);
      break;
    case HighlightTextureDesc::Kind::kFile:
      h.texture = load_texture(desc.texture.file);
      break;
  }
  h.texture_ms = ms_since(t0);
  return h;
}

// The settings for light i: the scene-wide ones, its own projector parameters if it has
// them, and the radius bound the scene chose (scene.h, HighlightDesc::RadiusBound).
highlight::HighlightSettings light_settings(const HighlightDesc& desc, size_t light,
                                            const HighlightResources& res) {
  highlight::HighlightSettings s = desc.settings;
  if (desc.light_projector[light]) s.projector = *desc.light_projector[light];
  if (desc.radius_bound == HighlightDesc::RadiusBound::kMesh)
    s.projector.radius_bound = res.mesh_radius;
  if (desc.radius_bound == HighlightDesc::RadiusBound::kBall)
    s.projector.radius_bound = res.curvature.radius_used;
  return s;
}

// Where the surface is umbilic or flat the curvature frame is the fallback frame, set once
// in object space from the camera at frame 0; when the object turns, that frame turns with
// it and a highlight on a sphere would spin. At each specular point this blends e_max
// towards the camera's right of the current frame (projected on the tangent plane) by the
// interpolated anisotropy weight w: e_max = normalize(w e_max + (1 - w) f), e_max aligned
// to f first. w = 1 (clearly anisotropic) leaves the curvature frame untouched; w = 0 gives
// exactly the camera-aligned frame, so the sphere's highlight stays still.
void orient_by_camera(const TriangleMesh& mesh, const HighlightResources& res,
                      const glm::dvec3& reference, highlight::SpecularPoint& p) {
  const std::array<int32_t, 3>& v = mesh.triangles[size_t(p.triangle)];
  const double w = std::clamp(p.alpha * res.curvature.anisotropy_weight[size_t(v[0])] +
                                  p.beta * res.curvature.anisotropy_weight[size_t(v[1])] +
                                  p.gamma * res.curvature.anisotropy_weight[size_t(v[2])],
                              0.0, 1.0);
  if (w >= 1.0) return;
  const glm::dvec3 f = fallback_direction(p.normal, reference);
  glm::dvec3 e = p.e_max;
  if (glm::dot(e, f) < 0) e = -e;
  const glm::dvec3 blended = w * e + (1.0 - w) * f;
  const double len = glm::length(blended);
  if (!(len > 1e-12)) return;
  p.e_max = blended / len;
  p.e_min = glm::cross(p.normal, p.e_max);
}

// HighlightDesc::one_per_region: among projectors[first, end) (one light's), drop those
// whose kept triangles overlap a better one's. Kept triangle lists are sorted, so overlap
// is a merge walk. Order of the survivors is unchanged.
void keep_one_per_region(std::vector<highlight::HighlightProjector>& projectors, size_t first) {
  auto overlap = [](const std::vector<int32_t>& a, const std::vector<int32_t>& b) {
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
      if (a[i] == b[j]) return true;
      a[i] < b[j] ? ++i : ++j;
    }
    return false;
  };
  auto better = [](const highlight::HighlightProjector& a, const highlight::HighlightProjector& b) {
    if (a.point.n_dot_h != b.point.n_dot_h) return a.point.n_dot_h > b.point.n_dot_h;
    return a.point.triangle < b.point.triangle;
  };
  const size_t n = projectors.size() - first;
  // Union the overlapping ones into regions (small n: a handful per light).
  std::vector<size_t> region(n);
  for (size_t i = 0; i < n; ++i) region[i] = i;
  auto find = [&](size_t i) {
    while (region[i] != i) i = region[i] = region[region[i]];
    return i;
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (overlap(projectors[first + i].triangles, projectors[first + j].triangles))
        region[find(j)] = find(i);
  std::vector<size_t> best(n, SIZE_MAX);
  for (size_t i = 0; i < n; ++i) {
    size_t& b = best[find(i)];
    if (b == SIZE_MAX || better(projectors[first + i], projectors[first + b])) b = i;
  }
  size_t out = first;
  for (size_t i = 0; i < n; ++i)
    if (best[find(i)] == i) projectors[out++] = std::move(projectors[first + i]);
  projectors.resize(out);
}

PreparedScene prepare_scene(const Scene& scene, ThreadPool& pool) {
  PreparedScene prepared;
  const auto t0 = Clock::now();
  if (scene.mesh.procedural) {
    try {
      prepared.mesh = make_procedural(*scene.mesh.procedural).mesh;
    } catch (const InputError& e) {  // name the scene, not only the surface
      throw InputError(scene.path.string(), "/mesh", e.what());
    }
  } else {
    prepared.mesh = load_mesh(scene.mesh.file, &prepared.load_report);
  }
  prepared.load_ms = ms_since(t0);
  check_float_precision(scene, prepared.mesh);  // far from the origin: refuse, not garbage
  if (scene.highlights) prepared.highlights = prepare_highlights(scene, prepared.mesh, pool);
  if (prepared.highlights) {
    const auto& h = *prepared.highlights;
    prepared.preprocess_ms = h.adjacency_ms + h.curvature_ms + h.texture_ms;
  }
  return prepared;
}

struct FrameRenderer::Buffers {
  raster::Framebuffer base, normal, mask, mask_light, coverage, resolved;
  std::vector<float> view_depth;
  std::vector<int64_t> first_bad;  // the tiled frame's first non-finite value per tile
  highlight::RestrictionWorkspaces walks;
  // The highlight draw (draw_highlights): #V scratch, its vertex buffer, triangles and
  // per-projector projections.
  std::vector<int32_t> vertex_slot;
  std::vector<HighlightVertex> highlight_vertices;
  std::vector<std::array<int32_t, 3>> highlight_triangles;
  std::vector<HighlightProjection> projections;
};

FrameRenderer::FrameRenderer(const Scene& scene, const PreparedScene& prepared, ThreadPool& pool)
    : scene_(scene), prepared_(prepared), pool_(pool), renderer_(pool), buffers_(new Buffers) {}

FrameRenderer::~FrameRenderer() { delete buffers_; }

void FrameRenderer::find_projectors(const glm::dmat4& world_from_object,
                                    const CameraMatrices& camera, FrameResult& result) {
  const HighlightDesc& desc = *scene_.highlights;
  const HighlightResources& res = *prepared_.highlights;
  const glm::dmat4 object_from_world = glm::inverse(world_from_object);
  const glm::dmat3 object_from_world_dir(object_from_world);
  highlight::ObjectEye eye;
  eye.orthographic = camera.view_point.orthographic;
  eye.position = glm::dvec3(object_from_world * glm::dvec4(camera.view_point.eye, 1.0));
  eye.direction = glm::normalize(object_from_world_dir * camera.view_point.to_eye);
  // The camera's right in object space at this frame (see orient_by_camera).
  const CameraDesc& c = scene_.camera;
  const glm::dvec3 reference = glm::normalize(
      object_from_world_dir * glm::normalize(glm::cross(c.target - c.position, c.up)));
  for (size_t i = 0; i < scene_.lights.size(); ++i) {
    if (!desc.light_enabled[i]) continue;
    const Light& l = scene_.lights[i];
    highlight::ObjectLight light;
    if (l.kind == LightKind::kPoint) {
      light.kind = highlight::LightKind::kPoint;
      light.position = glm::dvec3(object_from_world * glm::dvec4(l.position, 1.0));
    } else {
      light.kind = highlight::LightKind::kDirectional;
      light.direction = glm::normalize(object_from_world_dir * l.direction);
    }
    const highlight::HighlightSettings settings = light_settings(desc, i, res);
    auto t0 = Clock::now();
    highlight::SpecularPointStats point_stats;
    const std::vector<highlight::SpecularPoint> points = highlight::find_specular_points(
        prepared_.mesh, res.frames, light, eye, settings.points, pool_, &point_stats);
    result.times.specular_points += ms_since(t0);
    result.times.halfway += point_stats.halfway_ms;
    result.times.point_search += point_stats.search_ms;
    t0 = Clock::now();
    const size_t first = result.projectors.size();
    const auto orient = [&](highlight::SpecularPoint& p) {
      orient_by_camera(prepared_.mesh, res, reference, p);
    };
    highlight::make_light_projectors(
        prepared_.mesh, res.adjacency, points, int32_t(i), settings, pool_, buffers_->walks,
        &result.projectors,
        desc.fallback_reference_given ? FunctionRef<void(highlight::SpecularPoint&)>() : orient);
    for (size_t k = first; k < result.projectors.size(); ++k)
      result.triangles_visited += result.projectors[k].visited;
    if (desc.one_per_region) keep_one_per_region(result.projectors, first);
    result.times.projectors += ms_since(t0);
  }
}

bool FrameRenderer::collect_highlight_geometry(const SurfaceUniforms& uniforms) {
  const HighlightDesc& desc = *scene_.highlights;
  const TriangleMesh& mesh = prepared_.mesh;
  Buffers& buf = *buffers_;
  // One draw for all projectors (shading/highlight_shaders.h): per projector, in order, the
  // vertices of its kept triangles (each once) and then those triangles.
  buf.vertex_slot.assign(size_t(mesh.vertex_count()), 0);
  buf.highlight_vertices.clear();
  buf.highlight_triangles.clear();
  buf.projections.clear();
  for (const highlight::HighlightProjector& hp : result_.projectors) {
    if (hp.triangles.empty()) continue;
    const int32_t projector = int32_t(buf.projections.size());
    const glm::vec3 tint = desc.color * uniforms.lights[size_t(hp.light)].color * desc.intensity;
    buf.projections.push_back({highlight::projector_clip_from_object(hp.projector), tint});
    const size_t first_vertex = buf.highlight_vertices.size();
    for (int32_t t : hp.triangles) {
      std::array<int32_t, 3> local{};
      for (int k = 0; k < 3; ++k) {
        const int32_t v = mesh.triangles[size_t(t)][size_t(k)];
        int32_t& slot = buf.vertex_slot[size_t(v)];  // index + 1 within this projector's
        if (slot == 0) {
          buf.highlight_vertices.push_back({v, projector});
          slot = int32_t(buf.highlight_vertices.size() - first_vertex);
        }
        local[size_t(k)] = int32_t(first_vertex) + slot - 1;
      }
      buf.highlight_triangles.push_back(local);
    }
    for (size_t i = first_vertex; i < buf.highlight_vertices.size(); ++i)
      buf.vertex_slot[size_t(buf.highlight_vertices[i].vertex)] = 0;
  }
  return !buf.highlight_triangles.empty();
}

raster::DrawCall FrameRenderer::highlight_call(const HighlightVertexShader& vs,
                                               const HighlightPixelShader& ps,
                                               raster::BlendMode blend) const {
  const Buffers& buf = *buffers_;
  raster::DrawCall call;
  call.vertex_shader = &vs;
  call.pixel_shader = &ps;
  call.vertex_count = int32_t(buf.highlight_vertices.size());
  call.triangles = buf.highlight_triangles.data();
  call.triangle_count = int32_t(buf.highlight_triangles.size());
  call.state.depth_test = raster::DepthTest::kLessEqual;
  call.state.depth_write = false;
  call.state.blend = blend;
  return call;
}

void FrameRenderer::draw_highlights(const SurfaceUniforms& uniforms, raster::Framebuffer& target,
                                    raster::BlendMode blend) {
  if (!collect_highlight_geometry(uniforms)) return;
  const Buffers& buf = *buffers_;
  HighlightVertexShader vs(prepared_.mesh, buf.highlight_vertices, buf.projections,
                           uniforms.world_from_object, uniforms.clip_from_world);
  HighlightPixelShader ps(prepared_.highlights->texture);
  renderer_.draw(highlight_call(vs, ps, blend), target);
}

namespace {

// Never let a NaN or an infinity reach an output. first_bad: per piece of the image (a tile,
// a band of rows), the index into image.pixels of its first non-finite value, or -1; the
// smallest names the pixel, the same on any pool. Every input the scene loader accepts is
// finite, so an infinity there is an overflow of float by the scene's own magnitudes
// (colours, coefficients, intensities, texture values): bad input, named in the scene file
// (exit 2). A NaN has no such reading and is an internal error.
void throw_if_nonfinite(const std::vector<int64_t>& first_bad, const Image& image,
                        const std::filesystem::path& scene_file) {
  int64_t bad = -1;
  for (int64_t b : first_bad)
    if (b >= 0 && (bad < 0 || b < bad)) bad = b;
  if (bad < 0) return;
  const size_t nc = image.channels.size(), pixel = size_t(bad) / nc;
  const std::string where = "pixel (" + std::to_string(pixel % size_t(image.width)) + ", " +
                            std::to_string(pixel / size_t(image.width)) + ") channel " +
                            image.channels[size_t(bad) % nc];
  if (std::isinf(image.pixels[size_t(bad)]))
    throw InputError(scene_file.string(), where,
                     "the value is infinite: the scene's colours, coefficients, intensities or "
                     "texture values overflow float");
  throw std::runtime_error("internal error: " + where + " is not finite");
}

// The tiled frame's output stage (FrameRenderer::render): each finished tile's colour rows
// copied into the RGBA image, and the tile's first non-finite value (row-major, -1 if none)
// into first_bad[tile], so the error names the same pixel on any pool.
class ImageTileSink : public raster::TileSink {
 public:
  ImageTileSink(Image& image, std::vector<int64_t>& first_bad, VectorIsa isa)
      : image_(image),
        first_bad_(first_bad),
        tiles_x_((image.width + raster::kTileSize - 1) / raster::kTileSize),
        isa_(isa) {}
  void tile_done(const raster::TileView& t) const override {
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "colour rows are copied as floats");
    int64_t bad = -1;
    const size_t n = size_t(t.x1 - t.x0) * 4;
    const size_t tile =
        size_t(t.y0 / raster::kTileSize) * size_t(tiles_x_) + size_t(t.x0 / raster::kTileSize);
    if (t.uniform) {  // every pixel the clear colour: its first bad channel at (x0, y0)
      const glm::vec4 c = t.uniform->color;
      const float rgba[4] = {c.r, c.g, c.b, c.a};
      for (int32_t y = t.y0; y < t.y1; ++y)
        fill_pixels(&image_.pixels[(size_t(y) * size_t(image_.width) + size_t(t.x0)) * 4],
                    size_t(t.x1 - t.x0), rgba, isa_);
      for (int k = 0; k < 4 && bad < 0; ++k)
        if (!std::isfinite(c[k]))
          bad = int64_t((size_t(t.y0) * size_t(image_.width) + size_t(t.x0)) * 4 + size_t(k));
      first_bad_[tile] = bad;
      return;
    }
    for (int32_t y = t.y0; y < t.y1; ++y) {
      const size_t begin = (size_t(y) * size_t(image_.width) + size_t(t.x0)) * 4;
      const float* row = &t.color[size_t(y - t.y0) * t.stride].x;
      if (!copy_and_find_nonfinite(row, &image_.pixels[begin], n, isa_) || bad >= 0) continue;
      for (size_t q = 0; q < n; ++q)
        if (!std::isfinite(row[q])) {
          bad = int64_t(begin + q);
          break;
        }
    }
    first_bad_[tile] = bad;
  }

 private:
  Image& image_;
  std::vector<int64_t>& first_bad_;
  int tiles_x_;
  VectorIsa isa_;  // of the rows' copy and fill (the same bits either way)
};

}  // namespace

FrameResult render_frame(const Scene& scene, const PreparedScene& prepared,
                         const FrameRequest& request, ThreadPool& pool) {
  FrameRenderer renderer(scene, prepared, pool);
  return renderer.render(request);
}

const FrameResult& FrameRenderer::render(const FrameRequest& request) {
  const Scene& scene = scene_;
  const PreparedScene& prepared = prepared_;
  raster::Renderer& renderer = renderer_;
  Buffers& buf = *buffers_;
  const auto t_frame = Clock::now();
  for (const auto& aov : request.aovs)
    if (aov != "Z" && aov != "N" && aov != "mask" && aov != "highlight")
      throw InputError("--aov", aov, "unknown AOV (known: Z, N, mask, highlight)");

  const int width = request.width > 0 ? request.width : scene.image.width;
  const int height = request.height > 0 ? request.height : scene.image.height;
  const int ss = scene.image.samples;

  // Frame set-up: camera, object placement, lights (host side, double precision).
  const CameraMatrices camera = camera_matrices(scene.camera, width, height);
  SurfaceUniforms uniforms;
  uniforms.world_from_object = world_from_object(scene.transform, scene.animation, request.frame);
  uniforms.clip_from_world = camera.clip_from_world;
  uniforms.material = scene.material;
  uniforms.lights = to_shader_lights(scene.lights);
  uniforms.view = camera.view_point;

  FrameResult& result = result_;
  result.times = {};
  renderer.reset_stats();
  if (!request.draw) {
    highlight::recycle_projectors(&result.projectors, buffers_->walks);
    result.triangles_visited = 0;
    result.image = Image();
    if (scene.highlights) find_projectors(uniforms.world_from_object, camera, result);
    result.times.total = ms_since(t_frame);
    return result;
  }

  // Shaders and the base draw.
  const raster::TargetClear base_clear{scene.image.background, 1.0f};
  SurfaceVertexShader surface_vs(prepared.mesh, uniforms);
  GouraudVertexShader gouraud_vs(prepared.mesh, uniforms);
  PhongPixelShader phong_ps(uniforms);
  CartoonPixelShader cartoon_ps(uniforms);
  VaryingColorPixelShader gouraud_ps;
  const bool gouraud = scene.material.model == ShadingModel::kGouraud;
  const raster::PixelShader& base_ps = gouraud ? static_cast<const raster::PixelShader&>(gouraud_ps)
                                       : scene.material.model == ShadingModel::kCartoon
                                           ? static_cast<const raster::PixelShader&>(cartoon_ps)
                                           : static_cast<const raster::PixelShader&>(phong_ps);
  raster::DrawCall base_call = surface_draw(
      prepared.mesh, gouraud ? static_cast<const raster::VertexShader&>(gouraud_vs) : surface_vs,
      base_ps);
  base_call.clear_first = &base_clear;
  highlight::recycle_projectors(&result.projectors, buffers_->walks);
  result.triangles_visited = 0;
  result.highlight_stats = {};

  // A frame whose only output is its colour (no AOV, one sample per pixel) is drawn tile by
  // tile (Renderer::draw_tiles): per tile, the clear, the base pass and the highlight pass in
  // a tile-sized buffer, then straight into the image. The same pixels as the passes below,
  // which fill full-size framebuffers for the AOV passes and the resolve to read. The
  // projectors come first here (they only need the geometry).
  if (request.aovs.empty() && ss == 1) {
    if (scene.highlights) find_projectors(uniforms.world_from_object, camera, result);
    auto t0 = Clock::now();
    raster::DrawCall calls[2] = {base_call, {}};
    int call_count = 1;
    std::optional<HighlightVertexShader> highlight_vs;
    std::optional<HighlightPixelShader> highlight_ps;
    if (scene.highlights && collect_highlight_geometry(uniforms)) {
      highlight_vs.emplace(prepared.mesh, buf.highlight_vertices, buf.projections,
                           uniforms.world_from_object, uniforms.clip_from_world);
      highlight_ps.emplace(prepared.highlights->texture);
      calls[call_count++] = highlight_call(*highlight_vs, *highlight_ps, scene.highlights->blend);
    }
    Image& image = result.image;
    image.width = width;
    image.height = height;
    image.channels = {"R", "G", "B", "A"};
    image.pixels.resize(size_t(width) * height * 4);
    const int tiles_x = (width + raster::kTileSize - 1) / raster::kTileSize;
    const int tiles_y = (height + raster::kTileSize - 1) / raster::kTileSize;
    std::vector<int64_t>& first_bad = buf.first_bad;
    first_bad.assign(size_t(tiles_x) * tiles_y, -1);
    raster::DrawStats stats[2];
    renderer.draw_tiles(calls, call_count, width, height,
                        ImageTileSink(image, first_bad, renderer.isa()), stats);
    result.stats = stats[0];
    if (call_count == 2) result.highlight_stats = stats[1];
    // Base pass, highlight pass and the copy into the image, drawn together.
    result.times.base_pass = ms_since(t0);
    result.tiled = true;
    throw_if_nonfinite(first_bad, image, scene.path);
    result.times.total = ms_since(t_frame);
    return result;
  }

  // Base pass.
  result.tiled = false;
  auto t0 = Clock::now();
  raster::Framebuffer& base = buf.base;
  // Sized here, cleared by the base draw itself (DrawCall::clear_first), tile by tile.
  base.width = width * ss, base.height = height * ss;
  base.color.resize(size_t(base.width) * base.height);
  base.depth.resize(base.color.size());
  renderer.draw(base_call, base);
  result.stats = renderer.stats();
  result.times.base_pass = ms_since(t0);

  // Highlights: specular points and projectors in object space, then one pass each.
  if (scene.highlights) {
    find_projectors(uniforms.world_from_object, camera, result);
    t0 = Clock::now();
    renderer.reset_stats();
    draw_highlights(uniforms, base, scene.highlights->blend);
    result.highlight_stats = renderer.stats();
    result.times.highlight_passes = ms_since(t0);
  }

  // AOV passes (only those asked for).
  t0 = Clock::now();
  std::vector<std::string> channels = {"R", "G", "B", "A"};
  const bool want_n =
      std::find(request.aovs.begin(), request.aovs.end(), "N") != request.aovs.end();
  if (want_n) {
    NormalAovPixelShader normal_ps;
    aov_pass(renderer, prepared.mesh, surface_vs, normal_ps, base, glm::vec4(0), buf.normal);
  }
  const bool want_mask =
      std::find(request.aovs.begin(), request.aovs.end(), "mask") != request.aovs.end();
  if (want_mask) {
    clear_framebuffer(renderer, buf.mask, base.width, base.height, glm::vec4(0), 1.0f);
    for (size_t i = 0; i < scene.lights.size(); ++i) {
      const double threshold =
          scene.highlights
              ? light_settings(*scene.highlights, i, *prepared.highlights).projector.threshold
              : highlight::ProjectorParams{}.threshold;
      SpecularMaskPixelShader mask_ps(uniforms, int(i), float(threshold));
      aov_pass(renderer, prepared.mesh, surface_vs, mask_ps, base, glm::vec4(0), buf.mask_light);
      for (size_t k = 0; k < buf.mask.color.size(); ++k)
        buf.mask.color[k] = glm::max(buf.mask.color[k], buf.mask_light.color[k]);
    }
  }
  const bool want_coverage =
      std::find(request.aovs.begin(), request.aovs.end(), "highlight") != request.aovs.end();
  if (want_coverage) {
    clear_framebuffer(renderer, buf.coverage, base.width, base.height, glm::vec4(0), 1.0f);
    std::copy(base.depth.begin(), base.depth.end(), buf.coverage.depth.begin());
    if (scene.highlights)
      draw_highlights(uniforms, buf.coverage, raster::BlendMode::kPremultipliedOver);
  }
  result.times.aov_passes = ms_since(t0);

  // Resolve and pack channels.
  t0 = Clock::now();
  if (ss > 1) buf.resolved = raster::resolve_box(base, ss);
  const raster::Framebuffer& color = ss > 1 ? buf.resolved : base;
  raster::Framebuffer resolved_normals;
  if (want_n && ss > 1) resolved_normals = raster::resolve_box(buf.normal, ss);
  const raster::Framebuffer& normals = ss > 1 ? resolved_normals : buf.normal;
  raster::Framebuffer resolved_mask, resolved_coverage;
  if (want_mask && ss > 1) resolved_mask = raster::resolve_box(buf.mask, ss);
  if (want_coverage && ss > 1) resolved_coverage = raster::resolve_box(buf.coverage, ss);
  const raster::Framebuffer& mask = ss > 1 ? resolved_mask : buf.mask;
  const raster::Framebuffer& coverage = ss > 1 ? resolved_coverage : buf.coverage;
  // Depth resolves as the mean of view depths over the samples.
  std::vector<float>& view_depth = buf.view_depth;
  const bool want_z =
      std::find(request.aovs.begin(), request.aovs.end(), "Z") != request.aovs.end();
  if (want_z) {
    view_depth.assign(size_t(width) * height, 0.0f);
    const double n = scene.camera.near, f = scene.camera.far;
    const bool ortho = scene.camera.projection == Projection::kOrthographic;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        double sum = 0;
        for (int sy = 0; sy < ss; ++sy)
          for (int sx = 0; sx < ss; ++sx) {
            const double d = base.depth[size_t(y * ss + sy) * base.width + (x * ss + sx)];
            // Invert z_ndc = f (z - n) / (z (f - n)) (perspective) or (z - n) / (f - n).
            sum += ortho ? n + d * (f - n) : n * f / (f - d * (f - n));
          }
        view_depth[size_t(y) * width + x] = float(sum / (ss * ss));
      }
  }
  for (const auto& aov : request.aovs) {
    if (aov == "Z") channels.push_back("Z");
    if (aov == "N") channels.insert(channels.end(), {"N.x", "N.y", "N.z"});
    if (aov == "mask") channels.push_back("mask");
    if (aov == "highlight") channels.push_back("highlight");
  }
  Image& image = result.image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.resize(size_t(width) * height * channels.size());
  const size_t nc = channels.size();
  // Pack rows in parallel (fixed chunks of rows; each writes only its own pixels), and find
  // the first non-finite value per chunk so the error names the same pixel on any pool.
  const int64_t rows_per_chunk = 16;
  std::vector<int64_t> first_bad(size_t((height + rows_per_chunk - 1) / rows_per_chunk), -1);
  enum class Aov : uint8_t { kZ, kN, kMask, kHighlight };
  std::vector<Aov> kinds;
  for (const auto& aov : request.aovs)
    kinds.push_back(aov == "Z"      ? Aov::kZ
                    : aov == "N"    ? Aov::kN
                    : aov == "mask" ? Aov::kMask
                                    : Aov::kHighlight);
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "colour rows are copied as floats");
  parallel_for(pool_, height, rows_per_chunk, [&](int64_t y0, int64_t y1) {
    const size_t begin = size_t(y0) * width, end = size_t(y1) * width;
    bool any_bad = false;
    if (kinds.empty()) {  // RGBA only: the colour rows are the image rows
      any_bad = copy_and_find_nonfinite(&color.color[begin].x, &image.pixels[begin * 4],
                                        (end - begin) * 4, renderer_.isa());
    } else {
      for (size_t i = begin; i < end; ++i) {
        float* px = &image.pixels[i * nc];
        const glm::vec4 c = color.color[i];
        px[0] = c.r, px[1] = c.g, px[2] = c.b, px[3] = c.a;
        size_t k = 4;
        for (const Aov kind : kinds) {
          switch (kind) {
            case Aov::kZ:
              px[k++] = view_depth[i];
              break;
            case Aov::kN: {
              const glm::vec4 nn = normals.color[i];
              px[k++] = nn.x, px[k++] = nn.y, px[k++] = nn.z;
              break;
            }
            case Aov::kMask:
              px[k++] = mask.color[i].r;
              break;
            case Aov::kHighlight:
              px[k++] = coverage.color[i].a;
              break;
          }
        }
      }
    }
    const float* values = &image.pixels[begin * nc];
    const size_t count = (end - begin) * nc;
    if (!kinds.empty()) any_bad = copy_and_find_nonfinite(values, nullptr, count, renderer_.isa());
    if (any_bad)
      for (size_t q = 0; q < count; ++q)
        if (!std::isfinite(values[q])) {
          first_bad[size_t(y0 / rows_per_chunk)] = int64_t(begin * nc + q);
          break;
        }
  });
  throw_if_nonfinite(first_bad, image, scene.path);
  result.times.resolve = ms_since(t0);
  result.times.total = ms_since(t_frame);
  return result;
}

}  // namespace glint
