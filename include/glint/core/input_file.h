// glint/core/input_file.h -- the one check every input file passes before it is opened.
//
// Scenes, meshes, textures and the images `glint diff` compares are read from regular
// files only: a FIFO, /dev/zero, a socket or a directory would hang a reader or feed it
// without end. The check follows symbolic links (a link to a regular file is fine) and
// throws InputError(path, "", why), which the command line prints on one line with exit 2.
// Sizes are in bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace glint {

// Throws InputError unless `path` names an existing regular file ("no such file", "is a
// directory", "not a regular file (a FIFO)", ...). Returns its size in bytes.
std::uintmax_t require_regular_file(const std::filesystem::path& path);

// An input file open for reading, through the one regular-file open every reader uses: the
// open does not block (O_NONBLOCK: a FIFO would wait for a writer), and what was opened is
// checked to be a regular file, so that it cannot be swapped for a FIFO between a check and
// the read. Throws InputError(path, "", why): "no such file", "is a directory, not a
// regular file", "not a regular file (a FIFO)", "cannot open: ...".
class RegularFile {
 public:
  explicit RegularFile(const std::filesystem::path& path);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  std::uintmax_t size() const { return size_; }  // when opened
  // Reads up to n bytes; 0 at the end. Throws InputError on a read error.
  std::size_t read(char* buffer, std::size_t n);

 private:
  std::string name_;
  int fd_ = -1;
  std::uintmax_t size_ = 0;
};

// Reads a whole regular file of at most max_bytes into a string; throws InputError when it
// is not a regular file, is larger ("file of N bytes is larger than the limit of M bytes")
// or cannot be read. The size is checked before anything is allocated.
std::string read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes);

// `text` made safe to quote in a one-line message: bytes outside printable ASCII as \xNN,
// cut after max_bytes with "... (N bytes)" so that a huge value never fills the terminal.
std::string quote_for_message(const std::string& text, std::size_t max_bytes = 64);

// `text` made safe to show anywhere (a terminal, JSON, HTML, XML) without losing anything:
// valid UTF-8 is kept as it is, except control characters (C0, DEL, C1), the characters that
// reorder a line (U+202A-U+202E, U+2066-U+2069) and the backslash, which become \xNN (one per
// byte), as does every byte that is not part of a valid UTF-8 sequence. Distinct texts give
// distinct results; printable ASCII and ordinary UTF-8 text come back unchanged. With
// keep_backslash, a backslash stays as it is (for messages that quote_for_message already
// escaped; distinct texts may then look alike).
std::string printable_text(const std::string& text, bool keep_backslash = false);

}  // namespace glint
