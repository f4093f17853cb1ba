// The AOVs of a frame (their names, passes and channels) and the frame's output stage: the
// tile sinks, the resolve and the packing of the image (see frame_stages.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include <glm/common.hpp>

#include "glint/core/error.h"
#include "glint/image/fill_pixels.h"
#include "glint/image/nonfinite.h"
#include "glint/raster/fixed_point.h"
#include "render/frame_stages.h"

namespace glint::render {

std::vector<Aov> parse_aovs(const std::vector<std::string>& names) {
  std::vector<Aov> aovs;
  for (const std::string& name : names) {
    if (name == "Z")
      aovs.push_back(Aov::kZ);
    else if (name == "N")
      aovs.push_back(Aov::kN);
    else if (name == "mask")
      aovs.push_back(Aov::kMask);
    else if (name == "highlight")
      aovs.push_back(Aov::kHighlight);
    else
      throw InputError("--aov", name, "unknown AOV (known: Z, N, mask, highlight)");
  }
  return aovs;
}

namespace {

bool wants(const std::vector<Aov>& aovs, Aov aov) {
  return std::find(aovs.begin(), aovs.end(), aov) != aovs.end();
}

}  // namespace

AovPasses::AovPasses(const scene::Scene& scene, const PreparedScene& prepared,
                     const shading::SurfaceUniforms& uniforms,
                     const raster::VertexShader& surface_vs, const std::vector<Aov>& aovs)
    : prepared_(prepared), surface_vs_(surface_vs), aovs_(aovs) {
  if (!wants(aovs, Aov::kMask)) return;   // an RGBA frame allocates nothing here
  mask_ps_.reserve(scene.lights.size());  // no reallocation after: calls point at them
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const double threshold =
        scene.highlights
            ? light_settings(*scene.highlights, i, *prepared.highlights).projector.threshold
            : highlight::ProjectorParams{}.threshold;
    mask_ps_.emplace_back(uniforms, int(i), float(threshold));
  }
}

void AovPasses::append(const raster::DrawCall* highlight, std::vector<raster::DrawCall>& calls,
                       std::vector<raster::TileCommand>& program) {
  using raster::TileCommand;
  // A copy: `highlight` may point into `calls`, which grows below.
  const std::optional<raster::DrawCall> highlight_draw =
      highlight ? std::optional<raster::DrawCall>(*highlight) : std::nullopt;
  // The surface again over the base pass's depth, with DepthTest::kEqual and no depth write:
  // identical geometry gives identical depth, so every visible pixel (and only those) is
  // shaded again, exactly.
  auto surface_pass = [&](const raster::PixelShader& ps, int32_t target) {
    raster::DrawCall call;
    call.vertex_shader = &surface_vs_;
    call.pixel_shader = &ps;
    call.vertex_count = prepared_.mesh.vertex_count();
    call.triangles = prepared_.mesh.triangles.data();
    call.triangle_count = prepared_.mesh.triangle_count();
    call.state.depth_test = raster::DepthTest::kEqual;
    call.state.depth_write = false;
    program.push_back(TileCommand::clear(target, glm::vec4(0)));
    program.push_back(TileCommand::draw(int32_t(calls.size()), target));
    calls.push_back(call);
  };
  if (wants(aovs_, Aov::kN)) surface_pass(normal_ps_, kNormalTarget);
  if (wants(aovs_, Aov::kMask)) {
    program.push_back(TileCommand::clear(kMaskTarget, glm::vec4(0)));
    for (const shading::SpecularMaskPixelShader& ps : mask_ps_) {
      surface_pass(ps, kMaskLightTarget);
      program.push_back(TileCommand::max(kMaskTarget, kMaskLightTarget));
    }
  }
  if (wants(aovs_, Aov::kHighlight)) {
    program.push_back(TileCommand::clear(kCoverageTarget, glm::vec4(0)));
    if (highlight_draw) {
      raster::DrawCall call = *highlight_draw;
      call.state.blend = raster::BlendMode::kPremultipliedOver;
      program.push_back(TileCommand::draw(int32_t(calls.size()), kCoverageTarget));
      calls.push_back(call);
    }
  }
}

ImageTileSink::ImageTileSink(image::Image& image, std::vector<int64_t>& first_bad, VectorIsa isa)
    : image_(image),
      first_bad_(first_bad),
      tiles_x_((image.width + raster::kTileSize - 1) / raster::kTileSize),
      isa_(isa) {}

void ImageTileSink::tile_done(const raster::TileView& t) const {
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "colour rows are copied as floats");
  int64_t bad = -1;
  const size_t n = size_t(t.x1 - t.x0) * 4;
  const size_t tile =
      size_t(t.y0 / raster::kTileSize) * size_t(tiles_x_) + size_t(t.x0 / raster::kTileSize);
  if (t.uniform) {  // every pixel the clear colour: its first bad channel at (x0, y0)
    const glm::vec4 c = t.uniform->color;
    const float rgba[4] = {c.r, c.g, c.b, c.a};
    for (int32_t y = t.y0; y < t.y1; ++y)
      image::fill_pixels(&image_.pixels[(size_t(y) * size_t(image_.width) + size_t(t.x0)) * 4],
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
    if (!image::copy_and_find_nonfinite(row, &image_.pixels[begin], n, isa_) || bad >= 0) continue;
    for (size_t q = 0; q < n; ++q)
      if (!std::isfinite(row[q])) {
        bad = int64_t(begin + q);
        break;
      }
  }
  first_bad_[tile] = bad;
}

FrameTargetSink::FrameTargetSink(FrameTargets& targets, const std::vector<Aov>& aovs)
    : targets_(targets),
      normal_(wants(aovs, Aov::kN)),
      mask_(wants(aovs, Aov::kMask)),
      coverage_(wants(aovs, Aov::kHighlight)) {}

