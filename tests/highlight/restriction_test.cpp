// The restriction walk (method.md §7) and its triangle/box test, checked against a
// reference computed differently (fixed-point relaxation over all triangles).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "glint/highlight/restriction.h"
#include "glint/mesh/adjacency.h"
#include "support.h"

using namespace glint;
using namespace glint::highlight;
using namespace glint::highlight::test;

namespace {

glm::dvec3 face_normal(const mesh::TriangleMesh& m, int32_t t) {
  const auto& f = m.triangles[t];
  return glm::normalize(
      glm::cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]));
}

// Accepted = facing and overlapping the box; kept = the accepted triangles connected to the
// seed through accepted triangles. Computed by relaxation until nothing changes.
std::vector<int32_t> reference_kept(const mesh::TriangleMesh& m, const mesh::MeshAdjacency& adj,
                                    const Projector& pr, int32_t seed, double facing) {
  const int32_t nf = m.triangle_count();
  std::vector<char> accepted(nf, 0), reached(nf, 0);
  const glm::dvec3 half(pr.half_right, pr.half_up, pr.half_depth);
  for (int32_t t = 0; t < nf; ++t) {
    glm::dvec3 v[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 x = m.positions[m.triangles[t][k]] - pr.centre;
      v[k] = {glm::dot(x, pr.right), glm::dot(x, pr.up), glm::dot(x, pr.axis)};
    }
    accepted[t] = glm::dot(face_normal(m, t), pr.axis) > facing &&
                  triangle_overlaps_box(v[0], v[1], v[2], glm::dvec3(0.0), half);
  }
  if (!accepted[seed]) return {};
  reached[seed] = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (int32_t t = 0; t < nf; ++t) {
      if (!accepted[t] || reached[t]) continue;
      for (int32_t u : adj.triangle_neighbors[t])
        if (u >= 0 && reached[u]) {
          reached[t] = 1;
          changed = true;
          break;
        }
    }
  }
  std::vector<int32_t> out;
  for (int32_t t = 0; t < nf; ++t)
    if (reached[t]) out.push_back(t);
  return out;
}

int32_t nearest_triangle(const mesh::TriangleMesh& m, glm::dvec3 p) {
  int32_t best = -1;
  double best_d = 1e300;
  for (int32_t t = 0; t < m.triangle_count(); ++t) {
    const auto& f = m.triangles[t];
    const glm::dvec3 c = (m.positions[f[0]] + m.positions[f[1]] + m.positions[f[2]]) / 3.0;
    if (glm::distance(c, p) < best_d) {
      best_d = glm::distance(c, p);
      best = t;
    }
  }
  return best;
}

Projector projector_at(glm::dvec3 p, glm::dvec3 n, double half) {
  Projector pr;
  pr.point = pr.centre = p;
  pr.axis = glm::normalize(n);
  const glm::dvec3 a = std::abs(pr.axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  pr.right = glm::normalize(a - glm::dot(a, pr.axis) * pr.axis);
  pr.up = glm::cross(pr.axis, pr.right);
  pr.half_right = pr.half_up = pr.half_depth = half;
  return pr;
}

}  // namespace

