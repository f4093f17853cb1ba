// Reading and checking a report part (see report_part.h).
#include "glint/golden/report_part.h"

#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "glint/core/json_file.h"

namespace glint::golden {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The largest values a part may carry: far beyond any real run, low enough that no sum or
// product of them overflows.
constexpr int64_t kMaxCount = int64_t(1) << 40;  // pixels, differences, components
constexpr int64_t kMaxScenes = 100000;
constexpr int64_t kMaxCoordinate = int64_t(1) << 20;
constexpr double kMaxMs = 1e12;
constexpr std::size_t kMaxText = std::size_t(1) << 20;  // one string

// A name as the writer shows it: 1 to 1024 bytes of printable text (core/input_file.h).
bool is_shown_name(const std::string& name) {
  return !name.empty() && name.size() <= 1024 && printable_text(name, true) == name;
}

const std::set<std::string> kStatuses = {"PASS", "WARN", "FAIL", "MISSING", "ERROR"};
const std::set<std::string> kTools = {"glint golden check", "glint port check"};

// A checker over one part: each accessor requires its key (unless said optional), checks the
// type and range, and throws InputError(file, pointer, reason) otherwise.
class Check {
 public:
  explicit Check(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& at, const std::string& why) const {
    throw InputError(file_, at.empty() ? "/" : at, why);
  }

  const json& object(const json& j, const std::string& at, const std::set<std::string>& required,
                     const std::set<std::string>& optional = {}, bool open = false) const {
    if (!j.is_object()) fail(at, "expected an object");
    for (const auto& k : required)
      if (!j.contains(k)) fail(at + "/" + k, "missing");
    if (!open)
      for (auto it = j.begin(); it != j.end(); ++it)
        if (!required.count(it.key()) && !optional.count(it.key()))
          fail(at + "/" + quote_for_message(it.key()), "unknown key");
    return j;
  }

  int64_t integer(const json& j, const std::string& at, int64_t lo, int64_t hi) const {
    if (!j.is_number_integer()) fail(at, "expected an integer");
    if (j.is_number_unsigned() && j.get<uint64_t>() > uint64_t(INT64_MAX))
      fail(at, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    const int64_t v = j.get<int64_t>();
    if (v < lo || v > hi)
      fail(at, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "], got " + std::to_string(v));
    return v;
  }

  // A finite number in [lo, hi]; with `null_ok`, null too (JSON's spelling of inf and NaN,
  // which diff_report.h writes for an infinite PSNR or a non-finite error).
  void number(const json& j, const std::string& at, double lo, double hi,
              bool null_ok = false) const {
    if (null_ok && j.is_null()) return;
    if (!j.is_number()) fail(at, null_ok ? "expected a number or null" : "expected a number");
    const double v = j.get<double>();
    if (!(std::isfinite(v) && v >= lo && v <= hi))
      fail(at, "must be a finite number in [" + json(lo).dump() + ", " + json(hi).dump() + "]");
  }

  // A threshold as the manifest writes it: a number >= 0 or "inf".
  void threshold(const json& j, const std::string& at, double lo = 0) const {
    if (j.is_string() && j.get<std::string>() == "inf") return;
    if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() < lo)
      fail(at, "expected a number >= " + json(lo).dump() + " or \"inf\"");
  }

  const std::string& string(const json& j, const std::string& at) const {
    if (!j.is_string()) fail(at, "expected a string");
    const std::string& s = j.get_ref<const std::string&>();
    if (s.size() > kMaxText) fail(at, "a string of more than 1 MiB");
    return s;
  }

  bool boolean(const json& j, const std::string& at) const {
    if (!j.is_boolean()) fail(at, "expected true or false");
    return j.get<bool>();
  }

  std::string choice(const json& j, const std::string& at,
                     const std::set<std::string>& options) const {
    const std::string& s = string(j, at);
    if (!options.count(s)) {
      std::string list;
      for (const auto& o : options) list += (list.empty() ? "" : ", ") + o;
      fail(at, "\"" + quote_for_message(s) + "\" is not one of " + list);
    }
    return s;
  }

