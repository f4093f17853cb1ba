// The plain ASCII OFF fast path (see plain_off.h for what it takes and why).
#include "mesh/plain_off.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <vector>

#include "glint/core/input_file.h"

namespace glint::mesh::detail {

namespace {

// Declining: the file goes to the checked CGAL path, which reads it or says what is wrong.
struct Decline {};

// The lines of a file, streamed through one buffer of kPlainOffChunk bytes.
class Lines {
 public:
  explicit Lines(const std::filesystem::path& path) : file_(path), buffer_(kPlainOffChunk) {}

  // The next line without its '\n', or false at the end. A line longer than the buffer is
  // declined.
  bool next(std::string_view* line) {
    for (;;) {
      const char* const from = buffer_.data() + begin_;
      if (const void* nl = std::memchr(from, '\n', end_ - begin_)) {
        const std::size_t n = static_cast<const char*>(nl) - from;
        *line = std::string_view(from, n);
        begin_ += n + 1;
        return true;
      }
      if (eof_) {
        if (begin_ == end_) return false;
        *line = std::string_view(from, end_ - begin_);  // the last line, without a newline
        begin_ = end_;
        return true;
      }
      if (begin_ == 0 && end_ == buffer_.size()) throw Decline{};  // longer than the buffer
      std::memmove(buffer_.data(), from, end_ - begin_);
      end_ -= begin_;
      begin_ = 0;
      const std::size_t got = file_.read(buffer_.data() + end_, buffer_.size() - end_);
      if (got == 0) eof_ = true;
      end_ += got;
    }
  }

 private:
  RegularFile file_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
};

// White space as operator>> (and so the scan and CGAL) knows it.
bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The next token of *rest (white space skipped), or an empty view at the end of the line.
std::string_view token(std::string_view* rest) {
  std::size_t i = 0;
  while (i < rest->size() && space((*rest)[i])) ++i;
  std::size_t j = i;
  while (j < rest->size() && !space((*rest)[j])) ++j;
  const std::string_view t = rest->substr(i, j - i);
  rest->remove_prefix(j);
  return t;
}

long long whole_integer(std::string_view t) {
  long long v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || t.empty()) throw Decline{};
  return v;
}

// A coordinate: finite, and zero or normal. Subnormals are declined because the C library's
// strtod, under CGAL's operator>>, flags their underflow.
double coordinate(std::string_view t) {
  double v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || t.empty()) throw Decline{};
  const int kind = std::fpclassify(v);
  if (kind != FP_NORMAL && kind != FP_ZERO) throw Decline{};
  return v;
}

// A header's counts are a claim until the body backs them (a sparse file of zeros passes the
// size check with any count): at most kReserveBytes of each array is reserved ahead of the
// body, and a larger one grows as it is read.
constexpr std::size_t kReserveBytes = std::size_t(32) << 20;

template <class T>
void reserve_ahead(std::vector<T>& v, long long n) {
  v.reserve(std::min(static_cast<std::size_t>(n), kReserveBytes / sizeof(T)));
}

bool blank(std::string_view line) { return std::all_of(line.begin(), line.end(), space); }

struct Counts {
  long long nv = 0, nf = 0;
};

// The header: blank lines and whole-line comments, then "OFF", then the counts.
Counts read_header(Lines& lines, std::uintmax_t file_size) {
  std::string_view line;
  auto header_line = [&]() {
    while (lines.next(&line)) {
      std::string_view rest = line;
      const std::string_view first = token(&rest);
      if (first.empty()) continue;
      if (first[0] == '#') continue;
      if (line.find('#') != std::string_view::npos) throw Decline{};
      return true;
    }
    return false;
  };
  if (!header_line()) throw Decline{};
  std::string_view rest = line;
  if (token(&rest) != "OFF") throw Decline{};
  if (blank(rest)) {
    if (!header_line()) throw Decline{};
    rest = line;
  }
  Counts c;
  c.nv = whole_integer(token(&rest));
  c.nf = whole_integer(token(&rest));
  // Three counts: with two, CGAL takes the next line's first number for the third.
  if (whole_integer(token(&rest)) < 0) throw Decline{};
  // No vertices or no faces: the CGAL path says what it says of an empty mesh.
  if (!blank(rest) || c.nv <= 0 || c.nf <= 0) throw Decline{};
  // The scan's size-first check: the shortest vertex line is 6 bytes, the shortest face 8.
  const long double need = 6.0L * c.nv + 8.0L * c.nf;
  if (need > static_cast<long double>(file_size) + 2) throw Decline{};
  return c;
}

void read(const std::filesystem::path& path, std::uintmax_t file_size, PolygonSoup* soup) {
  Lines lines(path);
  const auto [nv, nf] = read_header(lines, file_size);
  std::string_view line, rest;
  // The next line that holds something (blank lines are skipped, as the scan and CGAL skip
  // them); the end of the file is declined.
  auto body_line = [&]() {
    do
      if (!lines.next(&line)) throw Decline{};
    while (blank(line));
  };
  reserve_ahead(soup->positions, nv);
  for (long long v = 0; v < nv; ++v) {
    body_line();
    rest = line;
    const double x = coordinate(token(&rest));
    const double y = coordinate(token(&rest));
    const double z = coordinate(token(&rest));
    if (!blank(rest)) throw Decline{};  // a fourth number, a comment
    soup->positions.emplace_back(x, y, z);
  }
  reserve_ahead(soup->corners, 3 * nf);
  reserve_ahead(soup->starts, nf + 1);
  soup->starts.push_back(0);
  for (long long f = 0; f < nf; ++f) {
    body_line();
    rest = line;
    const long long n = whole_integer(token(&rest));
    if (n < 3) throw Decline{};
    for (long long k = 0; k < n; ++k) {
      const long long id = whole_integer(token(&rest));
      if (id < 0 || id >= nv) throw Decline{};
      soup->corners.push_back(id);
    }
    if (!blank(rest)) throw Decline{};  // a face colour, a comment, too few indices
    soup->starts.push_back(soup->corners.size());
  }
  while (lines.next(&line))
    if (!blank(line)) throw Decline{};
}

}  // namespace

bool plain_off_header(const std::filesystem::path& path, std::uintmax_t file_size,
                      MeshCounts* counts) {
  try {
    Lines lines(path);
    const Counts c = read_header(lines, file_size);
    *counts = {c.nv, c.nf, true};
    return true;
  } catch (const Decline&) {
    return false;
  }
}

bool read_plain_off(const std::filesystem::path& path, std::uintmax_t file_size,
                    PolygonSoup* soup) {
  *soup = {};
  try {
    read(path, file_size, soup);
    return true;
  } catch (const Decline&) {
    *soup = {};
    return false;
  }
}

}  // namespace glint::mesh::detail
