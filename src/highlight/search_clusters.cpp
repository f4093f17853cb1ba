// The search's clusters (see search_clusters.h).
#include "glint/highlight/search_clusters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>

namespace glint::highlight {

namespace {

// The grid's cell side in mean edge lengths, and the cube map's cells a face side. A cluster
// must be small enough that its D ball culls (the bound in specular_points.cpp needs the
// ball's radius, its normals' spread and H's over its positions, well below its distance
// from the origin), and hold enough triangles that its own test costs less than theirs.
// Measured on the search at 1 thread (session 30, docs/performance.md), cell sides of 4, 6,
// 8, 12, 16 and 24 edges against 4, 6 and 8 cells a face: on the 64 x 32 sphere 12 and 4
// (150 clusters, 26 triangles each, 88 % of the triangles skipped) took the search from
// 0.025 to 0.011 ms where 4 and 8 (782 clusters) took 0.019; finer normals skip more
// triangles and cost more clusters.
constexpr double kCellEdges = 12.0;
constexpr int kNormalCells = 4;
constexpr int kNormalKeys = 6 * kNormalCells * kNormalCells + 1;  // + the undefined normal's
constexpr int64_t kMaxCells = int64_t(1) << 20;
// Fewer triangles a cluster on average than this, and the clusters' own tests cost about what
// they save: a scanned mesh's noisy normals scatter a cell's triangles over many cube-map
// cells (CGAL's head 18.8 a cluster, the mannequin 15.9, the knots 9.8; their searches were
// no faster with clusters, table_head2's 25 % slower at 2 threads), where the procedural
// sphere, torus and ellipsoid of the table and the footprint study hold 26.5, 23.2 and 42.2.
constexpr int64_t kMinTrianglesPerCluster = 20;
// Larger meshes get no clusters: their making (a cold 45-120 ms at 1,000,000 triangles on the
// 2-core VM) would cost the time to the first image more than a frame's search saves.
constexpr int64_t kMaxClusteredTriangles = int64_t(1) << 18;

// The cube-map cell of direction m: the face of its largest component, then its other two
// components over it, in kNormalCells bins each. The last key for a zero or non-finite m.
int normal_key(const glm::dvec3& m) {
  const double ax = std::abs(m.x), ay = std::abs(m.y), az = std::abs(m.z);
  if (!(std::isfinite(ax) && std::isfinite(ay) && std::isfinite(az)) ||
      (ax == 0 && ay == 0 && az == 0))
    return kNormalKeys - 1;
  int face;
  double major, u, v;
  if (ax >= ay && ax >= az)
    face = m.x > 0 ? 0 : 1, major = ax, u = m.y, v = m.z;
  else if (ay >= az)
    face = m.y > 0 ? 2 : 3, major = ay, u = m.x, v = m.z;
  else
    face = m.z > 0 ? 4 : 5, major = az, u = m.x, v = m.y;
  auto bin = [](double s) {  // s in [-1, 1]
    return std::clamp(int((s + 1.0) * 0.5 * kNormalCells), 0, kNormalCells - 1);
  };
  return (face * kNormalCells + bin(u / major)) * kNormalCells + bin(v / major);
}

// A computed distance from a computed centre, rounded up past both one's rounding error: a
// few ulps of the distance and of the centre's magnitude (a cluster far from the origin has
// coordinates far larger than its radius).
double rounded_up(double r, const glm::dvec3& centre) {
  return r * (1.0 + 1e-12) + 1e-15 * (std::abs(centre.x) + std::abs(centre.y) + std::abs(centre.z));
}

}  // namespace

SearchClusters build_search_clusters(const mesh::TriangleMesh& mesh) {
  SearchClusters out;
  const int64_t nv = mesh.vertex_count(), nf = mesh.triangle_count();
  if (nf == 0 || nf > kMaxClusteredTriangles || mesh.normals.size() != mesh.positions.size())
    return out;
  const auto& P = mesh.positions;
  const auto& N = mesh.normals;

  // The grid: its origin, its cell side (kCellEdges mean edges, the mean over each triangle's
  // first edge) and its cells per axis, at most kMaxCells in all.
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const glm::dvec3& p : P)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      lo = glm::min(lo, p), hi = glm::max(hi, p);
  double edges = 0;
  int64_t counted = 0;
  for (const auto& t : mesh.triangles) {
    const double e = glm::distance(P[size_t(t[0])], P[size_t(t[1])]);
    if (std::isfinite(e)) edges += e, ++counted;
  }
  double side = counted > 0 ? kCellEdges * edges / double(counted) : 0;
  const glm::dvec3 extent = hi - lo;
  if (!(side > 0) || !std::isfinite(side) || !std::isfinite(extent.x + extent.y + extent.z))
    side = std::isfinite(extent.x + extent.y + extent.z)
               ? std::max({extent.x, extent.y, extent.z, 1e-300})
               : 1;
  int64_t cells[3];
  for (;;) {
    for (int a = 0; a < 3; ++a)
      cells[a] = std::isfinite(extent[a])
                     ? std::clamp<int64_t>(int64_t(extent[a] / side) + 1, 1, kMaxCells)
                     : 1;
    if (cells[0] * cells[1] * cells[2] <= kMaxCells) break;
    side *= 1.25;
  }
  auto cell = [&](double x, int a) {
    const double c = (x - lo[a]) / side;
    return c >= 0 && c < double(cells[a]) ? int64_t(c) : c >= double(cells[a]) ? cells[a] - 1 : 0;
  };

