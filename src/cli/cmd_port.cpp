// glint port check -- a port's outputs against the goldens, in one process
// (glint/golden/port_check.h; docs/porting.md, tier 3).
//
// Every golden scene (GOLDEN/NAME/image.exr) is checked, or those --only and --shard select:
// CANDIDATE/NAME/{image.exr, projectors.json, curvature.json}, the documents optional, a
// scene without its image MISSING. Tolerances: --manifest FILE (default
// GOLDEN/port-manifest.json, the shipped port tier). Exit 0 when every scene passes (or
// warns), 1 when any fails or is missing, 2 for a usage error or bad input (no golden folder,
// a broken manifest, a candidate file that is a golden file: golden_aliases).
#include <filesystem>
#include <iostream>

#include "cli/check_output.h"
#include "cli/commands.h"
#include "cli/memory_budget.h"
#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/golden/port_check.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "port",
    "check --candidate DIR [--golden DIR] [--manifest FILE] [--report DIR] [--junit FILE] "
    "[--shard K/N] [--only NAME]",
    "check a port's outputs (DIR/NAME/image.exr, projectors.json, curvature.json) against the "
    "goldens",
    1,
    1,
    {
        {"--candidate", "DIR", "the port's outputs, laid out like golden/ (required)"},
        {"--golden", "DIR", "golden folder (default golden)"},
        {"--manifest", "FILE", "tolerances (default GOLDEN/port-manifest.json: the port tier)"},
        {"--report", "DIR", "write DIR/index.html, DIR/report.json and the images"},
        {"--junit", "FILE", "write the JUnit XML (one testcase per scene)", false, ".xml"},
        {"--shard", "K/N", "only shard K of N (1 <= K <= N; every N-th scene in name order)"},
        {"--only", "NAME", "only these scenes (repeatable, or comma-separated)", true},
        {"--max-memory", "BYTES",
         "refuse candidate documents needing more (512M, 8G; default 3/4 of the machine's)"},
        {"--threads", "N",
         "worker threads for FLIP (default: one a core, up to 2 more while cores are taken); "
         "results are the same"},
    }};

int run(const Args& args) {
  if (args.positional()[0] != "check")
    throw UsageError("glint port: expected 'check', got '" + args.positional()[0] + "'");
  const auto candidate = args.get("--candidate");
  if (!candidate) throw UsageError("glint port check: --candidate DIR is required");
  if (!std::filesystem::is_directory(*candidate))
    throw UsageError("glint port check: --candidate " + *candidate + ": no such folder");
  const std::filesystem::path golden = existing_folder(args, "--golden", "golden", "golden");
  const std::filesystem::path manifest_path =
      args.get_or("--manifest", (golden / "port-manifest.json").string());
  if (!std::filesystem::exists(manifest_path))
    throw InputError(manifest_path.string(), "", "no such manifest");
  const golden::GoldenManifest manifest = golden::load_manifest(manifest_path);
  std::vector<std::string> selection;
  const std::vector<golden::GoldenScene> scenes = select_scenes(
      args, golden::list_golden_scenes(golden), "glint port check", golden.string(), &selection);

  // The goldens compared with themselves would pass with max error 0: refused before any
  // scene is compared (exit 2, a refused comparison: docs/porting.md).
  if (const auto aliases = golden::golden_aliases(*candidate, golden, scenes); !aliases.empty())
    throw InputError(
        aliases.front().file.string(), "",
        aliases.front().reason +
            ": a port check compares a port's outputs with the goldens, never "
            "the goldens with themselves" +
            (aliases.size() > 1 ? " (" + std::to_string(aliases.size() - 1) + " more such file(s))"
                                : ""));
  ThreadPool pool(args.get_int("--threads", 0, 1, 256));
  warn_thread_shortfall(pool, "port check");
  // A candidate's documents are read within what the budget leaves of the images the
  // checks before it keep for the report (a document over it is exit 2, named).
  const MemoryBudget budget = memory_budget(args, "port check");
  std::uint64_t held = 8u << 20;  // the program, as in a render's estimate
  std::vector<golden::SceneCheck> checks;
  for (const auto& scene : scenes) {
    golden::SceneCheck c =
        golden::check_candidate(scene.name, *candidate, golden, manifest, &pool,
                                json_limits(golden::candidate_json_limits(), budget, held));
    held += 4 * (c.rendered.pixels.size() + c.golden.pixels.size());
    print_scene(c);
    checks.push_back(std::move(c));
  }
  golden::ReportContext context =
      check_context(kSpec, args, "glint port check", golden, manifest_path, *candidate, selection);
  context.candidate = *candidate;
  context.bless_hint = false;  // a port's output is never blessed
  return finish_check(args, std::move(checks), context, "glint.port");
}

}  // namespace
const Command kPortCommand{&kSpec, run};
}  // namespace glint::cli
