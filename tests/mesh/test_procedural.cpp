#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "glint/core/error.h"
#include "glint/mesh/procedural.h"

using namespace glint;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Topology {
  int64_t boundary_edges = 0, interior_edges = 0, nonmanifold_edges = 0;
  int64_t inconsistent = 0;  // directed edges used twice: neighbours wound oppositely
  int64_t euler = 0;
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
};

Topology topology(const mesh::TriangleMesh& m) {
  std::map<std::pair<int32_t, int32_t>, int> undirected, directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int32_t a = t[k], b = t[(k + 1) % 3];
      ++undirected[std::minmax(a, b)];
      ++directed[{a, b}];
    }
  Topology r;
  for (const auto& [e, n] : undirected) {
    if (n == 1) ++r.boundary_edges;
    if (n == 2) ++r.interior_edges;
    if (n > 2) ++r.nonmanifold_edges;
  }
  for (const auto& [e, n] : directed) r.inconsistent += n > 1;
  r.euler = m.vertex_count() - static_cast<int64_t>(undirected.size()) + m.triangle_count();
  return r;
}

double signed_volume(const mesh::TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
  return v;
}

// Invariants every vertex's exact frame must satisfy.
void check_frames(const mesh::ProceduralMesh& pm) {
  REQUIRE(pm.truth.size() == pm.mesh.positions.size());
  REQUIRE(pm.mesh.normals.size() == pm.mesh.positions.size());
  for (size_t i = 0; i < pm.truth.size(); ++i) {
    const mesh::SurfaceFrame& f = pm.truth[i];
    INFO("vertex " << i);
    CHECK(std::abs(glm::length(f.normal) - 1.0) < 1e-12);
    CHECK(std::abs(glm::length(f.e_max) - 1.0) < 1e-12);
    CHECK(std::abs(glm::length(f.e_min) - 1.0) < 1e-12);
    CHECK(f.kappa_max >= f.kappa_min);
    CHECK(std::abs(glm::dot(f.e_max, f.e_min)) < 1e-12);
    CHECK(std::abs(glm::dot(f.e_max, f.normal)) < 1e-12);
    CHECK(std::abs(glm::dot(f.e_min, f.normal)) < 1e-12);
    CHECK(glm::dot(glm::cross(f.e_max, f.e_min), f.normal) > 1.0 - 1e-12);  // right-handed
    CHECK(pm.mesh.positions[i] == f.position);
    CHECK(pm.mesh.normals[i] == f.normal);
  }
}

// Face normals agree with the exact normals at their corners up to the tessellation: the
// normal turns by at most about |kappa| * edge length across a triangle.
void check_face_normals(const mesh::ProceduralMesh& pm) {
  for (size_t t = 0; t < pm.mesh.triangles.size(); ++t) {
    const auto& tri = pm.mesh.triangles[t];
    const glm::dvec3 p0 = pm.mesh.positions[tri[0]], p1 = pm.mesh.positions[tri[1]],
                     p2 = pm.mesh.positions[tri[2]];
    const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
    REQUIRE(glm::length(c) > 0);  // no degenerate triangles, poles included
    const glm::dvec3 face = glm::normalize(c);
    const double h = std::max({glm::length(p1 - p0), glm::length(p2 - p1), glm::length(p0 - p2)});
    for (int k = 0; k < 3; ++k) {
      const mesh::SurfaceFrame& f = pm.truth[tri[k]];
      const double kappa = std::max(std::abs(f.kappa_max), std::abs(f.kappa_min));
      const double angle = std::acos(std::clamp(glm::dot(face, f.normal), -1.0, 1.0));
      INFO("triangle " << t << " corner " << k);
      CHECK(angle <= 1.0 * kappa * h + 1e-9);
    }
  }
}

// The shape operator rebuilt from (kappa, e) must map each chart derivative dx to the
// normal's derivative dn, both by central differences of the exact frames: an independent
// check of curvature against the normal field.
void check_shape_operator_fd(const mesh::SurfaceParams& p, double u, double v) {
  const double h = 1e-5;
  const mesh::SurfaceFrame f = mesh::surface_frame_at(p, u, v);
  const double scale = std::max({std::abs(f.kappa_max), std::abs(f.kappa_min), 1e-3});
  for (int dir = 0; dir < 2; ++dir) {
    const double du = dir == 0 ? h : 0, dv = dir == 1 ? h : 0;
    const mesh::SurfaceFrame a = mesh::surface_frame_at(p, u + du, v + dv);
    const mesh::SurfaceFrame b = mesh::surface_frame_at(p, u - du, v - dv);
    const glm::dvec3 dx = a.position - b.position, dn = a.normal - b.normal;
    const glm::dvec3 Sdx = f.kappa_max * glm::dot(dx, f.e_max) * f.e_max +
                           f.kappa_min * glm::dot(dx, f.e_min) * f.e_min;
    INFO(mesh::surface_kind_name(p.kind) << " at u=" << u << " v=" << v << " dir " << dir);
    CHECK(glm::length(Sdx - dn) <= 1e-6 * scale * glm::length(dx));
  }
}