  // Each triangle's cell (its centroid's) and cube-map key (its mean normal's); then the
  // triangles in order of (cell, key, index): two stable counting sorts, by key then by cell.
  const int64_t total_cells = cells[0] * cells[1] * cells[2];
  std::vector<int32_t> tri_cell(static_cast<size_t>(nf));
  std::vector<uint8_t> tri_key(static_cast<size_t>(nf));
  for (int64_t f = 0; f < nf; ++f) {
    const auto& t = mesh.triangles[size_t(f)];
    const glm::dvec3 c = (P[size_t(t[0])] + P[size_t(t[1])] + P[size_t(t[2])]) / 3.0;
    const glm::dvec3 m = (N[size_t(t[0])] + N[size_t(t[1])]) + N[size_t(t[2])];
    tri_cell[size_t(f)] =
        int32_t((cell(c.x, 0) * cells[1] + cell(c.y, 1)) * cells[2] + cell(c.z, 2));
    tri_key[size_t(f)] = uint8_t(normal_key(m));
  }
  // order[from, ...) into `to`, stably by bucket(triangle) in [0, buckets).
  auto counting_sort = [nf](const std::vector<int32_t>& from, std::vector<int32_t>& to,
                            int64_t buckets, auto bucket) {
    std::vector<int32_t> start(static_cast<size_t>(buckets) + 1, 0);
    for (int64_t i = 0; i < nf; ++i) ++start[size_t(bucket(from[size_t(i)])) + 1];
    for (int64_t k = 0; k < buckets; ++k) start[size_t(k) + 1] += start[size_t(k)];
    for (int64_t i = 0; i < nf; ++i)
      to[size_t(start[size_t(bucket(from[size_t(i)]))]++)] = from[size_t(i)];
  };
  std::vector<int32_t> order(static_cast<size_t>(nf)), by_key(static_cast<size_t>(nf));
  for (int64_t f = 0; f < nf; ++f) order[size_t(f)] = int32_t(f);
  counting_sort(order, by_key, kNormalKeys, [&](int32_t f) { return tri_key[size_t(f)]; });
  counting_sort(by_key, order, total_cells, [&](int32_t f) { return tri_cell[size_t(f)]; });
  by_key = {};
  // The clusters are the runs of equal (cell, key): too few triangles a run, and none.
  int64_t runs = 0;
  for (int64_t i = 0; i < nf; ++i)
    runs += i == 0 ||
            tri_cell[size_t(order[size_t(i)])] != tri_cell[size_t(order[size_t(i - 1)])] ||
            tri_key[size_t(order[size_t(i)])] != tri_key[size_t(order[size_t(i - 1)])];
  if (runs * kMinTrianglesPerCluster > nf) return out;

