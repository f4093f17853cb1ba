// glint/golden/golden_report.h -- the `--report DIR` of `glint golden check` and
// `glint port check`: an HTML page for people and the same figures as JSON for CI, and
// `glint report merge`, which joins the parts that shards wrote.
//
// Files (PART is "" for a run without --shard, "-K-of-N" for shard K of N, so shards that
// share DIR never overwrite each other's page or figures; their scene folders are disjoint):
// DIR/report{PART}.json  {"version": 2, "tool", "glint" (ReportContext::glint), "command",
//                  "commit", "manifest", "golden", "candidate", "run": the run's identity
//                  (run_identity.h: commit, golden and manifest digests, candidate, the
//                  ordered selection), "shard": {"index", "count"}, "sharded", "selected"
//                  (scenes before sharding), "summary": {...}, "scenes": [...]}; each scene
//                  with "status", "message", "reasons" (what failed or warned, a word or two
//                  each: golden_check.h, SceneCheck::reasons), "prepare_ms", "frame_ms",
//                  "image" (diff_report's to_json), "channels" (per channel: mean and max
//                  error and where), "structure" (largest failing cluster, highlight coverage
//                  counts), "flip" (FLIP's figures where the manifest enables it:
//                  diff/flip_report.h's to_json, else null), "documents", "not_provided",
//                  "tolerances", "bless" (the command that would re-bless it, golden check
//                  only) and "files": every path the page shows, relative to DIR ("new_exr",
//                  "new_png", "golden_png", "heat_png", "flip_png", in the scene's folder,
//                  report_part.h's report_folder) and the compared files as given ("golden",
//                  "new"). Names and messages are written as printable UTF-8
//                  (core/input_file.h, printable_text): a scene file name that is not
//                  UTF-8 or holds a newline still gives valid JSON, HTML and XML.
//                  `glint report merge` reads a part only after report_part.h's checks.
// DIR/index{PART}.html   plain HTML and CSS, no script, every value escaped for where it
//                  stands (text, attribute, link: a relative, percent-encoded path), ids
//                  made from positions, never from names: summary line (counts per status;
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
// DIR/FOLDER/new.exr, new.png, golden.png, heat.png, flip.png; DIR/colour_bar.png.
// All files of a report are committed together (core/atomic_file.h's OutputTransaction), or
// none; DIR is created when missing.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/core/atomic_file.h"
#include "glint/golden/golden_check.h"
#include "glint/golden/run_identity.h"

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
  RunIdentity run;                          // what makes parts one run's (run_identity.h)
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
// The same files staged in `outputs` (core/atomic_file.h), for a command that commits them
// together with its other outputs (its JUnit file last).
void stage_golden_report(OutputTransaction& outputs, const std::filesystem::path& dir,
                         std::vector<SceneCheck> checks, const ReportContext& context);

struct MergeResult {
  nlohmann::json report;              // the merged report.json
  std::vector<std::string> problems;  // incomplete or inconsistent parts (empty: complete)
  bool passed = false;                // complete, and every scene passed or warned
};

// Reads every report*.json in `dirs` (the parts of one sharded run) through report_part.h's
// checks (InputError, exit 2, for a part that fails them, or when no part is found) and
// writes OUT/report.json and OUT/index.html with paths relative to OUT. The merged report is
// complete only when the parts are the N parts of ONE run: the same tool, run identity and
// shard count, each shard once, every scene of the selection once; anything else is listed
// in `problems` and the report is INCOMPLETE, never "all passed".
MergeResult merge_reports(const std::vector<std::filesystem::path>& dirs,
                          const std::filesystem::path& out);

}  // namespace glint::golden
