// src/cli/check_output.h -- what `glint golden check` and `glint port check` share: scene
// selection (--only, --shard), the console lines (one per scene, then the WARN list and the
// summary), --junit and --report, and the exit code (0 every scene passed or warned, 1 any
// failed, was missing or could not be checked).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "glint/core/args.h"
#include "glint/golden/golden_check.h"
#include "glint/golden/golden_report.h"
#include "glint/golden/run_identity.h"

namespace glint::cli {

// --only NAME (repeatable or comma-separated; an unknown name is a usage error naming
// `where`) then --shard K/N. *selection: the names --only left before sharding, in order.
std::vector<golden::GoldenScene> select_scenes(const Args& args,
                                               std::vector<golden::GoldenScene> scenes,
                                               const std::string& command, const std::string& where,
                                               std::vector<std::string>* selection);

// The report's context of a check: `tool` ("glint port check"), the command line as parsed,
// the golden folder's commit, the manifest, the shard, how many scenes --only selected, and
// with --report the run identity (golden/run_identity.h: the golden folder's commit and
// digest, the manifest's digest, "none" when absent, and `judged`, what was checked).
golden::ReportContext check_context(const CommandSpec& spec, const Args& args,
                                    const std::string& tool, const std::filesystem::path& golden,
                                    const std::filesystem::path& manifest,
                                    const std::string& judged,
                                    const std::vector<std::string>& selection);

// The folder `option` names, or `fallback` (a path relative to the working folder) when it
// is not given. Throws InputError when it is not a folder; for the default, the message says
// where it was looked up and how to name another ("golden: no such golden folder in the
// working folder /home/x (golden/ is looked up in the working folder; name another with
// --golden DIR)").
std::filesystem::path existing_folder(const Args& args, const std::string& option,
                                      const std::string& fallback, const std::string& what);

// The command line as parsed, options in the spec's order ("glint port check --candidate
// out ..."), for reports.
std::string command_line(const CommandSpec& spec, const Args& args);

// The commit of the git checkout holding `path` ("unknown" outside one or without git).
std::string checkout_commit(const std::string& path);

// One line on stdout for a scene.
void print_scene(const golden::SceneCheck& check);

// After the scene lines: every WARN scene with its figures, the summary line, then --report
// and --junit when given, committed together (core/atomic_file.h) with the JUnit file, the
// verdict a CI system reads, last: a run that cannot write its report writes no verdict.
// The reports and the JUnit carry `glint --version` (version.h). Returns the exit code.
int finish_check(const Args& args, std::vector<golden::SceneCheck> checks,
                 golden::ReportContext context, const std::string& junit_classname);

}  // namespace glint::cli
