// glint/golden/report_part.h -- a report part as `glint report merge` reads it: every field
// checked by type and range before anything of it is used, so that a forged, truncated or
// mixed-up part can neither crash the merge nor make it pass.
//
// The format is golden_report.h's (version 2). read_report_part() refuses, with
// InputError(file, JSON pointer, reason) (exit 2):
//   - anything the one JSON reader refuses (core/json_file.h: not a regular file, over 256
//     MiB, deeper than 64, a duplicate key, ...);
//   - a missing or unknown key, a value of the wrong type or out of range (a count below
//     zero, a shard k of n with not 1 <= k <= n, an index past the selection, a time that is
//     not a finite number >= 0, a status that is not PASS, WARN, FAIL, MISSING or ERROR);
//   - a part of another version (1 carried no run identity: re-run the check);
//   - an empty selection (a check of nothing never passes), a selection naming a scene
//     twice, `selected` not its size, more shards than selected scenes;
//   - scenes that are not exactly the part's shard of the selection (select_shard's
//     round-robin), each once: a scene renamed, added or dropped is refused;
//   - a summary that does not count the part's scenes;
//   - a file link that is not the one the writer makes (NAME's folder, new.exr, new.png,
//     golden.png, heat.png), a bless hint that is not the scene's own command;
//   - a merged report (merge reads parts, not its own output), a file named
//     report-K-of-N.json that holds another shard.
// Inside a scene's "image" (glint diff's own JSON, diff_report.h) the fields the page shows
// are checked; others the diff module may add pass through, never shown.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "glint/golden/run_identity.h"

namespace glint::golden {

constexpr int kReportVersion = 2;

struct ReportPart {
  std::filesystem::path file;
  nlohmann::json document;  // checked as above
  std::string tool;
  RunIdentity run;
  int shard_index = 1, shard_count = 1;
};

ReportPart read_report_part(const std::filesystem::path& file);
// The same for a document already parsed; `file` names it in messages.
ReportPart check_report_part(nlohmann::json document, const std::filesystem::path& file);

// A scene's name as every report, JUnit file and console line shows it (printable UTF-8,
// core/input_file.h's printable_text), and the folder of its images inside a report:
// that name with every byte outside [A-Za-z0-9._-] percent-encoded, and a name of dots only
// encoded whole, so that no name leaves the report folder.
std::string report_folder(const std::string& shown_name);

}  // namespace glint::golden
