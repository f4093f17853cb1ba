#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "glint/mesh/load_mesh.h"
#include "glint/mesh/procedural.h"
#include "glint/mesh/write_ply.h"

using namespace glint;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("glint_test_ply_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

fs::path temp_path(const std::string& name) {
  static const TempDir dir;  // removed when the test program exits
  return dir.path / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("write_ply: binary and ASCII round-trip through load_mesh exactly") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kTorus);
  p.resolution_u = 9;
  p.resolution_v = 5;
  const mesh::ProceduralMesh pm = mesh::make_procedural(p);
  std::vector<double> kmax, kmin;
  for (const auto& f : pm.truth) {
    kmax.push_back(f.kappa_max);
    kmin.push_back(f.kappa_min);
  }
  for (mesh::PlyEncoding enc :
       {mesh::PlyEncoding::kBinaryLittleEndian, mesh::PlyEncoding::kAscii}) {
    const fs::path path = temp_path(enc == mesh::PlyEncoding::kAscii ? "a.ply" : "b.ply");
    mesh::write_ply(path, pm.mesh, {{"kappa_max", kmax}, {"kappa_min", kmin}}, enc);
    const std::string text = slurp(path);
    CHECK(text.find("property double kappa_max\nproperty double kappa_min\n") != std::string::npos);
    mesh::MeshLoadReport report;
    const mesh::TriangleMesh back = mesh::load_mesh(path, &report);
    CHECK(report.normals_from_file);
    CHECK(back.positions == pm.mesh.positions);  // float64 and %.17g: bit-exact
    CHECK(back.triangles == pm.mesh.triangles);
    for (size_t v = 0; v < back.normals.size(); ++v)
      CHECK(glm::length(back.normals[v] - pm.mesh.normals[v]) < 1e-15);
  }
}

TEST_CASE("write_ply: bad properties are refused and leave no file") {
  mesh::SurfaceParams p = mesh::default_surface_params(mesh::SurfaceKind::kPlane);
  p.resolution_u = p.resolution_v = 2;
  const mesh::TriangleMesh m = mesh::make_procedural(p).mesh;
  const fs::path path = temp_path("bad.ply");
  std::vector<double> ok(m.positions.size(), 1.0), short_(3, 1.0), nan = ok;
  nan[4] = std::nan("");
  CHECK_THROWS_AS(mesh::write_ply(path, m, {{"k", short_}}), std::invalid_argument);
  CHECK_THROWS_AS(mesh::write_ply(path, m, {{"k", nan}}), std::invalid_argument);
  CHECK_THROWS_AS(mesh::write_ply(path, m, {{"has space", ok}}), std::invalid_argument);
  CHECK_THROWS_AS(mesh::write_ply(path, m, {{"nx", ok}}), std::invalid_argument);
  CHECK_THROWS_AS(mesh::write_ply(path, m, {{"k", ok}, {"k", ok}}), std::invalid_argument);
  CHECK_FALSE(fs::exists(path));
}
