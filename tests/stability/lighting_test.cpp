// Lighting cases of the stability suite (docs/stability.md, "Lighting"): L = -V, grazing
// light, light behind every face, shininess 1 and 1e4, the threshold at 0, 1 - 1e-7 and 1, a
// light colour of 0, 64 lights. Scenes are a plane facing an orthographic camera (closed
// forms per pixel) or a sphere with stylized highlights (the whole frame).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "glint/core/error.h"
#include "support.h"

using namespace glint;
using namespace glint::stability;

namespace {

// The plane y = 0 (normal +y) seen from straight above by an orthographic camera: every
// pixel of the central 64 x 64 is the plane. N = V = (0, 1, 0) exactly.
std::string plane_scene(const std::string& lights, const std::string& material,
                        const std::string& extra = "") {
  return R"({"image": {"width": 64, "height": 64},
    "camera": {"projection": "orthographic", "position": [0, 5, 0], "up": [0, 0, -1], "height": 1.5},
    "lights": )" +
         lights + R"(, "material": )" + material + R"(,
    "mesh": {"procedural": "plane", "size": 2, "resolution_u": 4, "resolution_v": 4})" +
         extra + "}";
}

std::string sphere_scene(const std::string& lights, const std::string& material,
                         const std::string& highlights) {
  return R"({"image": {"width": 96, "height": 96},
    "camera": {"projection": "orthographic", "position": [0, 0, 6], "height": 2.6},
    "lights": )" +
         lights + R"(, "material": )" + material + R"(,
    "mesh": {"procedural": "sphere", "resolution_u": 48, "resolution_v": 24},
    "highlights": )" +
         highlights + "}";
}

// Largest |pixel - c| over the RGB of every pixel (all of them show the plane).
double max_error(const image::Image& im, glm::dvec3 c) {
  double e = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int k = 0; k < 3; ++k) e = std::max(e, std::abs(double(im.at(x, y, k)) - c[k]));
  return e;
}

const glm::dvec3 kAlbedo(0.8, 0.3, 0.2);

// Blinn-Phong of material.h in double for the plane: N = V = +y, directional light l.
glm::dvec3 plane_colour(glm::dvec3 l, double ka, double kd, double ks, double n) {
  l = glm::normalize(l);
  glm::dvec3 c = ka * kAlbedo;
  if (l.y > 0) {
    const glm::dvec3 h = glm::normalize(l + glm::dvec3(0, 1, 0));
    c += kd * l.y * kAlbedo + glm::dvec3(ks * std::pow(std::max(h.y, 0.0), n));
  }
  return c;
}

}  // namespace

TEST_CASE("lighting: L = -V exactly: H undefined, finite, only the ambient term") {
  // Orthographic eye along +z, light along -z: every visible fragment faces away from the
  // light; at the silhouette interpolated normals may face it, where H = normalize(0).
  for (const char* shading : {"phong", "gouraud", "cartoon"}) {
    const std::string material =
        std::string(R"({"shading": ")") + shading + R"(", "ks": 0.5, "cartoon_specular": true})";
    const Rendered r = render_text(
        sphere_scene(R"([{"type": "directional", "direction": [0, 0, -1]}])", material, "{}"));
    REQUIRE(image_finite(r.result.image));
    CHECK(r.result.projectors.empty());  // H = 0 at every vertex: no point, no projector
    // Phong and Gouraud: every sphere pixel is exactly the ambient term k_a albedo.
    if (std::string(shading) != "cartoon") {
      const glm::vec3 ambient = 0.1f * glm::vec3(kAlbedo);
      int64_t sphere = 0, other = 0;
      const image::Image& im = r.result.image;
      for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
          const glm::vec3 c(im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2));
          if (c == glm::vec3(0)) continue;  // background
          ++sphere;
          other += c != ambient;
        }
      STABILITY_FIGURE("L = -V, %s: %lld sphere pixels, %lld not ambient", shading,
                       (long long)sphere, (long long)other);
      CHECK(sphere > 1000);
      CHECK(other == 0);
    }
  }
}

