#include "glint/mesh/write_ply.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>

#include "glint/core/atomic_file.h"

namespace glint::mesh {

namespace {

// Little-endian bytes whatever the host's order.
void put_le(std::string* out, uint64_t bits, int bytes) {
  for (int i = 0; i < bytes; ++i) out->push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
}
void put_double(std::string* out, double x) { put_le(out, std::bit_cast<uint64_t>(x), 8); }
void put_int32(std::string* out, int32_t x) { put_le(out, static_cast<uint32_t>(x), 4); }

void put_ascii(std::string* out, double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  out->append(buf);
}

}  // namespace

void write_ply(const std::filesystem::path& path, const TriangleMesh& mesh,
               const std::vector<std::pair<std::string, std::vector<double>>>& vertex_properties,
               PlyEncoding encoding) {
  const size_t nv = mesh.positions.size();
  const bool normals = !mesh.normals.empty();
  if (normals && mesh.normals.size() != nv)
    throw std::invalid_argument("write_ply: mesh has " + std::to_string(mesh.normals.size()) +
                                " normals for " + std::to_string(nv) + " vertices");
  std::set<std::string> names = {"x", "y", "z", "nx", "ny", "nz"};
  for (const auto& [name, values] : vertex_properties) {
    if (name.empty() || name.find_first_of(" \t\r\n") != std::string::npos)
      throw std::invalid_argument("write_ply: bad property name '" + name + "'");
    if (!names.insert(name).second)
      throw std::invalid_argument("write_ply: duplicate property name '" + name + "'");
    if (values.size() != nv)
      throw std::invalid_argument("write_ply: property '" + name + "' has " +
                                  std::to_string(values.size()) + " values for " +
                                  std::to_string(nv) + " vertices");
    for (size_t v = 0; v < nv; ++v)
      if (!std::isfinite(values[v]))
        throw std::invalid_argument("write_ply: property '" + name + "' is not finite at vertex " +
                                    std::to_string(v));
  }
  for (size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(mesh.positions[v][k]) || (normals && !std::isfinite(mesh.normals[v][k])))
        throw std::invalid_argument("write_ply: vertex " + std::to_string(v) + " is not finite");
  for (const auto& t : mesh.triangles)
    for (int32_t i : t)
      if (i < 0 || static_cast<size_t>(i) >= nv)
        throw std::invalid_argument("write_ply: triangle index out of range");

  const bool binary = encoding == PlyEncoding::kBinaryLittleEndian;
  std::string out = "ply\n";
  out += binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
  out += "comment written by glint\n";
  out += "element vertex " + std::to_string(nv) + "\n";
  for (const char* p : {"x", "y", "z"}) out += std::string("property double ") + p + "\n";
  if (normals)
    for (const char* p : {"nx", "ny", "nz"}) out += std::string("property double ") + p + "\n";
  for (const auto& prop : vertex_properties) out += "property double " + prop.first + "\n";
  out += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  for (size_t v = 0; v < nv; ++v) {
    std::vector<double> row = {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z};
    if (normals) row.insert(row.end(), {mesh.normals[v].x, mesh.normals[v].y, mesh.normals[v].z});
    for (const auto& prop : vertex_properties) row.push_back(prop.second[v]);
    for (size_t k = 0; k < row.size(); ++k) {
      if (binary) {
        put_double(&out, row[k]);
      } else {
        if (k) out += ' ';
        put_ascii(&out, row[k]);
      }
    }
    if (!binary) out += '\n';
  }
  for (const auto& t : mesh.triangles) {
    if (binary) {
      out.push_back(3);
      for (int32_t i : t) put_int32(&out, i);
    } else {
      out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
             "\n";
    }
  }
  write_atomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream f(temp, std::ios::binary);
    f.write(out.data(), static_cast<std::streamsize>(out.size()));
    f.close();
    if (!f) throw std::runtime_error(temp.string() + ": cannot write");
  });
}

}  // namespace glint::mesh
