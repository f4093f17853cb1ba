// golden/manifest.json: reading, validating and layering the per-scene tolerances.
#include "glint/golden/manifest.h"

#include <limits>

#include "glint/core/error.h"
#include "glint/core/json_file.h"

namespace glint::golden {
namespace {

using json = nlohmann::json;

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& place, const std::string& message) const {
    throw InputError(file, place, message);
  }

  void require_object(const json& j, const std::string& place) const {
    if (!j.is_object()) fail(place, "expected an object");
  }

  double threshold(const json& j, const std::string& place) const {
    if (j.is_string() && j.get<std::string>() == "inf")
      return std::numeric_limits<double>::infinity();
    if (!j.is_number()) fail(place, "expected a number >= 0 or \"inf\"");
    const double v = j.get<double>();
    if (!(v >= 0)) fail(place, "expected a number >= 0 or \"inf\"");
    return v;
  }

  void apply_image(const json& j, const std::string& place, diff::DiffThresholds& t) const {
    require_object(j, place);
    const std::map<std::string, double diff::DiffThresholds::*> numbers = {
        {"fail", &diff::DiffThresholds::fail},
        {"failrel", &diff::DiffThresholds::failrel},
        {"failpercent", &diff::DiffThresholds::failpercent},
        {"hardfail", &diff::DiffThresholds::hardfail},
        {"warn", &diff::DiffThresholds::warn},
        {"warnrel", &diff::DiffThresholds::warnrel},
        {"warnpercent", &diff::DiffThresholds::warnpercent},
        {"hardwarn", &diff::DiffThresholds::hardwarn}};
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = place + "/" + it.key();
      if (auto n = numbers.find(it.key()); n != numbers.end()) {
        t.*(n->second) = threshold(it.value(), p);
      } else if (it.key() == "channels") {
        if (!it.value().is_array()) fail(p, "expected an array of channel names");
        t.channels.clear();
        for (const auto& c : it.value()) {
          if (!c.is_string()) fail(p, "expected an array of channel names");
          t.channels.push_back(c.get<std::string>());
        }
      } else if (it.key() == "allow_nonfinite") {
        if (!it.value().is_boolean()) fail(p, "expected true or false");
        t.allow_nonfinite = it.value().get<bool>();
      } else {
        fail(p,
             "unknown image tolerance (fail, failrel, failpercent, hardfail, warn, warnrel, "
             "warnpercent, hardwarn, channels, allow_nonfinite)");
      }
    }
    try {
      diff::validate(t);
    } catch (const std::invalid_argument& e) {
      fail(place, e.what());
    }
  }

  NumberTolerance number(const json& j, const std::string& place, NumberTolerance t) const {
    require_object(j, place);
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = place + "/" + it.key();
      if (it.key() == "abs")
        t.abs = threshold(it.value(), p);
      else if (it.key() == "rel")
        t.rel = threshold(it.value(), p);
      else
        fail(p, "unknown number tolerance (abs, rel)");
    }
    return t;
  }

  void apply_json(const json& j, const std::string& place, JsonTolerance& t) const {
    require_object(j, place);
    // The section's own abs and rel first, so that a field giving only one of them inherits
    // the other from this section, not from the layer below (keys iterate in sorted order,
    // "fields" before "rel").
    json plain = json::object();
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "ignore" && it.key() != "warn" && it.key() != "fields")
        plain[it.key()] = it.value();
    t.number = number(plain, place, t.number);
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "ignore") {
        if (!it.value().is_array()) fail(place + "/ignore", "expected an array of keys");
        for (const auto& k : it.value()) {
          if (!k.is_string()) fail(place + "/ignore", "expected an array of keys");
          t.ignore.insert(k.get<std::string>());
        }
      } else if (it.key() == "warn") {
        const double f = threshold(it.value(), place + "/warn");
        if (!(f > 0 && f <= 1))
          fail(place + "/warn", "expected a fraction of the tolerance in (0, 1]");
        t.warn = f;
      } else if (it.key() == "fields") {
        require_object(it.value(), place + "/fields");
        for (auto f = it.value().begin(); f != it.value().end(); ++f) {
          const auto old = t.fields.count(f.key()) ? t.fields.at(f.key()) : t.number;
          t.fields[f.key()] = number(f.value(), place + "/fields/" + f.key(), old);
        }
      }
    }
  }

  void apply_structure(const json& j, const std::string& place, StructureTolerances& t) const {
    require_object(j, place);
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = place + "/" + it.key();
      if (it.key() == "max_cluster") {
        if (!it.value().is_number_integer() || it.value().get<int64_t>() < 0)
          fail(p, "expected an integer >= 0 (pixels; 0 = off)");
        t.max_cluster = it.value().get<int64_t>();
      } else if (it.key() == "highlight_fail") {
        t.highlight_fail = threshold(it.value(), p);
      } else if (it.key() == "highlight_failpercent") {
        t.highlight_failpercent = threshold(it.value(), p);
        if (t.highlight_failpercent > 100) fail(p, "expected a percentage in [0, 100]");
      } else if (it.key() == "warn_cluster") {
        if (!it.value().is_number_integer() || it.value().get<int64_t>() < 0)
          fail(p, "expected an integer >= 0 (pixels; 0 = off)");
        t.warn_cluster = it.value().get<int64_t>();
      } else if (it.key() == "highlight_warnpercent") {
        t.highlight_warnpercent = threshold(it.value(), p);
        if (t.highlight_warnpercent > 100) fail(p, "expected a percentage in [0, 100]");
      } else if (it.key() == "position") {
        t.position = threshold(it.value(), p);
        if (t.position > 1) fail(p, "expected a fraction of a pixel in [0, 1]");
      } else {
        fail(p,
             "unknown structure tolerance (max_cluster, highlight_fail, "
             "highlight_failpercent, warn_cluster, highlight_warnpercent, position)");
      }
    }
  }

  double fraction(const json& j, const std::string& place) const {
    if (!j.is_number() || !(j.get<double>() >= 0 && j.get<double>() <= 1))
      fail(place, "expected a FLIP error in [0, 1]");
    return j.get<double>();
  }

  void apply_flip(const json& j, const std::string& place, FlipTolerances& t) const {
    require_object(j, place);
    t.enabled = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = place + "/" + it.key();
      if (it.key() == "ppd") {
        if (!it.value().is_number() || !(it.value().get<double>() >= diff::flip::kMinPpd &&
                                         it.value().get<double>() <= diff::flip::kMaxPpd))
          fail(p, "expected pixels per degree in [1, 1000]");
        t.ppd = it.value().get<double>();
      } else if (it.key() == "exposure") {
        const json& e = it.value();
        if (!e.is_array() || e.size() != 3 || !e[0].is_number() || !e[1].is_number() ||
            !e[2].is_number_integer())
          fail(p, "expected [START, STOP, COUNT] (COUNT an integer)");
        diff::flip::ExposureRange r{e[0].get<double>(), e[1].get<double>(), 0};
        const int64_t count = e[2].get<int64_t>();
        r.count = count < 1 || count > diff::flip::kMaxCount ? 0 : int(count);
        try {
          diff::flip::validate(r);
        } catch (const std::invalid_argument& x) {
          fail(p, x.what());
        }
        t.exposure = r;
      } else if (it.key() == "fail_mean") {
        t.fail_mean = fraction(it.value(), p);
      } else if (it.key() == "fail_p95") {
        t.fail_p95 = fraction(it.value(), p);
      } else {
        fail(p, "unknown FLIP tolerance (ppd, exposure, fail_mean, fail_p95)");
      }
    }
  }

  void apply(const json& j, const std::string& place, GoldenTolerances& t) const {
    require_object(j, place);
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "image")
        apply_image(it.value(), place + "/image", t.image);
      else if (it.key() == "json")
        apply_json(it.value(), place + "/json", t.json);
      else if (it.key() == "structure")
        apply_structure(it.value(), place + "/structure", t.structure);
      else if (it.key() == "flip")
        apply_flip(it.value(), place + "/flip", t.flip);
      else if (it.key() != "comment")
        fail(place + "/" + it.key(), "unknown key (image, json, structure, flip, comment)");
    }
  }
};