TEST_CASE("lighting: grazing light (N.L = 1e-7): the closed form, no projector") {
  const double g = 1e-7;
  const glm::dvec3 l(std::sqrt(1 - g * g), g, 0);
  char lights[128];
  std::snprintf(lights, sizeof lights,
                R"([{"type": "directional", "direction": [%.17g, %.17g, 0]}])", l.x, l.y);
  const Rendered r =
      render_text(plane_scene(lights, R"({"ks": 0.5, "shininess": 40})", R"(, "highlights": {})"));
  REQUIRE(image_finite(r.result.image));
  const double e = max_error(r.result.image, plane_colour(l, 0.1, 0.7, 0.5, 40));
  STABILITY_FIGURE("grazing N.L = 1e-7: max error %.3g against the double closed form", e);
  CHECK(e < 1e-6);
  CHECK(r.result.projectors.empty());  // a flat plane under a directional light: no point
}

TEST_CASE("lighting: light behind every face: exactly the ambient term, no projector") {
  const Rendered r =
      render_text(plane_scene(R"([{"type": "directional", "direction": [0.3, -1, 0.2]}])",
                              R"({"ks": 0.5})", R"(, "highlights": {})"));
  REQUIRE(image_finite(r.result.image));
  const glm::vec3 ambient = 0.1f * glm::vec3(kAlbedo);
  CHECK(max_error(r.result.image, glm::dvec3(ambient)) == 0.0);
  CHECK(r.result.projectors.empty());
}

TEST_CASE("lighting: shininess 1 and 1e4: the closed form within float's bound") {
  // H at a fixed angle a from N: N.H = cos(a); cos(a)^1e4 = 1/2 at a = sqrt(2 ln 2 / 1e4).
  for (const double n : {1.0, 1e4}) {
    const double a = n == 1.0 ? 0.3 : std::sqrt(2 * std::log(2.0) / 1e4);
    const glm::dvec3 l(std::sin(2 * a), std::cos(2 * a), 0);
    char lights[128], material[96];
    std::snprintf(lights, sizeof lights,
                  R"([{"type": "directional", "direction": [%.17g, %.17g, 0]}])", l.x, l.y);
    std::snprintf(material, sizeof material, R"({"ks": 0.5, "shininess": %g})", n);
    const Rendered r = render_text(plane_scene(lights, material));
    REQUIRE(image_finite(r.result.image));
    const glm::dvec3 truth = plane_colour(l, 0.1, 0.7, 0.5, n);
    const double e = max_error(r.result.image, truth);
    STABILITY_FIGURE("shininess %g: specular %.4f, max error %.3g (float N.H to the power n)", n,
                     0.5 * std::pow(std::cos(a), n), e);
    // float N.H carries ~6e-8 relative error; the power multiplies it by n.
    CHECK(e < 1e-6 + n * 6e-8 * 0.5);
  }
}

TEST_CASE("lighting: threshold s_t at 0 and 1 - 1e-7 sizes the projector, 1 is an error") {
  // The highlight API takes s_t in [0, 1); the scene format caps it at 0.999999.
  const mesh::ProceduralMesh pm = uv_sphere(1.0, 48, 24);
  const Chain c = analyse(pm.mesh);
  const auto points = points_of(c.mesh, c.frames, directional(glm::dvec3(0.3, 0.4, 1)),
                                orthographic(glm::dvec3(0, 0, 1)));
  REQUIRE(points.size() == 1);
  double half[2] = {0, 0};
  int k = 0;
  for (const double s : {0.0, 1 - 1e-7}) {
    highlight::ProjectorParams params;
    params.threshold = s;
    highlight::validate_projector_params(params, "stability", "projector");
    const highlight::Projector p = highlight::make_projector(points[0], params);
    REQUIRE(projector_finite(p));
    // Eq. 9 maps the point to the texture's centre and right + half_right to its edge.
    const glm::dmat4 m = highlight::projector_clip_from_object(p);
    const glm::dvec2 centre = highlight::projector_texcoord(m, p.centre);
    const glm::dvec2 edge = highlight::projector_texcoord(m, p.centre + p.half_right * p.right);
    CHECK(std::abs(centre.x - 0.5) < 1e-12);
    CHECK(std::abs(edge.x - 1.0) < 1e-9);
    half[k++] = p.half_right;
  }
  // The same point, the same rho: the half-sizes are in the ratio sqrt(1 - s^2) of eq. 8.
  const double s = 1 - 1e-7;
  const double ratio = half[1] / half[0], expected = std::sqrt(1 - s * s);
  STABILITY_FIGURE("threshold 1 - 1e-7: half-size ratio %.6g, sqrt(1 - s^2) = %.6g (relative %.2g)",
                   ratio, expected, std::abs(ratio / expected - 1));
  CHECK(std::abs(ratio / expected - 1) < 1e-12);
  // Through a whole frame at the scene format's largest threshold: finite, one projector.
  const Rendered r =
      render_text(sphere_scene(R"([{"type": "directional", "direction": [0.3, 0.4, 1]}])",
                               R"({"ks": 0})", R"({"threshold": 0.999999})"));
  REQUIRE(image_finite(r.result.image));
  REQUIRE(r.result.projectors.size() == 1);
  CHECK(projector_finite(r.result.projectors[0].projector));
  // s_t = 1: a region of zero size. Invalid, and said so, in the API and in a scene.
  highlight::ProjectorParams one;
  one.threshold = 1.0;
  CHECK_THROWS_WITH_AS(highlight::validate_projector_params(one, "stability", "projector"),
                       doctest::Contains("threshold"), InputError);
  CHECK_THROWS_WITH_AS(render_text(sphere_scene("[{}]", "{}", R"({"threshold": 1})")),
                       doctest::Contains("/highlights/threshold"), InputError);
}

