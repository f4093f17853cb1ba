// What every port uploads (see the header).
#include "glint/port/device_data.h"

namespace glint::port {

std::vector<float> mesh_vertices(const mesh::TriangleMesh& mesh) {
  std::vector<float> v;
  v.reserve(mesh.positions.size() * 6);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) v.push_back(float(mesh.positions[i][k]));
    for (int k = 0; k < 3; ++k) v.push_back(float(mesh.normals[i][k]));
  }
  return v;
}

std::vector<uint32_t> mesh_indices(const mesh::TriangleMesh& mesh) {
  std::vector<uint32_t> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) indices.push_back(uint32_t(t[size_t(k)]));
  return indices;
}

void highlight_indices(const mesh::TriangleMesh& mesh,
                       const std::vector<highlight::HighlightProjector>& projectors,
                       std::vector<uint32_t>* out) {
  out->clear();
  for (const auto& hp : projectors)
    for (int32_t t : hp.triangles)
      for (int k = 0; k < 3; ++k) out->push_back(uint32_t(mesh.triangles[size_t(t)][size_t(k)]));
}

std::vector<float> highlight_texels(const render::PreparedScene& prepared) {
  const auto& t = prepared.highlights->texture;
  const size_t n = size_t(t.width) * size_t(t.height);
  std::vector<float> texels(n * 4);
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < 4; ++k)
      texels[i * 4 + k] = t.gray.empty() ? t.texels[i][int(k)] : t.gray[i];
  return texels;
}

void DevicePointSearch::find_candidates(const highlight::ObjectLight& light,
                                        const highlight::ObjectEye& eye,
                                        const highlight::SpecularPointOptions& options,
                                        std::vector<highlight::PointCandidate>& out) {
  SearchUniforms u;
  switch (light.kind) {
    case highlight::LightKind::kPoint:
      u.light_vector = glm::vec4(glm::vec3(light.position), 1.0f);
      break;
    case highlight::LightKind::kDirectional:
      u.light_vector = glm::vec4(glm::vec3(light.direction), 0.0f);
      break;
  }
  u.eye_vector = eye.orthographic ? glm::vec4(glm::vec3(eye.direction), 1.0f)
                                  : glm::vec4(glm::vec3(eye.position), 0.0f);
  u.limits = glm::vec4(float(options.barycentric_eps), float(options.max_relative_residual),
                       float(options.rank_threshold), 0.0f);
  u.triangle_count = triangle_count_;
  const glm::vec4* results = dispatch(u);
  for (int32_t t = 0; t < triangle_count_; ++t)
    if (results[t].w == 1.0f) out.push_back({t, results[t].x, results[t].y, results[t].z, false});
}

}  // namespace glint::port
