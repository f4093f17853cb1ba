// glint/core/atomic_file.h -- write outputs so that a failed run never replaces a good file.
//
// Every file glint writes goes through here. The content is written to a temporary in the
// same directory, hidden and not ending in the output's extension (".out.exr.glint-tmp-<pid>-
// <n>", so a "*.exr" glob never picks one up), and renamed over the target only once it is
// complete. A throw in between removes the temporary and leaves the target untouched; the
// error names the output, never the temporary. A temporary survives only a killed process;
// is_glint_temporary() recognises one (`glint golden check` reports them, `update` removes
// them).
//
// OutputTransaction does the same for all outputs of one run together: each is written to
// its temporary when staged, and commit() renames them all into place only after every one
// was written and every target was checked to be replaceable (not a directory). A run that
// fails before commit() -- a bad frame, a full disk, an output that is a directory -- replaces
// none of its outputs.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace glint {

using FileWriter = std::function<void(const std::filesystem::path& temp_path)>;

// The temporary name for `target` (unique within this process).
std::filesystem::path temporary_path_for(const std::filesystem::path& target);
// Whether a file name has the form temporary_path_for() gives.
bool is_glint_temporary(const std::filesystem::path& path);

// Calls write(temp_path), which must create temp_path; then renames it to `path`. Creates
// the parent directory when missing. On any exception the temporary is removed and the
// exception propagates (its message naming `path` where it named the temporary); `path` is
// unchanged.
void write_atomically(const std::filesystem::path& path, const FileWriter& write);

// Convenience: writes `text` to `path` atomically.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

class OutputTransaction {
 public:
  OutputTransaction() = default;
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  ~OutputTransaction();  // removes the temporaries of a transaction never committed

  // Writes one output to its temporary now (as write_atomically, without the rename).
  // Staging one path twice is an error (std::logic_error): the command line refuses such
  // runs before any work.
  void stage(const std::filesystem::path& path, const FileWriter& write);
  void stage_text(const std::filesystem::path& path, const std::string& text);

  // Renames every staged output into place, in staging order, after checking that no target
  // is a directory. Throws, with nothing renamed, when one is.
  void commit();

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // (out, temp)
  bool committed_ = false;
};

}  // namespace glint
