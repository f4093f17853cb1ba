// The plain ASCII OFF fast path (src/mesh/plain_off.h) against the checked CGAL path it
// stands beside: on every file it takes, the very doubles and indices CGAL reads; every file
// it does not fully understand, malformed ones included, declined to that path.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "glint/mesh/load_mesh.h"
#include "mesh/mesh_scan.h"
#include "mesh/plain_off.h"
#include "mesh/polygon_soup.h"
#include "scratch_dir.h"

using namespace glint::mesh::detail;
namespace fs = std::filesystem;

namespace {

const glint::test::ScratchDir scratch("plain_off");

bool fast(const fs::path& p, PolygonSoup* soup) {
  return read_plain_off(p, fs::file_size(p), soup);
}

// The file read by both paths: taken by the fast path, passed by the scan, read by CGAL, and
// the two soups identical bit for bit. Returns whether the fast path took it.
bool same_as_cgal(const fs::path& p) {
  INFO(p.string());
  PolygonSoup mine;
  if (!fast(p, &mine)) {
    CHECK(mine.positions.empty());
    CHECK(mine.corners.empty());
    return false;
  }
  REQUIRE_FALSE(scan_off(p, fs::file_size(p)).has_value());
  PolygonSoup theirs;
  REQUIRE(cgal_read_soup(p, MeshFormat::kOff, &theirs));
  REQUIRE(mine.positions.size() == theirs.positions.size());
  CHECK(std::memcmp(mine.positions.data(), theirs.positions.data(),
                    mine.positions.size() * sizeof(mine.positions[0])) == 0);
  CHECK(mine.corners == theirs.corners);
  CHECK(mine.starts == theirs.starts);
  CHECK(theirs.normals.empty());
  return true;
}

std::vector<fs::path> off_files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".off") out.push_back(e.path());
  return out;
}

const char* kCube =
    "8 6 0\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

// A named file body.
struct Case {
  const char* name;
  std::string text;
};

}  // namespace

TEST_CASE("plain OFF: the fast path reads the benchmark and test meshes as CGAL does") {
  // CGAL's scanned models (build/meshes), every OFF of the test corpus and of the fuzzers'
  // regressions: each file the fast path takes must be CGAL's soup, and the good ones must
  // be taken (else this test would compare nothing).
  const fs::path source(GLINT_SOURCE_DIR), binary(GLINT_BINARY_DIR);
  std::vector<fs::path> files;
  for (const fs::path& dir :
       {binary / "meshes", source / "tests" / "data", source / "tests" / "fuzz" / "corpus" / "off",
        source / "tests" / "fuzz" / "regressions" / "off"})
    for (const fs::path& p : off_files_in(dir)) files.push_back(p);
  int taken = 0;
  for (const fs::path& p : files) taken += same_as_cgal(p);
  for (const char* name :
       {"armadillo.off", "bunny00.off", "head.off", "knot1.off", "mannequin-devil.off"}) {
    INFO(std::string(name));
    PolygonSoup soup;
    CHECK(fast(binary / "meshes" / name, &soup));
  }
  PolygonSoup cube;
  CHECK(fast(source / "tests" / "fuzz" / "corpus" / "off" / "cube.off", &cube));
  MESSAGE(taken << " of " << files.size() << " files taken by the fast path");
}

TEST_CASE("plain OFF: every OFF of CGAL's data archive that it takes reads as CGAL reads it") {
  const char* archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!fs::exists(archive)) return;  // configure requires it; a bare machine may not have it
  const fs::path dir = scratch.path() / "cgal";
  fs::create_directories(dir);
  const std::string cmd = "tar -xzf " + std::string(archive) + " -C " + dir.string() +
                          " --strip-components=2 --wildcards 'data/meshes/*.off' 2>/dev/null";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::vector<fs::path> files = off_files_in(dir);
  REQUIRE(files.size() > 100);
  int taken = 0;
  for (const fs::path& p : files) taken += same_as_cgal(p);
  MESSAGE(taken << " of " << files.size() << " files taken by the fast path");
  CHECK(taken > 50);
}

