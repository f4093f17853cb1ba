#include "mesh/mesh_scan.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "glint/core/input_file.h"

namespace glint::mesh::detail {

namespace {

// A whole token as an integer (no "2.9", no "12abc"); false on overflow.
bool whole_integer(const std::string& token, long long* out) {
  const char* end = token.data() + token.size();
  auto [p, ec] = std::from_chars(token.data(), end, *out);
  return ec == std::errc() && p == end && !token.empty();
}

// A whole token as a number (strtod syntax, which includes nan and inf).
bool whole_number(const std::string& token, double* out) {
  char* end = nullptr;
  *out = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

// What is wrong with one coordinate token, or empty when it is a finite number.
std::string coordinate_problem(const std::string& token) {
  double x = 0;
  if (!whole_number(token, &x)) return "cannot read coordinate '" + quote_for_message(token) + "'";
  if (std::isnan(x)) return "coordinate is NaN";
  if (std::isinf(x)) return "coordinate is infinite";
  return "";
}

std::string line_note(int64_t line) { return " (line " + std::to_string(line) + ")"; }

// A line longer than kMaxLineBytes: found after reading that much of it, so that a file of
// one endless line (a sparse file of zeros) costs bounded memory and time. The scans turn it
// into a ScanProblem.
struct LineTooLong {
  int64_t line;
};

// std::getline with that cap. `line_no` counts the lines read.
class LineReader {
 public:
  LineReader(std::istream& in, int64_t* line_no) : in_(in), no_(line_no) {}
  bool next(std::string& line) {
    in_.getline(buffer_.data(), std::streamsize(buffer_.size()));
    const std::streamsize n = in_.gcount();
    if (in_.fail() && !in_.eof()) throw LineTooLong{*no_ + 1};  // filled, no newline
    if (n == 0) return false;                                   // the end
    ++*no_;
    line.assign(buffer_.data(), std::size_t(in_.eof() ? n : n - 1));  // without the newline
    return true;
  }

 private:
  std::istream& in_;
  int64_t* no_;
  std::vector<char> buffer_ = std::vector<char>(kMaxLineBytes + 1);
};

ScanProblem too_long(const LineTooLong& e) {
  return {"line " + std::to_string(e.line),
          "longer than " + std::to_string(kMaxLineBytes >> 20) + " MiB: not a text mesh file"};
}

// Reads the next line that holds a token (after removing '#' comments) into `tokens`.
bool next_tokens(LineReader& in, std::vector<std::string>* tokens) {
  std::string line;
  while (in.next(line)) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    tokens->clear();
    std::istringstream ss(line);
    for (std::string t; ss >> t;) tokens->push_back(std::move(t));
    if (!tokens->empty()) return true;
  }
  return false;
}

}  // namespace

namespace {

// scan_off, or with `header_only` its header alone (the counts into *header_only).
std::optional<ScanProblem> scan_off_lines(const std::filesystem::path& path,
                                          std::uintmax_t file_size, MeshCounts* header_only) {
  std::ifstream file(path, std::ios::binary);
  int64_t no = 0;
  LineReader in(file, &no);
  std::vector<std::string> tokens;
  if (!next_tokens(in, &tokens)) return ScanProblem{"", "empty file"};
  std::string& magic = tokens[0];
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0)
    return ScanProblem{"line " + std::to_string(no), "missing OFF header"};
  // Prefixes ST (texture coordinates), C (colour) and N (normal) only add numbers after a
  // vertex's x y z; 4OFF, nOFF and binary OFF change the layout and are not read.
  const std::string prefix = magic.substr(0, magic.size() - 3);
  for (const char* p : {"4", "n"})
    if (prefix.find(p) != std::string::npos)
      return ScanProblem{"header",
                         "OFF variant '" + quote_for_message(magic) + "' is not supported"};
  if (prefix.find_first_not_of("STCN") != std::string::npos)
    return ScanProblem{"header", "unknown OFF variant '" + quote_for_message(magic) + "'"};
  tokens.erase(tokens.begin());
  if (!tokens.empty() && tokens[0] == "BINARY")
    return ScanProblem{"header", "binary OFF is not supported"};
  if (tokens.empty() && !next_tokens(in, &tokens))
    return ScanProblem{"header", "missing vertex and face counts"};
  long long nv = -1, nf = -1, ne = 0;
  if (tokens.size() < 2 || tokens.size() > 3 || !whole_integer(tokens[0], &nv) ||
      !whole_integer(tokens[1], &nf) || (tokens.size() == 3 && !whole_integer(tokens[2], &ne)) ||
      nv < 0 || nf < 0 || ne < 0)
    return ScanProblem{"header", "cannot read vertex and face counts" + line_note(no)};
  // The shortest vertex line is "0 0 0\n" (6 bytes), the shortest face "3 0 1 2\n" (8).
  const long double need = 6.0L * nv + 8.0L * nf;
  if (need > static_cast<long double>(file_size) + 2)
    return ScanProblem{"header", "declares " + std::to_string(nv) + " vertices and " +
                                     std::to_string(nf) + " faces, more than a file of " +
                                     std::to_string(file_size) + " bytes can hold"};
  if (header_only) {
    *header_only = {nv, nf};  // a face as one triangle: the corners are not read here
    return std::nullopt;
  }
  for (long long v = 0; v < nv; ++v) {
    const std::string place = "vertex " + std::to_string(v);
    if (!next_tokens(in, &tokens))
      return ScanProblem{place, "file ends after " + std::to_string(v) + " of " +
                                    std::to_string(nv) + " vertices"};
    if (tokens.size() < 3) return ScanProblem{place, "fewer than 3 coordinates" + line_note(no)};
    for (size_t k = 0; k < tokens.size(); ++k) {
      const std::string problem = coordinate_problem(tokens[k]);
      if (problem.empty()) continue;
      if (k < 3) return ScanProblem{place, problem + line_note(no)};
      return ScanProblem{place, "cannot read '" + quote_for_message(tokens[k]) +
                                    "' after the coordinates" + line_note(no)};
    }
  }
  for (long long f = 0; f < nf; ++f) {
    const std::string place = "face " + std::to_string(f);
    if (!next_tokens(in, &tokens))
      return ScanProblem{
          place, "file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces"};
    long long n = 0;
    if (!whole_integer(tokens[0], &n) || n < 0)
      return ScanProblem{place, "cannot read the vertex count '" + quote_for_message(tokens[0]) +
                                    "'" + line_note(no)};
    if (n > static_cast<long long>(tokens.size()) - 1)
      return ScanProblem{place, "declares " + std::to_string(n) +
                                    " vertex indices, the line holds " +
                                    std::to_string(tokens.size() - 1) + line_note(no)};
    for (long long k = 1; k <= n; ++k) {
      long long id = 0;
      if (!whole_integer(tokens[k], &id))
        return ScanProblem{place, "cannot read vertex index '" + quote_for_message(tokens[k]) +
                                      "'" + line_note(no)};
      if (id < 0 || id >= nv)
        return ScanProblem{place, "vertex index " + std::to_string(id) +
                                      " out of range (mesh has " + std::to_string(nv) +
                                      " vertices)" + line_note(no)};
    }
    // After the indices a face may give a colour: up to 4 numbers, nothing else.
    const size_t extra = tokens.size() - 1 - static_cast<size_t>(n);
    for (size_t k = static_cast<size_t>(n) + 1; k < tokens.size(); ++k) {
      double x = 0;
      if (extra > 4 || !whole_number(tokens[k], &x))
        return ScanProblem{place, "unexpected '" + quote_for_message(tokens[k]) +
                                      "' after the vertex indices" + line_note(no)};
    }
  }
  if (next_tokens(in, &tokens))
    return ScanProblem{"line " + std::to_string(no),
                       "unexpected '" + quote_for_message(tokens[0]) + "' after the last face"};
  return std::nullopt;
}

}  // namespace

