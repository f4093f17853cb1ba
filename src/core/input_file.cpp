#include "glint/core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "glint/core/error.h"

namespace glint {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a regular file";
  if (S_ISFIFO(mode)) return "not a regular file (a FIFO)";
  if (S_ISCHR(mode)) return "not a regular file (a character device)";
  if (S_ISBLK(mode)) return "not a regular file (a block device)";
  if (S_ISSOCK(mode)) return "not a regular file (a socket)";
  return "not a regular file";
}

}  // namespace

std::uintmax_t require_regular_file(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int e = errno;
    throw InputError(path.string(), "",
                     e == ENOENT ? std::string("no such file") : std::strerror(e));
  }
  if (!S_ISREG(st.st_mode)) throw InputError(path.string(), "", kind_of(st.st_mode));
  return static_cast<std::uintmax_t>(st.st_size);
}

RegularFile::RegularFile(const std::filesystem::path& path) : name_(path.string()) {
  // Open without blocking (a FIFO would wait for a writer at open), then check what was
  // opened, so that the file cannot be swapped for a FIFO between the check and the read.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    throw InputError(name_, "",
                     e == ENOENT ? std::string("no such file")
                                 : std::string("cannot open: ") + std::strerror(e));
  }
  struct stat st {};
  const int rc = ::fstat(fd_, &st);
  const int e = errno;
  if (rc != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw InputError(name_, "", rc != 0 ? std::strerror(e) : kind_of(st.st_mode));
  }
  size_ = static_cast<std::uintmax_t>(st.st_size);
}

RegularFile::~RegularFile() { ::close(fd_); }

std::size_t RegularFile::read(char* buffer, std::size_t n) {
  for (;;) {
    const ssize_t got = ::read(fd_, buffer, n);
    if (got >= 0) return static_cast<std::size_t>(got);
    if (errno != EINTR)
      throw InputError(name_, "", std::string("cannot read: ") + std::strerror(errno));
  }
}

std::string read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  RegularFile file(path);
  const std::uintmax_t size = file.size();
  if (size > max_bytes)
    throw InputError(path.string(), "",
                     "file of " + std::to_string(size) + " bytes is larger than the limit of " +
                         std::to_string(max_bytes) + " bytes");
  std::string text(static_cast<std::size_t>(size), '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const std::size_t n = file.read(text.data() + got, text.size() - got);
    if (n == 0) break;  // shrank while reading: keep what is there
    got += n;
  }
  text.resize(got);
  return text;
}

std::string quote_for_message(const std::string& text, std::size_t max_bytes) {
  std::string out;
  const std::size_t n = std::min(text.size(), max_bytes);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (text.size() > max_bytes) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

namespace {

// The length of the valid UTF-8 sequence at text[i], or 0 (RFC 3629: no overlong forms, no
// surrogates, nothing past U+10FFFF).
std::size_t utf8_length(const std::string& text, std::size_t i) {
  const auto at = [&](std::size_t k) {
    return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u;
  };
  const unsigned c = at(i);
  const auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xbf) {
    return at(k) >= lo && at(k) <= hi;
  };
  if (c < 0x80) return 1;
  if (c >= 0xc2 && c <= 0xdf) return cont(i + 1) ? 2 : 0;
  if (c == 0xe0) return cont(i + 1, 0xa0) && cont(i + 2) ? 3 : 0;
  if ((c >= 0xe1 && c <= 0xec) || c == 0xee || c == 0xef) return cont(i + 1) && cont(i + 2) ? 3 : 0;
  if (c == 0xed) return cont(i + 1, 0x80, 0x9f) && cont(i + 2) ? 3 : 0;
  if (c == 0xf0) return cont(i + 1, 0x90) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  if (c >= 0xf1 && c <= 0xf3) return cont(i + 1) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  if (c == 0xf4) return cont(i + 1, 0x80, 0x8f) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  return 0;
}

void append_hex(std::string& out, unsigned char c) {
  static const char* hex = "0123456789abcdef";
  out += "\\x";
  out += hex[c >> 4];
  out += hex[c & 15];
}

}  // namespace

std::string printable_text(const std::string& text, bool keep_backslash) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_length(text, i);
    const auto c = static_cast<unsigned char>(text[i]);
    bool shown = n > 0;
    if (n == 1) shown = c >= 0x20 && c != 0x7f && (c != '\\' || keep_backslash);
    if (n == 2) shown = !(c == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0);  // C1
    if (n == 3 && c == 0xe2) {  // U+202A-U+202E, U+2066-U+2069: bidirectional controls
      const auto b = static_cast<unsigned char>(text[i + 1]),
                 d = static_cast<unsigned char>(text[i + 2]);
      shown = !((b == 0x80 && d >= 0xaa && d <= 0xae) || (b == 0x81 && d >= 0xa6 && d <= 0xa9));
    }
    if (shown) {
      out.append(text, i, n);
      i += n;
    } else {
      for (std::size_t k = 0; k < std::max<std::size_t>(n, 1); ++k)
        append_hex(out, static_cast<unsigned char>(text[i + k]));
      i += std::max<std::size_t>(n, 1);
    }
  }
  return out;
}

}  // namespace glint