  std::vector<std::string> strings(const json& j, const std::string& at, std::size_t max) const {
    if (!j.is_array()) fail(at, "expected an array of strings");
    if (j.size() > max) fail(at, "more than " + std::to_string(max) + " entries");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < j.size(); ++i)
      out.push_back(string(j[i], at + "/" + std::to_string(i)));
    return out;
  }

  void tolerances(const json& t, const std::string& at) const {
    // "flip" (the manifest's FLIP entry) is not shown: its type only.
    object(t, at, {"image", "json"}, {"structure", "flip"});
    if (t.contains("flip")) object(t["flip"], at + "/flip", {}, {}, true);
    const json& im = object(t["image"], at + "/image",
                            {"fail", "failrel", "failpercent", "hardfail", "warn", "warnrel",
                             "warnpercent", "hardwarn", "channels", "allow_nonfinite"});
    for (const char* k : {"fail", "failrel", "failpercent", "hardfail", "warn", "warnrel",
                          "warnpercent", "hardwarn"})
      threshold(im[k], at + "/image/" + k);
    strings(im["channels"], at + "/image/channels", 64);
    boolean(im["allow_nonfinite"], at + "/image/allow_nonfinite");
    const json& js = object(t["json"], at + "/json", {"abs", "rel", "fields", "ignore"}, {"warn"});
    if (js.contains("warn")) number(js["warn"], at + "/json/warn", 0, 1e308);
    threshold(js["abs"], at + "/json/abs");
    threshold(js["rel"], at + "/json/rel");
    object(js["fields"], at + "/json/fields", {}, {}, true);
    if (js["fields"].size() > 1000) fail(at + "/json/fields", "more than 1000 entries");
    for (auto it = js["fields"].begin(); it != js["fields"].end(); ++it) {
      const std::string f = at + "/json/fields/" + quote_for_message(it.key());
      object(it.value(), f, {"abs", "rel"});
      threshold(it.value()["abs"], f + "/abs");
      threshold(it.value()["rel"], f + "/rel");
    }
    strings(js["ignore"], at + "/json/ignore", 1000);
    if (t.contains("structure")) {
      const json& st = object(t["structure"], at + "/structure",
                              {"max_cluster", "highlight_fail", "highlight_failpercent"},
                              {"warn_cluster", "highlight_warnpercent", "position"});
      if (st.contains("position")) number(st["position"], at + "/structure/position", 0, 1);
      if (st.contains("warn_cluster"))
        integer(st["warn_cluster"], at + "/structure/warn_cluster", 0, kMaxCount);
      if (st.contains("highlight_warnpercent"))
        number(st["highlight_warnpercent"], at + "/structure/highlight_warnpercent", 0, 100);
      integer(st["max_cluster"], at + "/structure/max_cluster", 0, kMaxCount);
      number(st["highlight_fail"], at + "/structure/highlight_fail", -1, 1e300);
      number(st["highlight_failpercent"], at + "/structure/highlight_failpercent", 0, 100);
    }
  }

  // glint diff's result (diff_report.h's to_json): what the page shows is checked, the rest
  // of the diff module's fields pass through and are never shown.
  void image(const json& im, const std::string& at) const {
    if (im.is_null()) return;
    object(im, at, {"verdict", "exit_code", "reason"}, {}, true);
    choice(im["verdict"], at + "/verdict", {"PASS", "WARN", "FAIL", "MISMATCH", "FILE ERROR"});
    integer(im["exit_code"], at + "/exit_code", 0, 255);
    string(im["reason"], at + "/reason");
    if (!im.contains("max_error")) return;
    for (const char* k :
         {"width", "height", "mean_error", "rms_error", "max", "pixels", "pixels_over", "channels"})
      if (!im.contains(k)) fail(at + "/" + k, "missing");
    integer(im["width"], at + "/width", 1, kMaxCoordinate);
    integer(im["height"], at + "/height", 1, kMaxCoordinate);
    for (const char* k : {"max_error", "mean_error", "rms_error"})
      number(im[k], at + "/" + k, 0, 1e308, true);
    const json& mx = object(im["max"], at + "/max", {"x", "y", "channel"}, {}, true);
    integer(mx["x"], at + "/max/x", -1, kMaxCoordinate);
    integer(mx["y"], at + "/max/y", -1, kMaxCoordinate);
    string(mx["channel"], at + "/max/channel");
    integer(im["pixels"], at + "/pixels", 0, kMaxCount);
    const json& over = object(im["pixels_over"], at + "/pixels_over", {"fail", "warn"}, {}, true);
    integer(over["fail"], at + "/pixels_over/fail", 0, kMaxCount);
    integer(over["warn"], at + "/pixels_over/warn", 0, kMaxCount);
    strings(im["channels"], at + "/channels", 1024);
  }

