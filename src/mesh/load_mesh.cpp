#include "glint/mesh/load_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "glint/mesh/vertex_normals.h"
#include "mesh/mesh_scan.h"
#include "mesh/plain_off.h"
#include "mesh/polygon_soup.h"

namespace glint::mesh {

namespace {

using detail::MeshFormat;
using detail::PolygonSoup;

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::kOff:
      return "OFF";
    case MeshFormat::kObj:
      return "OBJ";
    case MeshFormat::kPly:
      return "PLY";
  }
  return "?";
}

// Newell's normal of a polygon loop: robust for non-planar loops, length = 2 x area when
// planar.
glm::dvec3 newell_normal(const std::vector<glm::dvec3>& loop) {
  glm::dvec3 n(0.0);
  for (size_t i = 0; i < loop.size(); ++i) {
    const glm::dvec3& a = loop[i];
    const glm::dvec3& b = loop[(i + 1) % loop.size()];
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

bool is_convex(const std::vector<glm::dvec3>& loop, const glm::dvec3& n) {
  const size_t m = loop.size();
  for (size_t i = 0; i < m; ++i) {
    const glm::dvec3 e0 = loop[(i + 1) % m] - loop[i], e1 = loop[(i + 2) % m] - loop[(i + 1) % m];
    if (!(glm::dot(glm::cross(e0, e1), n) > 0.0)) return false;
  }
  return true;
}

// Zero area or a repeated index: the triangle has no normal and no interior.
bool degenerate(const std::vector<glm::dvec3>& p, const std::array<int32_t, 3>& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return true;
  const glm::dvec3 e0 = p[t[1]] - p[t[0]], e1 = p[t[2]] - p[t[0]], e2 = p[t[2]] - p[t[1]];
  const double longest = std::max({glm::dot(e0, e0), glm::dot(e1, e1), glm::dot(e2, e2)});
  // Area relative to the longest edge squared: below 1e-12 the normal is rounding noise.
  return !(glm::length(glm::cross(e0, e1)) > 1e-12 * longest);
}

MeshFormat format_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".off") return MeshFormat::kOff;
  if (ext == ".obj") return MeshFormat::kObj;
  if (ext == ".ply") return MeshFormat::kPly;
  throw InputError(path.string(), "",
                   "unknown mesh format '" + ext + "' (expected .off, .obj or .ply)");
}

}  // namespace

MeshCounts declared_mesh_counts(const std::filesystem::path& path) {
  const MeshFormat format = format_of(path);
  const std::uintmax_t size = require_regular_file(path);
  RegularFile probe(path);  // the open a FIFO swapped in after the check would not pass
  MeshCounts counts;
  // A header the fast path takes gives the counts without the scan's 16 MiB line buffer.
  if (format == MeshFormat::kOff && detail::plain_off_header(path, size, &counts)) return counts;
  std::optional<detail::ScanProblem> problem;
  if (format == MeshFormat::kOff) problem = detail::declared_off(path, size, &counts);
  if (format == MeshFormat::kObj) problem = detail::declared_obj(path, &counts);
  if (format == MeshFormat::kPly) problem = detail::declared_ply(path, &counts);
  if (problem) throw InputError(path.string(), problem->place, problem->message);
  return counts;
}

