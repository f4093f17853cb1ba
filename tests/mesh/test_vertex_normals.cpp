#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/core/parallel.h"
#include "glint/mesh/load_mesh.h"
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

TEST_CASE("vertex_normals: the pooled angles give the serial normals bit for bit") {
  // A scanned model with irregular triangles, a zero-area face and an isolated vertex (the
  // fallbacks), on pools of 1, 2 and 3 threads: the same bits and the same fallback list.
  mesh::TriangleMesh m = mesh::load_mesh(std::string(GLINT_BINARY_DIR) + "/meshes/bunny00.off");
  m.positions.push_back(m.positions[0]);  // an isolated vertex
  const auto a = m.triangles[0][0], b = m.triangles[0][1];
  m.triangles.push_back({a, b, a});  // a repeated index: zero area
  std::vector<int32_t> serial_fallback;
  const std::vector<glm::dvec3> serial = mesh::angle_weighted_normals(m, &serial_fallback);
  REQUIRE(serial_fallback.size() == 1);
  for (int threads : {1, 2, 3}) {
    INFO(threads);
    ThreadPool pool(threads);
    std::vector<int32_t> fallback;
    const std::vector<glm::dvec3> pooled = mesh::angle_weighted_normals(m, pool, &fallback);
    REQUIRE(pooled.size() == serial.size());
    CHECK(std::memcmp(pooled.data(), serial.data(), serial.size() * sizeof(serial[0])) == 0);
    CHECK(fallback == serial_fallback);
  }
}

TEST_CASE("load_mesh: on a pool, the same mesh bit for bit") {
  const std::string path = std::string(GLINT_BINARY_DIR) + "/meshes/armadillo.off";
  const mesh::TriangleMesh serial = mesh::load_mesh(path);
  ThreadPool pool(2);
  const mesh::TriangleMesh pooled = mesh::load_mesh(path, nullptr, pool);
  REQUIRE(pooled.normals.size() == serial.normals.size());
  CHECK(std::memcmp(pooled.normals.data(), serial.normals.data(),
                    serial.normals.size() * sizeof(serial.normals[0])) == 0);
  CHECK(pooled.triangles == serial.triangles);
}