TEST_CASE("lighting: a light colour of 0: the ambient image, the highlight only by its alpha") {
  const std::string lights =
      R"([{"type": "directional", "direction": [0.3, 0.4, 1], "color": [0, 0, 0]}])";
  for (const char* blend : {"add", "over"}) {
    const Rendered r = render_text(
        sphere_scene(lights, R"({"ks": 0.5})", std::string(R"({"blend": ")") + blend + "\"}"),
        {"highlight"});
    REQUIRE(image_finite(r.result.image));
    REQUIRE(r.result.projectors.size() == 1);
    const image::Image& im = r.result.image;
    const int h = im.channel_index("highlight");
    const glm::vec3 ambient = 0.1f * glm::vec3(kAlbedo);
    int64_t wrong = 0, covered = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        const glm::vec3 c(im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2));
        if (c == glm::vec3(0) && im.at(x, y, h) == 0.0f) continue;  // background
        const float a = im.at(x, y, h);
        covered += a > 0;
        // add: + 0; over: the black highlight darkens by its coverage, c = (1 - a) ambient.
        const glm::vec3 expected = std::string(blend) == "add" ? ambient : (1.0f - a) * ambient;
        wrong += glm::length(c - expected) > 1e-7f;
      }
    STABILITY_FIGURE("light colour 0, blend %s: %lld highlight pixels, %lld off the closed form",
                     blend, (long long)covered, (long long)wrong);
    CHECK(covered > 20);
    CHECK(wrong == 0);
  }
}

TEST_CASE("lighting: 64 lights: the same as one light 64 times as bright, 64 equal projectors") {
  std::string many = "[", one = R"([{"type": "directional", "direction": [0.3, 0.4, 1]}])";
  for (int i = 0; i < 64; ++i)
    many +=
        std::string(i ? "," : "") +
        R"({"type": "directional", "direction": [0.3, 0.4, 1], "color": [0.015625, 0.015625, 0.015625]})";
  many += "]";
  const Rendered a = render_text(sphere_scene(one, R"({"ks": 0.5})", R"({"blend": "add"})"));
  const Rendered b = render_text(sphere_scene(many, R"({"ks": 0.5})", R"({"blend": "add"})"));
  REQUIRE(image_finite(b.result.image));
  REQUIRE(a.result.projectors.size() == 1);
  REQUIRE(b.result.projectors.size() == 64);
  bool same = true;
  for (const auto& p : b.result.projectors)
    same = same && p.point.position == a.result.projectors[0].point.position &&
           p.projector.half_right == a.result.projectors[0].projector.half_right &&
           p.triangles == a.result.projectors[0].triangles;
  CHECK(same);
  // The base pass sums 64 terms of 1/64 (exact scalings) instead of one: rounding only.
  // (The highlights: 64 textures of tint 1/64 added, against one of tint 1.)
  double e = 0;  // RGB (alpha: each additive highlight adds its own coverage)
  const image::Image &ia = a.result.image, &ib = b.result.image;
  for (int y = 0; y < ia.height; ++y)
    for (int x = 0; x < ia.width; ++x)
      for (int ch = 0; ch < 3; ++ch)
        e = std::max(e, std::abs(double(ia.at(x, y, ch)) - double(ib.at(x, y, ch))));
  STABILITY_FIGURE("64 lights: max difference %.3g from one light of 64 times the colour", e);
  CHECK(e < 1e-5);
}