TEST_CASE("triangle/box overlap: separating axes, not just vertices or bounding boxes") {
  const glm::dvec3 c(0.0), h(1.0);
  // Fully inside, disjoint, touching a face (closed box).
  CHECK(triangle_overlaps_box({0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, c, h));
  CHECK_FALSE(triangle_overlaps_box({2, 0, 0}, {3, 0, 0}, {2, 1, 0}, c, h));
  CHECK(triangle_overlaps_box({1, 0, 0}, {2, 0, 0}, {1, 1, 0}, c, h));
  // A large triangle through the box with every vertex outside.
  CHECK(triangle_overlaps_box({-10, -10, 0}, {10, -10, 0}, {0, 10, 0}, c, h));
  // Bounding box overlaps the corner region, the triangle passes outside the corner: only
  // an edge x triangle-normal or triangle-plane axis separates it.
  CHECK_FALSE(triangle_overlaps_box({1.5, 0.8, 0}, {0.8, 1.5, 0}, {1.5, 1.5, 0}, c, h));
  CHECK_FALSE(triangle_overlaps_box({3.1, 0, 0}, {0, 3.1, 0}, {0, 0, 3.1}, c, h));  // x+y+z=3.1
  CHECK(
      triangle_overlaps_box({2.9, 0, 0}, {0, 2.9, 0}, {0, 0, 2.9}, c, h));  // corner (1,1,1) beyond
  // Degenerate (a segment) through the box.
  CHECK(triangle_overlaps_box({-2, 0, 0}, {2, 0, 0}, {0, 0, 0}, c, h));
}

TEST_CASE("sphere: the kept set is the connected cap the reference finds") {
  const mesh::ProceduralMesh pm = sphere(1.0, 64, 32);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  std::vector<int32_t> kept;
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, 0.5, 0.8));
  const Projector pr = projector_at(n, n, 0.3);
  const int32_t seed = nearest_triangle(pm.mesh, n);
  const int64_t visited = restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &kept);
  CHECK(kept == reference_kept(pm.mesh, adj, pr, seed, 0.0));
  REQUIRE(kept.size() > 10);
  CHECK(std::is_sorted(kept.begin(), kept.end()));
  CHECK(visited >= static_cast<int64_t>(kept.size()));
  CHECK(visited < pm.mesh.triangle_count() / 10);  // the walk stays local
  for (int32_t t : kept) {
    const auto& f = pm.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) CHECK(glm::dot(pm.mesh.positions[f[k]], n) > 0.85);  // a cap
  }
  // Deterministic and reusable: the same call again, then another projector, then again.
  std::vector<int32_t> again;
  restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &again);
  CHECK(again == kept);
  restrict_projector(pm.mesh, adj, projector_at(-n, -n, 0.5), nearest_triangle(pm.mesh, -n), {}, ws,
                     &again);
  CHECK(again != kept);
  restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &again);
  CHECK(again == kept);
  // The bounding-box test keeps a superset.
  RestrictionOptions bbox;
  bbox.box_test = BoxTest::kBoundingBox;
  restrict_projector(pm.mesh, adj, pr, seed, bbox, ws, &again);
  CHECK(std::includes(again.begin(), again.end(), kept.begin(), kept.end()));
}

TEST_CASE("thin two-sided plate: the back sheet is not kept") {
  // A flat ellipsoid, 0.04 thick: the projector's box holds both sheets and the rim.
  const mesh::ProceduralMesh pm = ellipsoid({0.2, 0.02, 0.2}, 48, 24);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  std::vector<int32_t> kept;
  const Projector pr = projector_at({0, 0.02, 0}, {0, 1, 0}, 0.5);
  const int32_t seed = nearest_triangle(pm.mesh, {0.01, 0.02, 0.01});
  restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &kept);
  CHECK(kept == reference_kept(pm.mesh, adj, pr, seed, 0.0));
  REQUIRE(!kept.empty());
  int64_t back = 0;
  for (int32_t t : kept) {
    CHECK(face_normal(pm.mesh, t).y > 0);
    const auto& f = pm.mesh.triangles[t];
    if (pm.mesh.positions[f[0]].y + pm.mesh.positions[f[1]].y + pm.mesh.positions[f[2]].y < -0.03)
      ++back;
  }
  CHECK(back == 0);
  // Without the facing test the walk goes round the rim onto the back sheet: the facing
  // test is what stops it.
  RestrictionOptions all;
  all.facing_threshold = -1.0;
  std::vector<int32_t> everything;
  restrict_projector(pm.mesh, adj, pr, seed, all, ws, &everything);
  CHECK(everything.size() > kept.size() + 100);
}

TEST_CASE("torus, box holding the whole mesh: exactly the front-facing connected triangles") {
  mesh::SurfaceParams sp;
  sp.kind = mesh::SurfaceKind::kTorus;
  sp.major_radius = 1.0;
  sp.minor_radius = 0.35;
  sp.resolution_u = 48;
  sp.resolution_v = 24;
  const mesh::ProceduralMesh pm = mesh::make_procedural(sp);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  std::vector<int32_t> kept;
  const Projector pr = projector_at({1.0, 0.35, 0}, {0, 1, 0}, 5.0);
  restrict_projector(pm.mesh, adj, pr, nearest_triangle(pm.mesh, {1.0, 0.35, 0}), {}, ws, &kept);
  // The upper half of a torus is one annulus: every face with n.y > 0 is connected to it.
  std::vector<int32_t> facing;
  for (int32_t t = 0; t < pm.mesh.triangle_count(); ++t)
    if (face_normal(pm.mesh, t).y > 0) facing.push_back(t);
  CHECK(kept == facing);
  CHECK(kept.size() < static_cast<size_t>(pm.mesh.triangle_count()));
}

