// The restriction walk (method.md §7) and the triangle/box overlap test it uses.
#include "glint/highlight/restriction.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "glint/core/error.h"
#include "glint/core/min_max3.h"

namespace glint::highlight {

std::unique_ptr<RestrictionWorkspace> RestrictionWorkspaces::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.empty()) return std::make_unique<RestrictionWorkspace>();
  std::unique_ptr<RestrictionWorkspace> workspace = std::move(free_.back());
  free_.pop_back();
  return workspace;
}

void RestrictionWorkspaces::give_back(std::unique_ptr<RestrictionWorkspace> workspace) {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(std::move(workspace));
}

std::vector<int32_t> RestrictionWorkspaces::take_list() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_lists_.empty()) return {};
  std::vector<int32_t> list = std::move(free_lists_.back());
  free_lists_.pop_back();
  list.clear();
  return list;
}

void RestrictionWorkspaces::give_back_list(std::vector<int32_t> list) {
  if (list.capacity() == 0) return;  // nothing to keep
  std::lock_guard<std::mutex> lock(mutex_);
  free_lists_.push_back(std::move(list));
}

namespace {

// The generic form of step 3: the axis a_k x e_i as glm::cross forms it, for inputs that are
// not all finite (where 0 * inf is NaN, which the specialised form below would not make).
bool edge_axes_separate_generic(const glm::dvec3 v[3], const glm::dvec3 e[3],
                                const glm::dvec3& half) {
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 axis_k(0.0);
      axis_k[k] = 1.0;
      const glm::dvec3 ax = glm::cross(axis_k, e[i]);
      if (glm::dot(ax, ax) == 0) continue;
      const double p0 = glm::dot(ax, v[0]), p1 = glm::dot(ax, v[1]), p2 = glm::dot(ax, v[2]);
      const double r = half.x * std::abs(ax.x) + half.y * std::abs(ax.y) + half.z * std::abs(ax.z);
      if (min3(p0, p1, p2) > r || max3(p0, p1, p2) < -r) return true;
    }
  }
  return false;
}

}  // namespace

bool triangle_overlaps_box(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                           const glm::dvec3& centre, const glm::dvec3& half) {
  const glm::dvec3 v[3] = {a - centre, b - centre, c - centre};
  // 1. The box's face normals: the triangle's bounding box against the box. A bounding box
  // inside the box means the triangle is inside it: overlap, without the other axes.
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    const double lo = min3(v[0][k], v[1][k], v[2][k]);
    const double hi = max3(v[0][k], v[1][k], v[2][k]);
    if (lo > half[k] || hi < -half[k]) return false;
    inside = inside && lo >= -half[k] && hi <= half[k];
  }
  if (inside) return true;
  const glm::dvec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  // 2. The triangle's normal (skipped for a degenerate triangle: the edge axes cover it).
  const glm::dvec3 n = glm::cross(e[0], e[1]);
  if (glm::dot(n, n) > 0) {
    const double r = half.x * std::abs(n.x) + half.y * std::abs(n.y) + half.z * std::abs(n.z);
    if (std::abs(glm::dot(n, v[0])) > r) return false;
  }
  // 3. The nine cross products of box axes and triangle edges. glm::cross(a_k, e) with a_k a
  // unit axis is (+-0, -e.z, e.y), (e.z, +-0, -e.x), (-e.y, e.x, +-0), and every product of its
  // zero with a finite value is a zero that leaves the sums it joins as they are: so for
  // finite inputs the two nonzero terms alone give the same dot products, squared length and
  // radius to the bit (a - b is a + (-b) in IEEE arithmetic), and so the same decisions, -0
  // against +0 included (they compare equal). A third of the generic form's multiplies, and
  // the walk's cost (the 128 x 128 sphere: 268 triangles a frame, most across the box's
  // edge). The sum of magnitudes is finite only where every v, e and half is.
  double magnitude = std::abs(half.x) + std::abs(half.y) + std::abs(half.z);
  for (const glm::dvec3& x : v) magnitude += std::abs(x.x) + std::abs(x.y) + std::abs(x.z);
  if (!(magnitude <= std::numeric_limits<double>::max()))
    return !edge_axes_separate_generic(v, e, half);
  auto separates = [&](double p0, double p1, double p2, double r) {
    return min3(p0, p1, p2) > r || max3(p0, p1, p2) < -r;
  };
  for (const glm::dvec3& ei : e) {
    if (ei.z * ei.z + ei.y * ei.y != 0 &&  // a_x x e = (0, -e.z, e.y)
        separates(ei.y * v[0].z - ei.z * v[0].y, ei.y * v[1].z - ei.z * v[1].y,
                  ei.y * v[2].z - ei.z * v[2].y, half.y * std::abs(ei.z) + half.z * std::abs(ei.y)))
      return false;
    if (ei.z * ei.z + ei.x * ei.x != 0 &&  // a_y x e = (e.z, 0, -e.x)
        separates(ei.z * v[0].x - ei.x * v[0].z, ei.z * v[1].x - ei.x * v[1].z,
                  ei.z * v[2].x - ei.x * v[2].z, half.x * std::abs(ei.z) + half.z * std::abs(ei.x)))
      return false;
    if (ei.y * ei.y + ei.x * ei.x != 0 &&  // a_z x e = (-e.y, e.x, 0)
        separates(ei.x * v[0].y - ei.y * v[0].x, ei.x * v[1].y - ei.y * v[1].x,
                  ei.x * v[2].y - ei.y * v[2].x, half.x * std::abs(ei.y) + half.y * std::abs(ei.x)))
      return false;
  }
  return true;
}

