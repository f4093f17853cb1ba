// glint golden -- placeholder until its issue lands; says so and fails.
#include <iostream>

#include "cli/commands.h"

namespace glint::cli {
namespace {
const CommandSpec kSpec{"golden", "[options]", "(not built yet)", 0, 8, {}};
int run(const Args&) {
  std::cerr << "glint golden: not built yet\n";
  return 1;
}
}  // namespace
const Command kGoldenCommand{&kSpec, run};
}  // namespace glint::cli
