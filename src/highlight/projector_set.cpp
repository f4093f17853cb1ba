// One frame's projectors: method.md §2-§7 chained per light, and their JSON form.
#include "glint/highlight/projector_set.h"
#include "glint/core/stopwatch.h"
#include "glint/core/union_find.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#include <glm/geometric.hpp>

#include "glint/core/error.h"
#include "glint/curvature/principal_frame.h"

namespace glint::highlight {

void make_light_projectors(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adjacency,
                           const std::vector<SpecularPoint>& points, const FrameLight& light,
                           const ObjectEye& eye, ThreadPool& pool,
                           RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                           ProjectorMaker make) {
  const HighlightSettings& settings = light.settings;
  const size_t first = out->size();
  out->resize(first + points.size());
  // The lists in projector order, here rather than in the tasks: with recycle_projectors'
  // reverse order, projector k gets the list projector k had the frame before.
  for (size_t k = 0; k < points.size(); ++k) (*out)[first + k].triangles = workspaces.take_list();
  pool.run(int64_t(points.size()), [&](int64_t k) {
    HighlightProjector& hp = (*out)[first + size_t(k)];
    hp.light = light.index;
    hp.point = points[size_t(k)];
    const Footprint eq8 = paper_footprint(hp.point, settings.projector);
    hp.tracking_size = std::max(eq8.half_max, eq8.half_min);
    if (settings.projector.footprint == FootprintKind::kTraced) {
      const TracedFootprint traced =
          trace_footprint(mesh, adjacency, hp.point, light.light, eye, settings.projector);
      hp.trace = traced.trace;
      hp.projector = make ? make(hp.point, settings.projector, hp.trace)
                          : make_projector(hp.point, settings.projector, traced.footprint);
    } else {
      hp.trace = FootprintTrace{};
      hp.projector = make ? make(hp.point, settings.projector, hp.trace)
                          : make_projector(hp.point, settings.projector);
    }
    hp.triangles.clear();
    hp.visited = 0;
    if (!draws(hp.projector)) return;  // the empty box (traced, no region): keeps nothing
    std::unique_ptr<RestrictionWorkspace> workspace = workspaces.take();
    hp.visited = restrict_projector(mesh, adjacency, hp.projector, hp.point.triangle,
                                    settings.restriction, *workspace, &hp.triangles);
    workspaces.give_back(std::move(workspace));
  });
}

void recycle_projectors(std::vector<HighlightProjector>* projectors,
                        RestrictionWorkspaces& workspaces) {
  // Last first: take_list hands back the last given, so the next frame's projector k (in
  // make_light_projectors' order) gets this frame's projector k's list, whose capacity a
  // frame like this one needs.
  for (auto hp = projectors->rbegin(); hp != projectors->rend(); ++hp)
    workspaces.give_back_list(std::move(hp->triangles));
  projectors->clear();
}

void orient_by_camera(const mesh::TriangleMesh& mesh, const PrincipalFrames& frames,
                      const glm::dvec3& reference, SpecularPoint& p) {
  if (frames.anisotropy_weight.empty()) return;
  const std::array<int32_t, 3>& v = mesh.triangles[size_t(p.triangle)];
  const std::vector<double>& weight = frames.anisotropy_weight;
  const double w = std::clamp(p.alpha * weight[size_t(v[0])] + p.beta * weight[size_t(v[1])] +
                                  p.gamma * weight[size_t(v[2])],
                              0.0, 1.0);
  if (w >= 1.0) return;
  const glm::dvec3 f = curvature::fallback_direction(p.normal, reference);
  glm::dvec3 e = p.e_max;
  if (glm::dot(e, f) < 0) e = -e;
  const glm::dvec3 blended = w * e + (1.0 - w) * f;
  const double len = glm::length(blended);
  if (!(len > 1e-12)) return;
  p.e_max = blended / len;
  p.e_min = glm::cross(p.normal, p.e_max);
}

void keep_one_per_region(std::vector<HighlightProjector>& projectors, size_t first) {
  auto overlap = [](const std::vector<int32_t>& a, const std::vector<int32_t>& b) {
    size_t i = 0, j = 0;  // both increasing: a merge walk
    while (i < a.size() && j < b.size()) {
      if (a[i] == b[j]) return true;
      a[i] < b[j] ? ++i : ++j;
    }
    return false;
  };
  auto better = [](const HighlightProjector& a, const HighlightProjector& b) {
    if (a.point.n_dot_h != b.point.n_dot_h) return a.point.n_dot_h > b.point.n_dot_h;
    return a.point.triangle < b.point.triangle;
  };
  const size_t n = projectors.size() - first;
  // Union the overlapping ones into regions (small n: a handful per light).
  UnionFind regions(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (overlap(projectors[first + i].triangles, projectors[first + j].triangles))
        regions.unite(i, j);
  std::vector<size_t> best(n, SIZE_MAX);
  for (size_t i = 0; i < n; ++i) {
    size_t& b = best[regions.find(i)];
    if (b == SIZE_MAX || better(projectors[first + i], projectors[first + b])) b = i;
  }
  size_t out = first;
  for (size_t i = 0; i < n; ++i) {
    if (best[regions.find(i)] != i) continue;
    // A survivor already in its place stays: moving a vector onto itself empties it (the
    // first survivor of a light lost its kept triangles, and drew no highlight).
    if (out != first + i) projectors[out] = std::move(projectors[first + i]);
    ++out;
  }
  projectors.resize(out);
}

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

void frame_specular_points(const FrameProjectorInput& input, ThreadPool& pool,
                           std::vector<std::vector<SpecularPoint>>* points,
                           FrameProjectorStats* stats) {
  GLINT_CHECK(input.mesh != nullptr && input.frames != nullptr);
  points->resize(input.lights.size());
  FrameProjectorStats s;
  for (size_t i = 0; i < input.lights.size(); ++i) {
    const FrameLight& fl = input.lights[i];
    const auto t0 = Clock::now();
    SpecularPointStats point_stats;
    (*points)[i] = input.hooks.find_points
                       ? input.hooks.find_points(fl, input.eye)
                       : find_specular_points(
                             *input.mesh, *input.frames, fl.light, input.eye, fl.settings.points,
                             pool, &point_stats,
                             input.frames_validated ? FramesCheck::kSizesOnly : FramesCheck::kFull,
                             input.search_clusters);
    s.specular_points_ms += ms_since(t0);
    s.halfway_ms += point_stats.halfway_ms;
    s.point_search_ms += point_stats.search_ms;
  }
  if (stats) {
    stats->specular_points_ms += s.specular_points_ms;
    stats->halfway_ms += s.halfway_ms;
    stats->point_search_ms += s.point_search_ms;
  }
}

void projectors_from_points(const FrameProjectorInput& input,
                            std::vector<std::vector<SpecularPoint>>& points, ThreadPool& pool,
                            RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                            FrameProjectorStats* stats) {
  GLINT_CHECK(input.mesh != nullptr && input.adjacency != nullptr && input.frames != nullptr);
  GLINT_CHECK(points.size() == input.lights.size());
  const mesh::TriangleMesh& mesh = *input.mesh;
  FrameProjectorStats s;
  for (size_t i = 0; i < input.lights.size(); ++i) {
    const FrameLight& fl = input.lights[i];
    const auto t0 = Clock::now();
    if (input.camera_reference)
      for (SpecularPoint& p : points[i])
        orient_by_camera(mesh, *input.frames, *input.camera_reference, p);
    const size_t first = out->size();
    make_light_projectors(mesh, *input.adjacency, points[i], fl, input.eye, pool, workspaces, out,
                          input.hooks.make_projector);
    for (size_t k = first; k < out->size(); ++k) s.triangles_visited += (*out)[k].visited;
    if (input.one_per_region) keep_one_per_region(*out, first);
    s.projectors_ms += ms_since(t0);
  }
  if (stats) {
    stats->projectors_ms += s.projectors_ms;
    stats->triangles_visited += s.triangles_visited;
  }
}

void frame_projectors(const FrameProjectorInput& input, ThreadPool& pool,
                      RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                      FrameProjectorStats* stats) {
  GLINT_CHECK(input.mesh != nullptr && input.adjacency != nullptr && input.frames != nullptr);
  std::vector<std::vector<SpecularPoint>> points;
  frame_specular_points(input, pool, &points, stats);
  projectors_from_points(input, points, pool, workspaces, out, stats);
}

namespace {

nlohmann::json vec3(const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

}  // namespace

nlohmann::json projectors_to_json(const std::vector<HighlightProjector>& projectors) {
  nlohmann::json list = nlohmann::json::array();
  for (const HighlightProjector& hp : projectors) {
    const SpecularPoint& p = hp.point;
    const Projector& pr = hp.projector;
    nlohmann::json j;
    j["light"] = hp.light;
    j["triangle"] = p.triangle;
    j["barycentric"] = nlohmann::json::array({p.alpha, p.beta, p.gamma});
    j["position"] = vec3(p.position);
    j["normal"] = vec3(p.normal);
    j["e_max"] = vec3(p.e_max);
    j["e_min"] = vec3(p.e_min);
    j["halfway"] = vec3(p.halfway);
    j["kappa_max"] = p.kappa_max;
    j["kappa_min"] = p.kappa_min;
    j["n_dot_h"] = p.n_dot_h;
    j["relative_residual"] = p.relative_residual;
    j["centre"] = vec3(pr.centre);
    j["right"] = vec3(pr.right);
    j["up"] = vec3(pr.up);
    j["axis"] = vec3(pr.axis);
    j["half_sizes"] = nlohmann::json::array({pr.half_right, pr.half_up, pr.half_depth});
    if (hp.trace.rays > 0) {
      const FootprintTrace& t = hp.trace;
      nlohmann::json extents = nlohmann::json::array(), ends = nlohmann::json::array();
      for (int32_t k = 0; k < t.rays; ++k) {
        extents.push_back(t.extent[size_t(k)]);
        ends.push_back(ray_end_name(t.end[size_t(k)]));
      }
      j["traced"] = {{"rays", t.rays},
                     {"extents", std::move(extents)},
                     {"ends", std::move(ends)},
                     {"fitted", t.fitted}};
    }
    j["triangles"] = hp.triangles;
    j["visited"] = hp.visited;
    list.push_back(std::move(j));
  }
  return nlohmann::json{{"version", 1}, {"projectors", std::move(list)}};
}

}  // namespace glint::highlight
