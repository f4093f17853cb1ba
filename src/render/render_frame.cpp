#include "glint/render/render_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "glint/core/error.h"
#include "glint/mesh/procedural.h"
#include "glint/render/camera.h"
#include "glint/shading/surface_shaders.h"

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Sizes `fb` (allocating only when the size changes) and clears it.
void clear_framebuffer(raster::Framebuffer& fb, int width, int height, glm::vec4 color,
                       float depth) {
  const size_t n = size_t(width) * height;
  fb.width = width;
  fb.height = height;
  fb.color.resize(n);
  fb.depth.resize(n);
  std::fill(fb.color.begin(), fb.color.end(), color);
  std::fill(fb.depth.begin(), fb.depth.end(), depth);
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
void aov_pass(raster::Renderer& renderer, const TriangleMesh& mesh,
              const raster::VertexShader& vs, const raster::PixelShader& ps,
              const raster::Framebuffer& base, glm::vec4 clear, raster::Framebuffer& target) {
  clear_framebuffer(target, base.width, base.height, clear, 1.0f);
  std::copy(base.depth.begin(), base.depth.end(), target.depth.begin());
  raster::DrawCall call = surface_draw(mesh, vs, ps);
  call.state.depth_test = raster::DepthTest::kEqual;
  call.state.depth_write = false;
  renderer.draw(call, target);
}

}  // namespace

PreparedScene prepare_scene(const Scene& scene, ThreadPool&) {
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
  return prepared;
}

struct FrameRenderer::Buffers {
  raster::Framebuffer base, normal, resolved;
  std::vector<float> view_depth;
};

FrameRenderer::FrameRenderer(const Scene& scene, const PreparedScene& prepared, ThreadPool& pool)
    : scene_(scene), prepared_(prepared), renderer_(pool), buffers_(new Buffers) {}

FrameRenderer::~FrameRenderer() { delete buffers_; }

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
    if (aov != "Z" && aov != "N")
      throw InputError("--aov", aov, "unknown AOV (known: Z, N)");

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

  // Base pass.
  auto t0 = Clock::now();
  raster::Framebuffer& base = buf.base;
  clear_framebuffer(base, width * ss, height * ss, scene.image.background, 1.0f);
  SurfaceVertexShader surface_vs(prepared.mesh, uniforms);
  GouraudVertexShader gouraud_vs(prepared.mesh, uniforms);
  PhongPixelShader phong_ps(uniforms);
  CartoonPixelShader cartoon_ps(uniforms);
  VaryingColorPixelShader gouraud_ps;
  const bool gouraud = scene.material.model == ShadingModel::kGouraud;
  const raster::PixelShader& base_ps =
      gouraud ? static_cast<const raster::PixelShader&>(gouraud_ps)
      : scene.material.model == ShadingModel::kCartoon
          ? static_cast<const raster::PixelShader&>(cartoon_ps)
          : static_cast<const raster::PixelShader&>(phong_ps);
  renderer.draw(surface_draw(prepared.mesh, gouraud ? static_cast<const raster::VertexShader&>(gouraud_vs)
                                                    : surface_vs,
                             base_ps),
                base);
  result.stats = renderer.stats();
  result.times.base_pass = ms_since(t0);

  // AOV passes (only those asked for).
  t0 = Clock::now();
  std::vector<std::string> channels = {"R", "G", "B", "A"};
  const bool want_n = std::find(request.aovs.begin(), request.aovs.end(), "N") != request.aovs.end();
  if (want_n) {
    NormalAovPixelShader normal_ps;
    aov_pass(renderer, prepared.mesh, surface_vs, normal_ps, base, glm::vec4(0), buf.normal);
  }
  result.times.aov_passes = ms_since(t0);

  // Resolve and pack channels.
  t0 = Clock::now();
  if (ss > 1) buf.resolved = raster::resolve_box(base, ss);
  const raster::Framebuffer& color = ss > 1 ? buf.resolved : base;
  raster::Framebuffer resolved_normals;
  if (want_n && ss > 1) resolved_normals = raster::resolve_box(buf.normal, ss);
  const raster::Framebuffer& normals = ss > 1 ? resolved_normals : buf.normal;
  // Depth resolves as the mean of view depths over the samples.
  std::vector<float>& view_depth = buf.view_depth;
  const bool want_z = std::find(request.aovs.begin(), request.aovs.end(), "Z") != request.aovs.end();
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
  }
  Image& image = result.image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.resize(size_t(width) * height * channels.size());
  const size_t nc = channels.size();
  for (size_t i = 0; i < size_t(width) * height; ++i) {
    float* px = &image.pixels[i * nc];
    const glm::vec4 c = color.color[i];
    px[0] = c.r, px[1] = c.g, px[2] = c.b, px[3] = c.a;
    size_t k = 4;
    for (const auto& aov : request.aovs) {
      if (aov == "Z") px[k++] = view_depth[i];
      if (aov == "N") {
        const glm::vec4 nn = normals.color[i];
        px[k++] = nn.x, px[k++] = nn.y, px[k++] = nn.z;
      }
    }
  }
  // Never let a NaN reach an output: a shader bug must fail loudly, not paint.
  for (size_t i = 0; i < image.pixels.size(); ++i)
    if (!std::isfinite(image.pixels[i]))
      throw std::runtime_error("internal error: pixel (" + std::to_string(i / nc % width) + ", " +
                               std::to_string(i / nc / width) + ") channel " + channels[i % nc] +
                               " is not finite");
  result.times.resolve = ms_since(t0);
  result.times.total = ms_since(t_frame);
  return result;
}

}  // namespace glint
