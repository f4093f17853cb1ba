// glint/core/atomic_file.h -- write outputs so that a failed run never replaces a good file.
//
// Every file glint writes goes through here: the content is written to a temporary name in
// the same directory ("<name>.tmp-<pid>-<n>") and renamed over the target only after it is
// complete. A throw in between removes the temporary and leaves the target untouched.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace glint {

// Calls write(temp_path), which must create temp_path; then renames it to `path`. Creates
// the parent directory when missing. On any exception the temporary is removed and the
// exception propagates; `path` is unchanged.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temp_path)>& write);

// Convenience: writes `text` to `path` atomically.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace glint