std::optional<ScanProblem> scan_off(const std::filesystem::path& path, std::uintmax_t file_size) {
  try {
    return scan_off_lines(path, file_size, nullptr);
  } catch (const LineTooLong& e) {
    return too_long(e);
  }
}

std::optional<ScanProblem> declared_off(const std::filesystem::path& path, std::uintmax_t file_size,
                                        MeshCounts* counts) {
  try {
    return scan_off_lines(path, file_size, counts);
  } catch (const LineTooLong& e) {
    return too_long(e);
  }
}

std::optional<ScanProblem> scan_obj(const std::filesystem::path& path) try {
  int64_t vertices = 0;
  {
    std::ifstream file(path, std::ios::binary);
    int64_t no = 0;
    LineReader in(file, &no);
    for (std::string line; in.next(line);) {
      std::istringstream ss(line);
      std::string tag;
      if (!(ss >> tag) || tag != "v") continue;
      const std::string place = "vertex " + std::to_string(vertices);
      for (int k = 0; k < 3; ++k) {
        std::string token;
        if (!(ss >> token)) return ScanProblem{place, "fewer than 3 coordinates" + line_note(no)};
        const std::string problem = coordinate_problem(token);
        if (!problem.empty()) return ScanProblem{place, problem + line_note(no)};
      }
      ++vertices;
    }
  }
  std::ifstream file(path, std::ios::binary);
  int64_t faces = 0, seen = 0, no = 0;  // seen: vertices so far; negative indices count back
  LineReader in(file, &no);
  for (std::string line; in.next(line);) {
    std::istringstream ss(line);
    std::string tag;
    if (!(ss >> tag)) continue;
    if (tag == "v") ++seen;
    if (tag != "f") continue;
    const std::string place = "face " + std::to_string(faces);
    for (std::string token; ss >> token;) {
      // v, v/vt, v//vn or v/vt/vn: the vertex is the part before the first slash.
      long long id = 0;
      if (!whole_integer(token.substr(0, token.find('/')), &id))
        return ScanProblem{
            place, "cannot read vertex index '" + quote_for_message(token) + "'" + line_note(no)};
      if (id == 0)
        return ScanProblem{place,
                           "vertex index 0: OBJ indices count from 1 (negative ones back "
                           "from the last vertex)" +
                               line_note(no)};
      const long long resolved = id < 0 ? seen + id + 1 : id;  // 1-based
      if (resolved < 1 || resolved > vertices)
        return ScanProblem{place, "vertex index " + std::to_string(id) +
                                      " out of range (mesh has " + std::to_string(vertices) +
                                      " vertices)" + line_note(no)};
    }
    ++faces;
  }
  if (vertices == 0) return ScanProblem{"", "no vertices"};
  if (faces == 0) return ScanProblem{"", "no faces"};
  return std::nullopt;
} catch (const LineTooLong& e) {
  return too_long(e);
}