TEST_CASE("translated projector: the walk reaches a box that misses the seed") {
  const mesh::ProceduralMesh pm = sphere(1.0, 64, 32);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  Projector pr = projector_at({0, 0, 1}, {0, 0, 1}, 0.1);
  pr.centre = pr.point + 0.4 * pr.right;  // far outside the untranslated box
  const int32_t seed = nearest_triangle(pm.mesh, {0, 0, 1});
  std::vector<int32_t> kept;
  restrict_projector(pm.mesh, adj, pr, seed, {}, ws, &kept);
  REQUIRE(!kept.empty());
  CHECK(!std::binary_search(kept.begin(), kept.end(), seed));
  const glm::dvec3 half(pr.half_right, pr.half_up, pr.half_depth);
  for (int32_t t : kept) {
    glm::dvec3 v[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 x = pm.mesh.positions[pm.mesh.triangles[t][k]] - pr.centre;
      v[k] = {glm::dot(x, pr.right), glm::dot(x, pr.up), glm::dot(x, pr.axis)};
    }
    CHECK(triangle_overlaps_box(v[0], v[1], v[2], glm::dvec3(0.0), half));
  }
  // The whole part of the cap inside the translated box is kept (it is connected).
  Projector moved = pr;
  moved.point = moved.centre;
  std::vector<int32_t> direct;
  restrict_projector(pm.mesh, adj, moved, nearest_triangle(pm.mesh, glm::normalize(moved.centre)),
                     {}, ws, &direct);
  CHECK(kept == direct);
}

TEST_CASE("a seed that fails the tests keeps nothing, out-of-range seed too") {
  const mesh::ProceduralMesh pm = sphere(1.0, 16, 8);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  std::vector<int32_t> kept{1, 2, 3};
  const Projector pr = projector_at({0, 0, 1}, {0, 0, 1}, 0.3);
  restrict_projector(pm.mesh, adj, pr, nearest_triangle(pm.mesh, {0, 0, -1}), {}, ws, &kept);
  CHECK(kept.empty());
  kept = {1};
  CHECK(restrict_projector(pm.mesh, adj, pr, pm.mesh.triangle_count(), {}, ws, &kept) == 0);
  CHECK(kept.empty());
}

TEST_CASE("corrugated sheet: the walk does not cross rejected triangles") {
  // y = 0.15 sin(4 pi x): with facing_threshold 0.9 the accepted triangles are strips along
  // the crests and troughs, parted by steep flanks. The box covers the whole sheet; only the
  // crest holding the seed may be kept.
  mesh::ProceduralMesh pm = plane(2.0, 64);
  for (auto& p : pm.mesh.positions) p.y = 0.15 * std::sin(4 * 3.14159265358979323846 * p.x);
  const mesh::MeshAdjacency adj = mesh::build_adjacency(pm.mesh);
  RestrictionWorkspace ws;
  RestrictionOptions o;
  o.facing_threshold = 0.9;
  const Projector pr = projector_at({0.125, 0.15, 0}, {0, 1, 0}, 3.0);
  const int32_t seed = nearest_triangle(pm.mesh, {0.125, 0.15, 0});
  std::vector<int32_t> kept;
  restrict_projector(pm.mesh, adj, pr, seed, o, ws, &kept);
  CHECK(kept == reference_kept(pm.mesh, adj, pr, seed, 0.9));
  REQUIRE(!kept.empty());
  for (int32_t t : kept) {
    const auto& f = pm.mesh.triangles[t];
    const double x =
        (pm.mesh.positions[f[0]].x + pm.mesh.positions[f[1]].x + pm.mesh.positions[f[2]].x) / 3;
    CHECK(std::abs(x - 0.125) < 0.13);  // the seed's crest, not the next one at 0.625
  }
}

namespace {

// Uniform doubles in [lo, hi) from a fixed seed.
struct SplitMix {
  explicit SplitMix(uint64_t seed) : state(seed) {}
  uint64_t state;
  double uniform(double lo, double hi) {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * double(z >> 11) * 0x1.0p-53;
  }
};

// triangle_overlaps_box as it was written before its edge axes were specialised (at 6bf66b3:
// glm::cross with the unit axes, std::min / std::max of initializer lists). Returns whether
// they overlap, and in *step the step that decided (1 the bounding boxes, 2 the normal, 3 an
// edge axis, 4 none separated).
bool generic_overlaps_box(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                          const glm::dvec3& centre, const glm::dvec3& half, int* step) {
  const glm::dvec3 v[3] = {a - centre, b - centre, c - centre};
  bool inside = true;
  *step = 1;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({v[0][k], v[1][k], v[2][k]});
    const double hi = std::max({v[0][k], v[1][k], v[2][k]});
    if (lo > half[k] || hi < -half[k]) return false;
    inside = inside && lo >= -half[k] && hi <= half[k];
  }
  if (inside) return true;
  const glm::dvec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  const glm::dvec3 n = glm::cross(e[0], e[1]);
  *step = 2;
  if (glm::dot(n, n) > 0) {
    const double r = half.x * std::abs(n.x) + half.y * std::abs(n.y) + half.z * std::abs(n.z);
    if (std::abs(glm::dot(n, v[0])) > r) return false;
  }
  *step = 3;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 axis_k(0.0);
      axis_k[k] = 1.0;
      const glm::dvec3 ax = glm::cross(axis_k, e[i]);
      if (glm::dot(ax, ax) == 0) continue;
      const double p0 = glm::dot(ax, v[0]), p1 = glm::dot(ax, v[1]), p2 = glm::dot(ax, v[2]);
      const double r = half.x * std::abs(ax.x) + half.y * std::abs(ax.y) + half.z * std::abs(ax.z);
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  }
  *step = 4;
  return true;
}

}  // namespace

