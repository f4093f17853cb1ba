// Shared parts of the check commands (see check_output.h).
#include "cli/check_output.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <iostream>
#include <set>
#include <sstream>

#include "cli/version.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "glint/golden/junit.h"

extern char** environ;

namespace glint::cli {

std::vector<golden::GoldenScene> select_scenes(const Args& args,
                                               std::vector<golden::GoldenScene> scenes,
                                               const std::string& command, const std::string& where,
                                               std::vector<std::string>* selection) {
  if (args.has("--only")) {
    std::set<std::string> wanted;
    for (const auto& value : args.all("--only")) {
      std::stringstream in(value);
      for (std::string name; std::getline(in, name, ',');)
        if (!name.empty()) wanted.insert(name);
    }
    if (wanted.empty()) throw UsageError(command + ": --only: no scene name given");
    std::vector<golden::GoldenScene> kept;
    for (const auto& s : scenes)
      if (wanted.erase(s.name)) kept.push_back(s);
    if (!wanted.empty())
      throw UsageError(command + ": --only: no scene named '" + *wanted.begin() + "' in " + where);
    scenes = kept;
  }
  selection->clear();
  for (const auto& s : scenes) selection->push_back(s.name);
  if (auto shard = args.get("--shard")) {
    try {
      scenes = golden::select_shard(scenes, golden::parse_shard(*shard));
    } catch (const std::invalid_argument& e) {
      throw UsageError(command + ": " + e.what());
    }
    // A check that checks nothing must not pass.
    if (scenes.empty())
      throw UsageError(command + ": --shard " + *shard + " selects no scene (of " +
                       std::to_string(selection->size()) +
                       "): a check that checks nothing must not pass");
  }
  if (scenes.empty()) throw UsageError(command + ": no scene selected in " + where);
  return scenes;
}

golden::ReportContext check_context(const CommandSpec& spec, const Args& args,
                                    const std::string& tool, const std::filesystem::path& golden,
                                    const std::filesystem::path& manifest,
                                    const std::string& judged,
                                    const std::vector<std::string>& selection) {
  golden::ReportContext context;
  context.tool = tool;
  context.command = command_line(spec, args);
  context.commit = checkout_commit(golden.string());
  context.manifest = manifest.string();
  context.golden = golden.string();
  if (auto shard = args.get("--shard"))
    context.shard = golden::parse_shard(*shard), context.sharded = true;
  context.selected = int(selection.size());
  if (!args.has("--report")) return context;
  golden::RunIdentity& id = context.run;
  id.commit = context.commit;
  id.golden_digest = golden::sha256_of_tree(golden);
  std::error_code ec;
  id.manifest_digest = std::filesystem::exists(std::filesystem::symlink_status(manifest, ec))
                           ? golden::sha256_of_file(manifest)
                           : "none";
  id.candidate = judged;
  id.selection = selection;
  return context;
}

std::filesystem::path existing_folder(const Args& args, const std::string& option,
                                      const std::string& fallback, const std::string& what) {
  const std::filesystem::path folder = args.get_or(option, fallback);
  if (std::filesystem::is_directory(folder)) return folder;
  if (args.has(option)) throw InputError(folder.string(), "", "no such " + what + " folder");
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::current_path(ec);
  throw InputError(folder.string(), "",
                   "no such " + what + " folder in the working folder " +
                       (ec ? std::string("(unknown)") : here.string()) + " (" + fallback +
                       "/ is looked up in the working folder; name another with " + option +
                       " DIR)");
}

std::string command_line(const CommandSpec& spec, const Args& args) {
  std::string s = "glint " + spec.name;
  for (const auto& p : args.positional()) s += " " + p;
  for (const auto& o : spec.options) {
    if (!args.has(o.name)) continue;
    if (o.value.empty()) {
      s += " " + o.name;
      continue;
    }
    for (const auto& v : args.all(o.name)) s += " " + o.name + " " + v;
  }
  return s;
}

std::string checkout_commit(const std::string& path) {
  // git with an argument vector (no shell), its stdout through a pipe; any failure gives
  // "unknown": the commit is a label in a report, never needed for the verdict.
  int fds[2];
  if (pipe(fds) != 0) return "unknown";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", 0, 0);
  std::string dir = path.empty() ? "." : path;
  std::vector<std::string> argv_s = {"git", "-C", dir, "rev-parse", "--short=12", "HEAD"};
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  // git starts with no signal blocked (main blocks SIGINT, SIGTERM and SIGHUP in glint's
  // own threads: core/atomic_file.h).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "git", &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  std::string out;
  if (rc == 0) {
    char buf[128];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0 && out.size() < 256;)
      out.append(buf, size_t(n));
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) out.clear();
  }
  close(fds[0]);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