std::optional<ScanProblem> declared_obj(const std::filesystem::path& path, MeshCounts* counts) try {
  std::ifstream file(path, std::ios::binary);
  int64_t no = 0;
  LineReader in(file, &no);
  *counts = {};
  for (std::string line; in.next(line);) {
    std::istringstream ss(line);
    std::string tag;
    if (!(ss >> tag)) continue;
    if (tag == "v") ++counts->vertices;
    if (tag != "f") continue;
    int64_t corners = 0;
    for (std::string token; ss >> token;) ++corners;
    counts->triangles += std::max<int64_t>(corners - 2, 0);  // a fan of the polygon
  }
  return std::nullopt;
} catch (const LineTooLong& e) {
  return too_long(e);
}

namespace {

struct PlyProperty {
  std::string name, type;  // type: a scalar's, or a list's items'

  int size = 0;        // bytes of a scalar, or of a list's items
  int count_size = 0;  // lists: bytes of the count; 0 for a scalar
  bool count_signed = false;
};
struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

// Bytes of a PLY scalar type, 0 when unknown; *is_signed says whether it can be negative.
int ply_type_size(const std::string& t, bool* is_signed = nullptr) {
  struct T {
    const char* name;
    int size;
    bool is_signed;
  };
  static const T types[] = {
      {"char", 1, true},  {"int8", 1, true},    {"uchar", 1, false},  {"uint8", 1, false},
      {"short", 2, true}, {"int16", 2, true},   {"ushort", 2, false}, {"uint16", 2, false},
      {"int", 4, true},   {"int32", 4, true},   {"uint", 4, false},   {"uint32", 4, false},
      {"float", 4, true}, {"float32", 4, true}, {"double", 8, true},  {"float64", 8, true}};
  for (const T& x : types)
    if (t == x.name) {
      if (is_signed) *is_signed = x.is_signed;
      return x.size;
    }
  return 0;
}

}  // namespace

