// glint golden check|update -- golden-image checks (glint/golden/golden_check.h).
//
// check:  renders each selected scene and compares image, highlight coverage and per-stage
//         data with GOLDEN. Exit 0 when every scene passes or warns (the warned ones are
//         listed with their figures after the scene lines), 1 when any fails, is missing its
//         golden or cannot be rendered, 2 for a usage error or bad input (scene folder,
//         manifest). One line per scene on stdout; --report DIR writes the HTML page and its
//         JSON (a shard writes its own part: golden_report.h), --junit FILE the JUnit XML.
// update: renders each selected scene and rewrites only the golden files that changed,
//         printing what changed and by how much; --failing re-blesses only the scenes that
//         `check` fails (over tolerance or missing). Never run on golden/ by the tests.
// --shard K/N selects every N-th scene (1-based K) in name order, for CI matrices and job
// arrays; --only NAME (repeatable, or comma-separated) selects scenes by name.
#include <algorithm>
#include <iostream>
#include <set>
#include <sstream>

#include "cli/check_output.h"
#include "cli/commands.h"
#include "cli/memory_budget.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "glint/golden/golden_check.h"
#include "glint/golden/golden_report.h"
#include "glint/render/memory_estimate.h"
#include "glint/scene/scene.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "golden",
    "check|update [--scenes DIR] [--golden DIR] [--report DIR] [--junit FILE] [--shard K/N] "
    "[--only NAME] [--failing]",
    "check renders against golden/ (exit 0 pass, 1 fail) or update golden/ (only what changed)",
    1,
    1,
    {
        {"--scenes", "DIR", "scene folder: every *.json in it is a golden scene (default scenes)"},
        {"--golden", "DIR", "golden folder with manifest.json and NAME/ (default golden)"},
        {"--report", "DIR", "check: write DIR/index.html, DIR/report.json and the images"},
        {"--junit", "FILE", "check: write the JUnit XML (one testcase per scene)", false, ".xml"},
        {"--shard", "K/N", "only shard K of N (1 <= K <= N; every N-th scene in name order)"},
        {"--only", "NAME", "only these scenes (repeatable, or comma-separated)", true},
        {"--failing", "", "update: only the scenes that check fails (over tolerance, missing)"},
        {"--threads", "N",
         "worker threads (default: one a core, and up to 2 more while other processes keep cores "
         "busy); output is identical for any N"},
        {"--max-memory", "BYTES",
         "refuse a scene needing more (512M, 8G; default 3/4 of the machine's memory)"},
    }};