void FrameTargetSink::tile_done(const raster::TileView& t) const {
  raster::Framebuffer& base = targets_.base;
  const size_t n = size_t(t.x1 - t.x0);
  for (int32_t y = t.y0; y < t.y1; ++y) {
    const size_t at = size_t(y) * size_t(base.width) + size_t(t.x0);
    if (t.uniform) {  // no AOV: only the colour target, every pixel the clear
      std::fill_n(&base.color[at], n, t.uniform->color);
      std::fill_n(&base.depth[at], n, t.uniform->depth);
      continue;
    }
    const size_t row = size_t(y - t.y0) * t.stride;
    std::copy_n(t.targets[kColourTarget] + row, n, &base.color[at]);
    std::copy_n(t.depth + row, n, &base.depth[at]);
    if (normal_) std::copy_n(t.targets[kNormalTarget] + row, n, &targets_.normal.color[at]);
    if (mask_) std::copy_n(t.targets[kMaskTarget] + row, n, &targets_.mask.color[at]);
    if (coverage_) std::copy_n(t.targets[kCoverageTarget] + row, n, &targets_.coverage.color[at]);
  }
}

void size_frame_targets(FrameTargets& targets, const std::vector<Aov>& aovs, int width,
                        int height) {
  auto size = [&](raster::Framebuffer& fb) {
    fb.width = width, fb.height = height;
    fb.color.resize(size_t(width) * height);
    fb.depth.resize(fb.color.size());  // read by resolve_box, never by the image
  };
  size(targets.base);
  if (wants(aovs, Aov::kN)) size(targets.normal);
  if (wants(aovs, Aov::kMask)) size(targets.mask);
  if (wants(aovs, Aov::kHighlight)) size(targets.coverage);
}

void resolve_and_pack(const scene::Scene& scene, const std::vector<Aov>& aovs, int width,
                      int height, FrameTargets& targets, ThreadPool& pool, VectorIsa isa,
                      image::Image& image) {
  const int ss = scene.image.samples;
  const raster::Framebuffer& base = targets.base;
  const bool want_n = wants(aovs, Aov::kN), want_mask = wants(aovs, Aov::kMask);
  const bool want_coverage = wants(aovs, Aov::kHighlight), want_z = wants(aovs, Aov::kZ);
  if (ss > 1) targets.resolved = raster::resolve_box(base, ss);
  const raster::Framebuffer& color = ss > 1 ? targets.resolved : base;
  if (want_n && ss > 1) targets.resolved_normal = raster::resolve_box(targets.normal, ss);
  if (want_mask && ss > 1) targets.resolved_mask = raster::resolve_box(targets.mask, ss);
  if (want_coverage && ss > 1)
    targets.resolved_coverage = raster::resolve_box(targets.coverage, ss);
  const raster::Framebuffer& normals = ss > 1 ? targets.resolved_normal : targets.normal;
  const raster::Framebuffer& mask = ss > 1 ? targets.resolved_mask : targets.mask;
  const raster::Framebuffer& coverage = ss > 1 ? targets.resolved_coverage : targets.coverage;
  // Depth resolves as the mean of view depths over the samples.
  std::vector<float>& view_depth = targets.view_depth;
  if (want_z) {
    view_depth.assign(size_t(width) * height, 0.0f);
    const double n = scene.camera.near, f = scene.camera.far;
    const bool ortho = scene.camera.projection == scene::Projection::kOrthographic;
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
  std::vector<std::string> channels = {"R", "G", "B", "A"};
  for (const Aov aov : aovs) {
    switch (aov) {
      case Aov::kZ:
        channels.push_back("Z");
        break;
      case Aov::kN:
        channels.insert(channels.end(), {"N.x", "N.y", "N.z"});
        break;
      case Aov::kMask:
        channels.push_back("mask");
        break;
      case Aov::kHighlight:
        channels.push_back("highlight");
        break;
    }
  }
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.resize(size_t(width) * height * channels.size());
  const size_t nc = channels.size();
  // Pack rows in parallel (fixed chunks of rows; each writes only its own pixels), and find
  // the first non-finite value per chunk so the error names the same pixel on any pool.
  const int64_t rows_per_chunk = 16;
  std::vector<int64_t>& first_bad = targets.first_bad;
  first_bad.assign(size_t((height + rows_per_chunk - 1) / rows_per_chunk), -1);
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "colour rows are copied as floats");
  parallel_for(pool, height, rows_per_chunk, [&](int64_t y0, int64_t y1) {
    const size_t begin = size_t(y0) * width, end = size_t(y1) * width;
    bool any_bad = false;
    if (aovs.empty()) {  // RGBA only: the colour rows are the image rows
      any_bad = image::copy_and_find_nonfinite(&color.color[begin].x, &image.pixels[begin * 4],
                                               (end - begin) * 4, isa);
    } else {
      for (size_t i = begin; i < end; ++i) {
        float* px = &image.pixels[i * nc];
        const glm::vec4 c = color.color[i];
        px[0] = c.r, px[1] = c.g, px[2] = c.b, px[3] = c.a;
        size_t k = 4;
        for (const Aov aov : aovs) {
          switch (aov) {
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
    if (!aovs.empty()) any_bad = image::copy_and_find_nonfinite(values, nullptr, count, isa);
    if (any_bad)
      for (size_t q = 0; q < count; ++q)
        if (!std::isfinite(values[q])) {
          first_bad[size_t(y0 / rows_per_chunk)] = int64_t(begin * nc + q);
          break;
        }
  });
  throw_if_nonfinite(first_bad, image, scene.path);
}

void throw_if_nonfinite(const std::vector<int64_t>& first_bad, const image::Image& image,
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

}  // namespace glint::render
