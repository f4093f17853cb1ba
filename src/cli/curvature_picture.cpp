#include "cli/curvature_picture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "glint/image/image.h"
#include "glint/raster/renderer.h"

namespace glint::cli {
namespace {

constexpr int kWidth = 900, kHeight = 700, kBar = 70;
const glm::vec4 kBackground(0.18f, 0.18f, 0.18f, 1.0f);

// The blue-white-red scale: -range blue, 0 white, +range red; linear in between, so a
// triangle whose vertices lie on one side of 0 interpolates it exactly.
glm::dvec3 diverging(double h, double range) {
  const double t = std::clamp(h / range, -1.0, 1.0);
  return t >= 0 ? glm::dvec3(1, 1 - t, 1 - t) : glm::dvec3(1 + t, 1 + t, 1);
}

// Window position (pixels, y down) and depth in [0, 1] -> clip space, w = 1.
glm::vec4 clip_from_window(double x, double y, double depth) {
  return glm::vec4(static_cast<float>(2 * x / kWidth - 1), static_cast<float>(1 - 2 * y / kHeight),
                   static_cast<float>(depth), 1.0f);
}

// Vertices given as clip positions with `count` varyings each, precomputed on the CPU (the
// picture is drawn once; nothing to gain from doing the view transform per draw).
class ArrayVertexShader final : public raster::VertexShader {
 public:
  ArrayVertexShader(int count, raster::Interpolation mode) {
    layout_.count = count;
    for (int k = 0; k < count; ++k) layout_.modes[k] = mode;
  }
  int32_t add(const glm::vec4& clip, std::initializer_list<float> varyings) {
    clip_.push_back(clip);
    values_.insert(values_.end(), varyings.begin(), varyings.end());
    return static_cast<int32_t>(clip_.size()) - 1;
  }
  int32_t size() const { return static_cast<int32_t>(clip_.size()); }
  raster::VaryingLayout varyings() const override { return layout_; }
  void shade_vertices(int32_t begin, int32_t end, glm::vec4* clip, float* varyings) const override {
    for (int32_t i = begin; i < end; ++i) {
      clip[i - begin] = clip_[i];
      for (int k = 0; k < layout_.count; ++k)
        varyings[(i - begin) * layout_.count + k] = values_[size_t(i) * layout_.count + k];
    }
  }

 private:
  raster::VaryingLayout layout_;
  std::vector<glm::vec4> clip_;
  std::vector<float> values_;
};

// The surface: varyings (H, n.x, n.y, n.z); colour by H, shaded by |n . toward| (two-sided:
// an open mesh's inside is shaded like its outside).
class CurvaturePixelShader final : public raster::PixelShader {
 public:
  CurvaturePixelShader(double range, const glm::dvec3& toward) : range_(range), toward_(toward) {}
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override {
    for (int i = 0; i < in.count; ++i) {
      const float* v = in.varyings + i * raster::kMaxVaryings;
      const glm::dvec3 n(v[1], v[2], v[3]);
      const double len = glm::length(n);
      // Interpolated normals of opposite vertices can cancel: no direction, darkest shade.
      const double facing = len > 1e-12 ? std::abs(glm::dot(n / len, toward_)) : 0.0;
      const glm::dvec3 c = (0.35 + 0.65 * facing) * diverging(v[0], range_);
      color[i] = glm::vec4(glm::vec3(c), 1.0f);
      keep[i] = 1;
    }
  }