// A scene that would pass the budget is refused before it is rendered (exit 2), as `glint
// render` refuses it; a scene that cannot be read is left to the check, which reports it.
void require_scene_within_budget(const Args& args, const golden::GoldenScene& scene,
                                 const ThreadPool& pool) {
  const MemoryBudget budget = memory_budget(args, "golden");
  scene::Scene s;
  try {
    s = scene::load_scene(scene.scene_file, json_limits(scene::scene_json_limits(), budget));
  } catch (const MemoryBudgetError&) {
    throw;
  } catch (const InputError&) {
    return;
  }
  // The check renders the frame, then its highlight coverage (one more channel).
  require_within_budget(
      "golden",
      estimate_render_memory(s.image.width, s.image.height, s.image.samples, {"highlight"},
                             pool.max_size(), render::estimate_scene_memory(s, pool.max_size())),
      budget);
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

int check(const Args& args, const std::vector<golden::GoldenScene>& scenes,
          const std::vector<std::string>& selection, ThreadPool& pool) {
  if (args.has("--failing")) throw UsageError("glint golden check: --failing is for update");
  const std::filesystem::path golden = args.get_or("--golden", "golden");
  // A check against goldens that are not there is a mistake of the command line, not a
  // run of MISSING scenes under default tolerances (port check says the same).
  if (!std::filesystem::is_directory(golden))
    throw InputError(golden.string(), "", "no such golden folder");
  if (!std::filesystem::exists(golden / "manifest.json"))
    throw InputError((golden / "manifest.json").string(), "",
                     "no such manifest (a golden folder holds its tolerances there)");
  for (const auto& t : stale_temporaries(golden))
    std::cout << "stale temporary " << printable_text(t.string())
              << " (left by a killed run; glint golden update removes it)\n";
  const golden::GoldenManifest manifest = golden::load_manifest(golden / "manifest.json");
  std::vector<golden::SceneCheck> checks;
  for (const auto& scene : scenes) {
    require_scene_within_budget(args, scene, pool);
    golden::SceneCheck c = golden::check_scene(scene, golden, manifest, pool);
    print_scene(c);
    checks.push_back(std::move(c));
  }
  golden::ReportContext context =
      check_context(kSpec, args, "glint golden check", golden, golden / "manifest.json",
                    args.get_or("--scenes", "scenes"), selection);
  return finish_check(args, std::move(checks), context, "glint.golden");
}

int update(const Args& args, const std::vector<golden::GoldenScene>& scenes, ThreadPool& pool) {
  if (args.has("--report") || args.has("--junit"))
    throw UsageError("glint golden update: --report and --junit are for check");
  const std::filesystem::path golden = args.get_or("--golden", "golden");
  // Refuse to write beside a broken manifest; --failing judges by it.
  const golden::GoldenManifest manifest = golden::load_manifest(golden / "manifest.json");
  int written = 0, skipped = 0;
  for (const auto& t : stale_temporaries(golden)) {
    std::error_code ec;
    std::filesystem::remove(t, ec);
    std::cout << (ec ? "cannot remove stale temporary " : "removed stale temporary ")
              << printable_text(t.string()) << (ec ? ": " + ec.message() : "") << "\n";
  }
  for (const auto& scene : scenes) {
    require_scene_within_budget(args, scene, pool);
    if (args.has("--failing")) {
      const golden::SceneCheck c = golden::check_scene(scene, golden, manifest, pool);
      if (c.status != golden::SceneCheck::Status::kFail &&
          c.status != golden::SceneCheck::Status::kMissing) {
        if (c.status == golden::SceneCheck::Status::kError)
          throw std::runtime_error(scene.name + ": " + c.message);
        std::cout << "within tolerance, kept: " << printable_text(scene.name) << " ("
                  << golden::status_name(c.status) << ")\n";
        ++skipped;
        continue;
      }
    }
    const golden::SceneUpdate u = golden::update_scene(scene, golden, pool);
    for (const auto& f : u.files) {
      switch (f.kind) {
        case golden::FileChange::Kind::kUnchanged:
          std::cout << "unchanged " << printable_text(f.file) << "\n";
          break;
        case golden::FileChange::Kind::kCreated:
          std::cout << "created   " << printable_text(f.file) << "\n", ++written;
          break;
        case golden::FileChange::Kind::kChanged:
          std::cout << "changed   " << printable_text(f.file) << ": " << f.how_much << "\n",
              ++written;
          break;
        case golden::FileChange::Kind::kRemoved:
          std::cout << "removed   " << printable_text(f.file) << ": " << f.how_much << "\n",
              ++written;
          break;
      }
    }
  }
  std::cout << written << " file(s) written or removed in " << golden.string();
  if (args.has("--failing")) std::cout << " (" << skipped << " scene(s) within tolerance kept)";
  std::cout << "\n";
  return 0;
}

int run(const Args& args) {
  const std::string action = args.positional()[0];
  if (action != "check" && action != "update")
    throw UsageError("glint golden: expected 'check' or 'update', got '" + action + "'");
  const std::string scenes_dir = existing_folder(args, "--scenes", "scenes", "scene").string();
  std::vector<std::string> selection;
  const std::vector<golden::GoldenScene> scenes =
      select_scenes(args, golden::list_scenes(scenes_dir), "glint golden", scenes_dir, &selection);
  ThreadPool pool(args.get_int("--threads", 0, 1, 256));
  warn_thread_shortfall(pool, "golden");
  return action == "check" ? check(args, scenes, selection, pool) : update(args, scenes, pool);
}

}  // namespace
const Command kGoldenCommand{&kSpec, run};
}  // namespace glint::cli
