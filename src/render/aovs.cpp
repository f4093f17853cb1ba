// The AOVs of a frame (their names, passes and channels) and the frame's output stage: the
// tile sinks, which resolve and pack the image tile by tile (see frame_stages.h).
#include "glint/render/aovs.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include <glm/common.hpp>

#include "glint/core/error.h"
#include "glint/image/fill_pixels.h"
#include "glint/image/nonfinite.h"
#include "glint/image/row_stores.h"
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

// The sinks' row copy: row[0, count) into pixels[begin, begin + count) with its non-finite
// scan; while bad < 0, the index of the row's first non-finite value (if any) goes into bad,
// so that rows copied in order leave the smallest index of them.
void copy_row(const float* row, std::vector<float>& pixels, size_t begin, size_t count,
              VectorIsa isa, image::RowStores stores, int64_t& bad) {
  if (!image::copy_and_find_nonfinite(row, &pixels[begin], count, isa, stores) || bad >= 0) return;
  for (size_t q = 0; q < count; ++q)
    if (!std::isfinite(row[q])) {
      bad = int64_t(begin + q);
      return;
    }
}

bool wants(const std::vector<Aov>& aovs, Aov aov) {
  return std::find(aovs.begin(), aovs.end(), aov) != aovs.end();
}

// Whether depth is linear in view space (an orthographic camera) for the Z AOV's resolve: one
// exhaustive switch, so that a new camera kind is a compile error here, not a perspective one.
bool orthographic(scene::Projection projection) {
  switch (projection) {
    case scene::Projection::kPerspective:
      return false;
    case scene::Projection::kOrthographic:
      return true;
  }
  return false;
}

}  // namespace

AovPasses::AovPasses(const FrameInputs& inputs, const PreparedScene& prepared,
                     const shading::SurfaceUniforms& uniforms,
                     const raster::VertexShader& surface_vs, const std::vector<Aov>& aovs)
    : prepared_(prepared), surface_vs_(surface_vs), aovs_(aovs) {
  if (!wants(aovs, Aov::kMask)) return;    // an RGBA frame allocates nothing here
  mask_ps_.reserve(inputs.lights.size());  // no reallocation after: calls point at them
  for (size_t i = 0; i < inputs.lights.size(); ++i)
    mask_ps_.emplace_back(uniforms, int(i), float(inputs.lights[i].settings.projector.threshold));
}

int32_t AovPasses::append(const raster::DrawCall* highlight, std::vector<raster::DrawCall>& calls,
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
  int32_t coverage = -1;
  if (wants(aovs_, Aov::kHighlight)) {
    program.push_back(TileCommand::clear(kCoverageTarget, glm::vec4(0)));
    if (highlight_draw) {
      raster::DrawCall call = *highlight_draw;
      call.state.blend = raster::BlendMode::kPremultipliedOver;
      coverage = int32_t(calls.size());
      program.push_back(TileCommand::draw(coverage, kCoverageTarget));
      calls.push_back(call);
    }
  }
  return coverage;
}

ImageTileSink::ImageTileSink(image::Image& image, std::vector<int64_t>& first_bad, VectorIsa isa,
                             image::RowStores stores)
    : image_(image),
      first_bad_(first_bad),
      tiles_x_((image.width + raster::kTileSize - 1) / raster::kTileSize),
      isa_(isa),
      stores_(stores) {}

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
                         size_t(t.x1 - t.x0), rgba, isa_, stores_);
    if (stores_ == image::RowStores::kStreaming) image::store_fence();
    for (int k = 0; k < 4 && bad < 0; ++k)
      if (!std::isfinite(c[k]))
        bad = int64_t((size_t(t.y0) * size_t(image_.width) + size_t(t.x0)) * 4 + size_t(k));
    first_bad_[tile] = bad;
    return;
  }
  for (int32_t y = t.y0; y < t.y1; ++y) {
    const size_t begin = (size_t(y) * size_t(image_.width) + size_t(t.x0)) * 4;
    const float* row = &t.color[size_t(y - t.y0) * t.stride].x;
    copy_row(row, image_.pixels, begin, n, isa_, stores_, bad);
  }
  if (stores_ == image::RowStores::kStreaming) image::store_fence();  // before the task ends
  first_bad_[tile] = bad;
}

std::vector<std::string> image_channels(const std::vector<Aov>& aovs) {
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
  return channels;
}

ResolveTileSink::ResolveTileSink(const scene::Scene& scene, const std::vector<Aov>& aovs,
                                 image::Image& image, std::vector<int64_t>& first_bad,
                                 VectorIsa isa, image::RowStores stores)
    : aovs_(aovs),
      image_(image),
      first_bad_(first_bad),
      ss_(scene.image.samples),
      tiles_x_((image.width + raster::kTileSize - 1) / raster::kTileSize),
      near_(scene.camera.near),
      far_(scene.camera.far),
      ortho_(orthographic(scene.camera.projection)),
      isa_(isa),
      stores_(stores) {}

