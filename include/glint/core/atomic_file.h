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
// its temporary when staged, and commit() puts them all in place only after every one was
// written, or none of them. It first keeps every target that exists (a hard link to it under
// a temporary's name, or, where a link is refused, the target itself moved aside), which is
// where a target that cannot be replaced (a file of another user in a sticky folder, an
// immutable file) is found, before any target is touched; then renames each temporary over
// its target, and on any failure puts every kept target back. A run that fails before or in
// commit() -- a bad frame, a full disk, an output that is a directory or cannot be
// replaced -- replaces none of its outputs.
//
// A temporary's name fits wherever its output's does: the output's name is shortened in it
// when the two would pass the folder's NAME_MAX (a 244-byte output name is a valid name).
//
// remove_temporaries_on_signal(), called once by a program at the start of main: SIGINT,
// SIGTERM and SIGHUP then remove every temporary this process has on disk (and put back a
// target moved aside) before the process ends by that signal (a shell sees 128 + N); a
// signal the process was started ignoring (nohup) stays ignored. A temporary survives only
// SIGKILL or a crash. This is the one piece of process-wide state
// here: a signal belongs to the process, not to a run.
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

  // Puts every staged output in place, in staging order, or none (above). Throws naming the
  // target that could not be written or replaced ("...; no output of this run was written").
  void commit();

  // commit() with the rename it places outputs by given (tests: a rename that fails at the
  // k-th output shows the roll-back). `rename(from, to)` returns 0 or an errno value.
  using Rename =
      std::function<int(const std::filesystem::path& from, const std::filesystem::path& to)>;
  void commit_with(const Rename& rename);

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // (out, temp)
  bool committed_ = false;
};

// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread (and so in every thread it starts
// later) and starts a thread that waits for them (above). Call before any other thread
// starts. Without a thread to spare (a full pids limit), does nothing: the signals keep
// their default action.
void remove_temporaries_on_signal();

}  // namespace glint