namespace {

TriangleMesh load(const std::filesystem::path& path, MeshLoadReport* report, ThreadPool* pool) {
  const std::string file = path.string();
  const MeshFormat format = format_of(path);
  const std::uintmax_t size = require_regular_file(path);
  RegularFile{path};  // opens without blocking: refuses what the check let through
  PolygonSoup soup;
  // Plain ASCII OFF, the commonest large file, in one pass (mesh/plain_off.h); everything it
  // declines, malformed files included, takes the checked CGAL path below.
  const bool fast = format == MeshFormat::kOff && detail::read_plain_off(path, size, &soup);
  if (!fast) {
    // The file's structure and every declared count are checked before CGAL allocates for
    // them (mesh/mesh_scan.h).
    std::optional<detail::ScanProblem> problem;
    if (format == MeshFormat::kOff) problem = detail::scan_off(path, size);
    if (format == MeshFormat::kObj) problem = detail::scan_obj(path);
    if (format == MeshFormat::kPly) problem = detail::scan_ply(path, size);
    if (problem) throw InputError(file, problem->place, problem->message);

    if (!detail::cgal_read_soup(path, format, &soup))
      throw InputError(
          file, "",
          std::string("not a valid ") + format_name(format) + " file (CGAL's reader rejected it)");
  }
  const size_t polygon_count = soup.polygon_count();
  auto polygon = [&](size_t f) {
    return std::span<const int64_t>(soup.corners.data() + soup.starts[f],
                                    soup.starts[f + 1] - soup.starts[f]);
  };

  const int64_t nv = static_cast<int64_t>(soup.positions.size());
  if (nv > INT32_MAX) throw InputError(file, "", "too many vertices");
  for (int64_t v = 0; v < nv; ++v) {
    const glm::dvec3& p = soup.positions[v];
    for (int k = 0; k < 3; ++k) {
      if (std::isnan(p[k]))
        throw InputError(file, "vertex " + std::to_string(v), "coordinate is NaN");
      if (std::isinf(p[k]))
        throw InputError(file, "vertex " + std::to_string(v), "coordinate is infinite");
    }
  }
  // OBJ counts from 1 in the file; say the index the way the user wrote it.
  const int64_t shown = format == MeshFormat::kObj ? 1 : 0;
  for (size_t f = 0; f < polygon_count; ++f)
    for (int64_t id : polygon(f))
      if (id < 0 || id >= nv)
        throw InputError(file, "face " + std::to_string(f),
                         "vertex index " + std::to_string(id + shown) + " out of range (mesh has " +
                             std::to_string(nv) + " vertices)");

  TriangleMesh mesh;
  mesh.source = file;
  mesh.positions = std::move(soup.positions);
  int64_t dropped = 0;
  std::vector<glm::dvec3> loop;
  mesh.triangles.reserve(soup.corners.size() / 3);  // exact for a triangle mesh
  for (size_t f = 0; f < polygon_count; ++f) {
    const std::span<const int64_t> poly = polygon(f);
    const size_t m = poly.size();
    if (m < 3) {
      ++dropped;
      continue;
    }
    auto keep = [&](std::array<int32_t, 3> t) {
      if (degenerate(mesh.positions, t))
        ++dropped;
      else
        mesh.triangles.push_back(t);
    };
    if (m == 3) {
      keep({static_cast<int32_t>(poly[0]), static_cast<int32_t>(poly[1]),
            static_cast<int32_t>(poly[2])});
      continue;
    }
    loop.clear();
    for (int64_t id : poly) loop.push_back(mesh.positions[id]);
    const glm::dvec3 n = newell_normal(loop);
    std::vector<std::array<int32_t, 3>> local;
    if (!is_convex(loop, n)) {
      local = detail::cgal_triangulate_loop(loop);
    }
    if (local.empty())  // convex, or CGAL found nothing: a fan from the first corner
      for (size_t k = 1; k + 1 < m; ++k)
        local.push_back({0, static_cast<int32_t>(k), static_cast<int32_t>(k + 1)});
    for (auto t : local) {
      // keep the polygon's winding (CGAL's hole filler does not promise one)
      const glm::dvec3 c = glm::cross(loop[t[1]] - loop[t[0]], loop[t[2]] - loop[t[0]]);
      if (glm::dot(c, n) < 0.0) std::swap(t[1], t[2]);
      keep({static_cast<int32_t>(poly[t[0]]), static_cast<int32_t>(poly[t[1]]),
            static_cast<int32_t>(poly[t[2]])});
    }
  }
  // The polygons are triangles now: their memory goes before the normals take theirs.
  soup.corners = {};
  soup.starts = {};
  if (polygon_count == 0) throw InputError(file, "", "no faces");
  if (mesh.triangles.empty())
    throw InputError(
        file, "", "no faces left after dropping " + std::to_string(dropped) + " degenerate faces");

  bool from_file = false;
  std::string warning;
  auto warn = [&](const std::string& w) { warning += (warning.empty() ? "" : "; ") + w; };
  if (!soup.normals.empty()) {
    from_file = true;
    for (size_t v = 0; v < soup.normals.size(); ++v) {
      const glm::dvec3& n = soup.normals[v];
      if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
        throw InputError(file, "vertex " + std::to_string(v), "normal is not finite");
      if (!(glm::length(n) > 0.0)) from_file = false;
    }
    if (from_file) {
      for (auto& n : soup.normals) n = glm::normalize(n);
      mesh.normals = std::move(soup.normals);
    } else {
      warn("file normals include a zero vector: computed angle-weighted normals instead");
    }
  }
  if (!from_file) {
    std::vector<int32_t> fallback;
    mesh.normals = pool ? angle_weighted_normals(mesh, *pool, &fallback)
                        : angle_weighted_normals(mesh, &fallback);
    if (!fallback.empty())
      warn(std::to_string(fallback.size()) + " vertices without a usable face (first: vertex " +
           std::to_string(fallback[0]) + ") got a fallback normal");
  }
  if (dropped > 0) warn("dropped " + std::to_string(dropped) + " degenerate faces");
  if (report) {
    report->polygons_read = static_cast<int64_t>(polygon_count);
    report->degenerate_faces_dropped = dropped;
    report->normals_from_file = from_file;
    report->reader = fast ? "plain OFF" : "CGAL";
    report->warning = warning;
  }
  return mesh;
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& path, MeshLoadReport* report) {
  return load(path, report, nullptr);
}

TriangleMesh load_mesh(const std::filesystem::path& path, MeshLoadReport* report,
                       ThreadPool& pool) {
  return load(path, report, &pool);
}

}  // namespace glint::mesh