 private:
  double range_;
  glm::dvec3 toward_;
};

// The overlay (lines, colour bar, tick): varyings are the linear RGB colour.
class ColourPixelShader final : public raster::PixelShader {
 public:
  void shade_pixels(const raster::FragmentBatch& in, glm::vec4* color,
                    uint8_t* keep) const override {
    for (int i = 0; i < in.count; ++i) {
      const float* v = in.varyings + i * raster::kMaxVaryings;
      color[i] = glm::vec4(v[0], v[1], v[2], 1.0f);
      keep[i] = 1;
    }
  }
};

// A quad of the overlay: corners a, b, c, d (window pixels, in order around it) at `depth`,
// each with its colour.
void add_quad(ArrayVertexShader& vs, std::vector<std::array<int32_t, 3>>& tris,
              const std::array<glm::dvec2, 4>& corner, double depth,
              const std::array<glm::dvec3, 4>& colour) {
  int32_t i[4];
  for (int k = 0; k < 4; ++k)
    i[k] = vs.add(clip_from_window(corner[k].x, corner[k].y, depth),
                  {float(colour[k].r), float(colour[k].g), float(colour[k].b)});
  tris.push_back({i[0], i[1], i[2]});
  tris.push_back({i[0], i[2], i[3]});
}

raster::DrawCall make_call(const raster::VertexShader& vs, int32_t vertex_count,
                           const raster::PixelShader& ps,
                           const std::vector<std::array<int32_t, 3>>& tris) {
  raster::DrawCall call;
  call.vertex_shader = &vs;
  call.pixel_shader = &ps;
  call.vertex_count = vertex_count;
  call.triangles = tris.data();
  call.triangle_count = static_cast<int32_t>(tris.size());
  call.state.cull = raster::CullMode::kNone;
  return call;
}

}  // namespace

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  // The element a full sort would put there (nth_element: linear, not n log n; a 1M-face
  // mesh's summary took six sorts of 500k values).
  const auto k =
      v.begin() + std::ptrdiff_t(std::min(v.size() - 1, size_t(q * (v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), k, v.end());
  return *k;
}

CurvaturePicture draw_curvature_picture(const mesh::TriangleMesh& mesh,
                                        const curvature::CurvatureField& f, ThreadPool& pool) {
  const double yaw = 0.6, pitch = 0.45;
  const glm::dvec3 right(std::cos(yaw), 0, -std::sin(yaw));
  const glm::dvec3 fwd0(std::sin(yaw), 0, std::cos(yaw));
  const glm::dvec3 up = std::cos(pitch) * glm::dvec3(0, 1, 0) - std::sin(pitch) * fwd0;
  const glm::dvec3 toward = glm::cross(right, up);  // towards the viewer
  const size_t nv = mesh.positions.size();
  glm::dvec3 lo(1e300), hi(-1e300);
  std::vector<glm::dvec3> view(nv);
  for (size_t v = 0; v < nv; ++v) {
    const glm::dvec3& p = mesh.positions[v];
    view[v] = glm::dvec3(glm::dot(p, right), glm::dot(p, up), glm::dot(p, toward));
    lo = glm::min(lo, view[v]);
    hi = glm::max(hi, view[v]);
  }
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, 1e-300});
  const double depth_span = std::max(hi.z - lo.z, 1e-300);
  const double scale = 0.9 * std::min(kWidth - kBar, kHeight) / span;
  const glm::dvec2 mid(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y));
  // Window pixels; depth in [0.1, 0.9], nearer the viewer smaller (DepthTest::kLess).
  auto window = [&](const glm::dvec3& q) {
    return glm::dvec3(0.5 * (kWidth - kBar) + (q.x - mid.x) * scale,
                      0.5 * kHeight - (q.y - mid.y) * scale, 0.1 + 0.8 * (hi.z - q.z) / depth_span);
  };

  std::vector<double> mean(nv), absmean(nv);
  for (size_t v = 0; v < nv; ++v) {
    mean[v] = 0.5 * (f.kappa_max[v] + f.kappa_min[v]);
    absmean[v] = std::abs(mean[v]);
  }
  const double range = std::max(percentile(absmean, 0.95), 1e-300);

  ArrayVertexShader surface_vs(4, raster::Interpolation::kNoPerspective);
  for (size_t v = 0; v < nv; ++v) {
    const glm::dvec3 w = window(view[v]);
    surface_vs.add(clip_from_window(w.x, w.y, w.z), {float(mean[v]), float(f.normal[v].x),
                                                     float(f.normal[v].y), float(f.normal[v].z)});
  }
  const CurvaturePixelShader surface_ps(range, toward);

  // The overlay: e_max lines (about 2,500, as thin quads drawn over the surface where they
  // lie within two mean edge lengths of the visible surface), the colour bar, its tick at 0.
  ArrayVertexShader overlay_vs(3, raster::Interpolation::kNoPerspective);
  std::vector<std::array<int32_t, 3>> overlay;
  const int32_t count = mesh.vertex_count();
  const int32_t step = std::max<int32_t>(1, count / 2500);
  const double half = 0.6 * std::max(f.mean_edge_length, 0.01 * span) * scale *
                      std::max(1.0, std::sqrt(static_cast<double>(step)));
  const double bias = 0.8 * 2 * f.mean_edge_length / depth_span;
  const glm::dvec3 ink(0.05);
  for (int32_t v = 0; v < count; v += step) {
    if (f.anisotropy_weight[v] < 0.5) continue;
    const glm::dvec3 c = window(view[v]);
    const glm::dvec2 d = half * glm::dvec2(glm::dot(f.e_max[v], right), -glm::dot(f.e_max[v], up));
    const double len = glm::length(d);
    // Across the line, 0.6 pixels each side; a line seen end-on is a dot of that size.
    const glm::dvec2 along = len > 0.6 ? d : glm::dvec2(0.6, 0);
    const glm::dvec2 across = 0.6 * glm::dvec2(-along.y, along.x) / glm::length(along);
    const glm::dvec2 o(c.x, c.y);
    add_quad(overlay_vs, overlay,
             {o - along - across, o + along - across, o + along + across, o - along + across},
             std::max(c.z - bias, 0.0), {ink, ink, ink, ink});
  }
  const double bx0 = kWidth - kBar + 20, bx1 = kWidth - 20, by0 = 30, by1 = kHeight - 30;
  const double bmid = 0.5 * (by0 + by1);
  const glm::dvec3 red = diverging(range, range), white = diverging(0, range),
                   blue = diverging(-range, range);
  add_quad(overlay_vs, overlay, {{{bx0, by0}, {bx1, by0}, {bx1, bmid}, {bx0, bmid}}}, 0.0,
           {red, red, white, white});
  add_quad(overlay_vs, overlay, {{{bx0, bmid}, {bx1, bmid}, {bx1, by1}, {bx0, by1}}}, 0.0,
           {white, white, blue, blue});
  const glm::dvec3 black(0);
  add_quad(overlay_vs, overlay,
           {{{bx0 - 10, bmid - 0.5},
             {bx1 + 10, bmid - 0.5},
             {bx1 + 10, bmid + 0.5},
             {bx0 - 10, bmid + 0.5}}},
           0.0, {black, black, black, black});
  const ColourPixelShader overlay_ps;

  raster::Renderer renderer(pool);
  raster::Framebuffer target(kWidth, kHeight, kBackground, 1.0f);
  renderer.draw(make_call(surface_vs, surface_vs.size(), surface_ps, mesh.triangles), target);
  raster::DrawCall lines = make_call(overlay_vs, overlay_vs.size(), overlay_ps, overlay);
  lines.state.depth_test = raster::DepthTest::kLessEqual;
  lines.state.depth_write = false;
  renderer.draw(lines, target);

  image::Image image(kWidth, kHeight, {"R", "G", "B"});
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      for (int k = 0; k < 3; ++k) image.pixels[image.offset(x, y, k)] = target.at(x, y)[k];
  return {std::move(image), range};
}

}  // namespace glint::cli