void print_scene(const golden::SceneCheck& c) {
  std::ostringstream s;
  s.precision(4);
  // Names and messages as printable text: a scene file's name may hold a newline, an escape
  // sequence or bytes that are not UTF-8 (core/input_file.h).
  s << golden::status_name(c.status) << " " << printable_text(c.name);
  const bool timed = c.prepare_ms + c.frame_ms > 0;
  const bool figures = c.image.verdict != diff::DiffResult::Verdict::kFileError &&
                       c.image.verdict != diff::DiffResult::Verdict::kMismatch;
  if (timed || figures) {
    s << " (";
    if (timed) s << c.prepare_ms + c.frame_ms << " ms";
    if (figures) {
      s.precision(6);
      s << (timed ? ", " : "") << "max error " << c.image.max_error << ", "
        << c.image.pixels_over_fail << " pixels over " << c.tolerances.image.fail;
      if (c.structure_checked) s << ", largest cluster " << c.clusters.largest.pixels << " px";
      if (c.flip_checked && c.flip.computed)
        s << ", FLIP mean " << c.flip.figures.mean << ", p95 " << c.flip.figures.p95;
    }
    s << ")";
  }
  if (!c.stages.empty()) s << " [" << printable_text(golden::stage_list(c), true) << "]";
  std::cout << s.str() << (c.message.empty() ? "" : ": " + printable_text(c.message, true)) << "\n";
}

int finish_check(const Args& args, std::vector<golden::SceneCheck> checks,
                 golden::ReportContext context, const std::string& junit_classname) {
  context.glint = version_info();
  int failed = 0, warned = 0;
  for (const auto& c : checks) {
    failed += c.status != golden::SceneCheck::Status::kPass &&
              c.status != golden::SceneCheck::Status::kWarn;
    warned += c.status == golden::SceneCheck::Status::kWarn;
  }
  if (warned > 0) {
    // A WARN passes, so it must be seen here and not only in the per-scene lines above.
    std::cout << "warned: " << warned << " scene(s) passed with differences over warn:\n";
    for (const auto& c : checks) {
      if (c.status != golden::SceneCheck::Status::kWarn) continue;
      std::cout << "  WARN " << printable_text(c.name) << ": " << printable_text(c.message, true)
                << "\n";
      std::istringstream figures(golden::scene_figures(c));
      for (std::string line; std::getline(figures, line);)
        std::cout << "    " << printable_text(line, true) << "\n";
    }
  }
  std::cout << (failed ? "FAILED: " : "ok: ") << checks.size() - size_t(failed) << " of "
            << checks.size() << " scenes passed"
            << (warned ? " (" + std::to_string(warned) + " with warnings)" : "")
            << (context.sharded ? " (shard " + std::to_string(context.shard.index) + "/" +
                                      std::to_string(context.shard.count) + ")"
                                : "")
            << "\n";
  // Every output of the check in one transaction, the JUnit verdict staged last.
  OutputTransaction outputs;
  const auto report = args.get("--report");
  const auto junit = args.get("--junit");
  std::string junit_text;
  if (junit) {
    std::string libraries;
    for (const auto& [name, v] : context.glint["libraries"].items())
      libraries += (libraries.empty() ? "" : ", ") + name + " " + v.get<std::string>();
    junit_text = golden::junit_xml(context.tool, junit_classname, checks,
                                   {{"glint.version", version_line()},
                                    {"glint.commit", context.glint["commit"].get<std::string>()},
                                    {"glint.libraries", libraries}});
  }
  if (report) golden::stage_golden_report(outputs, *report, std::move(checks), context);
  if (junit) outputs.stage_text(*junit, junit_text);
  outputs.commit();
  if (report)
    std::cout << "report: " << *report << "/index"
              << (context.sharded ? "-" + std::to_string(context.shard.index) + "-of-" +
                                        std::to_string(context.shard.count)
                                  : "")
              << ".html\n";
  if (junit) std::cout << "junit: " << *junit << "\n";
  return failed ? 1 : 0;
}

}  // namespace glint::cli
