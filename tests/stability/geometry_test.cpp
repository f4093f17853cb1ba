// Geometry cases of the stability suite (docs/stability.md, "Geometry"): curvature, frames,
// specular points and projectors on degenerate, extreme and hostile meshes. Each case checks
// that every output is finite AND a closed form, an invariance or a count.
#include <doctest/doctest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "glint/curvature/orientation.h"
#include "glint/curvature/principal_frame.h"
#include "support.h"

using namespace glint;
using namespace glint::stability;
using highlight::SpecularPoint;

namespace {

double angle_between(glm::dvec3 a, glm::dvec3 b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The maximum specular point of a sphere of radius R about `centre` under a directional light
// and an orthographic eye: centre + R H.
glm::dvec3 sphere_point(glm::dvec3 centre, double radius, glm::dvec3 l, glm::dvec3 v) {
  return centre + radius * glm::normalize(glm::normalize(l) + glm::normalize(v));
}

// The triangle whose centroid is nearest the direction d (outward mesh).
int32_t triangle_towards(const mesh::TriangleMesh& m, glm::dvec3 d) {
  int32_t best = 0;
  double best_dot = -2;
  for (int32_t t = 0; t < m.triangle_count(); ++t) {
    const auto& tri = m.triangles[t];
    const glm::dvec3 c = (m.positions[tri[0]] + m.positions[tri[1]] + m.positions[tri[2]]) / 3.0;
    const double k = glm::dot(glm::normalize(c), glm::normalize(d));
    if (k > best_dot) best_dot = k, best = t;
  }
  return best;
}

// The ball radius of the sphere cases. Not 0.5: on the 24 x 12 sphere some vertex pairs are
// exactly 0.5 apart (2 sin 75 sin 15 = 1/2), and the paper's ball, a step function of the
// distance, then takes or drops them with the last bit of rounding (docs/stability.md).
constexpr double kRadius = 0.47;

curvature::CurvatureOptions with_radius(double radius) {
  curvature::CurvatureOptions o;
  o.radius = radius;
  return o;
}

const glm::dvec3 kEye(0, 0, 1);

}  // namespace

TEST_CASE("geometry: flat plane: kappa = 0, the fallback frame, a projector of radius_bound") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kPlane;
  p.resolution_u = p.resolution_v = 16;
  curvature::CurvatureOptions o;
  o.fallback_reference = glm::dvec3(1, 0, 0);  // tangent to the plane (normal +y)
  const Chain c = analyse(mesh::make_procedural(p).mesh, o);
  REQUIRE(field_finite(c.curvature));
  double kappa = 0, frame = 0;
  for (int v = 0; v < c.mesh.vertex_count(); ++v) {
    kappa =
        std::max({kappa, std::abs(c.curvature.kappa_max[v]), std::abs(c.curvature.kappa_min[v])});
    frame = std::max(frame, glm::length(c.curvature.e_max[v] - glm::dvec3(1, 0, 0)));
    CHECK(c.curvature.anisotropy_weight[v] == 0);
  }
  CHECK(kappa < 1e-12);
  CHECK(frame < 1e-12);
  // A point light and a perspective eye: the mirror point of the light in the plane y = 0.
  highlight::ObjectLight light;
  light.kind = highlight::LightKind::kPoint;
  light.position = glm::dvec3(0.3, 2.0, -0.2);
  highlight::ObjectEye eye;
  eye.position = glm::dvec3(-0.4, 3.0, 0.5);
  const auto points = points_of(c.mesh, c.frames, light, eye);
  REQUIRE(points.size() == 1);
  REQUIRE(point_finite(points[0]));
  // Heights 2 and 3 above the plane: the mirror point is 2/5 of the way from light to eye.
  const glm::dvec3 mirror = light.position + (eye.position - light.position) * (2.0 / 5.0);
  const glm::dvec3 expected(mirror.x, 0, mirror.z);
  const double error = glm::distance(points[0].position, expected);
  STABILITY_FIGURE("flat plane: mirror point error %.3g (edge 0.125), max |kappa| %.3g", error,
                   kappa);
  CHECK(error < 1e-3);
  highlight::ProjectorParams params;
  params.radius_bound = 0.5;
  const highlight::Projector pr = highlight::make_projector(points[0], params);
  REQUIRE(projector_finite(pr));
  const double bounded = std::sqrt(1.0 - 0.9 * 0.9) * 0.5;
  CHECK(pr.half_right == bounded);
  CHECK(pr.half_up == bounded);
}

