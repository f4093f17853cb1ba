// glint/golden/golden_report.h -- the `--report DIR` of `glint golden check` and
// `glint port check`: an HTML page for people and the same figures as JSON for CI, and
// `glint report merge`, which joins the parts that shards wrote.
//
// Files (PART is "" for a run without --shard, "-K-of-N" for shard K of N, so shards that
// share DIR never overwrite each other's page or figures; their scene folders are disjoint):
// DIR/report{PART}.json  {"version": 1, "tool", "glint" (ReportContext::glint), "command",
//                  "commit", "manifest", "golden",
//                  "candidate", "shard": {"index", "count"}, "selected" (scenes before
//                  sharding), "summary": {...}, "scenes": [...]}; each scene with "status",
//                  "message", "reasons" (what failed or warned, a word or two each:
//                  golden_check.h, SceneCheck::reasons), "prepare_ms", "frame_ms", "image"
//                  (diff_report's to_json), "channels" (per channel: mean and max error and where),
//                  "structure" (largest failing cluster, highlight coverage counts), "flip"
//                  (FLIP's figures where the manifest enables it: diff/flip_report.h's to_json,
//                  else null), "documents",
//                  "not_provided", "tolerances", "bless" (the command that would re-bless it,
//                  golden check only) and "files": every path the page shows, relative to
//                  DIR ("new_exr", "new_png", "golden_png", "heat_png", "flip_png") and the
//                  compared files as given ("golden", "new").
// DIR/index{PART}.html   plain HTML and CSS, no script: summary line (counts per status;
//                  "N of M scenes failed" or "all M passed", never for a partial run: a
//                  shard's page says which shard it is), the command, commit, manifest and
//                  shard that made it, an overview table (status, reason, render time but
//                  not in a port check, which renders nothing, and the figures), then one
//                  section per scene,
//                  failures first (ERROR, MISSING, FAIL, WARN, PASS; by name within one):
//                  new and golden at full size with a flip toggle (a CSS checkbox), the heat
//                  map on a FIXED scale (log10 of the per-pixel error from 1e-7 to 1, the
//                  colour bar beside it, the largest failing cluster boxed in cyan), links to
//                  the new EXR, the figures (FLIP's in the overview too), the FLIP error map
//                  (magma, 0 .. 1, its colour bar under it) and the bless hint.
// DIR/NAME/new.exr, new.png, golden.png, heat.png, flip.png; DIR/colour_bar.png.
// Every file is written atomically; DIR is created when missing.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/golden/golden_check.h"

namespace glint::golden {

struct ReportContext {
  std::string tool = "glint golden check";  // or "glint port check"
  std::string command;                      // the command line as run
  std::string commit;                       // of the golden folder's checkout, or "unknown"
  std::string manifest, golden, candidate;  // paths as given ("" when not applicable)
  Shard shard;                              // 1/1 without --shard
  bool sharded = false;                     // --shard given
  int selected = 0;                         // scenes selected before sharding
  bool bless_hint = true;                   // golden check: print `glint golden update --only`
  // The glint that made the report (`glint --version` as JSON: version, commit, build,
  // compiler, libraries); null when unknown. Written as report.json's "glint" and on the page.
  nlohmann::json glint;
};

// The heat-map scale of every report: log10 of the error, 1e-7 at the bottom, 1 at the top.
constexpr double kReportHeatLog10Min = -7, kReportHeatLog10Max = 0;

// Orders `checks` failures first and writes the report part (see above). Throws
// std::runtime_error when a file cannot be written.
void write_golden_report(const std::filesystem::path& dir, std::vector<SceneCheck> checks,
                         const ReportContext& context);

struct MergeResult {
  nlohmann::json report;              // the merged report.json
  std::vector<std::string> problems;  // incomplete or inconsistent parts (empty: complete)
  bool passed = false;                // complete, and every scene passed or warned
};

// Reads every report*.json in `dirs` (the parts of one sharded run), checks that they are
// one run (same tool and shard count, each shard once, all present, scene counts adding up)
// and writes OUT/report.json and OUT/index.html with paths relative to OUT. A merged
// report is never "all passed" when a shard is missing or failed. Throws InputError when no
// part is found or a part is not a glint report.
MergeResult merge_reports(const std::vector<std::filesystem::path>& dirs,
                          const std::filesystem::path& out);

}  // namespace glint::golden
