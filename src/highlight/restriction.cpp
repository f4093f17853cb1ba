// The restriction walk (method.md §7) and the triangle/box overlap test it uses.
#include "glint/highlight/restriction.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "glint/core/error.h"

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

bool triangle_overlaps_box(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                           const glm::dvec3& centre, const glm::dvec3& half) {
  const glm::dvec3 v[3] = {a - centre, b - centre, c - centre};
  // 1. The box's face normals: the triangle's bounding box against the box. A bounding box
  // inside the box means the triangle is inside it: overlap, without the other axes.
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({v[0][k], v[1][k], v[2][k]});
    const double hi = std::max({v[0][k], v[1][k], v[2][k]});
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
  // 3. The nine cross products of box axes and triangle edges.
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
  return true;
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
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    const double facing = len > 0 ? glm::dot(n, projector.axis) / len : 0.0;
    if (!(facing > options.facing_threshold)) continue;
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
