// src/cli/commands.h -- the glint commands. Each lives in its own cmd_<name>.cpp, parses its
// own arguments with core/args.h, and returns the process exit code:
//   0 success, 1 failure (a comparison failed), 2 bad input or usage (one line on stderr);
//   `glint diff` adds 3 not comparable, 4 file error, 5 warn (README: exit codes).
#pragma once

#include "glint/core/args.h"

namespace glint::cli {

struct Command {
  const CommandSpec* spec;
  int (*run)(const Args& args);
};

// Defined by each cmd_<name>.cpp.
extern const Command kRenderCommand;
extern const Command kBenchCommand;
extern const Command kCurvatureCommand;
extern const Command kDiffCommand;
extern const Command kGoldenCommand;
extern const Command kCoherenceCommand;
extern const Command kPortCommand;
extern const Command kReportCommand;

}  // namespace glint::cli
