// Hostile mesh files (issue 18): tiny files claiming huge counts are refused from their
// size before anything is allocated for the claim; indices CGAL would accept or wrap are
// refused naming the element; non-regular files are refused without being read.
#include <doctest/doctest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/core/error.h"
#include "glint/mesh/load_mesh.h"
#include "scratch_dir.h"

using namespace glint;
namespace fs = std::filesystem;

namespace {

const test::ScratchDir scratch("hostile");

long max_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// The error load_mesh throws for `p`, checking it is quick and allocates little: a claim
// the file cannot back must cost nothing.
std::string error_of(const fs::path& p) {
  const long rss_before = max_rss_kib();
  const auto t0 = std::chrono::steady_clock::now();
  std::string what = "(no error)";
  try {
    mesh::load_mesh(p);
  } catch (const InputError& e) {
    what = e.what();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(seconds < 2.0);
  CHECK(max_rss_kib() - rss_before < 64 * 1024);  // under 64 MiB more at the peak
  return what;
}

std::string binary_ply_header(int vertices, int faces) {
  return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uint int vertex_indices\nend_header\n";
}

}  // namespace

TEST_CASE("hostile mesh: an OFF header claiming 2e9 vertices") {
  const fs::path p =
      scratch.write("claims.off", "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(error_of(p) == p.string() +
                           ": header: declares 2000000000 vertices and 1 faces, more than a file "
                           "of 45 bytes can hold");
}

TEST_CASE("hostile mesh: a 51-byte OFF with a 1e9-vertex face") {
  const std::string text = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2 0 1 2\n";
  const fs::path p = scratch.write("bigface.off", text);
  CHECK(error_of(p) == p.string() +
                           ": face 0: declares 1000000000 vertex indices, the line holds 6 "
                           "(line 6)");
}

TEST_CASE("hostile mesh: OFF index 2.9 and trailing junk") {
  const std::string head = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  const fs::path frac = scratch.write("frac.off", head + "3 0 1 2.9\n");
  CHECK(error_of(frac) == frac.string() + ": face 0: cannot read vertex index '2.9' (line 6)");
  const fs::path junk = scratch.write("junk.off", head + "3 0 1 2\nthis is junk\n");
  CHECK(error_of(junk) == junk.string() + ": line 7: unexpected 'this' after the last face");
  const fs::path on_line = scratch.write("online.off", head + "3 0 1 2 x\n");
  CHECK(error_of(on_line) ==
        on_line.string() + ": face 0: unexpected 'x' after the vertex indices (line 6)");
  // A face colour after the indices is part of the format.
  CHECK(mesh::load_mesh(scratch.write("colour.off", head + "3 0 1 2 0.5 0.5 0.5\n"))
            .triangle_count() == 1);
}

TEST_CASE("hostile mesh: OBJ index 2147483648 and index 0") {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const fs::path big = scratch.write("big.obj", v + "f 1 2 2147483648\n");
  CHECK(error_of(big) ==
        big.string() +
            ": face 0: vertex index 2147483648 out of range (mesh has 3 vertices) (line 4)");
  const fs::path zero = scratch.write("zero.obj", v + "f 0 1 2\n");
  CHECK(error_of(zero) == zero.string() +
                              ": face 0: vertex index 0: OBJ indices count from 1 (negative ones "
                              "back from the last vertex) (line 4)");
}

TEST_CASE("hostile mesh: a 220-byte binary PLY whose face list claims 4e9 entries") {
  std::string s = binary_ply_header(3, 1);
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  s.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  const uint32_t count = 4000000000u;
  s.append(reinterpret_cast<const char*>(&count), 4);
  const int32_t idx[3] = {0, 1, 2};
  s.append(reinterpret_cast<const char*>(idx), sizeof idx);
  const fs::path p = scratch.write("claims.ply", s);
  CHECK(error_of(p) == p.string() +
                           ": face 0: list 'vertex_indices' declares 4000000000 entries, more "
                           "than the 12 bytes left in the file hold");
  // The header's own counts are checked against the body first.
  const fs::path header = scratch.write("header.ply", binary_ply_header(1000000000, 1) + "xyz");
  CHECK(error_of(header).find(": header: declared elements need at least 12000000004 bytes") !=
        std::string::npos);
}

TEST_CASE("hostile mesh: a PLY element with rows but no properties") {
  // Rows of no bytes: 1e18 of them fit any file, and walking them would never end.
  std::string s = binary_ply_header(3, 1);
  s.insert(s.find("end_header"), "element junk 1000000000000000000\n");
  const fs::path q = scratch.write("empty_rows2.ply", s);
  CHECK(error_of(q) == q.string() +
                           ": header: element 'junk' declares 1000000000000000000 rows but no "
                           "properties");
}

TEST_CASE("hostile mesh: a FIFO is refused without being opened") {
  const fs::path fifo = scratch.path() / "pipe.off";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(error_of(fifo) == fifo.string() + ": not a regular file (a FIFO)");
  CHECK(error_of("/dev/zero.off") == "/dev/zero.off: no such file");
}