void ResolveTileSink::tile_done(const raster::TileView& t) const {
  const int ss = ss_;
  const int x0 = t.x0 / ss, y0 = t.y0 / ss, x1 = t.x1 / ss, y1 = t.y1 / ss;  // output pixels
  const size_t nc = image_.channels.size(), width = size_t(image_.width);
  const float n = float(ss * ss);
  // A uniform view (no AOV pass: target_count 1) holds its clear in every sample.
  const glm::vec4 clear_color = t.uniform ? t.uniform->color : glm::vec4(0.0f);
  const float clear_depth = t.uniform ? t.uniform->depth : 0.0f;
  // A uniform view's every output pixel: its ss^2 clear samples resolved, once a view.
  glm::vec4 uniform_value = clear_color;
  if (t.uniform && ss > 1) {
    glm::vec4 sum(0.0f);
    for (int q = 0; q < ss * ss; ++q) sum += clear_color;
    uniform_value = sum / n;
  }
  // Output pixel (x, y) of colour target k, resolved as raster::resolve_box does: the
  // samples summed row by row, left to right, then divided by ss^2 (at one sample, the
  // sample itself).
  auto resolve = [&](int k, int x, int y) {
    if (t.uniform) {
      GLINT_CHECK(k == kColourTarget);
      return uniform_value;
    }
    const glm::vec4* p =
        t.targets[size_t(k)] + size_t(y * ss - t.y0) * t.stride + size_t(x * ss - t.x0);
    if (ss == 1) return *p;
    glm::vec4 sum(0.0f);
    for (int sy = 0; sy < ss; ++sy)
      for (int sx = 0; sx < ss; ++sx) sum += p[size_t(sy) * t.stride + size_t(sx)];
    return sum / n;
  };
  // Z: the mean of the samples' view depths, inverting z_ndc = f (z - n) / (z (f - n))
  // (perspective) or (z - n) / (f - n).
  auto view_depth = [&](int x, int y) {
    const double nd = near_, fd = far_;
    double sum = 0;
    for (int sy = 0; sy < ss; ++sy)
      for (int sx = 0; sx < ss; ++sx) {
        const double d =
            t.uniform ? clear_depth
                      : t.depth[size_t(y * ss + sy - t.y0) * t.stride + size_t(x * ss + sx - t.x0)];
        sum += ortho_ ? nd + d * (fd - nd) : nd * fd / (fd - d * (fd - nd));
      }
    return float(sum / (ss * ss));
  };
  // Each output row packed, piece by piece, into `row` (on the stack, in the image's layout),
  // then copied into the image with its non-finite scan in one pass (streamed into a large
  // image: stores_). A piece is the whole row but for frames of more than 16 channels (an AOV
  // named more than once); pieces and rows in order, so the first non-finite value found is
  // the smallest index of the tile's.
  constexpr size_t kRowFloats = size_t(raster::kTileSize) * 16;
  GLINT_CHECK(nc <= kRowFloats);
  const int piece = int(kRowFloats / nc);
  alignas(32) float row[kRowFloats];
  int64_t bad = -1;
  // A uniform view's rows are all the same values (its colour and Z do not depend on the
  // pixel): one row packed serves every row, where a row is one piece.
  const bool same_rows = t.uniform && piece >= x1 - x0;
  for (int y = y0; y < y1; ++y)
    for (int p0 = x0; p0 < x1; p0 += piece) {
      const int p1 = std::min(x1, p0 + piece);
      for (int x = p0; x < p1 && (!same_rows || y == y0); ++x) {
        float* px = &row[size_t(x - p0) * nc];
        const glm::vec4 c = resolve(kColourTarget, x, y);
        px[0] = c.r, px[1] = c.g, px[2] = c.b, px[3] = c.a;
        size_t k = 4;
        for (const Aov aov : aovs_) {
          switch (aov) {
            case Aov::kZ:
              px[k++] = view_depth(x, y);
              break;
            case Aov::kN: {
              const glm::vec4 nn = resolve(kNormalTarget, x, y);
              px[k++] = nn.x, px[k++] = nn.y, px[k++] = nn.z;
              break;
            }
            case Aov::kMask:
              px[k++] = resolve(kMaskTarget, x, y).r;
              break;
            case Aov::kHighlight:
              px[k++] = resolve(kCoverageTarget, x, y).a;
              break;
          }
        }
      }
      const size_t begin = (size_t(y) * width + size_t(p0)) * nc;
      const size_t count = size_t(p1 - p0) * nc;
      copy_row(row, image_.pixels, begin, count, isa_, stores_, bad);
    }
  if (stores_ == image::RowStores::kStreaming) image::store_fence();  // before the task ends
  first_bad_[size_t(y0 / raster::kTileSize) * size_t(tiles_x_) + size_t(x0 / raster::kTileSize)] =
      bad;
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