json threshold_json(double v) {
  return v == std::numeric_limits<double>::infinity() ? json("inf") : json(v);
}

}  // namespace

GoldenManifest parse_manifest(const nlohmann::json& document, const std::string& name) {
  const Reader r{name};
  r.require_object(document, "");
  GoldenManifest m;
  m.document = document;
  // nlohmann::json objects iterate in key order, so "default" is applied before "scenes"
  // is validated against it, wherever it stands in the file.
  for (auto it = document.begin(); it != document.end(); ++it) {
    if (it.key() == "comment") continue;
    if (it.key() == "default") {
      r.apply(it.value(), "/default", m.defaults);
    } else if (it.key() == "scenes") {
      r.require_object(it.value(), "/scenes");
      for (auto s = it.value().begin(); s != it.value().end(); ++s) {
        GoldenTolerances check = m.defaults;  // validate now, layer later
        r.apply(s.value(), "/scenes/" + s.key(), check);
        m.scenes[s.key()] = s.value();
      }
    } else {
      r.fail("/" + it.key(), "unknown key (comment, default, scenes)");
    }
  }
  return m;
}

GoldenTolerances GoldenManifest::for_scene(const std::string& name) const {
  GoldenTolerances t = defaults;
  if (auto it = scenes.find(name); it != scenes.end())
    Reader{"manifest"}.apply(it->second, "/scenes/" + name, t);
  return t;
}

