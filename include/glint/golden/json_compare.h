// glint/golden/json_compare.h -- comparing two JSON documents of per-stage data (the
// projectors JSON, the curvature summary) against a golden, the way a port is judged.
//
// The verdict is structural first, numeric second:
//  - Structure must be identical: the same type at every place, objects with the same key
//    set, arrays of the same length. A missing or extra key, a changed length or type is a
//    difference, whatever the tolerances.
//  - Integers (JSON numbers written without '.' or exponent, e.g. triangle ids, counts,
//    light indices) must be equal exactly: a kept-triangle list [3, 7, 9] is not "close to"
//    [3, 7, 8]. An integer in one document where the other has a float is a type difference.
//  - An array of integers only (kept triangle ids) that differs is ONE difference that names
//    the ids missing in the new document and those added in it (as sets, with both lengths),
//    not its length alone or every shifted element.
//  - Strings, booleans and null must be equal exactly.
//  - Floats pass when |a - b| <= abs or |a - b| <= rel * max(|a|, |b|) (either suffices: abs
//    covers values near zero, rel covers large ones). The tolerance is looked up by the
//    leaf's object key in JsonTolerance::fields (e.g. "relative_residual"), else the
//    default. A NaN never matches anything (glint writes none; a NaN in a port is a fault).
// Keys in JsonTolerance::ignore are skipped on both sides.
// Places are JSON pointers ("/0/triangles/3"). Every difference is listed (up to a limit),
// in document order, so a report shows the first one that matters. Deterministic.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace glint::golden {

struct NumberTolerance {
  double abs = 0;  // absolute tolerance, document units
  double rel = 0;  // relative to max(|a|, |b|)
};

struct JsonTolerance {
  NumberTolerance number;                         // for every float leaf without an entry below
  std::map<std::string, NumberTolerance> fields;  // by the leaf's object key
  // Object keys not compared at all, at any depth (present or not, any value): counters of
  // glint's own implementation that a port need not reproduce ("visited").
  std::set<std::string> ignore;
  // WARN level (golden/port-manifest.json's json "warn"): a document within tolerance whose
  // max_tolerance_used exceeds this fraction warns. < 0: off. compare_json ignores it.
  double warn = -1;
};

struct JsonDiff {
  bool equal = true;                     // no structural, exact or numeric difference
  std::vector<std::string> differences;  // "<pointer>: <what>", at most kMaxListed
  int64_t difference_count = 0;          // all of them, also those not listed
  int64_t floats_compared = 0, integers_compared = 0;
  double max_abs_error = 0;     // over float leaves of identical structure
  double max_rel_error = 0;     // |a - b| / max(|a|, |b|) (0 when both are 0)
  std::string max_abs_pointer;  // where max_abs_error is ("" when 0)
  // The largest share of its tolerance any float leaf uses: min(d / abs, d / (rel * scale))
  // (1 at the limit, over 1 beyond it; 0 for equal values), and where.
  double max_tolerance_used = 0;
  std::string max_tolerance_pointer;

  static constexpr int kMaxListed = 20;
};

// Ids (kept or seed triangles) for a message: "[3, 7, 9]", at most JsonDiff::kMaxListed of
// them, then "... (N in all)", so that a hostile document's thousands of ids make a line of
// bounded length, not one as long as the document.
std::string id_list(const std::vector<int64_t>& ids);

// Compares `candidate` with `golden` under `tolerance`.
JsonDiff compare_json(const nlohmann::json& golden, const nlohmann::json& candidate,
                      const JsonTolerance& tolerance);

}  // namespace glint::golden
