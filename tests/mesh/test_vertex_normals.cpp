#include <doctest/doctest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "glint/mesh/vertex_normals.h"

using namespace glint;

TEST_CASE("vertex_normals: angle weights make the normal independent of how a face is split") {
  // Vertex 0 at a corner where the xy face (+z normal... here -z, see winding) meets the xz
  // face. Splitting the xz face into many triangles must not pull the normal towards it.
  mesh::TriangleMesh one, many;
  one.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  one.triangles = {{0, 2, 1}, {0, 1, 3}};  // normals -z and -y
  many.positions = one.positions;
  many.triangles = {{0, 2, 1}};
  const int n = 8;  // the xz quarter fan split into 8 slivers around vertex 0
  for (int i = 0; i < n; ++i) {
    const double a0 = 0.5 * 3.14159265358979323846 * i / n,
                 a1 = 0.5 * 3.14159265358979323846 * (i + 1) / n;
    many.positions.push_back({std::cos(a0), 0, std::sin(a0)});
    many.positions.push_back({std::cos(a1), 0, std::sin(a1)});
    const auto b = static_cast<int32_t>(many.positions.size() - 2);
    many.triangles.push_back({0, b, b + 1});
  }
  const glm::dvec3 n1 = mesh::angle_weighted_normals(one)[0];
  const glm::dvec3 n2 = mesh::angle_weighted_normals(many)[0];
  const double s = 1.0 / std::sqrt(2.0);
  CHECK(glm::length(n1 - glm::dvec3(0, -s, -s)) < 1e-12);
  CHECK(glm::length(n2 - glm::dvec3(0, -s, -s)) < 1e-12);
}

TEST_CASE("vertex_normals: isolated and degenerate-only vertices get reported fallbacks") {
  mesh::TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {2, 0, 0}, {3, 0, 0}};
  m.triangles = {{0, 1, 2}, {1, 4, 5}};  // vertex 3 isolated; 4, 5 only in a zero-area face
  std::vector<int32_t> fallback;
  const auto normals = mesh::angle_weighted_normals(m, &fallback);
  CHECK(fallback == std::vector<int32_t>{3, 4, 5});
  CHECK(normals[3] == glm::dvec3(0, 0, 1));
  CHECK(normals[4] == glm::dvec3(0, 0, 1));
  CHECK(glm::length(normals[0] - glm::dvec3(0, 0, 1)) < 1e-15);
  // vertex 1 has one real face and one zero-area face: no fallback, the real face's normal
  CHECK(glm::length(normals[1] - glm::dvec3(0, 0, 1)) < 1e-15);
  for (const auto& n : normals) CHECK(std::abs(glm::length(n) - 1.0) < 1e-15);
}
