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

}  // namespace glint::port