std::string error_of(const mesh::SurfaceParams& p) {
  try {
    mesh::make_procedural(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("procedural: closed surfaces are watertight, consistently wound, outward") {
  struct Case {
    mesh::SurfaceKind kind;
    int euler;
  };
  for (const Case c :
       {Case{mesh::SurfaceKind::kSphereUV, 2}, Case{mesh::SurfaceKind::kIcosphere, 2},
        Case{mesh::SurfaceKind::kEllipsoid, 2}, Case{mesh::SurfaceKind::kTorus, 0},
        Case{mesh::SurfaceKind::kTorusKnot, 0}}) {
    mesh::SurfaceParams p = mesh::default_surface_params(c.kind);
    p.radii = glm::dvec3(1.0, 0.6, 1.7);
    const mesh::ProceduralMesh pm = mesh::make_procedural(p);
    INFO(mesh::surface_kind_name(c.kind));
    const Topology topo = topology(pm.mesh);
    CHECK(topo.closed());
    CHECK(topo.inconsistent == 0);
    CHECK(topo.euler == c.euler);
    CHECK(signed_volume(pm.mesh) > 0);
    check_frames(pm);
    check_face_normals(pm);
  }
}

TEST_CASE("procedural: open surfaces have the expected boundary and orientation") {
  for (mesh::SurfaceKind kind :
       {mesh::SurfaceKind::kCylinder, mesh::SurfaceKind::kPlane, mesh::SurfaceKind::kSaddle}) {
    mesh::SurfaceParams p = mesh::default_surface_params(kind);
    p.resolution_u = 12;
    p.resolution_v = 5;
    const mesh::ProceduralMesh pm = mesh::make_procedural(p);
    INFO(mesh::surface_kind_name(kind));
    const Topology topo = topology(pm.mesh);
    CHECK(topo.nonmanifold_edges == 0);
    CHECK(topo.inconsistent == 0);
    CHECK(pm.mesh.triangle_count() == 2 * 12 * 5);
    if (kind == mesh::SurfaceKind::kCylinder) {
      CHECK(topo.boundary_edges == 2 * 12);  // the two rims
      CHECK(topo.euler == 0);
    } else {
      CHECK(topo.boundary_edges == 2 * (12 + 5));
      CHECK(topo.euler == 1);
    }
    check_frames(pm);
    check_face_normals(pm);
    // Outward: the face normals agree with the exact normals (checked above); for the plane
    // also the stated +y.
    if (kind == mesh::SurfaceKind::kPlane) {
      const auto& t = pm.mesh.triangles[0];
      const glm::dvec3 n = glm::cross(pm.mesh.positions[t[1]] - pm.mesh.positions[t[0]],
                                      pm.mesh.positions[t[2]] - pm.mesh.positions[t[0]]);
      CHECK(n.y > 0);
    }
  }
}

TEST_CASE("procedural: counts follow the documented formulas") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kSphereUV);
  p.resolution_u = 10;
  p.resolution_v = 6;
  mesh::ProceduralMesh pm = mesh::make_procedural(p);
  CHECK(pm.mesh.vertex_count() == 10 * 5 + 2);
  CHECK(pm.mesh.triangle_count() == 2 * 10 * 5);
  p.kind = mesh::SurfaceKind::kIcosphere;
  p.subdivisions = 3;
  pm = mesh::make_procedural(p);
  CHECK(pm.mesh.triangle_count() == 20 * 64);
  CHECK(pm.mesh.vertex_count() == 10 * 64 + 2);
}

TEST_CASE("procedural: the paper's torus knot has 2,880 faces at its default resolution") {
  const mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kTorusKnot);
  CHECK(p.resolution_u == 60);
  CHECK(p.resolution_v == 24);
  const mesh::ProceduralMesh pm = mesh::make_procedural(p);
  CHECK(pm.mesh.triangle_count() == 2880);
  CHECK(pm.mesh.vertex_count() == 1440);
}

