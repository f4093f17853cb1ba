// The mesh module's only CGAL translation unit (CGAL headers compile slowly): file readers
// and polygon triangulation, behind the plain types of polygon_soup.h.
#include <fstream>
#include <string>
#include <utility>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/read_ply_points.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include "mesh/polygon_soup.h"

namespace glint::mesh::detail {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;

// Whether a PLY header declares nx, ny and nz on its vertex element. The header is ASCII
// even in binary files.
bool ply_has_vertex_normals(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line, element;
  int found = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "end_header") break;
    if (line.rfind("element ", 0) == 0) element = line.substr(8, line.find(' ', 8) - 8);
    if (element == "vertex" && line.rfind("property ", 0) == 0) {
      const std::string name = line.substr(line.find_last_of(' ') + 1);
      found += name == "nx" || name == "ny" || name == "nz";
    }
  }
  return found == 3;
}

}  // namespace

bool cgal_read_soup(const std::filesystem::path& path, MeshFormat format, PolygonSoup* soup) {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<Vector> normals;
  bool ok = false;
  switch (format) {
    case MeshFormat::kOff: {
      std::ifstream in(path);
      ok = CGAL::IO::read_OFF(
          in, points, polygons,
          CGAL::parameters::vertex_normal_output_iterator(std::back_inserter(normals))
              .verbose(false));
      break;
    }
    case MeshFormat::kObj: {
      std::ifstream in(path);
      ok = CGAL::IO::read_OBJ(in, points, polygons, CGAL::parameters::verbose(false));
      break;
    }
    case MeshFormat::kPly: {
      std::ifstream in(path, std::ios::binary);
      CGAL::IO::set_mode(in, CGAL::IO::BINARY);
      ok = CGAL::IO::read_PLY(in, points, polygons, CGAL::parameters::verbose(false));
      if (ok && ply_has_vertex_normals(path)) {
        // A second pass: CGAL's polygon-soup PLY reader ignores vertex normals.
        std::ifstream again(path, std::ios::binary);
        CGAL::IO::set_mode(again, CGAL::IO::BINARY);
        using PointNormal = std::pair<Point, Vector>;
        std::vector<PointNormal> pn;
        if (CGAL::IO::read_PLY_with_properties(
                again, std::back_inserter(pn),
                CGAL::IO::make_ply_point_reader(CGAL::First_of_pair_property_map<PointNormal>()),
                CGAL::IO::make_ply_normal_reader(
                    CGAL::Second_of_pair_property_map<PointNormal>())) &&
            pn.size() == points.size()) {
          for (const auto& p : pn) normals.push_back(p.second);
        }
      }
      break;
    }
  }
  if (!ok) return false;
  soup->positions.clear();
  soup->positions.reserve(points.size());
  for (const Point& p : points) soup->positions.emplace_back(p.x(), p.y(), p.z());
  soup->corners.clear();
  soup->starts.assign(1, 0);
  for (const auto& polygon : polygons) {
    for (std::size_t id : polygon)
      soup->corners.push_back(static_cast<int64_t>(id));  // OBJ's negative refs wrap; caught later
    soup->starts.push_back(soup->corners.size());
  }
  if (polygons.empty()) soup->starts.clear();
  soup->normals.clear();
  if (normals.size() == points.size())
    for (const Vector& n : normals) soup->normals.emplace_back(n.x(), n.y(), n.z());
  return true;
}

std::vector<std::array<int32_t, 3>> cgal_triangulate_loop(const std::vector<glm::dvec3>& loop) {
  std::vector<Point> points;
  points.reserve(loop.size());
  for (const auto& p : loop) points.emplace_back(p.x, p.y, p.z);
  std::vector<CGAL::Triple<int, int, int>> triples;
  CGAL::Polygon_mesh_processing::triangulate_hole_polyline(points, std::back_inserter(triples));
  std::vector<std::array<int32_t, 3>> out;
  for (const auto& t : triples) out.push_back({t.first, t.second, t.third});
  return out;
}

}  // namespace glint::mesh::detail