std::optional<ScanProblem> declared_ply(const std::filesystem::path& path, MeshCounts* counts) try {
  std::ifstream file(path, std::ios::binary);
  int64_t no = 0;
  LineReader lines(file, &no);
  std::string line;
  *counts = {};
  if (!lines.next(line) || (line != "ply" && line != "ply\r"))
    return ScanProblem{"header", "missing 'ply' magic"};
  while (lines.next(line)) {
    std::istringstream ss(line);
    std::string word, name;
    long long n = 0;
    ss >> word;
    if (word == "end_header") return std::nullopt;
    if (word != "element" || !(ss >> name >> n) || n < 0) continue;  // scan_ply says what is wrong
    if (name == "vertex") counts->vertices = n;
    if (name == "face") counts->triangles = n;  // a face as one triangle: corners not read here
  }
  return ScanProblem{"header", "file ends before end_header"};
} catch (const LineTooLong& e) {
  return too_long(e);
}

std::optional<ScanProblem> scan_ply(const std::filesystem::path& path,
                                    std::uintmax_t file_size) try {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int64_t no = 0;
  LineReader lines(in, &no);
  auto header_line = [&]() {
    if (!lines.next(line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!header_line() || line != "ply") return ScanProblem{"header", "missing 'ply' magic"};
  enum class Format { kAscii, kLittle, kBig } format = Format::kAscii;
  bool have_format = false;
  std::vector<PlyElement> elements;
  for (;;) {
    if (!header_line()) return ScanProblem{"header", "file ends before end_header"};
    std::istringstream ss(line);
    std::string word;
    ss >> word;
    const std::string where = line_note(no);
    if (word == "end_header") break;
    if (word == "comment" || word == "obj_info" || word.empty()) continue;
    if (word == "format") {
      std::string f;
      ss >> f;
      if (f == "ascii")
        format = Format::kAscii;
      else if (f == "binary_little_endian")
        format = Format::kLittle;
      else if (f == "binary_big_endian")
        format = Format::kBig;
      else
        return ScanProblem{"header", "unknown format '" + quote_for_message(f) + "'" + where};
      have_format = true;
    } else if (word == "element") {
      PlyElement e;
      std::string count;
      ss >> e.name >> count;
      if (!whole_integer(count, &e.count) || e.count < 0)
        return ScanProblem{"header", "cannot read the count of element '" +
                                         quote_for_message(e.name) + "'" + where};
      elements.push_back(std::move(e));
    } else if (word == "property") {
      if (elements.empty()) return ScanProblem{"header", "property before any element" + where};
      PlyProperty p;
      std::string type;
      ss >> type;
      if (type == "list") {
        std::string count_type, item_type;
        ss >> count_type >> item_type >> p.name;
        p.type = item_type;
        p.count_size = ply_type_size(count_type, &p.count_signed);
        p.size = ply_type_size(item_type);
        if (p.count_size == 0 || p.size == 0 || p.count_size == 8)
          return ScanProblem{"header", "bad list types '" + quote_for_message(count_type) + " " +
                                           quote_for_message(item_type) + "'" + where};
      } else {
        ss >> p.name;
        p.type = type;
        p.size = ply_type_size(type);
        if (p.size == 0)
          return ScanProblem{"header",
                             "unknown property type '" + quote_for_message(type) + "'" + where};
      }
      elements.back().properties.push_back(p);
    } else {
      return ScanProblem{"header", "unexpected '" + quote_for_message(word) + "'" + where};
    }
  }
  if (!have_format) return ScanProblem{"header", "missing format line"};
  // CGAL reads a vertex's position and normal only as float or double (an int32 "nx" trips
  // an assertion in its reader).
  for (const PlyElement& e : elements) {
    if (e.name != "vertex") continue;
    for (const PlyProperty& p : e.properties)
      for (const char* coordinate : {"x", "y", "z", "nx", "ny", "nz"})
        if (p.name == coordinate && (p.count_size || (p.size != 4 && p.size != 8) ||
                                     p.type.find("int") != std::string::npos))
          return ScanProblem{"header",
                             "vertex property '" + p.name + "' must be float or double, not " +
                                 (p.count_size ? "a list" : "'" + quote_for_message(p.type) + "'")};
  }
  // Rows without properties take no bytes: no file size could bound their count.
  for (const PlyElement& e : elements)
    if (e.properties.empty() && e.count > 0)
      return ScanProblem{"header", "element '" + quote_for_message(e.name) + "' declares " +
                                       std::to_string(e.count) + " rows but no properties"};
  const std::streamoff body_start = in.tellg();
  const long double body = static_cast<long double>(file_size) - body_start;
  // Each row needs, per property, a scalar's bytes or a list's count (binary), or a token
  // and a separator (ASCII): the declared counts must fit the body before any is read.
  long double need = 0;
  for (const PlyElement& e : elements) {
    long double row = 0;
    for (const PlyProperty& p : e.properties)
      row += format == Format::kAscii ? 2 : (p.count_size ? p.count_size : p.size);
    need += row * e.count;
  }
  if (need > body + 1)
    return ScanProblem{
        "header", "declared elements need at least " +
                      std::to_string(static_cast<long long>(need)) + " bytes, the file holds " +
                      std::to_string(static_cast<long long>(body)) + " after its header"};
  // Walk the body, checking each list's declared length against the bytes left.
  long double left = body;
  for (const PlyElement& e : elements) {
    for (long long row = 0; row < e.count; ++row) {
      const std::string place = e.name + " " + std::to_string(row);
      for (const PlyProperty& p : e.properties) {
        if (format == Format::kAscii) {
          std::string token;
          // At most kMaxTokenBytes of a token: no number is longer, and a body of one endless
          // token costs no more than that.
          if (!(in >> std::setw(kMaxTokenBytes + 1) >> token))
            return ScanProblem{place, "file ends in property '" + p.name + "'"};
          if (token.size() >= kMaxTokenBytes)
            return ScanProblem{place, "a value of more than " + std::to_string(kMaxTokenBytes) +
                                          " bytes in property '" + p.name + "'"};
          left -= token.size() + 1;
          if (!p.count_size) {
            double x = 0;
            if (!whole_number(token, &x))
              return ScanProblem{place,
                                 "cannot read '" + quote_for_message(token) + "' (" + p.name + ")"};
            continue;
          }
          long long n = 0;
          if (!whole_integer(token, &n) || n < 0)
            return ScanProblem{place, "cannot read the length '" + quote_for_message(token) +
                                          "' of list '" + p.name + "'"};
          if (2.0L * n > left + 1)
            return ScanProblem{place, "list '" + p.name + "' declares " + std::to_string(n) +
                                          " entries, more than the rest of the file holds"};
          for (long long k = 0; k < n; ++k) {
            if (!(in >> token)) return ScanProblem{place, "file ends in list '" + p.name + "'"};
            left -= token.size() + 1;
            double x = 0;
            if (!whole_number(token, &x))
              return ScanProblem{
                  place, "cannot read '" + quote_for_message(token) + "' in list '" + p.name + "'"};
          }
          continue;
        }
        if (!p.count_size) {
          if (left < p.size) return ScanProblem{place, "file ends in property '" + p.name + "'"};
          in.ignore(p.size);
          left -= p.size;
          continue;
        }
        unsigned char raw[4] = {0, 0, 0, 0};
        if (left < p.count_size || !in.read(reinterpret_cast<char*>(raw), p.count_size))
          return ScanProblem{place, "file ends in list '" + p.name + "'"};
        left -= p.count_size;
        unsigned long long n = 0;
        for (int k = 0; k < p.count_size; ++k) {
          const int byte = format == Format::kLittle ? p.count_size - 1 - k : k;
          n = (n << 8) | raw[byte];
        }
        if (p.count_signed && (n >> (8 * p.count_size - 1)) != 0)
          return ScanProblem{place, "list '" + p.name + "' has a negative length"};
        if (static_cast<long double>(n) * p.size > left)
          return ScanProblem{place, "list '" + p.name + "' declares " + std::to_string(n) +
                                        " entries, more than the " +
                                        std::to_string(static_cast<long long>(left)) +
                                        " bytes left in the file hold"};
        in.ignore(static_cast<std::streamsize>(n * p.size));
        left -= static_cast<long double>(n) * p.size;
      }
    }
  }
  return std::nullopt;
} catch (const LineTooLong& e) {
  return too_long(e);
}

}  // namespace glint::mesh::detail
