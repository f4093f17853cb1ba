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

// Reads a whole regular file of at most max_bytes into a string; throws InputError when it
// is not a regular file, is larger ("file of N bytes is larger than the limit of M bytes")
// or cannot be read. The size is checked before anything is allocated.
std::string read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes);

// `text` made safe to quote in a one-line message: bytes outside printable ASCII as \xNN,
// cut after max_bytes with "... (N bytes)" so that a huge value never fills the terminal.
std::string quote_for_message(const std::string& text, std::size_t max_bytes = 64);

}  // namespace glint
