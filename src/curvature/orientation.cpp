// Consistent face orientation and its repair through CGAL's Polygon Mesh Processing (see
// orientation.h).
#include "glint/curvature/orientation.h"

#include <array>
#include <vector>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Simple_cartesian.h>
#include <glm/geometric.hpp>

namespace glint::curvature {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;

}  // namespace

int64_t count_inconsistent_edges(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj) {
  int64_t count = 0;
  for (int32_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int32_t o = adj.triangle_neighbors[t][k];
      if (o <= t) continue;
      const int32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      for (int j = 0; j < 3; ++j)
        if (mesh.triangles[o][j] == a && mesh.triangles[o][(j + 1) % 3] == b) ++count;
    }
  return count;
}

bool is_closed(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj) {
  for (const auto& nb : adj.triangle_neighbors)
    for (int32_t o : nb)
      if (o < 0) return false;
  return mesh.triangle_count() > 0;
}

OrientationRepair orient_consistently(mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj) {
  OrientationRepair r;
  const int64_t bad = count_inconsistent_edges(mesh, adj);
  if (bad == 0) return r;
  if (!is_closed(mesh, adj)) {
    r.message = std::to_string(bad) +
                " edges join inconsistently oriented faces; the mesh is open, so it is left "
                "as it is (signed curvature is unreliable there)";
    return r;
  }
  std::vector<Kernel::Point_3> points;
  points.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) points.emplace_back(p.x, p.y, p.z);
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    polygons.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                        static_cast<std::size_t>(t[2])});
  const bool orientable = CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons);
  if (!orientable || points.size() != mesh.positions.size()) {
    r.message = std::to_string(bad) +
                " edges join inconsistently oriented faces and the surface is not orientable "
                "without splitting vertices; left as it is";
    return r;
  }
  // Outward: per connected component of the (now consistent) faces, the signed volume.
  const int32_t nf = mesh.triangle_count();
  std::vector<int32_t> component(nf, -1), stack;
  std::vector<double> volume;
  for (int32_t s = 0; s < nf; ++s) {
    if (component[s] >= 0) continue;
    const int32_t id = static_cast<int32_t>(volume.size());
    volume.push_back(0);
    component[s] = id;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int32_t t = stack.back();
      stack.pop_back();
      for (int32_t o : adj.triangle_neighbors[t])
        if (o >= 0 && component[o] < 0) {
          component[o] = id;
          stack.push_back(o);
        }
    }
  }
  const glm::dvec3 origin = mesh.positions.empty() ? glm::dvec3(0) : mesh.positions[0];
  for (int32_t t = 0; t < nf; ++t) {
    const auto& p = polygons[t];
    const glm::dvec3 a = mesh.positions[p[0]] - origin, b = mesh.positions[p[1]] - origin,
                     c = mesh.positions[p[2]] - origin;
    volume[component[t]] += glm::dot(a, glm::cross(b, c)) / 6;
  }
  for (int32_t t = 0; t < nf; ++t) {
    std::array<int32_t, 3> tri = {static_cast<int32_t>(polygons[t][0]),
                                  static_cast<int32_t>(polygons[t][1]),
                                  static_cast<int32_t>(polygons[t][2])};
    if (volume[component[t]] < 0) std::swap(tri[1], tri[2]);
    // Compare as a cyclic order with the original.
    const auto& o = mesh.triangles[t];
    const bool same = (tri[0] == o[0] && tri[1] == o[1]) || (tri[0] == o[1] && tri[1] == o[2]) ||
                      (tri[0] == o[2] && tri[1] == o[0]);
    if (!same) ++r.flipped_faces;
    mesh.triangles[t] = tri;
  }
  r.changed = r.flipped_faces > 0;
  r.message = std::to_string(bad) + " edges joined inconsistently oriented faces; " +
              std::to_string(r.flipped_faces) + " faces re-oriented (closed mesh, outward)";
  return r;
}

}  // namespace glint::curvature
