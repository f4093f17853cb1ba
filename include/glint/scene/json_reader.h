// glint/scene/json_reader.h -- strict reading of JSON objects, with the place of every error.
//
// A scene names only what it uses, so every key is optional unless said otherwise, and a key
// the reader was not asked for is an error naming its JSON pointer and the nearest known key:
//   scenes/knot.json: /lights/0/colour: unknown key (did you mean "color"?)
// Usage: construct over an object, call get()/child() for every key the format knows, then
// finish(), which throws for anything left over. Every key asked for must be in the scene
// schema (scene_schema.h; its pattern is the pointer with array indices as "*"): one that is
// not throws std::logic_error, a programming error, so the reader can read no key the schema
// lacks; choice() takes its values from the schema.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

namespace glint::scene {

class JsonReader {
 public:
  // value must be an object (else InputError at `pointer`). file: for messages.
  JsonReader(const nlohmann::json& value, std::string file, std::string pointer);

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  bool has(const std::string& key);  // marks the key known
  bool is_string(const std::string& key) const {
    return value_.contains(key) && value_[key].is_string();
  }

  double number(const std::string& key, double fallback, double min, double max);
  int integer(const std::string& key, int fallback, int min, int max);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  // One of the key's enumerated values in the scene schema (value_names); the error lists
  // them.
  std::string choice(const std::string& key, const std::string& fallback);
  // Each component must lie in [-kVec3Limit, kVec3Limit].
  glm::dvec3 vec3(const std::string& key, const glm::dvec3& fallback);
  static constexpr double kVec3Limit = 1e12;
  glm::vec4 color4(const std::string& key, const glm::vec4& fallback);  // 3 or 4 numbers
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback);

  // Calls read(child) if `key` is present (an object).
  void object(const std::string& key, const std::function<void(JsonReader&)>& read);
  // Calls read(child, index) for every element of the array `key` (objects).
  void array_of_objects(const std::string& key,
                        const std::function<void(JsonReader&, size_t index)>& read);

  // Throws InputError for the first key that no call above asked for.
  void finish() const;

  // Throws InputError at this object's `key`.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const nlohmann::json* get_known(const std::string& key);
  void mark(const std::string& key);  // known, and listed in the schema
  std::string at(const std::string& key) const { return pointer_ + "/" + key; }

  const nlohmann::json& value_;
  std::string file_, pointer_;
  std::string pattern_;  // key_pattern(pointer_)
  std::set<std::string> known_;
};

// Levenshtein distance, for "did you mean".
int edit_distance(const std::string& a, const std::string& b);

}  // namespace glint::scene
