#include "glint/scene/json_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "glint/scene/scene_schema.h"

namespace glint::scene {

using nlohmann::json;

JsonReader::JsonReader(const json& value, std::string file, std::string pointer)
    : value_(value),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      pattern_(key_pattern(pointer_)) {
  if (!value_.is_object())
    throw InputError(file_, pointer_.empty() ? "/" : pointer_, "expected an object");
}

void JsonReader::mark(const std::string& key) {
  if (known_.insert(key).second && !find_scene_key(pattern_ + "/" + key))
    throw std::logic_error("the scene reader reads " + pattern_ + "/" + key +
                           ", which the scene schema (src/scene/scene_schema.cpp) does not list");
}

bool JsonReader::has(const std::string& key) {
  mark(key);
  return value_.contains(key);
}

const json* JsonReader::get_known(const std::string& key) {
  mark(key);
  auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

void JsonReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, at(key), message);
}

double JsonReader::number(const std::string& key, double fallback, double min, double max) {
  const json* v = get_known(key);
  if (!v) return fallback;
  if (!v->is_number()) fail(key, "expected a number");
  const double x = v->get<double>();
  if (!std::isfinite(x) || x < min || x > max) {
    auto fmt = [](double d) { return json(d).dump(); };
    fail(key, "must be in [" + fmt(min) + ", " + fmt(max) + "], got " + v->dump());
  }
  return x;
}

int JsonReader::integer(const std::string& key, int fallback, int min, int max) {
  const json* v = get_known(key);
  if (!v) return fallback;
  if (!v->is_number_integer()) fail(key, "expected an integer");
  const auto x = v->get<long long>();
  if (x < min || x > max)
    fail(key, "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                  "], got " + v->dump());
  return int(x);
}

bool JsonReader::boolean(const std::string& key, bool fallback) {
  const json* v = get_known(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "expected true or false");
  return v->get<bool>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) {
  const json* v = get_known(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "expected a string");
  return v->get<std::string>();
}

std::string JsonReader::choice(const std::string& key, const std::string& fallback) {
  const std::string s = string(key, fallback);
  const std::vector<std::string> choices = value_names(*find_scene_key(pattern_ + "/" + key));
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  fail(key, "\"" + quote_for_message(s) + "\" is not one of " + list);
}

std::vector<double> JsonReader::numbers(const std::string& key,
                                        const std::vector<double>& fallback) {
  const json* v = get_known(key);
  if (!v) return fallback;
  if (!v->is_array()) fail(key, "expected an array of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < v->size(); ++i) {
    const json& e = (*v)[i];
    if (!e.is_number() || !std::isfinite(e.get<double>()))
      throw InputError(file_, at(key) + "/" + std::to_string(i), "expected a finite number");
    out.push_back(e.get<double>());
  }
  return out;
}

glm::dvec3 JsonReader::vec3(const std::string& key, const glm::dvec3& fallback) {
  if (!value_.contains(key)) return mark(key), fallback;
  const auto v = numbers(key, {});
  if (v.size() != 3) fail(key, "expected 3 numbers [x, y, z]");
  // Beyond this, lengths and cross products overflow to infinity or round to zero, and a
  // position or direction would fail later under another name ("not finite", "parallel").
  for (size_t i = 0; i < 3; ++i)
    if (!(std::abs(v[i]) <= kVec3Limit))
      throw InputError(file_, at(key) + "/" + std::to_string(i),
                       "must be within [-1e12, 1e12], got " + json(v[i]).dump());
  return {v[0], v[1], v[2]};
}

glm::vec4 JsonReader::color4(const std::string& key, const glm::vec4& fallback) {
  if (!value_.contains(key)) return mark(key), fallback;
  const auto v = numbers(key, {});
  if (v.size() != 3 && v.size() != 4) fail(key, "expected [r, g, b] or [r, g, b, a]");
  // Colours are float: a finite number beyond float's range would become an infinity.
  for (size_t i = 0; i < v.size(); ++i)
    if (!(std::abs(v[i]) <= double(std::numeric_limits<float>::max())))
      throw InputError(file_, at(key) + "/" + std::to_string(i),
                       "expected a number within float's range (|x| <= 3.4e38)");
  return {float(v[0]), float(v[1]), float(v[2]), v.size() == 4 ? float(v[3]) : 1.0f};
}

void JsonReader::object(const std::string& key, const std::function<void(JsonReader&)>& read) {
  const json* v = get_known(key);
  if (!v) return;
  JsonReader child(*v, file_, at(key));
  read(child);
  child.finish();
}

void JsonReader::array_of_objects(const std::string& key,
                                  const std::function<void(JsonReader&, size_t)>& read) {
  const json* v = get_known(key);
  if (!v) return;
  if (!v->is_array()) fail(key, "expected an array");
  for (size_t i = 0; i < v->size(); ++i) {
    JsonReader child((*v)[i], file_, at(key) + "/" + std::to_string(i));
    read(child, i);
    child.finish();
  }
}

void JsonReader::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (known_.count(it.key())) continue;
    std::string best;
    int best_distance = 1 << 30;
    for (const auto& k : known_) {
      const int d = edit_distance(it.key(), k);
      if (d < best_distance) best_distance = d, best = k;
    }
    std::string message = "unknown key";
    if (!best.empty() && best_distance <= std::max<int>(2, int(it.key().size()) / 3))
      message += " (did you mean \"" + best + "\"?)";
    // The key as written may be huge or hold control bytes: quote it capped.
    throw InputError(file_, pointer_ + "/" + quote_for_message(it.key()), message);
  }
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = int(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = int(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace glint::scene