GoldenManifest load_manifest(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return GoldenManifest{};
  JsonLimits limits;
  limits.max_bytes = kManifestJsonBytes;
  return parse_manifest(read_json_file(path, limits), path.string());
}

nlohmann::json to_json(const GoldenTolerances& t) {
  json image = {{"fail", threshold_json(t.image.fail)},
                {"failrel", threshold_json(t.image.failrel)},
                {"failpercent", threshold_json(t.image.failpercent)},
                {"hardfail", threshold_json(t.image.hardfail)},
                {"warn", threshold_json(t.image.warn)},
                {"warnrel", threshold_json(t.image.warnrel)},
                {"warnpercent", threshold_json(t.image.warnpercent)},
                {"hardwarn", threshold_json(t.image.hardwarn)},
                {"channels", t.image.channels},
                {"allow_nonfinite", t.image.allow_nonfinite}};
  json fields = json::object();
  for (const auto& [key, n] : t.json.fields)
    fields[key] = {{"abs", threshold_json(n.abs)}, {"rel", threshold_json(n.rel)}};
  json out = {{"image", image},
              {"json",
               {{"abs", threshold_json(t.json.number.abs)},
                {"rel", threshold_json(t.json.number.rel)},
                {"fields", fields},
                {"ignore", t.json.ignore}}}};
  if (t.json.warn > 0) out["json"]["warn"] = t.json.warn;
  if (t.structure.enabled()) {
    out["structure"] = {{"max_cluster", t.structure.max_cluster},
                        {"highlight_fail", t.structure.highlight_fail},
                        {"highlight_failpercent", t.structure.highlight_failpercent}};
    if (t.structure.warn_cluster > 0) out["structure"]["warn_cluster"] = t.structure.warn_cluster;
    if (t.structure.highlight_warnpercent >= 0)
      out["structure"]["highlight_warnpercent"] = t.structure.highlight_warnpercent;
  }
  if (t.structure.position > 0) out["structure"]["position"] = t.structure.position;
  if (t.flip.enabled) {
    auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
    out["flip"] = {
        {"ppd", t.flip.ppd},
        {"exposure", t.flip.exposure ? json::array({t.flip.exposure->start, t.flip.exposure->stop,
                                                    t.flip.exposure->count})
                                     : json("automatic")},
        {"fail_mean", optional(t.flip.fail_mean)},
        {"fail_p95", optional(t.flip.fail_p95)}};
  }
  return out;
}

}  // namespace glint::golden
