// glint/core/args.h -- the one argument parser of glint's command line and of every port's
// (include/glint/port/command_line.h).
//
// Each command declares its options (name, whether it takes a value, help text); parse()
// rejects unknown options and missing values with a UsageError (exit code 2). Options may be
// given as "--name value" or "--name=value"; "-o" is the only short option glint uses.
// Messages name the program and the command ("glint render: ...", "glint-gl: ...").
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace glint {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;   // "--threads" or "-o"
  std::string value;  // placeholder shown in help ("N"), empty for a flag
  std::string help;
  bool repeatable = false;  // value options only: every occurrence is kept
  // An output file whose format is fixed (".exr"): its name must end in this, in any case.
  // A name that says another format is a mistake, refused before any work is done.
  std::string extension = {};
};

struct CommandSpec {
  std::string name;      // "render"; empty for a program's one command (a port's render)
  std::string synopsis;  // "SCENE -o OUT.exr [options]"
  std::string summary;   // one line
  int min_positional = 0, max_positional = 0;
  std::vector<OptionSpec> options;
  std::string program = "glint";  // in messages and help: "glint render", "glint-gl"

  std::string title() const { return name.empty() ? program : program + " " + name; }
};

class Args {
 public:
  // Parses argv[first..argc). Throws UsageError naming the command.
  static Args parse(const CommandSpec& spec, int argc, char** argv, int first);

  bool help() const { return help_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  const std::vector<std::string>& all(const std::string& name) const;
  std::string get_or(const std::string& name, const std::string& fallback) const;
  int get_int(const std::string& name, int fallback, int min, int max) const;
  const std::vector<std::string>& positional() const { return positional_; }
  std::string title() const { return spec_ ? spec_->title() : "glint"; }  // in messages

 private:
  const CommandSpec* spec_ = nullptr;
  bool help_ = false;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

std::string help_text(const CommandSpec& spec);

// A printf pattern with one integer conversion (%d, %04d, %6d), checked once: the output
// names of a frame range (--frames A:B).
struct FramePattern {
  std::string before, after;
  bool zero_pad = false;
  size_t width = 0;
};
// Throws UsageError("COMMAND: OPTION ...") unless `pattern` holds exactly one such conversion
// (field width at most 255).
FramePattern parse_frame_pattern(const std::string& pattern, const std::string& option,
                                 const std::string& command);
// The pattern with `frame` in it, never truncated (frames are >= 0).
std::string frame_path(const FramePattern& pattern, int frame);

// The frames of a run: --frame K (default 0) or --frames A:B (inclusive), never both, within
// a scene of `frame_count` frames. Throws UsageError ("glint render: --frames: frame 95 is
// past the scene's last frame (90 frames, 0 to 89)").
struct FrameRange {
  int first = 0, last = 0;
  bool range = false;  // --frames given: each output's name holds the frame (FrameOutput)
};
FrameRange parse_frames(const Args& args, int frame_count);
// The UsageError above unless frame `last` is within `frame_count` frames.
void check_last_frame(const std::string& command, const std::string& option, int last,
                      int frame_count);

// An output that every frame of a run writes: named as given, or, with a range, a pattern
// (parse_frame_pattern) that the frame goes into.
class FrameOutput {
 public:
  // Throws UsageError("COMMAND: OPTION ...") for a range's name that is no pattern.
  FrameOutput(const std::string& name, const std::string& option, const FrameRange& frames,
              const std::string& command);
  const std::string& option() const { return option_; }
  std::string path(int frame) const { return pattern_ ? frame_path(*pattern_, frame) : name_; }

 private:
  std::string name_, option_;
  std::optional<FramePattern> pattern_;
};

// The outputs of one run, named before any work is done. claim() refuses (UsageError,
// "COMMAND: ...") an output that is the same file as one claimed before (symbolic links in
// the existing part of the path followed) or an existing directory; check_inputs() refuses
// an output that would overwrite one of the run's inputs.
class OutputNames {
 public:
  explicit OutputNames(std::string command) : command_(std::move(command)) {}
  void claim(const std::filesystem::path& path, const std::string& what);
  // Every frame's path of `output` ("-o (frame 3)" in a range's messages).
  void claim(const FrameOutput& output, const FrameRange& frames);
  void check_inputs(const std::vector<std::pair<std::filesystem::path, std::string>>& inputs) const;

 private:
  std::string command_;
  std::map<std::filesystem::path, std::string> outputs_;  // resolved path -> what it is
};

// "WxH" -> {W, H}; throws UsageError.
std::pair<int, int> parse_size(const std::string& option, const std::string& text);
// "A:B" (inclusive) or "K" -> {A, B}; throws UsageError.
std::pair<int, int> parse_frame_range(const std::string& option, const std::string& text);

}  // namespace glint
