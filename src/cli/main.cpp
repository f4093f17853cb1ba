// glint: the command line. Dispatches to one command; turns errors into exit codes.
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "cli/commands.h"
#include "cli/version.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/input_file.h"

namespace {

using glint::cli::Command;

const Command* const kCommands[] = {
    &glint::cli::kRenderCommand, &glint::cli::kBenchCommand,  &glint::cli::kCurvatureCommand,
    &glint::cli::kDiffCommand,   &glint::cli::kGoldenCommand, &glint::cli::kCoherenceCommand,
    &glint::cli::kPortCommand,   &glint::cli::kReportCommand,
};

// An error as one line of printable text: a file name may hold a newline, an escape sequence
// or bytes that are not UTF-8 (core/input_file.h).
std::string shown(const char* message) { return glint::printable_text(message, true); }

void print_usage(std::ostream& out) {
  out << "usage: glint COMMAND [options]   (glint COMMAND --help for its options; "
         "glint --version)\n\n"
         "glint is a deterministic CPU reference rasterizer for stylized specular highlights\n"
         "(Lee & Choi 2006).\n\ncommands:\n";
  for (const Command* c : kCommands) {
    std::string name = "  " + c->spec->name;
    name.resize(14, ' ');
    out << name << c->spec->summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread starts: SIGINT, SIGTERM and SIGHUP remove the run's temporaries.
  glint::remove_temporaries_on_signal();
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << glint::cli::version_text();
    return 0;
  }
  for (const Command* c : kCommands) {
    if (c->spec->name != name) continue;
    try {
      auto args = glint::Args::parse(*c->spec, argc, argv, 2);
      if (args.help()) {
        std::cout << glint::help_text(*c->spec);
        return 0;
      }
      return c->run(args);
    } catch (const glint::UsageError& e) {
      std::cerr << shown(e.what()) << "\n";
      return 2;
    } catch (const glint::InputError& e) {
      std::cerr << "glint " << name << ": " << shown(e.what()) << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "glint " << name << ": error: " << shown(e.what()) << "\n";
      return 1;
    }
  }
  std::cerr << "glint: unknown command '" << name << "' (see glint --help)\n";
  return 2;
}
