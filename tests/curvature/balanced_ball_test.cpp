// The balanced ball (curvature::Ball::kBalanced, docs/method.md §1): the paper's triangles,
// each edge weighted by the share of its two faces in the ball. Checked against a reference
// written from the definition here (its own walk, its own dihedral angles, per-edge weights
// counted from the member faces), on meshes that reach every branch; and for what the
// weighting is for: the paper ball's rim bias gone at the paper ball's cost.
#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "curvature_test_util.h"
#include "glint/curvature/principal_frame.h"

namespace glint {
namespace {

using curvature::Ball;
using test::params;
using test::surface;

bool degenerate(const mesh::TriangleMesh& m, int32_t t) {
  const auto& f = m.triangles[t];
  const glm::dvec3 &a = m.positions[f[0]], &b = m.positions[f[1]], &c = m.positions[f[2]];
  const double len = glm::length(glm::cross(b - a, c - a));
  const double longest2 =
      std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  return f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || !std::isfinite(len) ||
         !(len > 1e-14 * longest2);
}

glm::dvec3 unit_normal(const mesh::TriangleMesh& m, int32_t t) {
  const auto& f = m.triangles[t];
  return glm::normalize(
      glm::cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]));
}

struct Reference {
  std::vector<curvature::PrincipalFrame> frame;  // #V
  std::vector<int32_t> skipped;
  int64_t boundary_vertices = 0;
};

// The balanced ball of every vertex from its definition: B = the non-degenerate triangles
// reached from v through vertices within r (a triangle joins when it touches such a vertex);
// T = sum over the edges e of member faces of (member faces of e) / 2 * beta |e| ê êᵀ, over
// the members' total area.
Reference reference(const mesh::TriangleMesh& m, const mesh::MeshAdjacency& adj, double r,
                    const curvature::CurvatureOptions& o) {
  Reference ref;
  curvature::FrameOptions fo;
  fo.radius = r;
  for (int32_t v = 0; v < m.vertex_count(); ++v) {
    std::set<int32_t> inside = {v}, members;
    std::vector<int32_t> queue = {v};
    for (size_t q = 0; q < queue.size(); ++q)
      for (int32_t i = adj.vertex_triangle_offsets[queue[q]];
           i < adj.vertex_triangle_offsets[queue[q] + 1]; ++i) {
        const int32_t t = adj.vertex_triangles[i];
        if (degenerate(m, t) || !members.insert(t).second) continue;
        for (int32_t w : m.triangles[t])
          if (!inside.count(w) && glm::length(m.positions[w] - m.positions[v]) <= r) {
            inside.insert(w);
            queue.push_back(w);
          }
      }
    double area = 0;
    bool boundary = false;
    for (int32_t t : members) {
      const auto& f = m.triangles[t];
      area += 0.5 * glm::length(glm::cross(m.positions[f[1]] - m.positions[f[0]],
                                           m.positions[f[2]] - m.positions[f[0]]));
      for (int k = 0; k < 3; ++k) boundary = boundary || adj.triangle_neighbors[t][k] < 0;
    }
    // Each member face adds half of each of its interior edges' terms, beta with its own sign
    // (a face across that runs the edge the same way is turned to this face's orientation).
    std::array<double, 9> T{};
    int half_edges = 0;
    for (int32_t t : members) {
      const auto& f = m.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const int32_t o_face = adj.triangle_neighbors[t][k];
        if (o_face < 0 || degenerate(m, o_face)) continue;
        ++half_edges;
        const int32_t a = f[k], b = f[(k + 1) % 3];
        bool same = false;
        for (int j = 0; j < 3; ++j)
          same = same || (m.triangles[o_face][j] == a && m.triangles[o_face][(j + 1) % 3] == b);
        const glm::dvec3 n1 = unit_normal(m, t), n2 = (same ? -1.0 : 1.0) * unit_normal(m, o_face);
        double beta = std::atan2(glm::length(glm::cross(n1, n2)), glm::dot(n1, n2));
        if (!o.unsigned_dihedral &&
            glm::dot(glm::cross(n1, n2), m.positions[b] - m.positions[a]) < 0)
          beta = -beta;
        const glm::dvec3 e = m.positions[std::max(a, b)] - m.positions[std::min(a, b)];
        const double len = glm::length(e);
        const glm::dvec3 u = e / len;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) T[3 * i + j] += 0.5 * beta * len * u[i] * u[j];
      }
    }
    ref.boundary_vertices += boundary;
    if (members.empty() || half_edges < 3 || !(area > 0)) {
      ref.skipped.push_back(v);
      ref.frame.push_back(curvature::principal_frame({}, m.normals[v], fo));
      continue;
    }
    for (double& x : T) x /= area;
    ref.frame.push_back(curvature::principal_frame(T, m.normals[v], fo));
  }
  return ref;
}

