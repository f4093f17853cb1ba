// One frame's projectors: method.md §2-§7 chained per light, and their JSON form.
#include "glint/highlight/projector_set.h"

namespace glint::highlight {

void make_light_projectors(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                           const std::vector<SpecularPoint>& points, int32_t light_index,
                           const HighlightSettings& settings, ThreadPool& pool,
                           RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                           FunctionRef<void(SpecularPoint&)> adjust) {
  const size_t first = out->size();
  out->resize(first + points.size());
  // The lists in projector order, here rather than in the tasks: with recycle_projectors'
  // reverse order, projector k gets the list projector k had the frame before.
  for (size_t k = 0; k < points.size(); ++k) (*out)[first + k].triangles = workspaces.take_list();
  pool.run(int64_t(points.size()), [&](int64_t k) {
    HighlightProjector& hp = (*out)[first + size_t(k)];
    hp.light = light_index;
    hp.point = points[size_t(k)];
    if (adjust) adjust(hp.point);
    hp.projector = make_projector(hp.point, settings.projector);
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

void build_light_projectors(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                            const PrincipalFrames& frames, int32_t light_index,
                            const ObjectLight& light, const ObjectEye& eye,
                            const HighlightSettings& settings, ThreadPool& pool,
                            RestrictionWorkspaces& workspaces, std::vector<HighlightProjector>* out,
                            SpecularPointStats* stats) {
  const std::vector<SpecularPoint> points =
      find_specular_points(mesh, frames, light, eye, settings.points, pool, stats);
  make_light_projectors(mesh, adjacency, points, light_index, settings, pool, workspaces, out);
}

std::vector<HighlightProjector> build_projectors(
    const TriangleMesh& mesh, const MeshAdjacency& adjacency, const PrincipalFrames& frames,
    const std::vector<ObjectLight>& lights, const ObjectEye& eye, const HighlightSettings& settings,
    ThreadPool& pool, RestrictionWorkspaces& workspaces) {
  std::vector<HighlightProjector> out;
  for (size_t i = 0; i < lights.size(); ++i)
    build_light_projectors(mesh, adjacency, frames, static_cast<int32_t>(i), lights[i], eye,
                           settings, pool, workspaces, &out);
  return out;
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
    j["triangles"] = hp.triangles;
    j["visited"] = hp.visited;
    list.push_back(std::move(j));
  }
  return nlohmann::json{{"version", 1}, {"projectors", std::move(list)}};
}

}  // namespace glint::highlight
