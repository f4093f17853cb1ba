// How big a mesh is, known before it is built or read (issue 26: the memory estimate of a run
// covers its mesh): procedural_counts is make_procedural's count for every kind, and
// declared_mesh_counts reads a file's header (or OBJ's lines) only, refusing at once a file
// of one endless line (a sparse file of zeros read for seconds to 2.1 GB before).
#include <doctest/doctest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/core/error.h"
#include "glint/mesh/load_mesh.h"
#include "glint/mesh/procedural.h"

using namespace glint;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "mesh_counts";
  fs::create_directories(dir);
  return dir / name;
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

}  // namespace

TEST_CASE("procedural_counts: the counts make_procedural builds, every kind") {
  using K = mesh::SurfaceKind;
  for (const K kind : {K::kSphereUV, K::kEllipsoid, K::kTorus, K::kCylinder, K::kPlane, K::kSaddle,
                       K::kTorusKnot}) {
    for (const auto& [u, v] : {std::pair{3, 3}, {7, 5}, {16, 9}, {64, 32}}) {
      mesh::SurfaceParams p = mesh::default_surface_params(kind);
      p.resolution_u = u, p.resolution_v = v;
      if (kind == K::kTorusKnot) p.tube_radius = 0.05;
      CAPTURE(mesh::surface_kind_name(kind));
      CAPTURE(u);
      CAPTURE(v);
      const mesh::TriangleMesh m = mesh::make_procedural(p).mesh;
      const mesh::MeshCounts c = mesh::procedural_counts(p);
      CHECK(c.vertices == m.vertex_count());
      CHECK(c.triangles == m.triangle_count());
    }
  }
  for (int s = 0; s <= 4; ++s) {
    mesh::SurfaceParams p = mesh::default_surface_params(K::kIcosphere);
    p.subdivisions = s;
    const mesh::TriangleMesh m = mesh::make_procedural(p).mesh;
    CHECK(mesh::procedural_counts(p).vertices == m.vertex_count());
    CHECK(mesh::procedural_counts(p).triangles == m.triangle_count());
  }
  mesh::SurfaceParams bad = mesh::default_surface_params(K::kSphereUV);
  bad.resolution_u = 2;
  CHECK_THROWS_AS(mesh::procedural_counts(bad), InputError);
}

TEST_CASE("declared_mesh_counts: from the header of OFF and PLY, from the lines of OBJ") {
  const std::string quad_off = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
  auto c = mesh::declared_mesh_counts(write_file("quad.off", quad_off));
  CHECK(c.vertices == 4);
  CHECK(c.triangles == 2);
  c = mesh::declared_mesh_counts(write_file(
      "quad.ply",
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"));
  CHECK(c.vertices == 4);
  CHECK(c.triangles == 2);
  // An OBJ pentagon is 3 triangles once fanned.
  c = mesh::declared_mesh_counts(
      write_file("penta.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n"));
  CHECK(c.vertices == 5);
  CHECK(c.triangles == 3);
  CHECK_THROWS_WITH_AS(mesh::declared_mesh_counts(write_file("x.stl", "solid")),
                       doctest::Contains("unknown mesh format '.stl'"), InputError);
  CHECK_THROWS_WITH_AS(
      mesh::declared_mesh_counts(write_file("lie.off", "OFF\n1000000 2000000 0\n")),
      doctest::Contains("more than a file of"), InputError);
}

TEST_CASE("declared_mesh_counts and load_mesh: a file of one endless line is refused at once") {
  // 64 MiB of zeros, no newline: read at most the 16 MiB line cap of it.
  const fs::path p = scratch("zeros.off");
  {
    std::ofstream out(p, std::ios::binary);
    const std::string mib(std::size_t(1) << 20, '\0');
    for (int i = 0; i < 64; ++i) out << mib;
  }
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH_AS(mesh::declared_mesh_counts(p),
                       doctest::Contains("zeros.off: line 1: longer than 16 MiB"), InputError);
  CHECK_THROWS_WITH_AS(mesh::load_mesh(p), doctest::Contains("line 1: longer than 16 MiB"),
                       InputError);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
  fs::remove(p);
}