  // FLIP's figures (diff/flip_report.h's to_json), or null where the manifest does not
  // enable it: every field the page shows.
  void flip(const json& f, const std::string& at) const {
    if (f.is_null()) return;
    object(
        f, at, {"metric", "mode", "ppd", "computed", "reason", "thresholds"},
        {"exposures", "width", "height", "mean", "weighted_median", "p95", "p99", "max", "max_at"});
    choice(f["metric"], at + "/metric", {"flip"});
    string(f["mode"], at + "/mode");
    number(f["ppd"], at + "/ppd", 0, 1e6);
    const bool computed = boolean(f["computed"], at + "/computed");
    string(f["reason"], at + "/reason");
    const json& t = object(f["thresholds"], at + "/thresholds", {"mean", "p95"});
    number(t["mean"], at + "/thresholds/mean", 0, 1, true);
    number(t["p95"], at + "/thresholds/p95", 0, 1, true);
    if (f.contains("exposures")) {
      const std::string e = at + "/exposures";
      const json& x =
          object(f["exposures"], e, {"start", "stop", "count", "automatic", "note"}, {"values"});
      number(x["start"], e + "/start", -1e3, 1e3);
      number(x["stop"], e + "/stop", -1e3, 1e3);
      integer(x["count"], e + "/count", 0, 1000);
      boolean(x["automatic"], e + "/automatic");
      string(x["note"], e + "/note");
      if (x.contains("values")) {
        if (!x["values"].is_array() || x["values"].size() > 1000)
          fail(e + "/values", "expected an array of at most 1000 numbers");
        for (std::size_t i = 0; i < x["values"].size(); ++i)
          number(x["values"][i], e + "/values/" + std::to_string(i), -1e3, 1e3);
      }
    }
    if (!computed) return;
    for (const char* k :
         {"width", "height", "mean", "weighted_median", "p95", "p99", "max", "max_at"})
      if (!f.contains(k)) fail(at + "/" + k, "missing, though FLIP was computed");
    integer(f["width"], at + "/width", 1, kMaxCoordinate);
    integer(f["height"], at + "/height", 1, kMaxCoordinate);
    for (const char* k : {"mean", "weighted_median", "p95", "p99", "max"})
      number(f[k], at + "/" + k, 0, 1);
    const json& m = object(f["max_at"], at + "/max_at", {"x", "y"});
    integer(m["x"], at + "/max_at/x", -1, kMaxCoordinate);
    integer(m["y"], at + "/max_at/y", -1, kMaxCoordinate);
  }