TEST_CASE("geometry: sphere: umbilic everywhere, no spin as the light moves, IoU bound") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 3;
  const mesh::ProceduralMesh pm = mesh::make_procedural(p);
  const Chain c = analyse(pm.mesh);
  REQUIRE(field_finite(c.curvature));
  double weight = 0;
  for (double w : c.curvature.anisotropy_weight) weight = std::max(weight, w);
  CHECK(weight == 0);  // the fallback frame at every vertex: nothing for noise to spin
  // The light sweeps 60 degrees: the projector's right stays the reference projected on the
  // tangent plane (the fallback), so the highlight turns only with the surface.
  const glm::dvec3 reference(0, 1, 0);
  double spin = 0;
  int count = 0;
  for (int k = 0; k <= 30; ++k) {
    const double a = glm::radians(2.0 * k - 30.0);
    const auto points =
        points_of(c.mesh, c.frames, directional(glm::dvec3(std::sin(a), 0.3, std::cos(a))),
                  orthographic(kEye));
    REQUIRE(points.size() == 1);
    REQUIRE(point_finite(points[0]));
    const highlight::Projector pr = highlight::make_projector(points[0], {});
    REQUIRE(projector_finite(pr));
    spin =
        std::max(spin, angle_between(pr.right, curvature::fallback_direction(pr.axis, reference)));
    ++count;
  }
  // IoU of the projected circle against the thresholded Phong region (the default ball).
  const Rendered r = render_text(R"({
    "image": {"width": 128, "height": 128},
    "camera": {"projection": "orthographic", "position": [0, 0, 6], "height": 3.2},
    "lights": [{"type": "directional", "direction": [0.5, 0.6, 1.0]}],
    "material": {"ks": 0},
    "mesh": {"procedural": "sphere", "resolution_u": 64, "resolution_v": 32},
    "highlights": {"texture": "circle", "threshold": 0.9}})",
                                 {"mask", "highlight"});
  REQUIRE(image_finite(r.result.image));
  const image::Image& im = r.result.image;
  const int m = im.channel_index("mask"), h = im.channel_index("highlight");
  int64_t both = 0, either = 0, mask = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const bool a = im.at(x, y, m) > 0.5f, b = im.at(x, y, h) > 0.5f;
      both += a && b, either += a || b, mask += a;
    }
  const double iou = either ? double(both) / double(either) : 0;
  STABILITY_FIGURE("sphere: spin %.3g deg over %d light directions; IoU %.3f (%lld mask px)",
                   glm::degrees(spin), count, iou, (long long)mask);
  CHECK(spin < glm::radians(0.5));
  CHECK(mask > 100);
  CHECK(iou > 0.9);
}

