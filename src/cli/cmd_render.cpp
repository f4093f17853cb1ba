// glint render -- placeholder until its issue lands; says so and fails.
#include <iostream>

#include "cli/commands.h"

namespace glint::cli {
namespace {
const CommandSpec kSpec{"render", "[options]", "(not built yet)", 0, 8, {}};
int run(const Args&) {
  std::cerr << "glint render: not built yet\n";
  return 1;
}
}  // namespace
const Command kRenderCommand{&kSpec, run};
}  // namespace glint::cli