  void scene(const json& s, const std::string& at, bool golden) const {
    object(s, at,
           {"name", "status", "message", "reasons", "prepare_ms", "frame_ms", "image", "channels",
            "structure", "flip", "documents", "not_provided", "stages", "figures", "tolerances",
            "files"},
           {"bless"});
    const std::string& name = string(s["name"], at + "/name");
    if (!is_shown_name(name))
      fail(at + "/name", "not a scene name as glint writes one (1 to 1024 printable bytes)");
    choice(s["status"], at + "/status", kStatuses);
    string(s["message"], at + "/message");
    strings(s["reasons"], at + "/reasons", 64);
    flip(s["flip"], at + "/flip");
    number(s["prepare_ms"], at + "/prepare_ms", 0, kMaxMs);
    number(s["frame_ms"], at + "/frame_ms", 0, kMaxMs);
    image(s["image"], at + "/image");
    if (!s["channels"].is_array()) fail(at + "/channels", "expected an array");
    if (s["channels"].size() > 1024) fail(at + "/channels", "more than 1024 entries");
    for (std::size_t i = 0; i < s["channels"].size(); ++i) {
      const std::string c = at + "/channels/" + std::to_string(i);
      const json& ch =
          object(s["channels"][i], c, {"channel", "mean_error", "max_error", "max", "nonfinite"});
      string(ch["channel"], c + "/channel");
      number(ch["mean_error"], c + "/mean_error", 0, 1e308, true);
      number(ch["max_error"], c + "/max_error", 0, 1e308, true);
      const json& mx = object(ch["max"], c + "/max", {"x", "y"});
      integer(mx["x"], c + "/max/x", -1, kMaxCoordinate);
      integer(mx["y"], c + "/max/y", -1, kMaxCoordinate);
      integer(ch["nonfinite"], c + "/nonfinite", 0, kMaxCount);
    }
    if (!s["structure"].is_null()) {
      const std::string c = at + "/structure";
      const json& st = object(s["structure"], c,
                              {"components", "failing_pixels", "largest_cluster",
                               "highlight_pixels", "highlight_over"});
      for (const char* k : {"components", "failing_pixels", "highlight_pixels", "highlight_over"})
        integer(st[k], c + "/" + k, 0, kMaxCount);
      const json& b =
          object(st["largest_cluster"], c + "/largest_cluster", {"pixels", "x0", "y0", "x1", "y1"});
      integer(b["pixels"], c + "/largest_cluster/pixels", 0, kMaxCount);
      for (const char* k : {"x0", "y0", "x1", "y1"})
        integer(b[k], c + "/largest_cluster/" + k, -1, kMaxCoordinate);
      if (!s["tolerances"].is_object() || !s["tolerances"].contains("structure"))
        fail(at + "/tolerances/structure", "missing, though the structure was checked");
    }
    if (!s["documents"].is_array()) fail(at + "/documents", "expected an array");
    if (s["documents"].size() > 64) fail(at + "/documents", "more than 64 entries");
    for (std::size_t i = 0; i < s["documents"].size(); ++i) {
      const std::string c = at + "/documents/" + std::to_string(i);
      const json& d = object(
          s["documents"][i], c,
          {"file", "status", "difference_count", "differences", "max_abs_error", "max_rel_error",
           "max_abs_pointer", "max_tolerance_used", "max_tolerance_pointer"});
      string(d["file"], c + "/file");
      choice(d["status"], c + "/status", {"PASS", "FAIL", "NO GOLDEN", "NOT PROVIDED"});
      integer(d["difference_count"], c + "/difference_count", 0, kMaxCount);
      strings(d["differences"], c + "/differences", 1000);
      number(d["max_abs_error"], c + "/max_abs_error", 0, 1e308, true);
      number(d["max_rel_error"], c + "/max_rel_error", 0, 1e308, true);
      string(d["max_abs_pointer"], c + "/max_abs_pointer");
      number(d["max_tolerance_used"], c + "/max_tolerance_used", 0, 1e308, true);
      string(d["max_tolerance_pointer"], c + "/max_tolerance_pointer");
    }
    strings(s["not_provided"], at + "/not_provided", 64);
    // Each stage as [file, where its numbers come from] (port_check.h's SceneCheck::stages).
    if (!s["stages"].is_array() || s["stages"].size() > 64)
      fail(at + "/stages", "expected an array of at most 64 [file, source] pairs");
    for (std::size_t i = 0; i < s["stages"].size(); ++i) {
      const std::string c = at + "/stages/" + std::to_string(i);
      if (!s["stages"][i].is_array() || s["stages"][i].size() != 2)
        fail(c, "expected a [file, source] pair");
      string(s["stages"][i][0], c + "/0");
      string(s["stages"][i][1], c + "/1");
    }
    string(s["figures"], at + "/figures");
    tolerances(s["tolerances"], at + "/tolerances");
    // The links are the writer's own, to the scene's folder in the part's: nothing else.
    const std::string folder = report_folder(name);
    const std::map<std::string, std::string> links = {{"new_exr", folder + "/new.exr"},
                                                      {"new_png", folder + "/new.png"},
                                                      {"golden_png", folder + "/golden.png"},
                                                      {"heat_png", folder + "/heat.png"},
                                                      {"flip_png", folder + "/flip.png"}};
    const json& files =
        object(s["files"], at + "/files", {},
               {"golden", "new", "new_exr", "new_png", "golden_png", "heat_png", "flip_png"});
    for (auto it = files.begin(); it != files.end(); ++it) {
      const std::string& v = string(it.value(), at + "/files/" + it.key());
      if (links.count(it.key()) && v != links.at(it.key()))
        fail(at + "/files/" + it.key(),
             "\"" + quote_for_message(v) + "\" is not this scene's " + links.at(it.key()));
    }
    if (s.contains("bless")) {
      if (!golden) fail(at + "/bless", "a port check has no bless hint");
      if (string(s["bless"], at + "/bless") != "glint golden update --only " + name)
        fail(at + "/bless", "not the scene's own `glint golden update --only " + name + "`");
    }
  }