TEST_CASE("procedural: sphere curvature is 1/R everywhere, umbilic") {
  for (mesh::SurfaceKind kind : {mesh::SurfaceKind::kSphereUV, mesh::SurfaceKind::kIcosphere}) {
    mesh::SurfaceParams p = mesh::default_surface_params(kind);
    p.radius = 2.5;
    p.subdivisions = 2;
    const mesh::ProceduralMesh pm = mesh::make_procedural(p);
    for (const mesh::SurfaceFrame& f : pm.truth) {
      CHECK(f.umbilic);
      CHECK(f.kappa_max == doctest::Approx(0.4).epsilon(1e-12));
      CHECK(f.kappa_min == doctest::Approx(0.4).epsilon(1e-12));
      CHECK(glm::length(f.position) == doctest::Approx(2.5).epsilon(1e-14));
      CHECK(glm::length(f.position / 2.5 - f.normal) < 1e-14);
    }
  }
}

TEST_CASE("procedural: cylinder is 1/R around the axis and 0 along it") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kCylinder);
  p.radius = 0.5;
  const mesh::ProceduralMesh pm = mesh::make_procedural(p);
  for (const mesh::SurfaceFrame& f : pm.truth) {
    CHECK_FALSE(f.umbilic);
    CHECK(f.kappa_max == doctest::Approx(2.0).epsilon(1e-12));
    CHECK(std::abs(f.kappa_min) < 1e-12);
    CHECK(std::abs(std::abs(f.e_min.y) - 1.0) < 1e-12);  // e_min along the axis
    CHECK(std::abs(f.e_max.y) < 1e-12);
  }
}

TEST_CASE("procedural: torus follows 1/r across the tube and cos(psi)/(R + r cos psi) along") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kTorus);
  p.major_radius = 2.0;
  p.minor_radius = 0.5;
  for (double v : {0.0, 0.125, 0.25, 0.5, 0.8}) {
    const mesh::SurfaceFrame f = mesh::surface_frame_at(p, 0.3, v);
    const double psi = 2 * kPi * v;
    CHECK(f.kappa_max == doctest::Approx(2.0).epsilon(1e-12));
    CHECK(f.kappa_min ==
          doctest::Approx(std::cos(psi) / (2.0 + 0.5 * std::cos(psi))).epsilon(1e-12));
  }
  // outer equator 1/(R + r), inner -1/(R - r)
  CHECK(mesh::surface_frame_at(p, 0.0, 0.0).kappa_min == doctest::Approx(1.0 / 2.5));
  CHECK(mesh::surface_frame_at(p, 0.0, 0.5).kappa_min == doctest::Approx(-1.0 / 1.5));
  // e_min runs around the y axis (along the tube)
  const mesh::SurfaceFrame f = mesh::surface_frame_at(p, 0.0, 0.1);  // phi = 0: along is +-z
  CHECK(std::abs(std::abs(f.e_min.z) - 1.0) < 1e-12);
}

TEST_CASE("procedural: ellipsoid and saddle closed values at special points") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kEllipsoid);
  p.radii = glm::dvec3(1.0, 2.0, 3.0);
  // north pole (0, b, 0): curvatures b/a^2 (along x) and b/c^2 (along z)
  mesh::SurfaceFrame f = mesh::surface_frame_at(p, 0.0, 0.0);
  CHECK(f.kappa_max == doctest::Approx(2.0).epsilon(1e-12));
  CHECK(f.kappa_min == doctest::Approx(2.0 / 9.0).epsilon(1e-12));
  CHECK(std::abs(std::abs(f.e_max.x) - 1.0) < 1e-12);
  // a spheroid's pole is umbilic
  p.radii = glm::dvec3(1.5, 0.7, 1.5);
  f = mesh::surface_frame_at(p, 0.3, 0.0);
  CHECK(f.umbilic);
  CHECK(f.kappa_max == doctest::Approx(0.7 / 2.25).epsilon(1e-12));

  mesh::SurfaceParams s = mesh::default_surface_params(mesh::SurfaceKind::kSaddle);
  s.saddle_scale = 0.75;
  f = mesh::surface_frame_at(s, 0.5, 0.5);  // origin: +-2 s, max along z, min along x
  CHECK(f.kappa_max == doctest::Approx(1.5).epsilon(1e-12));
  CHECK(f.kappa_min == doctest::Approx(-1.5).epsilon(1e-12));
  CHECK(std::abs(std::abs(f.e_max.z) - 1.0) < 1e-12);
  CHECK(f.normal == glm::dvec3(0, 1, 0));
}