// compute_curvature's balanced ball against the reference: the same skipped vertices and
// boundary count, and curvatures equal to rounding (the sums run in different orders).
void check_against_reference(const mesh::TriangleMesh& m, curvature::CurvatureOptions o = {},
                             int threads = 1) {
  o.ball = Ball::kBalanced;
  const mesh::MeshAdjacency adj = mesh::build_adjacency(m);
  ThreadPool pool(threads);
  const curvature::CurvatureField f = curvature::compute_curvature(m, adj, o, pool);
  const Reference ref = reference(m, adj, f.radius_used, o);
  CHECK(f.skipped == ref.skipped);
  CHECK(f.boundary_vertices == ref.boundary_vertices);
  double scale = 0;
  for (const auto& fr : ref.frame)
    scale = std::max({scale, std::abs(fr.kappa_max), std::abs(fr.kappa_min)});
  REQUIRE(scale > 0);
  double worst = 0;
  for (int32_t v = 0; v < m.vertex_count(); ++v) {
    worst = std::max(worst, std::abs(f.kappa_max[v] - ref.frame[v].kappa_max) / scale);
    worst = std::max(worst, std::abs(f.kappa_min[v] - ref.frame[v].kappa_min) / scale);
  }
  CHECK(worst < 1e-12);
}

}  // namespace

TEST_CASE("balanced ball: the definition's tensor on closed surfaces, regular and irregular") {
  for (mesh::SurfaceKind k : {mesh::SurfaceKind::kTorus, mesh::SurfaceKind::kEllipsoid}) {
    mesh::SurfaceParams p = params(k, 32, 16);
    check_against_reference(surface(p).p.mesh);
    p.jitter = 0.35;
    check_against_reference(surface(p).p.mesh);
    curvature::CurvatureOptions wide;
    wide.default_radius_factor = 4.5;
    wide.unsigned_dihedral = true;
    check_against_reference(surface(p).p.mesh, wide, 2);
  }
}

TEST_CASE("balanced ball: boundaries, slivers, isolated vertices, a NaN, flipped faces") {
  check_against_reference(surface(params(mesh::SurfaceKind::kCylinder, 24, 6)).p.mesh);
  check_against_reference(surface(params(mesh::SurfaceKind::kSaddle, 12, 12)).p.mesh);
  mesh::SurfaceParams ico = params(mesh::SurfaceKind::kIcosphere);
  ico.subdivisions = 2;
  mesh::TriangleMesh m = surface(ico).p.mesh;
  m.triangles.push_back({0, 0, 1});  // a repeated index
  const int32_t c = m.vertex_count();
  m.positions.push_back(0.5 * (m.positions[0] + m.positions[1]));
  m.normals.push_back(m.normals[0]);
  m.triangles.push_back({0, 1, c});  // collinear
  const int32_t b = m.vertex_count();
  for (int i = 0; i < 3; ++i) {
    m.positions.push_back(glm::dvec3(5 + i, 5 + (i == 2), 5));  // a lone triangle: 3 boundary
    m.normals.push_back(glm::dvec3(0, 0, 1));                   // edges, too small a ball
  }
  m.triangles.push_back({b, b + 1, b + 2});
  m.positions.push_back(glm::dvec3(9, 9, 9));  // isolated
  m.normals.push_back(glm::dvec3(0, 0, 1));
  const mesh::MeshAdjacency adj = mesh::build_adjacency(m);
  ThreadPool pool(1);
  curvature::CurvatureOptions o;
  o.ball = Ball::kBalanced;
  const curvature::CurvatureField f = curvature::compute_curvature(m, adj, o, pool);
  CHECK(f.degenerate_faces == 2);
  // The collinear corner (its one face is degenerate), the lone triangle's corners (3 half-
  // edges, none interior) and the isolated vertex.
  using curvature::SkipReason;
  CHECK(f.skipped == std::vector<int32_t>{c, b, b + 1, b + 2, b + 3});
  CHECK(f.skip_reasons == std::vector<SkipReason>{SkipReason::kIsolated, SkipReason::kSmallBall,
                                                  SkipReason::kSmallBall, SkipReason::kSmallBall,
                                                  SkipReason::kIsolated});
  check_against_reference(m);
  // A NaN position: its faces are degenerate, their neighbours see a degenerate face across.
  mesh::TriangleMesh n = surface(params(mesh::SurfaceKind::kTorus, 32, 16)).p.mesh;
  n.positions[40].y = std::numeric_limits<double>::quiet_NaN();
  check_against_reference(n);
  // Flipped faces left as they are: each face counts its edges with its own sign of beta.
  mesh::TriangleMesh flipped = surface(params(mesh::SurfaceKind::kTorus, 32, 16)).p.mesh;
  for (int32_t t : {7, 100, 101, 333, 600})
    std::swap(flipped.triangles[t][1], flipped.triangles[t][2]);
  check_against_reference(flipped);
  const mesh::MeshAdjacency fa = mesh::build_adjacency(flipped);
  o.ball = Ball::kBalanced;
  CHECK(curvature::compute_curvature(flipped, fa, o, pool).inconsistent_edges == 13);
}

