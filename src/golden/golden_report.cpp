// The HTML + JSON golden report (see golden_report.h).
#include "glint/golden/golden_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "glint/core/atomic_file.h"
#include "glint/core/format_number.h"
#include "glint/diff/diff_report.h"
#include "glint/image/write_image.h"

namespace glint {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

int severity(SceneCheck::Status s) {
  switch (s) {
    case SceneCheck::Status::kError:
      return 0;
    case SceneCheck::Status::kMissing:
      return 1;
    case SceneCheck::Status::kFail:
      return 2;
    case SceneCheck::Status::kWarn:
      return 3;
    default:
      return 4;
  }
}

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

bool compared(const DiffResult& r) {
  return r.verdict != DiffResult::Verdict::kMismatch &&
         r.verdict != DiffResult::Verdict::kFileError;
}

const char* document_status(DocumentCheck::Status s) {
  switch (s) {
    case DocumentCheck::Status::kPass:
      return "PASS";
    case DocumentCheck::Status::kFail:
      return "FAIL";
    case DocumentCheck::Status::kMissingGolden:
      return "MISSING GOLDEN";
    default:
      return "NOT PROVIDED";
  }
}

const char* kStyle = R"(
body { font: 14px/1.4 sans-serif; margin: 24px; color: #222; background: #fafafa; }
h1 { font-size: 20px; margin: 0 0 8px; }
.summary { padding: 10px 14px; border-radius: 6px; margin-bottom: 18px; font-size: 15px; }
.summary.ok { background: #e3f4e1; } .summary.bad { background: #fbe1e1; }
.scene { background: #fff; border: 1px solid #ddd; border-left: 8px solid #888;
         border-radius: 6px; padding: 10px 14px; margin-bottom: 16px; }
.scene.PASS { border-left-color: #3a3; } .scene.WARN { border-left-color: #d90; }
.scene.FAIL, .scene.MISSING, .scene.ERROR { border-left-color: #c22; }
.scene h2 { font-size: 16px; margin: 0 0 6px; }
.badge { display: inline-block; padding: 1px 8px; border-radius: 4px; color: #fff;
         font-size: 12px; margin-right: 8px; background: #888; }
.badge.PASS { background: #3a3; } .badge.WARN { background: #d90; }
.badge.FAIL, .badge.MISSING, .badge.ERROR { background: #c22; }
.message { font-family: monospace; color: #a11; margin: 4px 0 8px; white-space: pre-wrap; }
.row { display: flex; gap: 16px; align-items: flex-start; flex-wrap: wrap; }
figure { margin: 0; text-align: center; font-size: 12px; color: #555; }
figure img { display: block; width: 160px; height: auto; image-rendering: pixelated;
             border: 1px solid #ccc; background: #000; }
table { border-collapse: collapse; font-size: 13px; }
td, th { padding: 1px 10px 1px 0; text-align: left; vertical-align: top; }
th { color: #555; font-weight: normal; }
table.overview { margin-bottom: 18px; background: #fff; border: 1px solid #ddd; }
table.overview td, table.overview th { padding: 2px 12px; border-bottom: 1px solid #eee; }
)";

}  // namespace

void write_golden_report(const fs::path& dir, std::vector<SceneCheck> checks) {
  std::stable_sort(checks.begin(), checks.end(), [](const SceneCheck& a, const SceneCheck& b) {
    if (severity(a.status) != severity(b.status)) return severity(a.status) < severity(b.status);
    return a.name < b.name;
  });

  std::map<std::string, int> counts;
  double total_ms = 0;
  for (const auto& c : checks)
    ++counts[status_name(c.status)], total_ms += c.prepare_ms + c.frame_ms;
  const int bad = int(checks.size()) - counts["PASS"] - counts["WARN"];

  json scenes = json::array();
  std::ostringstream body, overview;
  overview << "<table class=\"overview\"><tr><th>scene</th><th>status</th><th>render ms</th>"
           << "<th>max error</th><th>mean error</th><th>pixels over fail</th></tr>\n";
  for (const auto& c : checks) {
    const bool figures = compared(c.image);
    overview << "<tr><td><a href=\"#" << escape(c.name) << "\">" << escape(c.name)
             << "</a></td><td><span class=\"badge " << status_name(c.status) << "\">"
             << status_name(c.status) << "</span></td><td>"
             << format_number(c.prepare_ms + c.frame_ms, 4) << "</td><td>"
             << (figures ? format_number(c.image.max_error, 6) : "-") << "</td><td>"
             << (figures ? format_number(c.image.mean_error, 6) : "-") << "</td><td>"
             << (figures ? std::to_string(c.image.pixels_over_fail) : "-") << "</td></tr>\n";
  }
  overview << "</table>\n";
  for (const auto& c : checks) {
    const fs::path folder = dir / c.name;
    bool have_new = false, have_golden = false, have_heat = false;
    double heat_scale = 0;
    if (c.rendered.width > 0) write_png(folder / "new.png", c.rendered), have_new = true;
    if (c.golden.width > 0) write_png(folder / "golden.png", c.golden), have_golden = true;
    if (compared(c.image)) {
      heat_scale = default_heat_scale(c.image);
      write_png(folder / "heat.png", diff_heat_map(c.image, heat_scale), PngEncoding::kDisplay);
      have_heat = true;
    }

    json docs = json::array();
    for (const auto& d : c.documents)
      docs.push_back({{"file", d.file},
                      {"status", document_status(d.status)},
                      {"difference_count", d.diff.difference_count},
                      {"differences", d.diff.differences},
                      {"max_abs_error", d.diff.max_abs_error},
                      {"max_rel_error", d.diff.max_rel_error},
                      {"max_abs_pointer", d.diff.max_abs_pointer}});
    json image = compared(c.image) || c.image.verdict == DiffResult::Verdict::kMismatch
                     ? json::parse(to_json(c.image, c.tolerances.image))
                     : json(nullptr);
    scenes.push_back({{"name", c.name},
                      {"status", status_name(c.status)},
                      {"message", c.message},
                      {"prepare_ms", c.prepare_ms},
                      {"frame_ms", c.frame_ms},
                      {"image", image},
                      {"heat_scale", heat_scale},
                      {"documents", docs},
                      {"tolerances", to_json(c.tolerances)}});

    const std::string st = status_name(c.status);
    body << "<section class=\"scene " << st << "\" id=\"" << escape(c.name)
         << "\">\n<h2><span class=\"badge " << st << "\">" << st << "</span>" << escape(c.name)
         << "</h2>\n";
    if (!c.message.empty()) body << "<div class=\"message\">" << escape(c.message) << "</div>\n";
    body << "<div class=\"row\">\n";
    auto fig = [&](bool have, const char* file, const std::string& caption) {
      if (have)
        body << "<figure><img src=\"" << escape(c.name) << "/" << file << "\" alt=\"" << caption
             << "\">" << escape(caption) << "</figure>\n";
    };
    fig(have_new, "new.png", "new");
    fig(have_golden, "golden.png", "golden");
    fig(have_heat, "heat.png", "error 0 .. " + format_number(heat_scale, 4));
    body << "<table>\n";
    auto row = [&](const std::string& k, const std::string& v) {
      body << "<tr><th>" << escape(k) << "</th><td>" << escape(v) << "</td></tr>\n";
    };
    row("render time", format_number(c.prepare_ms + c.frame_ms, 4) + " ms (prepare " +
                           format_number(c.prepare_ms, 4) + ", frame " +
                           format_number(c.frame_ms, 4) + ")");
    if (compared(c.image)) {
      const DiffResult& r = c.image;
      row("size", std::to_string(r.width) + " x " + std::to_string(r.height));
      row("max error", format_number(r.max_error, 6) +
                           (r.max_error > 0 ? " at (" + std::to_string(r.max_x) + ", " +
                                                  std::to_string(r.max_y) + ") " + r.max_channel
                                            : ""));
      row("mean / RMS error",
          format_number(r.mean_error, 6) + " / " + format_number(r.rms_error, 6));
      row("PSNR", std::isinf(r.psnr) ? "inf (identical)" : format_number(r.psnr, 5) + " dB");
      row("pixels over fail " + format_number(c.tolerances.image.fail, 3),
          std::to_string(r.pixels_over_fail) + " of " + std::to_string(r.pixels) + " (allowed " +
              format_number(c.tolerances.image.failpercent, 3) + " %)");
      row("pixels over warn " + format_number(c.tolerances.image.warn, 3),
          std::to_string(r.pixels_over_warn));
    }
    for (const auto& d : c.documents)
      row(d.file, std::string(document_status(d.status)) + ", max abs error " +
                      format_number(d.diff.max_abs_error, 6) + ", " +
                      std::to_string(d.diff.difference_count) + " difference(s)");
    body << "</table>\n</div>\n</section>\n";
  }

  json summary = {{"scenes", checks.size()}, {"failed", bad}, {"total_ms", total_ms}};
  for (const auto& [k, v] : counts) summary[k] = v;
  write_text_atomically(dir / "report.json",
                        json{{"summary", summary}, {"scenes", scenes}}.dump(2) + "\n");

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>glint golden check"
       << "</title>\n<style>" << kStyle << "</style></head><body>\n<h1>glint golden check</h1>\n"
       << "<div class=\"summary " << (bad ? "bad" : "ok") << "\"><b>"
       << (bad ? std::to_string(bad) + " of " + std::to_string(checks.size()) + " scenes failed"
               : "all " + std::to_string(checks.size()) + " scenes passed")
       << "</b> &mdash; ";
  bool first = true;
  for (const auto& [k, v] : counts) html << (first ? "" : ", ") << v << " " << k, first = false;
  html << "; total render time " << format_number(total_ms, 4)
       << " ms. Figures: report.json.</div>\n"
       << overview.str() << body.str() << "</body></html>\n";
  write_text_atomically(dir / "index.html", html.str());
}

}  // namespace glint