TEST_CASE("procedural: exact curvature agrees with finite differences of the exact normal") {
  mesh::SurfaceParams ell = mesh::default_surface_params(mesh::SurfaceKind::kEllipsoid);
  ell.radii = glm::dvec3(1.0, 0.6, 1.7);
  mesh::SurfaceParams torus = mesh::default_surface_params(mesh::SurfaceKind::kTorus);
  mesh::SurfaceParams saddle = mesh::default_surface_params(mesh::SurfaceKind::kSaddle);
  saddle.saddle_scale = 0.8;
  mesh::SurfaceParams knot = mesh::default_surface_params(mesh::SurfaceKind::kTorusKnot);
  mesh::SurfaceParams knot52 = knot;
  knot52.knot_p = 5;
  knot52.knot_q = 2;
  knot52.tube_radius = 0.12;
  mesh::SurfaceParams sphere = mesh::default_surface_params(mesh::SurfaceKind::kSphereUV);
  sphere.radius = 0.3;
  mesh::SurfaceParams cyl = mesh::default_surface_params(mesh::SurfaceKind::kCylinder);
  for (const mesh::SurfaceParams& p : {ell, torus, saddle, knot, knot52, sphere, cyl})
    for (double u : {0.05, 0.31, 0.62, 0.9})
      for (double v : {0.1, 0.37, 0.5, 0.77}) check_shape_operator_fd(p, u, v);
}

TEST_CASE("procedural: parameters out of range throw InputError naming kind and parameter") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kSphereUV);
  p.radius = -1;
  CHECK(error_of(p).rfind("procedural sphere: radius: must be a finite number > 0", 0) == 0);
  p.radius = std::nan("");
  CHECK(error_of(p).rfind("procedural sphere: radius:", 0) == 0);
  p = mesh::default_surface_params(mesh::SurfaceKind::kSphereUV);
  p.resolution_v = 2;
  CHECK(error_of(p).rfind("procedural sphere: resolution_v: must be >= 3", 0) == 0);
  p = mesh::default_surface_params(mesh::SurfaceKind::kTorus);
  p.minor_radius = 1.5;
  CHECK(error_of(p).rfind("procedural torus: minor_radius:", 0) == 0);
  p = mesh::default_surface_params(mesh::SurfaceKind::kEllipsoid);
  p.radii.z = 0;
  CHECK(error_of(p).rfind("procedural ellipsoid: radii.z:", 0) == 0);
  p = mesh::default_surface_params(mesh::SurfaceKind::kTorusKnot);
  p.knot_p = 2;
  p.knot_q = 4;
  CHECK(error_of(p).rfind("procedural torus_knot: knot_q: knot_p and knot_q must be coprime", 0) ==
        0);
  p = mesh::default_surface_params(mesh::SurfaceKind::kTorusKnot);
  p.tube_radius = 0.6;
  CHECK(error_of(p).rfind("procedural torus_knot: tube_radius: too large", 0) == 0);
  p = mesh::default_surface_params(mesh::SurfaceKind::kTorusKnot);
  p.resolution_u = 1 << 14;
  p.resolution_v = 1 << 14;
  CHECK(error_of(p).rfind("procedural torus_knot: resolution: too many vertices", 0) == 0);
  p = mesh::default_surface_params(mesh::SurfaceKind::kIcosphere);
  p.subdivisions = 11;
  CHECK(error_of(p).rfind("procedural icosphere: subdivisions:", 0) == 0);
}

TEST_CASE("procedural: surface kind names round-trip") {
  for (mesh::SurfaceKind k :
       {mesh::SurfaceKind::kSphereUV, mesh::SurfaceKind::kIcosphere, mesh::SurfaceKind::kEllipsoid,
        mesh::SurfaceKind::kTorus, mesh::SurfaceKind::kCylinder, mesh::SurfaceKind::kPlane,
        mesh::SurfaceKind::kSaddle, mesh::SurfaceKind::kTorusKnot}) {
    mesh::SurfaceKind back = mesh::SurfaceKind::kPlane;
    REQUIRE(parse_surface_kind(surface_kind_name(k), &back));
    CHECK(back == k);
  }
  mesh::SurfaceKind unused;
  CHECK_FALSE(parse_surface_kind("teapot", &unused));
}

