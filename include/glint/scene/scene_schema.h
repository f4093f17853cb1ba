// glint/scene/scene_schema.h -- every key of the scene format (docs/scene-format.md) and every
// enumerated value, as one list: the scene reader reads no key that this list lacks (it
// throws std::logic_error, a programming error, the first time it is asked for one) and takes
// its enumerated values from here; tests/scene/scene_schema_test.cpp checks that it reads
// every key listed here and accepts exactly the values listed; docs/scene-format.md names
// every key; tools/scene_coverage (the coverage table of docs/porting.md) counts the golden
// scenes that exercise each key and value.
//
// A key is a JSON pointer pattern: object keys by name, an array element as "*"
// ("/lights/*/type"). Defaults are the reader's, as JSON (null where there is none: a
// required key, a value that depends on another, such as a procedural mesh's parameters).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace glint::scene {

struct SceneKey {
  enum class Kind {
    kNumber,
    kInteger,
    kBoolean,
    kString,
    kChoice,
    kVector,
    kColor,
    kNumbers,
    kObject,  // a section holding keys of its own ("/camera")
    kArray,   // an array of objects ("/lights")
  };
  std::string pointer;  // "/camera/projection"
  Kind kind = Kind::kNumber;
  // kChoice: the enumerated values, the default first where there is one. A value in angle
  // brackets stands for a family the reader accepts besides the names ("<file>": an image
  // file, "<number>": a number); it is not a name a scene writes.
  std::vector<std::string> values;
  nlohmann::json fallback;  // the default (null: none)
  // Why no golden scene can judge it ("" when one can): a golden is frame 0, for example.
  std::string unjudged;
};

// Every key, in the order docs/scene-format.md presents them.
const std::vector<SceneKey>& scene_keys();

// The key of `pattern` ("/lights/*/color"), or nullptr.
const SceneKey* find_scene_key(const std::string& pattern);

// A reader's JSON pointer as a pattern: every array index replaced by "*"
// ("/lights/2/highlight" -> "/lights/*/highlight").
std::string key_pattern(const std::string& pointer);

// The names among `key.values` (those not in angle brackets).
std::vector<std::string> value_names(const SceneKey& key);

}  // namespace glint::scene