TEST_CASE("balanced ball: bit-identical for 1, 2 and 3 threads") {
  mesh::SurfaceParams p = params(mesh::SurfaceKind::kTorus, 48, 24);
  p.jitter = 0.3;
  const auto s = surface(p);
  curvature::CurvatureOptions o;
  o.ball = Ball::kBalanced;
  std::vector<curvature::CurvatureField> f;
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    f.push_back(curvature::compute_curvature(s.p.mesh, s.adj, o, pool));
  }
  const size_t n = f[0].normal.size();
  for (int i : {1, 2}) {
    CHECK(std::memcmp(f[0].normal.data(), f[i].normal.data(), n * sizeof(glm::dvec3)) == 0);
    CHECK(std::memcmp(f[0].e_max.data(), f[i].e_max.data(), n * sizeof(glm::dvec3)) == 0);
    CHECK(std::memcmp(f[0].kappa_max.data(), f[i].kappa_max.data(), n * sizeof(double)) == 0);
    CHECK(std::memcmp(f[0].kappa_min.data(), f[i].kappa_min.data(), n * sizeof(double)) == 0);
  }
}

TEST_CASE("balanced ball: the paper ball's rim bias removed (icosphere)") {
  mesh::SurfaceParams p = params(mesh::SurfaceKind::kIcosphere);
  p.radius = 2.5;
  p.subdivisions = 4;
  const auto s = surface(p);
  ThreadPool pool(1);
  // Measured (median, p95): the paper ball 16.5 %, 17.5 % at 1.5 mean edges and 7.3 %, 8.1 %
  // at 3; the balanced ball 0.36 %, 0.91 % and 1.6 %, 2.0 % (what remains grows with the
  // radius: the far edges' tilt against the tangent plane, docs/curvature.md). Bounds 1.5x.
  struct Row {
    double factor, median, p95;
  };
  for (const Row& row : {Row{1.5, 0.0055, 0.014}, Row{3.0, 0.025, 0.03}}) {
    curvature::CurvatureOptions o;
    o.default_radius_factor = row.factor;
    std::vector<double> paper, balanced;
    for (Ball ball : {Ball::kPaper, Ball::kBalanced}) {
      o.ball = ball;
      const curvature::CurvatureField f = curvature::compute_curvature(s.p.mesh, s.adj, o, pool);
      for (int32_t v = 0; v < s.p.mesh.vertex_count(); ++v)
        (ball == Ball::kPaper ? paper : balanced)
            .push_back(std::abs(0.5 * (f.kappa_max[v] + f.kappa_min[v]) * p.radius - 1));
    }
    MESSAGE(row.factor, " mean edges: mean curvature error, median and p95: paper ",
            test::percentile(paper, 0.5), " ", test::percentile(paper, 0.95), ", balanced ",
            test::percentile(balanced, 0.5), " ", test::percentile(balanced, 0.95));
    CHECK(test::percentile(paper, 0.5) > 0.05);
    CHECK(test::percentile(balanced, 0.5) < row.median);
    CHECK(test::percentile(balanced, 0.95) < row.p95);
  }
}

}  // namespace glint