 private:
  std::string file_;
};

}  // namespace

std::string report_folder(const std::string& shown_name) {
  const bool dots = shown_name.find_first_not_of('.') == std::string::npos;
  std::string out;
  static const char* hex = "0123456789ABCDEF";
  for (const char ch : shown_name) {
    const auto c = static_cast<unsigned char>(ch);
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || (c == '.' && !dots);
    if (safe) {
      out += ch;
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

ReportPart read_report_part(const fs::path& file) {
  JsonLimits limits;
  limits.max_bytes = kReportPartJsonBytes;
  return check_report_part(read_json_file(file, limits), file);
}

ReportPart check_report_part(json document, const fs::path& file) {
  const Check c(file.string());
  if (document.is_object() && document.contains("merged"))
    c.fail("/merged", "a merged report, not a part: merge the parts it was made from");
  if (document.is_object() && document.contains("version") && document["version"] != kReportVersion)
    c.fail("/version", "a part of report version " + quote_for_message(document["version"].dump()) +
                           ", not " + std::to_string(kReportVersion) +
                           " (version 1 parts carry no run identity: re-run the check)");
  c.object(document, "",
           {"version", "tool", "glint", "command", "commit", "manifest", "golden", "candidate",
            "run", "shard", "sharded", "selected", "colour_bar", "summary", "scenes"});
  // The glint that wrote it (`glint --version`'s JSON), or null: what the page shows of it.
  if (const json& g = document["glint"]; !g.is_null()) {
    c.object(g, "/glint", {}, {}, true);
    for (const char* k : {"version", "commit", "build", "compiler"})
      if (g.contains(k)) c.string(g[k], std::string("/glint/") + k);
    if (g.contains("libraries")) {
      const json& l = c.object(g["libraries"], "/glint/libraries", {}, {}, true);
      if (l.size() > 64) c.fail("/glint/libraries", "more than 64 entries");
      for (auto it = l.begin(); it != l.end(); ++it)
        c.string(it.value(), "/glint/libraries/" + quote_for_message(it.key()));
    }
  }
  ReportPart part;
  part.file = file;
  part.tool = c.choice(document["tool"], "/tool", kTools);
  const bool golden = part.tool == "glint golden check";
  for (const char* k : {"command", "commit", "manifest", "golden", "candidate"})
    c.string(document[k], std::string("/") + k);
  if (document["colour_bar"] != "colour_bar.png")
    c.fail("/colour_bar", "not the writer's colour_bar.png");

  const json& run =
      c.object(document["run"], "/run",
               {"commit", "golden_digest", "manifest_digest", "candidate", "selection"});
  part.run.commit = c.string(run["commit"], "/run/commit");
  part.run.golden_digest = c.string(run["golden_digest"], "/run/golden_digest");
  if (!is_sha256_digest(part.run.golden_digest))
    c.fail("/run/golden_digest", "expected sha256: and 64 hex digits");
  part.run.manifest_digest = c.string(run["manifest_digest"], "/run/manifest_digest");
  if (!is_sha256_digest(part.run.manifest_digest) && part.run.manifest_digest != "none")
    c.fail("/run/manifest_digest", "expected sha256: and 64 hex digits, or none");
  part.run.candidate = c.string(run["candidate"], "/run/candidate");
  part.run.selection = c.strings(run["selection"], "/run/selection", kMaxScenes);
  const auto& selection = part.run.selection;
  if (selection.empty()) c.fail("/run/selection", "empty: a check of no scene is never a pass");
  std::set<std::string> distinct;
  for (std::size_t i = 0; i < selection.size(); ++i) {
    const std::string at = "/run/selection/" + std::to_string(i);
    if (!is_shown_name(selection[i])) c.fail(at, "not a scene name as glint writes one");
    if (!distinct.insert(selection[i]).second)
      c.fail(at, "\"" + quote_for_message(selection[i]) + "\" given twice");
  }
  c.integer(document["selected"], "/selected", int64_t(selection.size()),
            int64_t(selection.size()));

  const json& shard = c.object(document["shard"], "/shard", {"index", "count"});
  part.shard_count = int(c.integer(shard["count"], "/shard/count", 1, int64_t(selection.size())));
  part.shard_index = int(c.integer(shard["index"], "/shard/index", 1, part.shard_count));
  const bool sharded = c.boolean(document["sharded"], "/sharded");
  if (!sharded && part.shard_count != 1) c.fail("/sharded", "false, but the shard count is not 1");
  const std::string stem = file.stem().string();
  if (stem.rfind("report-", 0) == 0 && stem != "report-" + std::to_string(part.shard_index) +
                                                   "-of-" + std::to_string(part.shard_count))
    c.fail("/shard", "shard " + std::to_string(part.shard_index) + " of " +
                         std::to_string(part.shard_count) + " in a file named " +
                         file.filename().string());

  // The part's scenes: exactly its shard of the selection (golden_check.h's select_shard:
  // index i goes to shard i mod N + 1), each once.
  std::set<std::string> expected;
  for (std::size_t i = 0; i < selection.size(); ++i)
    if (int(i % std::size_t(part.shard_count)) == part.shard_index - 1)
      expected.insert(selection[i]);
  const json& scenes = document["scenes"];
  if (!scenes.is_array()) c.fail("/scenes", "expected an array");
  std::set<std::string> seen;
  std::map<std::string, int64_t> counts;
  int64_t failed = 0;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string at = "/scenes/" + std::to_string(i);
    c.scene(scenes[i], at, golden);
    const std::string& name = scenes[i]["name"].get_ref<const std::string&>();
    if (!expected.count(name))
      c.fail(at + "/name", "\"" + quote_for_message(name) + "\" is not a scene of shard " +
                               std::to_string(part.shard_index) + " of " +
                               std::to_string(part.shard_count) + " of this run's selection");
    if (!seen.insert(name).second)
      c.fail(at + "/name", "\"" + quote_for_message(name) + "\" given twice");
    const std::string& st = scenes[i]["status"].get_ref<const std::string&>();
    ++counts[st];
    failed += st != "PASS" && st != "WARN";
  }
  for (const auto& n : expected)
    if (!seen.count(n))
      c.fail("/scenes", "scene \"" + quote_for_message(n) + "\" of this shard is missing");

  std::set<std::string> summary_keys = {"scenes", "failed", "total_ms"};
  for (const auto& [k, v] : counts) summary_keys.insert(k);
  const json& summary = c.object(document["summary"], "/summary", summary_keys);
  if (c.integer(summary["scenes"], "/summary/scenes", 0, kMaxScenes) != int64_t(scenes.size()))
    c.fail("/summary/scenes",
           "does not count the part's " + std::to_string(scenes.size()) + " scenes");
  if (c.integer(summary["failed"], "/summary/failed", 0, kMaxScenes) != failed)
    c.fail("/summary/failed",
           "does not count the part's " + std::to_string(failed) + " failed scenes");
  c.number(summary["total_ms"], "/summary/total_ms", 0, kMaxMs * double(kMaxScenes));
  for (const auto& [k, v] : counts)
    if (c.integer(summary[k], "/summary/" + k, 0, kMaxScenes) != v)
      c.fail("/summary/" + k,
             "does not count the part's " + std::to_string(v) + " " + k + " scenes");
  part.document = std::move(document);
  return part;
}

}  // namespace glint::golden
