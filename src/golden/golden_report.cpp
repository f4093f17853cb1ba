// The HTML + JSON golden and port reports, and their merge (see golden_report.h).
#include "glint/golden/golden_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/format_number.h"
#include "glint/core/input_file.h"
#include "glint/core/json_file.h"
#include "glint/diff/clusters.h"
#include "glint/diff/diff_report.h"
#include "glint/diff/flip_report.h"
#include "glint/golden/junit.h"
#include "glint/golden/report_part.h"
#include "glint/image/heat_map.h"
#include "glint/image/write_image.h"

namespace glint::golden {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

int severity(const std::string& s) {
  if (s == "ERROR") return 0;
  if (s == "MISSING") return 1;
  if (s == "FAIL") return 2;
  if (s == "WARN") return 3;
  return 4;
}

// Every value a page shows is escaped for where it stands: text and attribute values through
// html() (printable UTF-8, core/input_file.h, then the five entities: nothing in a value can
// open a tag, end an attribute or start a script), links through url() (a relative path with
// every byte outside [A-Za-z0-9._~/-] percent-encoded: no scheme such as "javascript:", no
// "//host"), element ids made from the scene's index, never from its name.
std::string html(const std::string& raw) {
  const std::string text = printable_text(raw, true);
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
      case '\'':
        out += "&#39;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

// printable_text line by line: the newlines of a multi-line text (the figures) kept.
std::string printable_lines(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    out += printable_text(text.substr(start, nl - start), true) + "\n";
  return out + printable_text(text.substr(start), true);
}

std::string url(const std::string& relative_path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char ch : relative_path) {
    const auto c = static_cast<unsigned char>(ch);
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    if (plain) {
      out += ch;
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  // A path is relative to the page; "/x" or "//host/x" would leave the report.
  return !out.empty() && out[0] == '/' ? "." + out : out;
}

std::string num(double v, int precision = 4) { return format_number(v, precision); }

std::string num(const json& j, int precision = 4) {
  if (j.is_number()) return num(j.get<double>(), precision);
  if (j.is_string()) return j.get<std::string>();  // "inf"; html() escapes it where shown
  return "-";
}

bool compared(const diff::DiffResult& r) {
  return r.verdict != diff::DiffResult::Verdict::kMismatch &&
         r.verdict != diff::DiffResult::Verdict::kFileError;
}

const char* document_status(DocumentCheck::Status s) {
  switch (s) {
    case DocumentCheck::Status::kPass:
      return "PASS";
    case DocumentCheck::Status::kFail:
      return "FAIL";
    case DocumentCheck::Status::kMissingGolden:
      return "NO GOLDEN";
    default:
      return "NOT PROVIDED";
  }
}

// The per-pixel error on the report's fixed logarithmic scale, as the colour map's [0, 1].
std::vector<float> log_scaled(const std::vector<float>& error) {
  std::vector<float> out(error.size());
  const double span = kReportHeatLog10Max - kReportHeatLog10Min;
  for (size_t i = 0; i < error.size(); ++i) {
    const double e = error[i];
    if (!(e > 0)) {
      out[i] = e == 0 ? 0.0f : 1.0f;  // NaN (never here) drawn at the top
      continue;
    }
    const double t = (std::log10(e) - kReportHeatLog10Min) / span;
    out[i] = float(std::clamp(t, 0.0, 1.0));
  }
  return out;
}

// A one-pixel cyan frame around the cluster's box (clipped to the image), on the heat map.
void draw_box(image::Image& heat, const diff::PixelCluster& box) {
  if (box.pixels <= 0) return;
  const int x0 = std::max(box.x0 - 1, 0), y0 = std::max(box.y0 - 1, 0);
  const int x1 = std::min(box.x1 + 1, heat.width - 1), y1 = std::min(box.y1 + 1, heat.height - 1);
  auto put = [&](int x, int y) {
    heat.at(x, y, 0) = 0, heat.at(x, y, 1) = 1, heat.at(x, y, 2) = 1;
  };
  for (int x = x0; x <= x1; ++x) put(x, y0), put(x, y1);
  for (int y = y0; y <= y1; ++y) put(x0, y), put(x1, y);
}

const char* kStyle = R"(
body { font: 14px/1.4 sans-serif; margin: 24px; color: #222; background: #fafafa; }
h1 { font-size: 20px; margin: 0 0 8px; }
.summary { padding: 10px 14px; border-radius: 6px; margin-bottom: 10px; font-size: 15px; }
.summary.ok { background: #e3f4e1; } .summary.bad { background: #fbe1e1; }
.summary.part { background: #fff4d6; }
.meta { font-family: monospace; font-size: 12px; margin-bottom: 16px; color: #444; }
.scene { background: #fff; border: 1px solid #ddd; border-left: 8px solid #888;
         border-radius: 6px; padding: 10px 14px; margin-bottom: 16px; }
.scene.PASS { border-left-color: #3a3; } .scene.WARN { border-left-color: #d90; }
.scene.FAIL, .scene.MISSING, .scene.ERROR { border-left-color: #c22; }
.scene h2 { font-size: 16px; margin: 0 0 6px; }
.badge { display: inline-block; padding: 1px 8px; border-radius: 4px; color: #fff;
         font-size: 12px; margin-right: 8px; background: #888; }
.badge.PASS { background: #3a3; } .badge.WARN { background: #d90; }
.badge.FAIL, .badge.MISSING, .badge.ERROR, .badge.INCOMPLETE { background: #c22; }
.message { font-family: monospace; color: #a11; margin: 4px 0 8px; white-space: pre-wrap; }
.bless { font-family: monospace; color: #245; margin: 4px 0 8px; }
.row { display: flex; gap: 16px; align-items: flex-start; flex-wrap: wrap; }
figure { margin: 0; text-align: center; font-size: 12px; color: #555; }
figure img { display: block; image-rendering: pixelated; border: 1px solid #ccc;
             background: #000; }
.flip { display: none; }
.flip + label { cursor: pointer; user-select: none; display: inline-block; margin-bottom: 4px;
                padding: 1px 8px; border: 1px solid #aaa; border-radius: 4px; font-size: 12px; }
.flipbox .golden { display: none; }
.flip:checked ~ .flipbox .golden { display: block; }
.flip:checked ~ .flipbox .new { display: none; }
.colourbar img { width: 256px; height: 14px; }
.ticks { display: flex; justify-content: space-between; width: 256px; font-size: 10px; }
table { border-collapse: collapse; font-size: 13px; }
td, th { padding: 1px 10px 1px 0; text-align: left; vertical-align: top; }
th { color: #555; font-weight: normal; }
table.overview { margin-bottom: 18px; background: #fff; border: 1px solid #ddd; }
table.overview td, table.overview th { padding: 2px 12px; border-bottom: 1px solid #eee; }
)";

std::string part_suffix(const json& report) {
  const json& sh = report["shard"];
  if (!report.value("sharded", false)) return "";
  return "-" + std::to_string(sh["index"].get<int>()) + "-of-" +
         std::to_string(sh["count"].get<int>());
}

// "glint: 0.1 (commit ..., Release, GCC ...); OpenEXR 3.1.5, ...<br>" for the page's meta
// block, or "" when the report does not say.
std::string glint_line(const json& report) {
  const json& g = report.contains("glint") ? report["glint"] : json(nullptr);
  if (!g.is_object()) return "";
  std::string libs;
  if (g.contains("libraries"))
    for (const auto& [name, v] : g["libraries"].items())
      libs += (libs.empty() ? "" : ", ") + name + " " + (v.is_string() ? v.get<std::string>() : "");
  return "glint: " +
         html(g.value("version", std::string("?")) + " (commit " +
              g.value("commit", std::string("?")) + ", " + g.value("build", std::string("?")) +
              ", " + g.value("compiler", std::string("?")) + "); " + libs) +
         "<br>";
}

// The overview's two FLIP cells of a scene ("-" where FLIP was not computed).
std::string flip_cells(const json& scene) {
  const json& f = scene.contains("flip") ? scene["flip"] : json(nullptr);
  if (!f.is_object() || !f.value("computed", false)) return "<td>-</td><td>-</td>";
  return "<td>" + html(num(f["mean"], 4)) + "</td><td>" + html(num(f["p95"], 4)) + "</td>";
}

// A scene's FLIP rows: how it was computed, then the figures.
template <typename Row>
void flip_rows(const json& scene, Row&& row) {
  const json& f = scene.contains("flip") ? scene["flip"] : json(nullptr);
  if (!f.is_object()) return;
  std::string how = f.value("mode", std::string()) + ", " + num(f["ppd"]) + " ppd";
  if (f.contains("exposures")) {
    const json& e = f["exposures"];
    how += ", exposures " + num(e["start"]) + " to " + num(e["stop"]) + " in " +
           std::to_string(e["count"].get<int>()) + " (" +
           (e.value("automatic", true) ? "automatic" : "given") +
           (e.value("note", std::string()).empty() ? "" : "; " + e["note"].get<std::string>()) +
           ")";
  }
  row("FLIP", how);
  if (!f.value("computed", false)) {
    row("FLIP not computed", f.value("reason", std::string()));
    return;
  }
  row("FLIP mean / weighted median", num(f["mean"], 6) + " / " + num(f["weighted_median"], 6));
  row("FLIP p95 / p99 / max",
      num(f["p95"], 6) + " / " + num(f["p99"], 6) + " / " + num(f["max"], 6));
  const json& t = f["thresholds"];
  if (!t["mean"].is_null() || !t["p95"].is_null())
    row("FLIP gates", "mean " + num(t["mean"], 6) + ", p95 " + num(t["p95"], 6));
}

// The page of a report document; image paths in it are relative to the page's folder.
std::string render_html(const json& report, const std::vector<std::string>& problems) {
  const json& summary = report["summary"];
  const int total = summary["scenes"].get<int>(), bad = summary["failed"].get<int>();
  const bool partial = report.value("sharded", false) && !report.value("merged", false);
  const bool incomplete = !problems.empty();
  std::ostringstream page, overview, body;
  const std::string tool = report.value("tool", "glint golden check");
  page << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html(tool)
       << "</title>\n<style>" << kStyle << "</style></head><body>\n<h1>" << html(tool) << "</h1>\n";
  std::string verdict;
  if (incomplete)
    verdict = "INCOMPLETE: " + std::to_string(bad) + " of " + std::to_string(total) +
              " scenes present failed, and the run is not whole";
  else if (bad)
    verdict = std::to_string(bad) + " of " + std::to_string(total) + " scenes failed";
  else
    verdict = "all " + std::to_string(total) + " scenes passed";
  if (partial)
    verdict = "shard " + std::to_string(report["shard"]["index"].get<int>()) + " of " +
              std::to_string(report["shard"]["count"].get<int>()) + " only: " + verdict +
              " (join the shards with `glint report merge`)";
  page << "<div class=\"summary "
       << (bad || incomplete ? "bad"
           : partial         ? "part"
                             : "ok")
       << "\"><b>" << html(verdict) << "</b> &mdash; ";
  bool first = true;
  for (auto it = summary.begin(); it != summary.end(); ++it) {
    if (it.key() == "scenes" || it.key() == "failed" || it.key() == "total_ms") continue;
    page << (first ? "" : ", ") << it.value().get<int>() << " " << html(it.key());
    first = false;
  }
  if (tool != "glint port check")
    page << "; total render time " << num(summary["total_ms"]) << " ms";
  page << ". Figures: report" << part_suffix(report) << ".json.</div>\n";
  for (const auto& p : problems) page << "<div class=\"message\">" << html(p) << "</div>\n";
  page << "<div class=\"meta\">" << glint_line(report)
       << "command: " << html(report.value("command", ""))
       << "<br>commit: " << html(report.value("commit", "unknown"))
       << "<br>manifest: " << html(report.value("manifest", ""))
       << "<br>golden: " << html(report.value("golden", ""));
  if (!report.value("candidate", "").empty())
    page << "<br>candidate: " << html(report.value("candidate", ""));
  page << "<br>shard: "
       << (report.value("merged", false)
               ? "merged from " + std::to_string(report.value("parts", 0)) + " part(s)"
               : std::to_string(report["shard"]["index"].get<int>()) + "/" +
                     std::to_string(report["shard"]["count"].get<int>()))
       << "<br>heat maps: log10 of the per-pixel max-channel error, "
       << "<span class=\"colourbar\"><img src=\"" << url(report.value("colour_bar", ""))
       << "\" alt=\"colour bar\"></span> 1e-7 (black) .. 1 (top), the same scale for every "
       << "scene; the largest failing cluster boxed in cyan</div>\n";

  // A port check renders nothing: no time column there. The reason column says in a word
  // what failed or warned (SceneCheck::reasons), so the table alone tells a count from a
  // cluster, a coverage, a JSON field or a missing file.
  const bool timed = tool != "glint port check";
  overview << "<table class=\"overview\"><tr><th>scene</th><th>status</th><th>reason</th>"
           << (timed ? "<th>render ms</th>" : "")
           << "<th>max error</th><th>mean error</th><th>pixels over fail</th>"
           << "<th>largest cluster</th>"
           << "<th>FLIP mean</th><th>FLIP p95</th></tr>\n";
  int index = 0;
  for (const auto& s : report["scenes"]) {
    const std::string name = s["name"], st = html(s["status"]);
    const std::string anchor = "scene-" + std::to_string(index++);
    const json& im = s["image"];
    const bool fig = im.is_object() && im.contains("max_error");
    std::string reasons;
    if (s.contains("reasons"))
      for (const auto& r : s["reasons"])
        reasons += (reasons.empty() ? "" : ", ") + r.get<std::string>();
    overview << "<tr><td><a href=\"#" << anchor << "\">" << html(name)
             << "</a></td><td><span class=\"badge " << st << "\">" << st << "</span></td><td>"
             << (reasons.empty() ? "-" : html(reasons)) << "</td><td>";
    if (timed)
      overview << num(s["prepare_ms"].get<double>() + s["frame_ms"].get<double>()) << "</td><td>";
    overview << (fig ? num(im["max_error"], 6) : "-") << "</td><td>"
             << (fig ? num(im["mean_error"], 6) : "-") << "</td><td>"
             << (fig ? std::to_string(im["pixels_over"]["fail"].get<int64_t>()) : "-")
             << "</td><td>"
             << (s["structure"].is_object()
                     ? std::to_string(s["structure"]["largest_cluster"]["pixels"].get<int64_t>())
                     : "-")
             << "</td>" << flip_cells(s) << "</tr>\n";

    const json& files = s["files"];
    body << "<section class=\"scene " << st << "\" id=\"" << anchor
         << "\">\n<h2><span class=\"badge " << st << "\">" << st << "</span>" << html(name)
         << "</h2>\n";
    if (!s["message"].get<std::string>().empty())
      body << "<div class=\"message\">" << html(s["message"]) << "</div>\n";
    if (s.contains("bless") && st != "PASS")
      body << "<div class=\"bless\">if the new image is right (glint changed on purpose): "
           << html(s["bless"]) << "</div>\n";
    body << "<div class=\"row\">\n";
    const std::string id = "flip-" + anchor;
    if (files.contains("new_png") || files.contains("golden_png")) {
      body << "<div><input type=\"checkbox\" class=\"flip\" id=\"" << html(id) << "\"><label for=\""
           << html(id) << "\">flip new / golden</label><div class=\"flipbox\">";
      if (files.contains("new_png"))
        body << "<figure class=\"new\"><img src=\"" << url(files["new_png"]) << "\" alt=\"new\">new"
             << (files.contains("new_exr") ? " (<a href=\"" + url(files["new_exr"]) + "\">EXR</a>)"
                                           : "")
             << "</figure>";
      if (files.contains("golden_png"))
        body << "<figure class=\"golden\"><img src=\"" << url(files["golden_png"])
             << "\" alt=\"golden\">golden</figure>";
      body << "</div></div>\n";
    }
    if (files.contains("heat_png"))
      body << "<figure><img src=\"" << url(files["heat_png"])
           << "\" alt=\"heat map\">error, log10 scale 1e-7 .. 1<div class=\"colourbar\"><img src=\""
           << url(report.value("colour_bar", ""))
           << "\" alt=\"\"></div><div class=\"ticks\"><span>1e-7</span><span>1e-5</span>"
           << "<span>1e-3</span><span>1e-1</span><span>1</span></div></figure>\n";
    if (files.contains("flip_png"))
      body << "<figure><img src=\"" << url(files["flip_png"])
           << "\" alt=\"FLIP error map\">FLIP error (magma, 0 .. 1, colour bar under "
           << "it)</figure>\n";
    body << "<table>\n";
    auto row = [&](const std::string& k, const std::string& v) {
      body << "<tr><th>" << html(k) << "</th><td>" << html(v) << "</td></tr>\n";
    };
    if (timed)
      row("render time", num(s["prepare_ms"].get<double>() + s["frame_ms"].get<double>()) +
                             " ms (prepare " + num(s["prepare_ms"]) + ", frame " +
                             num(s["frame_ms"]) + ")");
    if (fig) {
      const json& t = s["tolerances"]["image"];
      row("size",
          std::to_string(im["width"].get<int>()) + " x " + std::to_string(im["height"].get<int>()));
      row("max error",
          num(im["max_error"], 6) + (im["max"]["x"].get<int>() >= 0
                                         ? " at (" + std::to_string(im["max"]["x"].get<int>()) +
                                               ", " + std::to_string(im["max"]["y"].get<int>()) +
                                               ") " + im["max"]["channel"].get<std::string>()
                                         : ""));
      row("mean / RMS error", num(im["mean_error"], 6) + " / " + num(im["rms_error"], 6));
      row("pixels over fail " + num(t["fail"], 3),
          std::to_string(im["pixels_over"]["fail"].get<int64_t>()) + " of " +
              std::to_string(im["pixels"].get<int64_t>()) + " (allowed " +
              num(t["failpercent"], 3) + " %)");
      row("pixels over warn " + num(t["warn"], 3),
          std::to_string(im["pixels_over"]["warn"].get<int64_t>()));
      for (const auto& ch : s["channels"])
        row("channel " + ch["channel"].get<std::string>(),
            "max " + num(ch["max_error"], 6) + ", mean " + num(ch["mean_error"], 6));
    }
    if (s["structure"].is_object()) {
      const json& c = s["structure"]["largest_cluster"];
      row("largest failing cluster",
          std::to_string(c["pixels"].get<int64_t>()) + " px" +
              (c["pixels"].get<int64_t>() > 0 ? " in (" + std::to_string(c["x0"].get<int>()) +
                                                    ", " + std::to_string(c["y0"].get<int>()) +
                                                    ")-(" + std::to_string(c["x1"].get<int>()) +
                                                    ", " + std::to_string(c["y1"].get<int>()) + ")"
                                              : "") +
              " (allowed " + num(s["tolerances"]["structure"]["max_cluster"]) + ")");
      row("highlight coverage",
          std::to_string(s["structure"]["highlight_over"].get<int64_t>()) + " of " +
              std::to_string(s["structure"]["highlight_pixels"].get<int64_t>()) + " px over " +
              num(s["tolerances"]["structure"]["highlight_fail"]));
    }
    flip_rows(s, row);
    for (const auto& d : s["documents"])
      row(d["file"], d["status"].get<std::string>() + ", max abs error " +
                         num(d["max_abs_error"], 6) + ", " +
                         std::to_string(d["difference_count"].get<int64_t>()) + " difference(s)");
    if (!s["not_provided"].empty()) {
      std::string list;
      for (const auto& f : s["not_provided"])
        list += (list.empty() ? "" : ", ") + f.get<std::string>();
      row("not provided", list);
    }
    if (!s["stages"].empty()) {  // where each file's numbers come from (port checks)
      std::string list;
      for (const auto& st : s["stages"])
        list +=
            (list.empty() ? "" : "; ") + st[0].get<std::string>() + " " + st[1].get<std::string>();
      row("stages", list);
    }
    body << "</table>\n</div>\n</section>\n";
  }
  overview << "</table>\n";
  page << overview.str() << body.str() << "</body></html>\n";
  return page.str();
}

json summary_of(const json& scenes) {
  std::map<std::string, int> counts;
  double total_ms = 0;
  int bad = 0;
  for (const auto& s : scenes) {
    const std::string st = s["status"];
    ++counts[st];
    total_ms += s["prepare_ms"].get<double>() + s["frame_ms"].get<double>();
    bad += st != "PASS" && st != "WARN";
  }
  json summary = {{"scenes", scenes.size()}, {"failed", bad}, {"total_ms", total_ms}};
  for (const auto& [k, v] : counts) summary[k] = v;
  return summary;
}

void sort_scenes(json& scenes) {
  std::vector<json> v(scenes.begin(), scenes.end());
  std::stable_sort(v.begin(), v.end(), [](const json& a, const json& b) {
    const int sa = severity(a["status"]), sb = severity(b["status"]);
    if (sa != sb) return sa < sb;
    return a["name"].get<std::string>() < b["name"].get<std::string>();
  });
  scenes = json(v);
}

void write_colour_bar(const fs::path& path) {
  std::vector<float> ramp(256 * 14);
  for (int y = 0; y < 14; ++y)
    for (int x = 0; x < 256; ++x) ramp[size_t(y) * 256 + size_t(x)] = float(x) / 255.0f;
  image::write_png(path, image::heat_map(ramp, 256, 14, 1.0), image::PngEncoding::kDisplay);
}

}  // namespace

void stage_golden_report(OutputTransaction& outputs, const fs::path& dir,
                         std::vector<SceneCheck> checks, const ReportContext& context) {
  outputs.stage(dir / "colour_bar.png", [&](const fs::path& temp) { write_colour_bar(temp); });
  json scenes = json::array();
  for (const auto& c : checks) {
    // The name as every output shows it (valid UTF-8, no control character), and the
    // folder of its images, which no name can lead out of the report (report_part.h).
    const std::string name = printable_text(c.name);
    const std::string folder = report_folder(name);
    json files = json::object();
    if (!c.golden_file.empty()) files["golden"] = printable_text(c.golden_file, true);
    if (!c.new_file.empty()) files["new"] = printable_text(c.new_file, true);
    if (c.rendered.width > 0) {
      outputs.stage(dir / folder / "new.exr",
                    [&](const fs::path& temp) { image::write_exr(temp, c.rendered); });
      outputs.stage(dir / folder / "new.png",
                    [&](const fs::path& temp) { image::write_png(temp, c.rendered); });
      files["new_exr"] = folder + "/new.exr", files["new_png"] = folder + "/new.png";
    }
    if (c.golden.width > 0) {
      outputs.stage(dir / folder / "golden.png",
                    [&](const fs::path& temp) { image::write_png(temp, c.golden); });
      files["golden_png"] = folder + "/golden.png";
    }
    json channels = json::array();
    if (compared(c.image)) {
      image::Image heat =
          image::heat_map(log_scaled(c.image.pixel_error), c.image.width, c.image.height, 1.0);
      if (c.structure_checked) draw_box(heat, c.clusters.largest);
      outputs.stage(dir / folder / "heat.png", [&](const fs::path& temp) {
        image::write_png(temp, heat, image::PngEncoding::kDisplay);
      });
      files["heat_png"] = folder + "/heat.png";
      for (const auto& s : diff::channel_stats(c.golden, c.rendered, c.image.channels))
        channels.push_back({{"channel", printable_text(s.channel, true)},
                            {"mean_error", s.mean_error},
                            {"max_error", s.max_error},
                            {"max", {{"x", s.max_x}, {"y", s.max_y}}},
                            {"nonfinite", s.nonfinite}});
    }
    json docs = json::array();
    for (const auto& d : c.documents) {
      json differences = json::array();
      for (const auto& line : d.diff.differences) differences.push_back(printable_text(line, true));
      docs.push_back(
          {{"file", printable_text(d.file, true)},
           {"status", document_status(d.status)},
           {"difference_count", d.diff.difference_count},
           {"differences", differences},
           {"max_abs_error", d.diff.max_abs_error},
           {"max_rel_error", d.diff.max_rel_error},
           {"max_abs_pointer", printable_text(d.diff.max_abs_pointer, true)},
           {"max_tolerance_used", d.diff.max_tolerance_used},
           {"max_tolerance_pointer", printable_text(d.diff.max_tolerance_pointer, true)}});
    }
    json image = compared(c.image) || c.image.verdict == diff::DiffResult::Verdict::kMismatch
                     ? json::parse(diff::to_json(c.image, c.tolerances.image))
                     : json(nullptr);
    json flip = nullptr;
    if (c.flip_checked) {
      flip = diff::flip::to_json(c.flip, {c.tolerances.flip.fail_mean, c.tolerances.flip.fail_p95});
      if (c.flip.computed) {
        outputs.stage(dir / folder / "flip.png", [&](const fs::path& temp) {
          image::write_png(temp, diff::flip::heat_map(c.flip), image::PngEncoding::kDisplay);
        });
        files["flip_png"] = folder + "/flip.png";
      }
    }
    json structure = nullptr;
    if (c.structure_checked) {
      const diff::PixelCluster& b = c.clusters.largest;
      structure = {{"components", c.clusters.components},
                   {"failing_pixels", c.clusters.set_pixels},
                   {"largest_cluster",
                    {{"pixels", b.pixels}, {"x0", b.x0}, {"y0", b.y0}, {"x1", b.x1}, {"y1", b.y1}}},
                   {"highlight_pixels", c.highlight_pixels},
                   {"highlight_over", c.highlight_over}};
    }
    json not_provided = json::array();
    for (const auto& f : c.not_provided) not_provided.push_back(printable_text(f, true));
    json stages = json::array();  // [file, where its numbers come from]
    for (const auto& [f, source] : c.stages)
      stages.push_back({printable_text(f, true), printable_text(source, true)});
    json reasons = json::array();
    for (const auto& r : c.reasons) reasons.push_back(printable_text(r, true));
    json scene = {{"name", name},
                  {"status", status_name(c.status)},
                  {"message", printable_text(c.message, true)},
                  {"reasons", reasons},
                  {"prepare_ms", c.prepare_ms},
                  {"frame_ms", c.frame_ms},
                  {"image", image},
                  {"channels", channels},
                  {"structure", structure},
                  {"flip", flip},
                  {"documents", docs},
                  {"not_provided", not_provided},
                  {"stages", stages},
                  {"figures", printable_lines(scene_figures(c))},
                  {"tolerances", to_json(c.tolerances)},
                  {"files", files}};
    if (context.bless_hint) scene["bless"] = "glint golden update --only " + name;
    scenes.push_back(scene);
  }
  sort_scenes(scenes);
  json selection = json::array();
  for (const auto& n : context.run.selection) selection.push_back(printable_text(n));
  json report = {{"version", kReportVersion},
                 {"tool", context.tool},
                 {"glint", context.glint},
                 {"command", printable_text(context.command, true)},
                 {"commit", printable_text(context.commit, true)},
                 {"manifest", printable_text(context.manifest, true)},
                 {"golden", printable_text(context.golden, true)},
                 {"candidate", printable_text(context.candidate, true)},
                 {"run",
                  {{"commit", printable_text(context.run.commit, true)},
                   {"golden_digest", context.run.golden_digest},
                   {"manifest_digest", context.run.manifest_digest},
                   {"candidate", printable_text(context.run.candidate, true)},
                   {"selection", selection}}},
                 {"shard", {{"index", context.shard.index}, {"count", context.shard.count}}},
                 {"sharded", context.sharded},
                 {"selected", context.selected},
                 {"colour_bar", "colour_bar.png"},
                 {"summary", summary_of(scenes)},
                 {"scenes", scenes}};
  const std::string part = part_suffix(report);
  outputs.stage_text(dir / ("report" + part + ".json"), report.dump(2) + "\n");
  outputs.stage_text(dir / ("index" + part + ".html"), render_html(report, {}));
}

void write_golden_report(const fs::path& dir, std::vector<SceneCheck> checks,
                         const ReportContext& context) {
  OutputTransaction outputs;
  stage_golden_report(outputs, dir, std::move(checks), context);
  outputs.commit();
}

namespace {

// What differs between two parts' run identities, in words ("" when they are one run's).
std::string identity_difference(const RunIdentity& a, const RunIdentity& b) {
  if (a.commit != b.commit) return "commit " + a.commit + ", not " + b.commit;
  if (a.golden_digest != b.golden_digest)
    return "golden tree " + a.golden_digest + ", not " + b.golden_digest;
  if (a.manifest_digest != b.manifest_digest)
    return "manifest " + a.manifest_digest + ", not " + b.manifest_digest;
  if (a.candidate != b.candidate) return "candidate " + a.candidate + ", not " + b.candidate;
  if (a.selection != b.selection)
    return "a selection of " + std::to_string(a.selection.size()) + " scenes, not the same " +
           std::to_string(b.selection.size());
  return "";
}

}  // namespace

MergeResult merge_reports(const std::vector<fs::path>& dirs, const fs::path& out) {
  std::vector<ReportPart> parts;
  for (const auto& dir : dirs) {
    if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "no such report folder");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      std::error_code ec;
      if (is_glint_temporary(e.path()) || e.path().extension() != ".json") continue;
      // An unsharded report.json is a whole run: merging it with parts is a mistake the
      // checks below report (its shard count is 1). The merged report in OUT is not a part.
      const bool part =
          n.rfind("report-", 0) == 0 ||
          (n == "report.json" && fs::weakly_canonical(dir, ec) != fs::weakly_canonical(out, ec));
      if (part) files.push_back(e.path());  // read_report_part refuses what is not a file
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) parts.push_back(read_report_part(f));
  }
  if (parts.empty()) {
    std::string list;
    for (const auto& d : dirs) list += (list.empty() ? "" : " ") + d.string();
    throw InputError(list, "", "no report-K-of-N.json part found");
  }

  // Only the N parts of one run, each once, make a whole report: the same tool, the same
  // run identity (run_identity.h) and the same shard count in every part.
  MergeResult r;
  const ReportPart& first = parts.front();
  const int count = first.shard_count;
  std::set<int> seen;
  std::set<std::string> names;
  json scenes = json::array();
  for (const ReportPart& p : parts) {
    const std::string file = printable_text(p.file.string(), true);
    if (p.tool != first.tool)
      r.problems.push_back(file + ": a part of " + p.tool + ", not " + first.tool);
    if (const std::string d = identity_difference(p.run, first.run); !d.empty())
      r.problems.push_back(file + ": a part of another run (" + printable_text(d, true) + " like " +
                           printable_text(first.file.string(), true) + ")");
    if (p.shard_count != count)
      r.problems.push_back(file + ": shard count " + std::to_string(p.shard_count) + ", not " +
                           std::to_string(count) + " like " +
                           printable_text(first.file.string(), true));
    if (!seen.insert(p.shard_index).second)
      r.problems.push_back(file + ": shard " + std::to_string(p.shard_index) + " given twice");
    const fs::path dir = p.file.parent_path();
    for (json s : p.document["scenes"]) {
      if (!names.insert(s["name"].get<std::string>()).second)
        r.problems.push_back(file + ": scene " + s["name"].get<std::string>() + " is in two parts");
      for (auto& [key, value] : s["files"].items())
        if (key != "golden" && key != "new")
          value = fs::proximate(fs::absolute(dir / value.get<std::string>()), fs::absolute(out))
                      .generic_string();
      scenes.push_back(s);
    }
  }
  for (int k = 1; k <= count; ++k)
    if (!seen.count(k))
      r.problems.push_back("shard " + std::to_string(k) + " of " + std::to_string(count) +
                           " is missing: its scenes were not checked");
  if (r.problems.empty() && scenes.size() != first.run.selection.size())
    r.problems.push_back(std::to_string(scenes.size()) + " scenes in the parts, but the run " +
                         "selected " + std::to_string(first.run.selection.size()));
  sort_scenes(scenes);
  json report = first.document;
  report["scenes"] = scenes;
  report["summary"] = summary_of(scenes);
  report["merged"] = true;
  report["parts"] = parts.size();
  report["problems"] = r.problems;
  report["complete"] = r.problems.empty();
  report["colour_bar"] = "colour_bar.png";
  report["sharded"] = false;
  std::string commands;
  for (const ReportPart& p : parts)
    commands += (commands.empty() ? "" : " | ") + p.document["command"].get<std::string>();
  report["command"] = commands;
  r.passed = r.problems.empty() && report["summary"]["failed"].get<int>() == 0;
  OutputTransaction outputs;
  outputs.stage(out / "colour_bar.png", [&](const fs::path& temp) { write_colour_bar(temp); });
  outputs.stage_text(out / "report.json", report.dump(2) + "\n");
  outputs.stage_text(out / "index.html", render_html(report, r.problems));
  outputs.commit();
  r.report = std::move(report);
  return r;
}

}  // namespace glint::golden
