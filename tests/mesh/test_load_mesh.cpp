#include <doctest/doctest.h>

#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/geometric.hpp>

#include "glint/core/error.h"
#include "glint/mesh/load_mesh.h"
#include "scratch_dir.h"

using namespace glint;
namespace fs = std::filesystem;

namespace {

const test::ScratchDir scratch("mesh");

std::string error_of(const fs::path& p) {
  try {
    mesh::load_mesh(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Unit cube as 6 quads, counter-clockwise from outside.
const char* kCubeOff =
    "OFF\n"
    "# a cube\n"
    "8 6 0\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n";

double signed_volume(const mesh::TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
  return v;
}

}  // namespace

TEST_CASE("load_mesh: OFF cube of quads is triangulated, wound outward, with normals") {
  mesh::MeshLoadReport report;
  const mesh::TriangleMesh m = mesh::load_mesh(scratch.write("cube.off", kCubeOff), &report);
  CHECK(m.vertex_count() == 8);
  CHECK(m.triangle_count() == 12);
  CHECK(report.polygons_read == 6);
  CHECK(report.degenerate_faces_dropped == 0);
  CHECK_FALSE(report.normals_from_file);
  CHECK(report.warning.empty());
  CHECK(signed_volume(m) == doctest::Approx(1.0));
  REQUIRE(m.normals.size() == 8);
  // Angle-weighted at a cube corner: each of the three faces subtends pi/2, so (-1,-1,-1)/sqrt3.
  const double s = 1.0 / std::sqrt(3.0);
  CHECK(glm::length(m.normals[0] - glm::dvec3(-s, -s, -s)) < 1e-12);
  CHECK(glm::length(m.normals[6] - glm::dvec3(s, s, s)) < 1e-12);
}

TEST_CASE("load_mesh: NOFF normals come from the file, normalised") {
  const std::string text = "NOFF\n3 1 0\n0 0 0 0 0 2\n1 0 0 0 0 1\n0 1 0 0 0.6 0.8\n3 0 1 2\n";
  mesh::MeshLoadReport report;
  const mesh::TriangleMesh m = mesh::load_mesh(scratch.write("tri.off", text), &report);
  CHECK(report.normals_from_file);
  CHECK(m.normals[0] == glm::dvec3(0, 0, 1));
  CHECK(glm::length(m.normals[2] - glm::dvec3(0, 0.6, 0.8)) < 1e-15);
}

TEST_CASE("load_mesh: OBJ with quads, slashes and comments") {
  const std::string text =
      "# square in z = 0 as one quad plus a triangle\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
      "vn 0 0 1\n"
      "f 1//1 2//1 3//1 4//1\n"
      "f 2 5 3\n";
  mesh::MeshLoadReport report;
  const mesh::TriangleMesh m = mesh::load_mesh(scratch.write("square.obj", text), &report);
  CHECK(m.vertex_count() == 5);
  CHECK(m.triangle_count() == 3);
  CHECK(report.polygons_read == 2);
  CHECK_FALSE(report.normals_from_file);  // OBJ vn is per corner: not read
  for (const auto& n : m.normals) CHECK(glm::length(n - glm::dvec3(0, 0, 1)) < 1e-12);
}

TEST_CASE("load_mesh: ASCII PLY with nx ny nz and a quad") {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 0 0 1\n1 0 0 0 0.6 0.8\n1 1 0 0 0 1\n0 1 0 0 0 3\n"
      "4 0 1 2 3\n";
  mesh::MeshLoadReport report;
  const mesh::TriangleMesh m = mesh::load_mesh(scratch.write("quad.ply", text), &report);
  CHECK(m.vertex_count() == 4);
  CHECK(m.triangle_count() == 2);
  CHECK(report.normals_from_file);
  CHECK(glm::length(m.normals[1] - glm::dvec3(0, 0.6, 0.8)) < 1e-7);
  CHECK(glm::length(m.normals[3] - glm::dvec3(0, 0, 1)) < 1e-15);
}

TEST_CASE("load_mesh: binary little-endian PLY, a NaN in it is caught after CGAL") {
  auto make = [](float bad) {
    std::string s =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, bad};
    s.append(reinterpret_cast<const char*>(xyz), sizeof xyz);  // x86: little-endian
    s.push_back(3);
    const int32_t idx[3] = {0, 1, 2};
    s.append(reinterpret_cast<const char*>(idx), sizeof idx);
    return s;
  };
  const mesh::TriangleMesh m = mesh::load_mesh(scratch.write("bin.ply", make(0.0f)));
  CHECK(m.triangle_count() == 1);
  CHECK(m.positions[1] == glm::dvec3(1, 0, 0));
  const fs::path p = scratch.write("bin_nan.ply", make(std::nanf("")));
  CHECK(error_of(p) == p.string() + ": vertex 2: coordinate is NaN");
}

TEST_CASE("load_mesh: a non-convex polygon is triangulated inside its outline") {
  // An L-shaped hexagon in z = 0, area 3, listed from the corner next to the reflex one: a fan
  // from its first corner would put a triangle outside the outline.
  const std::string text = "OFF\n6 1 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n0 0 0\n2 0 0\n6 0 1 2 3 4 5\n";
  const mesh::TriangleMesh m = mesh::load_mesh(scratch.write("ell.off", text));
  REQUIRE(m.triangle_count() == 4);
  double area = 0;
  for (const auto& t : m.triangles) {
    const glm::dvec3 c =
        glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    CHECK(c.z > 0);  // winding kept
    area += 0.5 * c.z;
  }
  CHECK(area == doctest::Approx(3.0));
}

TEST_CASE("load_mesh: degenerate faces are dropped and counted") {
  const std::string text =
      "OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n0 0 1\n"
      "3 0 1 2\n"
      "3 0 1 1\n"  // repeated index
      "3 0 1 3\n"  // collinear: zero area
      "3 0 2 4\n";
  mesh::MeshLoadReport report;
  const mesh::TriangleMesh m = mesh::load_mesh(scratch.write("degenerate.off", text), &report);
  CHECK(m.triangle_count() == 2);
  CHECK(report.polygons_read == 4);
  CHECK(report.degenerate_faces_dropped == 2);
  CHECK(report.warning.find("dropped 2 degenerate faces") != std::string::npos);
  for (const auto& n : m.normals) CHECK(std::isfinite(glm::length(n)));
}

TEST_CASE("load_mesh: bad inputs throw InputError naming the file and the element") {
  const fs::path missing = scratch.path() / "missing.off";
  CHECK(error_of(missing) == missing.string() + ": no such file");

  const fs::path ext = scratch.write("mesh.stl", "solid x\n");
  CHECK(error_of(ext).find("unknown mesh format '.stl'") != std::string::npos);

  const fs::path nan_off = scratch.write("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  CHECK(error_of(nan_off) == nan_off.string() + ": vertex 1: coordinate is NaN (line 4)");

  const fs::path inf_obj = scratch.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
  CHECK(error_of(inf_obj) == inf_obj.string() + ": vertex 2: coordinate is infinite (line 3)");

  const fs::path bad_index =
      scratch.write("index.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 900\n");
  CHECK(error_of(bad_index) ==
        bad_index.string() +
            ": face 1: vertex index 900 out of range (mesh has 3 vertices) (line 7)");

  const fs::path bad_obj_index = scratch.write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  CHECK(error_of(bad_obj_index) ==
        bad_obj_index.string() +
            ": face 0: vertex index 9 out of range (mesh has 3 vertices) (line 4)");

  const fs::path bad_ply_index = scratch.write(
      "index.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  CHECK(error_of(bad_ply_index) ==
        bad_ply_index.string() + ": face 0: vertex index 7 out of range (mesh has 3 vertices)");

  const fs::path no_faces = scratch.write("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  CHECK(error_of(no_faces) == no_faces.string() + ": no faces");

  const fs::path all_degenerate =
      scratch.write("alldeg.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  CHECK(error_of(all_degenerate) ==
        all_degenerate.string() + ": no faces left after dropping 1 degenerate faces");

  const fs::path garbage = scratch.write("garbage.ply", "this is not a mesh\n\x01\x02\x03");
  CHECK(error_of(garbage) == garbage.string() + ": header: missing 'ply' magic");

  const fs::path garbage_off = scratch.write("garbage.off", "hello world\n");
  CHECK(error_of(garbage_off) == garbage_off.string() + ": line 1: missing OFF header");

  const fs::path short_off =
      scratch.write("short.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n\n\n\n\n\n\n\n\n\n\n");
  CHECK(error_of(short_off) == short_off.string() + ": vertex 2: file ends after 2 of 4 vertices");

  const fs::path dir = scratch.path() / "adir.off";
  fs::create_directories(dir);
  CHECK(error_of(dir) == dir.string() + ": is a directory, not a regular file");
}

TEST_CASE("load_mesh: CGAL's head.off from the Debian archive (when installed)") {
  const char* archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!fs::exists(archive)) return;
  const fs::path dir = scratch.path() / "cgal";
  fs::create_directories(dir);
  const std::string cmd = "tar -xzf " + std::string(archive) + " -C " + dir.string() +
                          " --strip-components=2 data/meshes/head.off 2>/dev/null";
  REQUIRE(std::system(cmd.c_str()) == 0);
  mesh::MeshLoadReport report;
  const mesh::TriangleMesh m = mesh::load_mesh(dir / "head.off", &report);
  CHECK(m.vertex_count() > 100);
  CHECK(m.triangle_count() > 100);
  CHECK(m.normals.size() == m.positions.size());
  for (const auto& n : m.normals) CHECK(std::abs(glm::length(n) - 1.0) < 1e-12);
  CHECK(report.warning.empty());
}

TEST_CASE("load_mesh: OBJ index one past the end and an OBJ with no faces") {
  // CGAL's OBJ reader lets index #V + 1 (1-based) through; glint's own range check stops it.
  const fs::path past = scratch.write("past.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  CHECK(error_of(past) ==
        past.string() + ": face 0: vertex index 4 out of range (mesh has 3 vertices) (line 4)");
  const fs::path none = scratch.write("none.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  CHECK(error_of(none) == none.string() + ": no faces");
  const fs::path rel = scratch.write("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  CHECK(mesh::load_mesh(rel).triangles[0] == std::array<int32_t, 3>{0, 1, 2});
}