TEST_CASE("geometry: ellipsoid within 1e-6 of a sphere: continuous with the sphere") {
  const mesh::ProceduralMesh sphere = uv_sphere(1.0, 32, 16);
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kEllipsoid;
  p.radii = glm::dvec3(1.0, 1.0 + 1e-6, 1.0);
  p.resolution_u = 32;
  p.resolution_v = 16;
  const mesh::ProceduralMesh ellipsoid = mesh::make_procedural(p);
  REQUIRE(ellipsoid.mesh.vertex_count() == sphere.mesh.vertex_count());
  const curvature::CurvatureOptions o = with_radius(kRadius);
  const Chain a = analyse(sphere.mesh, o), b = analyse(ellipsoid.mesh, o);
  REQUIRE(field_finite(b.curvature));
  double dk = 0, de = 0;
  for (int v = 0; v < a.mesh.vertex_count(); ++v) {
    dk = std::max({dk, std::abs(a.curvature.kappa_max[v] - b.curvature.kappa_max[v]),
                   std::abs(a.curvature.kappa_min[v] - b.curvature.kappa_min[v])});
    de = std::max(de, angle_between(a.curvature.e_max[v], b.curvature.e_max[v]));
  }
  const glm::dvec3 l(0.4, 0.5, 1.0);
  const auto pa = points_of(a.mesh, a.frames, directional(l), orthographic(kEye));
  const auto pb = points_of(b.mesh, b.frames, directional(l), orthographic(kEye));
  REQUIRE(pa.size() == 1);
  REQUIRE(pb.size() == 1);
  REQUIRE(point_finite(pb[0]));
  const highlight::Projector ra = highlight::make_projector(pa[0], {});
  const highlight::Projector rb = highlight::make_projector(pb[0], {});
  const double dp = glm::distance(pa[0].position, pb[0].position);
  const double ds =
      std::max(std::abs(ra.half_right / rb.half_right - 1), std::abs(ra.half_up / rb.half_up - 1));
  STABILITY_FIGURE("ellipsoid 1e-6: |dkappa| %.3g, e_max %.3g rad, point %.3g, half sizes %.3g rel",
                   dk, de, dp, ds);
  CHECK(dk < 1e-5);
  CHECK(de < 1e-5);
  CHECK(dp < 1e-5);
  CHECK(ds < 1e-5);
}

TEST_CASE("geometry: cylinder: kappa_min = 0, rho bounded by radius_bound") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kCylinder;
  p.resolution_u = 48;
  p.resolution_v = 16;
  const Chain c = analyse(mesh::make_procedural(p).mesh);
  REQUIRE(field_finite(c.curvature));
  highlight::SpecularPointOptions options;
  options.ridges = true;  // a line of maxima: the paper's solve finds none
  const auto points =
      points_of(c.mesh, c.frames, directional(glm::dvec3(1, 0, 1)), orthographic(kEye), options);
  REQUIRE(points.size() == 1);
  REQUIRE(point_finite(points[0]));
  highlight::ProjectorParams params;
  params.radius_bound = 2.0;
  const highlight::Projector pr = highlight::make_projector(points[0], params);
  REQUIRE(projector_finite(pr));
  const double s = std::sqrt(1.0 - 0.9 * 0.9);
  STABILITY_FIGURE("cylinder: kappa_min %.3g, kappa_max %.4f at the point; half_up %.4f = r bound",
                   points[0].kappa_min, points[0].kappa_max, pr.half_up);
  CHECK(std::abs(points[0].kappa_min) < 0.5);
  CHECK(pr.half_up == s * 2.0);  // along e_min: bounded by r exactly
  CHECK(pr.half_right == doctest::Approx(s * 1.0).epsilon(0.1));  // 1/kappa_max ~ R
}

TEST_CASE("geometry: saddle: opposite signs, the signed dihedral resolves them, unsigned not") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kSaddle;
  p.saddle_scale = 0.5;
  const mesh::ProceduralMesh pm = mesh::make_procedural(p);
  const Chain s = analyse(pm.mesh);
  curvature::CurvatureOptions u;
  u.unsigned_dihedral = true;
  const Chain g = analyse(pm.mesh, u);
  REQUIRE(field_finite(s.curvature));
  REQUIRE(field_finite(g.curvature));
  // The centre vertex (0, 0, 0): kappa = +-2 saddle_scale = +-1 exactly.
  int centre = 0;
  for (int v = 0; v < pm.mesh.vertex_count(); ++v)
    if (glm::length(pm.mesh.positions[v]) < glm::length(pm.mesh.positions[centre])) centre = v;
  REQUIRE(pm.truth[centre].kappa_max == doctest::Approx(1.0));
  const double smax = s.curvature.kappa_max[centre], smin = s.curvature.kappa_min[centre];
  const double umin = g.curvature.kappa_min[centre];
  STABILITY_FIGURE("saddle centre: signed (%.3f, %.3f), unsigned kappa_min %.3f (truth +-1)", smax,
                   smin, umin);
  CHECK(smax == doctest::Approx(1.0).epsilon(0.15));
  CHECK(smin == doctest::Approx(-1.0).epsilon(0.15));
  CHECK(umin > 0.5);  // the paper's |beta| loses the sign
}