  out.triangles.reserve(size_t(nf));
  out.corners.reserve(size_t(nf));
  std::vector<int32_t> corners;  // a cluster's vertices, in the order its triangles meet them
  std::vector<int32_t> stamp(static_cast<size_t>(nv), -1);  // the last cluster a vertex joined
  const double inf = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < order.size();) {
    size_t j = i;  // one cluster's triangles: order[i, j)
    const int32_t cell_i = tri_cell[size_t(order[i])];
    const uint8_t key_i = tri_key[size_t(order[i])];
    while (j < order.size() && tri_cell[size_t(order[j])] == cell_i &&
           tri_key[size_t(order[j])] == key_i)
      ++j;
    {
      SearchCluster c;
      c.first_triangle = int32_t(out.triangles.size());
      c.triangle_count = int32_t(j - i);
      corners.clear();
      const int32_t id = int32_t(out.clusters.size());
      for (size_t k = i; k < j; ++k) {
        const auto& t = mesh.triangles[size_t(order[k])];
        out.triangles.push_back(order[k]);
        out.corners.push_back(t);
        for (const int32_t v : t)
          if (stamp[size_t(v)] != id) stamp[size_t(v)] = id, corners.push_back(v);
      }
      c.first_vertex = int32_t(out.vertices.size());
      c.vertex_count = int32_t(corners.size());
      out.vertices.insert(out.vertices.end(), corners.begin(), corners.end());

      // The balls: the normals' mean and the positions' box centre, each radius the largest
      // distance from it, rounded up; infinite where a value is not finite (never skipped).
      glm::dvec3 n_sum(0.0), p_lo(inf), p_hi(-inf);
      bool finite = true;
      for (const int32_t v : corners) {
        const glm::dvec3 &n = N[size_t(v)], &p = P[size_t(v)];
        finite = finite && std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) &&
                 std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
        n_sum += N[size_t(v)];
        p_lo = glm::min(p_lo, P[size_t(v)]), p_hi = glm::max(p_hi, P[size_t(v)]);
      }
      c.normal_centre = n_sum / double(corners.size());
      c.centre = 0.5 * (p_lo + p_hi);
      double rn = 0, rp = 0;  // squared first
      for (const int32_t v : corners) {
        const glm::dvec3 dn = N[size_t(v)] - c.normal_centre, dp = P[size_t(v)] - c.centre;
        rn = std::max(rn, glm::dot(dn, dn)), rp = std::max(rp, glm::dot(dp, dp));
      }
      rn = std::sqrt(rn), rp = std::sqrt(rp);
      c.normal_radius = finite ? rounded_up(rn, c.normal_centre) : inf;
      c.radius = finite ? rounded_up(rp, c.centre) : inf;
      out.clusters.push_back(c);
      i = j;
    }
  }
  out.vertex_count = nv;
  out.triangle_count = nf;
  return out;
}

size_t search_clusters_bytes(int64_t triangle_count) {
  if (triangle_count <= 0 || triangle_count > kMaxClusteredTriangles) return 0;
  // Kept clusters hold kMinTrianglesPerCluster triangles or more on average; each triangle's
  // index and corners; each cluster's vertices at most three a triangle.
  const size_t f = size_t(triangle_count);
  return f / size_t(kMinTrianglesPerCluster) * sizeof(SearchCluster) + f * sizeof(int32_t) +
         f * sizeof(std::array<int32_t, 3>) + 3 * f * sizeof(int32_t);
}

}  // namespace glint::highlight