bool faces_projector(const glm::dvec3& n, const glm::dvec3& axis, double threshold) {
  const double x = glm::dot(n, axis);
  // The paper's threshold 0 without the square root and the division: the quotient x / |n|
  // is positive exactly where x is and |n| is positive and finite, unless it underflows to 0;
  // with x > 1e-150 and n.n in [1e-300, 1e300] it is at least 1e-300. Elsewhere (a tiny or
  // huge triangle, or a NaN) the quotient itself. (Each visited triangle's square root and
  // division, one after the other, were the walk's latency; same decisions.)
  if (threshold == 0) {
    if (!(x > 0)) return false;  // x / |n| <= 0, or NaN, or the zero normal's 0
    const double nn = glm::dot(n, n);
    if (x > 1e-150 && nn >= 1e-300 && nn <= 1e300) return true;
  }
  const double len = glm::length(n);
  const double facing = len > 0 ? x / len : 0.0;
  return facing > threshold;
}

namespace {

bool bbox_overlaps_box(const glm::dvec3 v[3], const glm::dvec3& centre, const glm::dvec3& half) {
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({v[0][k], v[1][k], v[2][k]}) - centre[k];
    const double hi = std::max({v[0][k], v[1][k], v[2][k]}) - centre[k];
    if (lo > half[k] || hi < -half[k]) return false;
  }
  return true;
}

}  // namespace

int64_t restrict_projector(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adjacency,
                           const Projector& projector, int32_t seed,
                           const RestrictionOptions& options, RestrictionWorkspace& ws,
                           std::vector<int32_t>* kept) {
  GLINT_CHECK(kept != nullptr);
  kept->clear();
  const int32_t nf = mesh.triangle_count();
  GLINT_CHECK(adjacency.triangle_neighbors.size() == static_cast<size_t>(nf));
  if (seed < 0 || seed >= nf) return 0;

  if (ws.stamp_.size() != static_cast<size_t>(nf)) {
    ws.stamp_.assign(static_cast<size_t>(nf), 0);
    ws.current_ = 0;
  }
  if (++ws.current_ == 0) {  // wrapped after 2^32 walks: forget every old stamp
    std::fill(ws.stamp_.begin(), ws.stamp_.end(), 0);
    ws.current_ = 1;
  }
  const uint32_t stamp = ws.current_;

  // Boxes in projector space (origin at the centre c). The walk box also covers p.
  const glm::dvec3 half(projector.half_right, projector.half_up, projector.half_depth);
  const glm::dvec3 d = projector.point - projector.centre;
  const glm::dvec3 p_local(glm::dot(d, projector.right), glm::dot(d, projector.up),
                           glm::dot(d, projector.axis));
  const glm::dvec3 walk_lo = glm::min(-half, p_local), walk_hi = glm::max(half, p_local);
  const glm::dvec3 walk_centre = 0.5 * (walk_lo + walk_hi), walk_half = 0.5 * (walk_hi - walk_lo);
  const bool same_box = walk_lo == -half && walk_hi == half;

  auto overlaps = [&](const glm::dvec3 v[3], const glm::dvec3& centre, const glm::dvec3& h) {
    return options.box_test == BoxTest::kSeparatingAxis
               ? triangle_overlaps_box(v[0], v[1], v[2], centre, h)
               : bbox_overlaps_box(v, centre, h);
  };

  ws.queue_.clear();
  ws.queue_.push_back(seed);
  ws.stamp_[seed] = stamp;
  int64_t visited = 0;
  for (size_t head = 0; head < ws.queue_.size(); ++head) {
    const int32_t t = ws.queue_[head];
    ++visited;
    const auto& tri = mesh.triangles[t];
    const glm::dvec3 &a = mesh.positions[tri[0]], &b = mesh.positions[tri[1]],
                     &c = mesh.positions[tri[2]];
    if (!faces_projector(glm::cross(b - a, c - a), projector.axis, options.facing_threshold))
      continue;
    glm::dvec3 v[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 x = mesh.positions[tri[k]] - projector.centre;
      v[k] = glm::dvec3(glm::dot(x, projector.right), glm::dot(x, projector.up),
                        glm::dot(x, projector.axis));
    }
    if (!overlaps(v, walk_centre, walk_half)) continue;
    if (same_box || overlaps(v, glm::dvec3(0.0), half)) kept->push_back(t);
    for (int k = 0; k < 3; ++k) {
      const int32_t u = adjacency.triangle_neighbors[t][k];
      if (u < 0 || ws.stamp_[u] == stamp) continue;
      ws.stamp_[u] = stamp;
      ws.queue_.push_back(u);
    }
  }
  std::sort(kept->begin(), kept->end());
  return visited;
}

}  // namespace glint::highlight