TEST_CASE("procedural: extreme scales and shapes stay finite and exact") {
  // A tiny and a huge sphere: curvature 1/R to rounding, no NaN.
  for (double R : {1e-6, 1e6}) {
    mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kSphereUV);
    p.radius = R;
    p.resolution_u = 8;
    p.resolution_v = 5;
    const mesh::ProceduralMesh pm = mesh::make_procedural(p);
    check_frames(pm);
    for (const auto& f : pm.truth) CHECK(f.kappa_max == doctest::Approx(1.0 / R).epsilon(1e-12));
  }
  // A flat ellipsoid (a thousand to one): rim curvature b/... stays finite and ordered.
  mesh::SurfaceParams e = mesh::default_surface_params(mesh::SurfaceKind::kEllipsoid);
  e.radii = glm::dvec3(1.0, 1e-3, 1.0);
  e.resolution_u = 16;
  e.resolution_v = 9;
  const mesh::ProceduralMesh flat = mesh::make_procedural(e);
  check_frames(flat);
  // equator point (1, 0, 0): curvatures a/b^2 across the rim and 1/a around it
  const mesh::SurfaceFrame rim = mesh::surface_frame_at(e, 0.0, 0.5);
  CHECK(rim.kappa_max == doctest::Approx(1e6).epsilon(1e-9));
  CHECK(rim.kappa_min == doctest::Approx(1.0).epsilon(1e-9));
  // A saddle with scale 0 is a plane: every point umbilic, curvature 0.
  mesh::SurfaceParams s = mesh::default_surface_params(mesh::SurfaceKind::kSaddle);
  s.saddle_scale = 0.0;
  s.resolution_u = s.resolution_v = 3;
  for (const auto& f : mesh::make_procedural(s).truth) {
    CHECK(f.umbilic);
    CHECK(f.kappa_max == 0.0);
  }
  // The thinnest allowed cylinder: one band of quads.
  mesh::SurfaceParams c = mesh::default_surface_params(mesh::SurfaceKind::kCylinder);
  c.resolution_u = 3;
  c.resolution_v = 1;
  CHECK(mesh::make_procedural(c).mesh.triangle_count() == 6);
}

TEST_CASE("procedural: output is bit-identical run to run") {
  const mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kTorusKnot);
  const mesh::ProceduralMesh a = mesh::make_procedural(p), b = mesh::make_procedural(p);
  CHECK(a.mesh.positions == b.mesh.positions);
  CHECK(a.mesh.normals == b.mesh.normals);
  CHECK(a.mesh.triangles == b.mesh.triangles);
}

TEST_CASE("procedural: a torus knot whose strands would touch is refused") {
  // (2, 3) knot, minor 0.35: strands cross 2 * 0.35 = 0.7 apart, so a tube of radius 0.36
  // overlaps itself there although it bends gently enough (0.36 * kappa_max ~ 0.45).
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kTorusKnot);
  p.tube_radius = 0.36;
  CHECK(error_of(p).rfind("procedural torus_knot: tube_radius: too large: the tube intersects",
                          0) == 0);
  p.tube_radius = 0.34;
  CHECK(error_of(p) == "(no error)");
}