TEST_CASE("plain OFF: the layouts it takes read as CGAL reads them") {
  const Case cases[] = {
      {"counts on the OFF line", std::string("OFF 8 6 0\n") + (kCube + 6)},
      {"comments and blank lines before the counts",
       std::string("# made by hand\n\nOFF\n  # the counts:\n\n") + kCube},
      {"CRLF, tabs and spaces", "OFF\r\n3 1 0\r\n\t0 0 0 \r\n1\t0 0\r\n0  1 0\r\n3 0 1 2\r\n\r\n"},
      {"blank lines among the vertices and faces",
       "OFF\n3 1 0\n\n0 0 0\n \n1 0 0\n0 1 0\n\n\t\n3 0 1 2\n\n"},
      {"no newline at the end", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2"},
      {"number spellings",
       "OFF\n4 2 0\n-0 .5 1.\n1e-3 -2.5E+2 0.10000000000000001\n"
       "1.7976931348623157e308 2.2250738585072014e-308 123456789012345678901234567890\n"
       "000.25 -1e0 3.14159265358979323846264338327950288\n3 0 1 2\n3 0 2 3\n"},
      {"a polygon of many corners",
       "OFF\n6 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 2 0\n-1 1 0\n"
       "6 0 1 2 3 4 5\n"},
  };
  for (const Case& c : cases) {
    INFO(std::string(c.name));
    CHECK(same_as_cgal(scratch.write("taken.off", c.text)));
  }
}

TEST_CASE("plain OFF: what it does not fully understand is declined to the CGAL path") {
  const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
  const Case cases[] = {
      {"COFF", "COFF\n3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n"},
      {"NOFF", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"},
      {"binary", "OFF BINARY\n"},
      {"a comment after a vertex", "OFF\n3 1 0\n0 0 0 # origin\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"a comment line among the vertices", "OFF\n3 1 0\n0 0 0\n# x\n1 0 0\n0 1 0\n3 0 1 2\n"},
      // CGAL reads a third count from the next line: the first coordinate.
      {"two counts", "OFF\n3 1\n" + tri + "3 0 1 2\n"},
      {"a comment on the counts line", "OFF\n3 1 0 # counts\n" + tri + "3 0 1 2\n"},
      {"a face colour", "OFF\n3 1 0\n" + tri + "3 0 1 2 255 0 0\n"},
      {"a fourth number on a vertex", "OFF\n3 1 0\n0 0 0 1\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"a subnormal", "OFF\n3 1 0\n1e-310 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"a plus sign", "OFF\n3 1 0\n+1 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"hex", "OFF\n3 1 0\n0x1p0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"nan", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"inf", "OFF\n3 1 0\n0 inf 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"overflow", "OFF\n3 1 0\n1e999 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"index 2.9", "OFF\n3 1 0\n" + tri + "3 0 1 2.9\n"},
      {"index out of range", "OFF\n3 1 0\n" + tri + "3 0 1 3\n"},
      {"a negative index", "OFF\n3 1 0\n" + tri + "3 0 -1 2\n"},
      {"fewer indices than declared", "OFF\n3 1 0\n" + tri + "4 0 1 2\n"},
      {"a face of two corners", "OFF\n3 1 0\n" + tri + "2 0 1\n"},
      {"junk after the last face", "OFF\n3 1 0\n" + tri + "3 0 1 2\njunk\n"},
      {"fewer vertices than declared", "OFF\n4 1 0\n" + tri},
      {"fewer faces than declared", "OFF\n3 2 0\n" + tri + "3 0 1 2\n"},
      {"counts beyond the file's size", "OFF\n2000000000 1 0\n" + tri + "3 0 1 2\n"},
      {"no faces", "OFF\n3 0 0\n" + tri},
      {"negative counts", "OFF\n3 -1 0\n" + tri + "3 0 1 2\n"},
      {"counts 3.0", "OFF\n3.0 1 0\n" + tri + "3 0 1 2\n"},
      {"missing header", "3 1 0\n" + tri + "3 0 1 2\n"},
      {"empty", ""},
      {"a line longer than the buffer",
       "OFF\n3 1 0\n0 0 " + std::string(kPlainOffMaxLine, '0') + "\n1 0 0\n0 1 0\n3 0 1 2\n"},
  };
  for (const Case& c : cases) {
    INFO(std::string(c.name));
    PolygonSoup soup;
    CHECK_FALSE(fast(scratch.write("declined.off", c.text), &soup));
    CHECK(soup.positions.empty());
    CHECK(soup.starts.empty());
  }
}

TEST_CASE("plain OFF: load_mesh reads plain OFF on the fast path, and the memory estimate knows") {
  const fs::path plain = scratch.write("plain.off", std::string("OFF\n") + kCube);
  const fs::path coff = scratch.write(
      "colour.off", "COFF\n3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n");
  glint::mesh::MeshLoadReport report;
  const glint::mesh::TriangleMesh cube = glint::mesh::load_mesh(plain, &report);
  CHECK(report.reader == "plain OFF");
  CHECK(cube.triangle_count() == 12);
  CHECK(glint::mesh::declared_mesh_counts(plain).plain_off);
  glint::mesh::load_mesh(coff, &report);
  CHECK(report.reader == "CGAL");
  CHECK_FALSE(glint::mesh::declared_mesh_counts(coff).plain_off);
}

TEST_CASE("plain OFF: a sparse file's huge declared count is not reserved ahead of the body") {
  // 13 GB of zeros after a header of 2e9 vertices: the size check passes it, and the body's
  // first endless line declines it. Reserving the count ahead (48 GB) threw std::bad_alloc.
  const fs::path p = scratch.write("sparse.off", "OFF\n2000000000 1 0\n0 0 0\n");
  fs::resize_file(p, 13000000000ULL);  // sparse: no disk space taken
  PolygonSoup soup;
  bool taken = true;
  CHECK_NOTHROW(taken = fast(p, &soup));
  CHECK_FALSE(taken);
  std::string what;
  try {
    glint::mesh::load_mesh(p);
  } catch (const std::exception& e) {
    what = e.what();
  }
  CHECK(what.find("longer than 16 MiB") != std::string::npos);
  fs::remove(p);
}
