// glint/core/error.h -- errors that carry a place.
//
// Two kinds of failure reach the user:
//  - InputError: the input is bad (a malformed mesh, scene, texture, a NaN, a missing file).
//    It names the file and the place inside it ("scenes/knot.json: /lights/0/colour: ...",
//    "bunny.off: face 12: vertex index 900 out of range"). The command line prints
//    what() on one line and exits with code 2.
//    MemoryBudgetError is one: the input asks for more memory than the run may take.
//  - anything else (std::runtime_error and friends): glint failed; exit code 1.
// There is no global error state: functions throw, callers decide.
#pragma once

#include <stdexcept>
#include <string>

namespace glint {

class InputError : public std::runtime_error {
 public:
  // file: path as the user gave it (or a procedural description); place: where inside it
  // ("line 3", "face 12", "/lights/0/color"), may be empty; message: what is wrong.
  InputError(std::string file, std::string place, const std::string& message)
      : std::runtime_error(format(file, place, message)),
        file_(std::move(file)),
        place_(std::move(place)) {}

  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }

 private:
  static std::string format(const std::string& file, const std::string& place,
                            const std::string& message) {
    std::string s = file;
    if (!place.empty()) s += (s.empty() ? "" : ": ") + place;
    return s.empty() ? message : s + ": " + message;
  }
  std::string file_, place_;
};

// A run that would need more memory than its budget (`--max-memory`, or the default that
// src/cli/memory_budget.h derives from the machine): refused before the memory is taken, on
// one line naming what is too big. An InputError, so the command line exits 2.
class MemoryBudgetError : public InputError {
 public:
  using InputError::InputError;
};

// An internal invariant that must hold whatever the input (pbrt's CHECK): always on.
#define GLINT_CHECK(cond)                                                             \
  do {                                                                                \
    if (!(cond))                                                                      \
      throw std::logic_error(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                             ": check failed: " #cond);                               \
  } while (0)

}  // namespace glint
