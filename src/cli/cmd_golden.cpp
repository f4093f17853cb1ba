// glint golden check|update -- golden-image checks (glint/golden/golden_check.h).
//
// check:  renders each selected scene and compares image and per-stage data with GOLDEN.
//         Exit 0 when every scene passes or warns, 1 when any fails, is missing its golden
//         or cannot be rendered, 2 for a usage error or bad input (scene folder, manifest).
//         One line per scene on stdout; --report DIR writes the HTML page and its JSON.
// update: renders each selected scene and rewrites only the golden files that changed,
//         printing what changed and by how much. Never run by the tests.
// --shard K/N selects every N-th scene (1-based K) in name order, for CI matrices and job
// arrays; --only NAME (repeatable, or comma-separated) selects scenes by name.
#include <algorithm>
#include <iostream>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/golden/golden_check.h"
#include "glint/golden/golden_report.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "golden",
    "check|update [--scenes DIR] [--golden DIR] [--report DIR] [--shard K/N] [--only NAME]",
    "check renders against golden/ (exit 0 pass, 1 fail) or update golden/ (only what changed)",
    1,
    1,
    {
        {"--scenes", "DIR", "scene folder: every *.json in it is a golden scene (default scenes)"},
        {"--golden", "DIR", "golden folder with manifest.json and NAME/ (default golden)"},
        {"--report", "DIR", "check: write DIR/index.html, DIR/report.json and the images"},
        {"--shard", "K/N", "only shard K of N (1 <= K <= N; every N-th scene in name order)"},
        {"--only", "NAME", "only these scenes (repeatable, or comma-separated)", true},
        {"--threads", "N", "worker threads (default: all cores); output is identical for any N"},
    }};

std::string ms(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v << " ms";
  return s.str();
}

std::vector<GoldenScene> select(const Args& args) {
  std::vector<GoldenScene> scenes = list_scenes(args.get_or("--scenes", "scenes"));
  if (args.has("--only")) {
    std::set<std::string> wanted;
    for (const auto& value : args.all("--only")) {
      std::stringstream in(value);
      for (std::string name; std::getline(in, name, ',');)
        if (!name.empty()) wanted.insert(name);
    }
    if (wanted.empty()) throw UsageError("glint golden: --only: no scene name given");
    std::vector<GoldenScene> kept;
    for (const auto& s : scenes)
      if (wanted.erase(s.name)) kept.push_back(s);
    if (!wanted.empty())
      throw UsageError("glint golden: --only: no scene named '" + *wanted.begin() + "' in " +
                       args.get_or("--scenes", "scenes"));
    scenes = kept;
  }
  if (auto shard = args.get("--shard")) {
    try {
      const size_t before = scenes.size();
      scenes = select_shard(scenes, parse_shard(*shard));
      if (scenes.empty())
        throw UsageError("glint golden: --shard " + *shard + " selects no scene (of " +
                         std::to_string(before) + "): a check that checks nothing must not pass");
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("glint golden: ") + e.what());
    }
  }
  if (scenes.empty())
    throw UsageError("glint golden: no scene selected in " + args.get_or("--scenes", "scenes"));
  return scenes;
}

// Temporaries a killed run left in the golden folder (core/atomic_file.h names them).
std::vector<std::filesystem::path> stale_temporaries(const std::filesystem::path& golden) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(golden, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (is_glint_temporary(it->path())) found.push_back(it->path());
  std::sort(found.begin(), found.end());
  return found;
}

int check(const Args& args, const std::vector<GoldenScene>& scenes, ThreadPool& pool) {
  const std::filesystem::path golden = args.get_or("--golden", "golden");
  for (const auto& t : stale_temporaries(golden))
    std::cout << "stale temporary " << t.string()
              << " (left by a killed run; glint golden update removes it)\n";
  const GoldenManifest manifest = load_manifest(golden / "manifest.json");
  std::vector<SceneCheck> checks;
  int failed = 0;
  for (const auto& scene : scenes) {
    SceneCheck c = check_scene(scene, golden, manifest, pool);
    const bool ok = c.status == SceneCheck::Status::kPass || c.status == SceneCheck::Status::kWarn;
    failed += ok ? 0 : 1;
    std::cout << status_name(c.status) << " " << c.name << " (" << ms(c.prepare_ms + c.frame_ms);
    if (c.image.verdict != DiffResult::Verdict::kFileError &&
        c.image.verdict != DiffResult::Verdict::kMismatch)
      std::cout << ", max error " << c.image.max_error << ", " << c.image.pixels_over_fail
                << " pixels over " << c.tolerances.image.fail;
    std::cout << ")" << (c.message.empty() ? "" : ": " + c.message) << "\n";
    checks.push_back(std::move(c));
  }
  std::cout << (failed ? "FAILED: " : "ok: ") << scenes.size() - failed << " of " << scenes.size()
            << " scenes passed\n";
  if (auto report = args.get("--report")) {
    write_golden_report(*report, std::move(checks));
    std::cout << "report: " << *report << "/index.html\n";
  }
  return failed ? 1 : 0;
}

int update(const Args& args, const std::vector<GoldenScene>& scenes, ThreadPool& pool) {
  if (args.has("--report")) throw UsageError("glint golden update: --report is for check");
  const std::filesystem::path golden = args.get_or("--golden", "golden");
  load_manifest(golden / "manifest.json");  // refuse to write beside a broken manifest
  int written = 0;
  for (const auto& t : stale_temporaries(golden)) {
    std::error_code ec;
    std::filesystem::remove(t, ec);
    std::cout << (ec ? "cannot remove stale temporary " : "removed stale temporary ") << t.string()
              << (ec ? ": " + ec.message() : "") << "\n";
  }
  for (const auto& scene : scenes) {
    const SceneUpdate u = update_scene(scene, golden, pool);
    for (const auto& f : u.files) {
      switch (f.kind) {
        case FileChange::Kind::kUnchanged:
          std::cout << "unchanged " << f.file << "\n";
          break;
        case FileChange::Kind::kCreated:
          std::cout << "created   " << f.file << "\n", ++written;
          break;
        case FileChange::Kind::kChanged:
          std::cout << "changed   " << f.file << ": " << f.how_much << "\n", ++written;
          break;
        case FileChange::Kind::kRemoved:
          std::cout << "removed   " << f.file << ": " << f.how_much << "\n", ++written;
          break;
      }
    }
  }
  std::cout << written << " file(s) written or removed in " << golden.string() << "\n";
  return 0;
}

int run(const Args& args) {
  const std::string action = args.positional()[0];
  if (action != "check" && action != "update")
    throw UsageError("glint golden: expected 'check' or 'update', got '" + action + "'");
  const std::vector<GoldenScene> scenes = select(args);
  ThreadPool pool(args.get_int("--threads", 0, 1, 256));
  return action == "check" ? check(args, scenes, pool) : update(args, scenes, pool);
}

}  // namespace
const Command kGoldenCommand{&kSpec, run};
}  // namespace glint::cli
