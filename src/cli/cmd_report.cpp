// glint report merge DIR... [-o OUT] -- joins the report parts that `glint golden check` or
// `glint port check` shards wrote (report-K-of-N.json, in one folder or several) into one
// report (OUT/index.html, OUT/report.json; OUT defaults to the first DIR). Exit 0 when every
// shard is there and every scene passed or warned, 1 when a scene failed or a shard is
// missing or inconsistent (the page then says INCOMPLETE, never "all passed"), 2 for a
// usage error or when no part is found.
#include <iostream>

#include "cli/commands.h"
#include "glint/golden/golden_report.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{"report",
                        "merge DIR... [-o OUT]",
                        "join the report parts of sharded golden or port checks",
                        2,
                        1000,
                        {
                            {"-o", "OUT", "folder of the merged report (default: the first DIR)"},
                        }};

int run(const Args& args) {
  const auto& pos = args.positional();
  if (pos[0] != "merge") throw UsageError("glint report: expected 'merge', got '" + pos[0] + "'");
  std::vector<std::filesystem::path> dirs(pos.begin() + 1, pos.end());
  const std::filesystem::path out = args.get_or("-o", dirs.front().string());
  const golden::MergeResult r = golden::merge_reports(dirs, out);
  const auto& summary = r.report["summary"];
  for (const auto& p : r.problems) std::cout << "INCOMPLETE: " << p << "\n";
  std::cout << (r.passed ? "ok: " : "FAILED: ")
            << summary["scenes"].get<int>() - summary["failed"].get<int>() << " of "
            << summary["scenes"].get<int>() << " scenes passed, from "
            << r.report["parts"].get<int>() << " part(s)"
            << (r.problems.empty() ? "" : "; the run is incomplete") << "\n";
  std::cout << "report: " << (out / "index.html").string() << "\n";
  return r.passed ? 0 : 1;
}

}  // namespace
const Command kReportCommand{&kSpec, run};
}  // namespace glint::cli