TEST_CASE("geometry: cube: sharp edges, finite, one point exactly on the corner") {
  mesh::TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back(glm::dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.source = "cube";
  const Chain c = analyse(m);
  REQUIRE(field_finite(c.curvature));
  CHECK(c.curvature.skipped.empty());
  for (int v = 0; v < 8; ++v)
    CHECK(glm::dot(c.curvature.normal[v], glm::normalize(m.positions[v] - glm::dvec3(0.5))) >
          0.999);
  // Light and eye along the corner's diagonal: H equals vertex 7's normal exactly.
  const glm::dvec3 d(1, 1, 1);
  highlight::SpecularPointStats stats;
  const auto points = points_of(c.mesh, c.frames, directional(d), orthographic(d), {}, &stats);
  REQUIRE(points.size() == 1);
  REQUIRE(point_finite(points[0]));
  const double error = glm::distance(points[0].position, glm::dvec3(1, 1, 1));
  STABILITY_FIGURE("cube: corner point error %.3g, %lld candidates merged into one", error,
                   (long long)points[0].merged);
  CHECK(error < 1e-12);
}

TEST_CASE("geometry: slivers of aspect ratio 1e3 and 1e6: finite, the sphere's point kept") {
  const mesh::ProceduralMesh base = uv_sphere(1.0, 24, 12);
  const glm::dvec3 l(0.3, 0.5, 1.0);
  const glm::dvec3 truth = sphere_point(glm::dvec3(0), 1.0, l, kEye);
  const curvature::CurvatureOptions o = with_radius(kRadius);
  const Chain plain = analyse(base.mesh, o);
  for (const double aspect : {1e3, 1e6}) {
    mesh::TriangleMesh m = base.mesh;
    // Split the triangle holding the point by a vertex just inside its edge c-a: (c, a, mid)
    // is a cap of aspect `aspect`, its neighbours two ordinary triangles.
    const int32_t t = triangle_towards(m, truth);
    const auto tri = m.triangles[t];
    const glm::dvec3 a = m.positions[tri[0]], b = m.positions[tri[1]], cc = m.positions[tri[2]];
    const glm::dvec3 mid = 0.5 * (a + cc);
    const glm::dvec3 q = mid + (b - mid) * (glm::distance(a, cc) / aspect / glm::distance(b, mid));
    const int32_t k = m.vertex_count();
    m.positions.push_back(q);
    m.normals.push_back(glm::normalize(q));
    m.triangles[t] = {tri[0], tri[1], k};
    m.triangles.push_back({tri[1], tri[2], k});
    m.triangles.push_back({tri[2], tri[0], k});
    const Chain c = analyse(m, o);
    REQUIRE(field_finite(c.curvature));
    double dk = 0;
    for (int v = 0; v < base.mesh.vertex_count(); ++v)
      dk = std::max(dk, std::abs(c.curvature.kappa_max[v] - plain.curvature.kappa_max[v]));
    const auto points = points_of(c.mesh, c.frames, directional(l), orthographic(kEye));
    REQUIRE(points.size() == 1);
    REQUIRE(point_finite(points[0]));
    const double error = glm::distance(points[0].position, truth);
    const auto reference = points_of(plain.mesh, plain.frames, directional(l), orthographic(kEye));
    REQUIRE(reference.size() == 1);
    const double plain_error = glm::distance(reference[0].position, truth);
    STABILITY_FIGURE("sliver %.0e: point error %.3g (unsplit mesh %.3g), kappa change %.3g", aspect,
                     error, plain_error, dk);
    CHECK(error < 2 * plain_error + 1e-3);
    CHECK(dk < 0.05);
  }
}

TEST_CASE("geometry: zero-area and duplicated-vertex triangles: skipped, counted, one point") {
  const mesh::ProceduralMesh base = uv_sphere(1.0, 24, 12);
  mesh::TriangleMesh m = base.mesh;
  const glm::dvec3 l(0.2, 0.3, 1.0);
  const glm::dvec3 truth = sphere_point(glm::dvec3(0), 1.0, l, kEye);
  const auto near_tri = m.triangles[triangle_towards(m, truth)];
  const int32_t v0 = near_tri[0], v1 = near_tri[1];
  const int32_t dup = m.vertex_count();
  m.positions.push_back(m.positions[v0]);  // a duplicated vertex, at the same place
  m.normals.push_back(m.normals[v0]);
  m.triangles.push_back({v0, v0, v1});   // a repeated index
  m.triangles.push_back({v0, v1, dup});  // zero area through the duplicate
  const Chain c = analyse(m, with_radius(kRadius));
  const Chain plain = analyse(base.mesh, with_radius(kRadius));
  REQUIRE(field_finite(c.curvature));
  CHECK(c.curvature.degenerate_faces == 2);
  const auto points = points_of(c.mesh, c.frames, directional(l), orthographic(kEye));
  const auto reference = points_of(plain.mesh, plain.frames, directional(l), orthographic(kEye));
  REQUIRE(points.size() == 1);
  REQUIRE(reference.size() == 1);
  REQUIRE(point_finite(points[0]));
  const double moved = glm::distance(points[0].position, reference[0].position);
  STABILITY_FIGURE("zero-area: %lld degenerate faces, point moved %.3g by them",
                   (long long)c.curvature.degenerate_faces, moved);
  CHECK(moved < 1e-12);
}

TEST_CASE("geometry: non-manifold edges and vertices: finite, the point of the sphere kept") {
  const mesh::ProceduralMesh base = uv_sphere(1.0, 24, 12);
  mesh::TriangleMesh m = base.mesh;
  const glm::dvec3 l(-0.3, 0.2, 1.0);
  const glm::dvec3 truth = sphere_point(glm::dvec3(0), 1.0, l, kEye);
  // A fin on an edge far from the point (three faces on that edge) ...
  const auto far = m.triangles[triangle_towards(m, -truth)];
  const int32_t f = m.vertex_count();
  m.positions.push_back(1.5 * m.positions[far[0]]);
  m.normals.push_back(glm::normalize(
      glm::cross(m.positions[far[1]] - m.positions[far[0]], m.positions[f] - m.positions[far[0]])));
  m.triangles.push_back({far[0], far[1], f});
  // ... and a second part touching the sphere at one vertex only (a bow tie).
  const int32_t apex = far[2];
  const glm::dvec3 o = m.positions[apex];
  const int32_t b = m.vertex_count();
  for (const glm::dvec3 d : {glm::dvec3(0.3, 0, 0), glm::dvec3(0, 0.3, 0)}) {
    m.positions.push_back(o * 1.3 + d);
    m.normals.push_back(glm::normalize(o));
  }
  m.triangles.push_back({apex, b, b + 1});
  const Chain c = analyse(m, with_radius(kRadius));
  REQUIRE(field_finite(c.curvature));
  const Chain plain = analyse(base.mesh, with_radius(kRadius));
  const auto points = points_of(c.mesh, c.frames, directional(l), orthographic(kEye));
  const auto reference = points_of(plain.mesh, plain.frames, directional(l), orthographic(kEye));
  REQUIRE(points.size() == 1);
  REQUIRE(reference.size() == 1);
  REQUIRE(point_finite(points[0]));
  const double moved = glm::distance(points[0].position, reference[0].position);
  STABILITY_FIGURE("non-manifold: point moved %.3g, kappa_max there %.4f (closed %.4f)", moved,
                   points[0].kappa_max, reference[0].kappa_max);
  CHECK(moved < 1e-12);
  CHECK(std::abs(points[0].kappa_max - reference[0].kappa_max) < 1e-9);
}

TEST_CASE("geometry: open boundary: counted, finite, the point away from it unchanged") {
  const mesh::ProceduralMesh base = uv_sphere(1.0, 24, 12);
  mesh::TriangleMesh m = base.mesh;
  // Remove the southern cap (every triangle with a vertex below y = -0.6).
  std::vector<std::array<int32_t, 3>> kept;
  for (const auto& t : m.triangles)
    if (std::min({m.positions[t[0]].y, m.positions[t[1]].y, m.positions[t[2]].y}) > -0.6)
      kept.push_back(t);
  REQUIRE(kept.size() < m.triangles.size());
  m.triangles = kept;
  const Chain c = analyse(m, with_radius(kRadius));
  const Chain plain = analyse(base.mesh, with_radius(kRadius));
  REQUIRE(field_finite(c.curvature));
  CHECK(c.curvature.boundary_vertices > 0);
  const glm::dvec3 l(0.2, 0.8, 1.0);
  const auto points = points_of(c.mesh, c.frames, directional(l), orthographic(kEye));
  const auto reference = points_of(plain.mesh, plain.frames, directional(l), orthographic(kEye));
  REQUIRE(points.size() == 1);
  REQUIRE(reference.size() == 1);
  REQUIRE(point_finite(points[0]));
  STABILITY_FIGURE("open boundary: %lld boundary vertices; point moved %.3g, kappa %.3g",
                   (long long)c.curvature.boundary_vertices,
                   glm::distance(points[0].position, reference[0].position),
                   std::abs(points[0].kappa_max - reference[0].kappa_max));
  CHECK(points[0].position == reference[0].position);
  CHECK(points[0].kappa_max == reference[0].kappa_max);
}

TEST_CASE("geometry: inconsistent orientation: detected, repaired to the consistent result") {
  mesh::SurfaceParams p;
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 2;
  const mesh::TriangleMesh good = mesh::make_procedural(p).mesh;
  mesh::TriangleMesh bad = good;
  for (int t : {3, 40, 41, 100, 250}) std::swap(bad.triangles[t][1], bad.triangles[t][2]);
  const mesh::MeshAdjacency adjacency = mesh::build_adjacency(bad);
  const int64_t inconsistent = curvature::count_inconsistent_edges(bad, adjacency);
  CHECK(inconsistent > 0);
  const Chain unrepaired = analyse(bad);
  REQUIRE(field_finite(unrepaired.curvature));
  CHECK(unrepaired.curvature.inconsistent_edges == inconsistent);
  const curvature::OrientationRepair repair = curvature::orient_consistently(bad, adjacency);
  CHECK(repair.changed);
  CHECK(repair.flipped_faces == 5);
  CHECK(curvature::count_inconsistent_edges(bad, mesh::build_adjacency(bad)) == 0);
  const Chain a = analyse(good), b = analyse(bad);
  double dk = 0;
  for (int v = 0; v < good.vertex_count(); ++v)
    dk = std::max(dk, std::abs(a.curvature.kappa_max[v] - b.curvature.kappa_max[v]));
  STABILITY_FIGURE("orientation: %lld inconsistent edges, 5 faces flipped back, kappa diff %.3g",
                   (long long)inconsistent, dk);
  CHECK(dk < 1e-12);
}

TEST_CASE("geometry: a mesh of one triangle: every vertex skipped, finite, its own point") {
  // Three points of the unit sphere around +z, with the sphere's normals.
  std::vector<glm::dvec3> ps = {glm::normalize(glm::dvec3(-0.2, -0.15, 1)),
                                glm::normalize(glm::dvec3(0.2, -0.15, 1)),
                                glm::normalize(glm::dvec3(0.0, 0.2, 1))};
  mesh::TriangleMesh m = mesh_of(ps, {{0, 1, 2}}, "one triangle");
  m.normals = ps;
  const Chain c = analyse(m);
  REQUIRE(field_finite(c.curvature));
  CHECK(c.curvature.skipped.size() == 3);
  const glm::dvec3 l(0.05, 0.02, 1.0);
  const auto points = points_of(c.mesh, c.frames, directional(l), orthographic(kEye));
  REQUIRE(points.size() == 1);
  REQUIRE(point_finite(points[0]));
  const highlight::Projector pr = highlight::make_projector(points[0], {});
  REQUIRE(projector_finite(pr));
  STABILITY_FIGURE("one triangle: N.H = 1 - %.3g at the point, residual %.3g",
                   1 - points[0].n_dot_h, points[0].relative_residual);
  CHECK(points[0].n_dot_h > 1 - 1e-3);
  CHECK(pr.half_right == std::sqrt(1.0 - 0.81) * 1.0);  // kappa 0 (skipped): bounded by r
}

TEST_CASE("geometry: two disconnected parts: each as it is alone") {
  const mesh::ProceduralMesh one = uv_sphere(1.0, 24, 12);
  mesh::TriangleMesh two = one.mesh;
  const int32_t n = one.mesh.vertex_count();
  for (int32_t v = 0; v < n; ++v) {
    two.positions.push_back(one.mesh.positions[v] + glm::dvec3(4, 0, 0));
    two.normals.push_back(one.mesh.normals[v]);
  }
  for (const auto& t : one.mesh.triangles) two.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  const Chain a = analyse(one.mesh, with_radius(kRadius)), b = analyse(two, with_radius(kRadius));
  REQUIRE(field_finite(b.curvature));
  double dk = 0;
  for (int32_t v = 0; v < n; ++v)
    dk = std::max({dk, std::abs(a.curvature.kappa_max[v] - b.curvature.kappa_max[v]),
                   std::abs(a.curvature.kappa_max[v] - b.curvature.kappa_max[v + n])});
  const glm::dvec3 l(0.3, 0.4, 1.0);
  const auto pa = points_of(a.mesh, a.frames, directional(l), orthographic(kEye));
  const auto pb = points_of(b.mesh, b.frames, directional(l), orthographic(kEye));
  REQUIRE(pa.size() == 1);
  REQUIRE(pb.size() == 2);
  const double d0 = glm::distance(pb[0].position, pa[0].position);
  const double d1 = glm::distance(pb[1].position - glm::dvec3(4, 0, 0), pa[0].position);
  STABILITY_FIGURE("two parts: kappa diff %.3g, points moved %.3g and %.3g", dk, d0, d1);
  CHECK(dk < 1e-12);
  CHECK(d0 < 1e-12);
  CHECK(d1 < 1e-12);
}

TEST_CASE("geometry: a vertex shared by 1,000 triangles: finite, the pole's point exact") {
  const mesh::ProceduralMesh pm = uv_sphere(1.0, 1000, 8);  // each pole: a fan of 1,000 triangles
  const Chain c = analyse(pm.mesh);
  REQUIRE(field_finite(c.curvature));
  int32_t pole = 0;
  for (int32_t v = 0; v < pm.mesh.vertex_count(); ++v)
    if (pm.mesh.positions[v].y > pm.mesh.positions[pole].y) pole = v;
  const mesh::MeshAdjacency& adj = c.adjacency;
  CHECK(adj.vertex_triangle_offsets[pole + 1] - adj.vertex_triangle_offsets[pole] == 1000);
  const auto points = points_of(c.mesh, c.frames, directional(glm::dvec3(0, 1, 0)),
                                orthographic(glm::dvec3(0, 1, 0)));
  REQUIRE(points.size() == 1);
  REQUIRE(point_finite(points[0]));
  const double error = glm::distance(points[0].position, glm::dvec3(0, 1, 0));
  STABILITY_FIGURE("1,000-triangle fan: pole kappa (%.4f, %.4f), point error %.3g, merged %d",
                   c.curvature.kappa_max[pole], c.curvature.kappa_min[pole], error,
                   points[0].merged);
  CHECK(error < 1e-12);
  CHECK(c.curvature.kappa_max[pole] == doctest::Approx(1.0).epsilon(0.25));
  CHECK(c.curvature.kappa_min[pole] == doctest::Approx(1.0).epsilon(0.25));
}