TEST_CASE("triangle_overlaps_box: the same decisions as the generic separating-axis test") {
  // Triangles about a box, their corners on a grid of quarter half-sizes (so that vertices
  // lie on the box's faces, edges run along the axes, triangles are degenerate or touch the
  // box along an edge axis) or anywhere, at scales from 1e-160 to 1e150, and with inf and NaN
  // coordinates; the decisions must be the generic test's, one by one.
  SplitMix rng(2027);
  int decided_by_edges = 0, kept = 0, rejected = 0;
  const double scales[] = {1.0, 1e-160, 1e150, 3.7e-3};
  for (int trial = 0; trial < 60000; ++trial) {
    const double s = scales[trial % 4];
    const glm::dvec3 centre = s * glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0);
    const glm::dvec3 half =
        s * glm::dvec3(rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5));
    const bool grid = trial % 3 != 0;
    glm::dvec3 p[3];
    for (glm::dvec3& x : p)
      for (int k = 0; k < 3; ++k) {
        const double u = grid ? 0.25 * std::floor(rng.uniform(-10, 10)) : rng.uniform(-2.5, 2.5);
        x[k] = centre[k] + u * half[k];
      }
    if (trial % 11 == 0) p[2] = p[trial % 2];  // a degenerate triangle
    if (trial % 97 == 0) p[trial % 3][trial % 2] = std::numeric_limits<double>::infinity();
    if (trial % 101 == 0) p[trial % 3][2] = std::numeric_limits<double>::quiet_NaN();
    int step = 0;
    const bool expected = generic_overlaps_box(p[0], p[1], p[2], centre, half, &step);
    const bool got = triangle_overlaps_box(p[0], p[1], p[2], centre, half);
    if (got != expected) {
      CAPTURE(trial);
      CAPTURE(step);
      CHECK(got == expected);
    }
    decided_by_edges += step == 3 ? 1 : 0;
    (expected ? kept : rejected) += 1;
  }
  // The cases the specialised axes decide are many (not a test of steps 1 and 2 alone).
  CHECK(decided_by_edges > 1000);
  CHECK(kept > 5000);
  CHECK(rejected > 5000);
}

TEST_CASE("faces_projector: the same decisions as the normalised dot product") {
  // n of every magnitude (subnormal to 1e300, zero, inf, NaN), unit and non-unit axes (a huge
  // axis with a tiny normal: x / |n| > 0 where n.n underflows to 0, and |n| is 0 there),
  // thresholds 0 and not.
  SplitMix rng(7);
  int kept = 0, total = 0;
  const double magnitudes[] = {1.0, 1e-155, 1e-170, 1e-320, 1e150, 1e160, 0.0};
  const double thresholds[] = {0.0, 0.0, 0.3, -0.2};
  for (int trial = 0; trial < 40000; ++trial) {
    const glm::dvec3 dir(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    glm::dvec3 n = magnitudes[trial % 7] * dir;
    if (trial % 53 == 0) n.x = std::numeric_limits<double>::infinity();
    if (trial % 59 == 0) n.y = std::numeric_limits<double>::quiet_NaN();
    glm::dvec3 axis = glm::normalize(glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 1.0));
    if (trial % 5 == 0) axis *= 1e30;
    if (trial % 5 == 1) axis = glm::normalize(dir + 0.01 * axis);  // nearly along n
    const double t = thresholds[trial % 4];
    const double len = glm::length(n);
    const bool expected = (len > 0 ? glm::dot(n, axis) / len : 0.0) > t;
    if (faces_projector(n, axis, t) != expected) {
      CAPTURE(trial);
      CHECK(faces_projector(n, axis, t) == expected);
    }
    kept += expected ? 1 : 0;
    ++total;
  }
  CHECK(kept > total / 4);
  CHECK(kept < 3 * total / 4);
}