TEST_CASE("procedural: jitter makes an irregular tessellation of the same exact surface") {
  for (mesh::SurfaceKind kind : {mesh::SurfaceKind::kTorus, mesh::SurfaceKind::kEllipsoid,
                                 mesh::SurfaceKind::kSaddle, mesh::SurfaceKind::kCylinder}) {
    mesh::SurfaceParams p = mesh::default_surface_params(kind);
    p.resolution_u = 24;
    p.resolution_v = 12;
    p.radii = glm::dvec3(1.0, 0.7, 0.5);
    const mesh::ProceduralMesh regular = mesh::make_procedural(p);
    p.jitter = 0.35;
    const mesh::ProceduralMesh jittered = mesh::make_procedural(p);
    INFO(mesh::surface_kind_name(kind));
    REQUIRE(jittered.mesh.vertex_count() == regular.mesh.vertex_count());
    CHECK(jittered.mesh.triangle_count() == regular.mesh.triangle_count());
    const Topology a = topology(regular.mesh), b = topology(jittered.mesh);
    CHECK(b.boundary_edges == a.boundary_edges);
    CHECK(b.nonmanifold_edges == 0);
    CHECK(b.inconsistent == 0);
    CHECK(b.euler == a.euler);
    check_frames(jittered);
    check_face_normals(jittered);
    // Vertices off the boundary moved (by at most 0.35 of a cell), boundary ones did not.
    std::vector<int> valence(jittered.mesh.vertex_count(), 0);
    for (const auto& t : jittered.mesh.triangles)
      for (int32_t v : t) ++valence[v];
    std::vector<bool> on_boundary(jittered.mesh.vertex_count(), false);
    {
      std::map<std::pair<int32_t, int32_t>, int> edges;
      for (const auto& t : jittered.mesh.triangles)
        for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
      for (const auto& [e, n] : edges)
        if (n == 1) on_boundary[e.first] = on_boundary[e.second] = true;
    }
    int moved = 0, interior = 0, irregular = 0;
    for (int32_t v = 0; v < jittered.mesh.vertex_count(); ++v) {
      const bool same = jittered.mesh.positions[v] == regular.mesh.positions[v];
      if (on_boundary[v]) CHECK(same);
      if (!on_boundary[v]) {
        ++interior;
        moved += !same;
        irregular += valence[v] != 6;
      }
    }
    CHECK(moved >= interior - 2);  // all but the poles
    CHECK(irregular > interior / 4);
  }
  // The truth moves with the vertex: on the torus, every vertex lies on the surface and its
  // kappa along the tube is cos(psi) / (R + r cos(psi)) at its own psi.
  mesh::SurfaceParams t = mesh::default_surface_params(mesh::SurfaceKind::kTorus);
  t.jitter = 0.45;
  const mesh::ProceduralMesh pm = mesh::make_procedural(t);
  for (const mesh::SurfaceFrame& f : pm.truth) {
    const double rho = std::hypot(f.position.x, f.position.z) - t.major_radius;
    CHECK(std::abs(std::hypot(rho, f.position.y) - t.minor_radius) < 1e-12);
    const double cos_psi = rho / t.minor_radius;
    const double along = cos_psi / (t.major_radius + t.minor_radius * cos_psi);
    CHECK(std::min(std::abs(f.kappa_min - along), std::abs(f.kappa_max - along)) < 1e-9);
  }
  CHECK(mesh::make_procedural(t).mesh.positions == pm.mesh.positions);  // deterministic
  t.jitter = 0.5;
  CHECK(error_of(t).rfind("procedural torus: jitter: must be in [0, 0.5)", 0) == 0);
  mesh::SurfaceParams ico = mesh::default_surface_params(mesh::SurfaceKind::kIcosphere);
  ico.jitter = 0.1;
  CHECK(error_of(ico).rfind("procedural icosphere: jitter:", 0) == 0);
}

TEST_CASE("procedural: on a pool, and the mesh alone, bit-identical to the serial generator") {
  for (mesh::SurfaceKind kind :
       {mesh::SurfaceKind::kSphereUV, mesh::SurfaceKind::kIcosphere, mesh::SurfaceKind::kEllipsoid,
        mesh::SurfaceKind::kTorus, mesh::SurfaceKind::kCylinder, mesh::SurfaceKind::kSaddle,
        mesh::SurfaceKind::kTorusKnot}) {
    mesh::SurfaceParams p = mesh::default_surface_params(kind);
    if (kind != mesh::SurfaceKind::kIcosphere) {
      p.resolution_u = 96;  // several chunks of the pool's grain
      p.resolution_v = 48;
      p.jitter = 0.2;
    }
    INFO(mesh::surface_kind_name(kind));
    const mesh::ProceduralMesh serial = mesh::make_procedural(p);
    for (int threads : {2, 3}) {
      ThreadPool pool(threads);
      const mesh::ProceduralMesh pooled = mesh::make_procedural(p, pool);
      CHECK(pooled.mesh.positions == serial.mesh.positions);
      CHECK(pooled.mesh.normals == serial.mesh.normals);
      CHECK(pooled.mesh.triangles == serial.mesh.triangles);
      REQUIRE(pooled.truth.size() == serial.truth.size());
      for (size_t i = 0; i < serial.truth.size(); ++i) {
        CHECK(pooled.truth[i].kappa_max == serial.truth[i].kappa_max);
        CHECK(pooled.truth[i].e_max == serial.truth[i].e_max);
      }
      const mesh::TriangleMesh alone = mesh::make_procedural_mesh(p, pool);
      CHECK(alone.positions == serial.mesh.positions);
      CHECK(alone.normals == serial.mesh.normals);
      CHECK(alone.triangles == serial.mesh.triangles);
      CHECK(alone.source == serial.mesh.source);
    }
  }
}
