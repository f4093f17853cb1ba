// Recursive structural and numeric comparison of two JSON documents (see json_compare.h).
#include "glint/golden/json_compare.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

namespace glint::golden {
namespace {

using json = nlohmann::json;

std::string type_name(const json& j) {
  if (j.is_number_integer()) return "integer";  // also unsigned
  if (j.is_number_float()) return "float";
  return j.type_name();
}

// A key as a JSON pointer token (RFC 6901): '~' -> "~0", '/' -> "~1".
std::string escape(const std::string& key) {
  std::string out;
  for (char ch : key) out += ch == '~' ? "~0" : ch == '/' ? "~1" : std::string(1, ch);
  return out;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

struct Walker {
  const JsonTolerance& tolerance;
  JsonDiff& out;

  void note(const std::string& pointer, const std::string& what) {
    out.equal = false;
    ++out.difference_count;
    if (out.differences.size() < size_t(JsonDiff::kMaxListed))
      out.differences.push_back((pointer.empty() ? "/" : pointer) + ": " + what);
  }

  const NumberTolerance& tolerance_for(const std::string& key) const {
    const auto it = tolerance.fields.find(key);
    return it == tolerance.fields.end() ? tolerance.number : it->second;
  }

  static bool integer_list(const json& j) {
    return j.is_array() &&
           std::all_of(j.begin(), j.end(), [](const json& e) { return e.is_number_integer(); });
  }

  // Two lists of integers (kept triangles, ids): equal element by element, or one
  // difference that names the ids only in the golden and only in the new document (as sets:
  // a reordered list is reported as reordered).
  void compare_ids(const json& g, const json& c, const std::string& pointer) {
    out.integers_compared += int64_t(std::min(g.size(), c.size()));
    if (g == c) return;
    std::vector<int64_t> a, b;
    for (const auto& e : g) a.push_back(e.get<int64_t>());
    for (const auto& e : c) b.push_back(e.get<int64_t>());
    std::vector<int64_t> sa = a, sb = b, only_g, only_c;
    std::sort(sa.begin(), sa.end()), std::sort(sb.begin(), sb.end());
    std::set_difference(sa.begin(), sa.end(), sb.begin(), sb.end(), std::back_inserter(only_g));
    std::set_difference(sb.begin(), sb.end(), sa.begin(), sa.end(), std::back_inserter(only_c));
    std::string what = "integer list differs: golden " + std::to_string(g.size()) + ", new " +
                       std::to_string(c.size()) + " entries";
    if (only_g.empty() && only_c.empty())
      what += "; the same ids in another order or multiplicity";
    else
      what += "; missing in new " + id_list(only_g) + ", added in new " + id_list(only_c);
    note(pointer, what);
  }

  // `key` is the nearest enclosing object key (array elements inherit it: the tolerance of
  // "position" applies to each of its three numbers).
  void walk(const json& g, const json& c, const std::string& pointer, const std::string& key) {
    const std::string tg = type_name(g), tc = type_name(c);
    if (tg != tc) {
      note(pointer, "type differs: golden " + tg + ", new " + tc);
      return;
    }
    if (g.is_object()) {
      for (auto it = g.begin(); it != g.end(); ++it) {
        if (tolerance.ignore.count(it.key())) continue;
        const std::string p = pointer + "/" + escape(it.key());
        if (!c.contains(it.key()))
          note(p, "missing in new");
        else
          walk(it.value(), c.at(it.key()), p, it.key());
      }
      for (auto it = c.begin(); it != c.end(); ++it)
        if (!g.contains(it.key()) && !tolerance.ignore.count(it.key()))
          note(pointer + "/" + escape(it.key()), "only in new");
    } else if (g.is_array()) {
      if (integer_list(g) && integer_list(c) && !(g.empty() && c.empty())) {
        compare_ids(g, c, pointer);
        return;
      }
      if (g.size() != c.size()) {
        note(pointer, "array length differs: golden " + std::to_string(g.size()) + ", new " +
                          std::to_string(c.size()));
        return;
      }
      for (size_t i = 0; i < g.size(); ++i)
        walk(g[i], c[i], pointer + "/" + std::to_string(i), key);
    } else if (g.is_number_integer()) {
      ++out.integers_compared;
      if (g != c) note(pointer, "integer differs: golden " + g.dump() + ", new " + c.dump());
    } else if (g.is_number_float()) {
      ++out.floats_compared;
      const double a = g.get<double>(), b = c.get<double>();
      const double d = std::abs(a - b);
      const double scale = std::max(std::abs(a), std::abs(b));
      const NumberTolerance& t = tolerance_for(key);
      if (!(d == d)) {  // NaN on either side
        note(pointer, "NaN: golden " + number_text(a) + ", new " + number_text(b));
        return;
      }
      const double rel = scale > 0 ? d / scale : 0;
      if (d > out.max_abs_error) out.max_abs_error = d, out.max_abs_pointer = pointer;
      out.max_rel_error = std::max(out.max_rel_error, rel);
      if (d > 0) {
        const double inf = std::numeric_limits<double>::infinity();
        const double used = std::min(t.abs > 0 ? d / t.abs : inf,
                                     t.rel > 0 && scale > 0 ? d / (t.rel * scale) : inf);
        if (used > out.max_tolerance_used)
          out.max_tolerance_used = used, out.max_tolerance_pointer = pointer;
      }
      if (!(d <= t.abs || d <= t.rel * scale))
        note(pointer, "differs by " + number_text(d) + " (relative " + number_text(rel) +
                          "): golden " + number_text(a) + ", new " + number_text(b) + " (abs " +
                          number_text(t.abs) + ", rel " + number_text(t.rel) + ")");
    } else if (g != c) {  // string, boolean, null
      note(pointer, "differs: golden " + g.dump() + ", new " + c.dump());
    }
  }
};

}  // namespace

std::string id_list(const std::vector<int64_t>& ids) {
  const size_t listed = std::min(ids.size(), size_t(JsonDiff::kMaxListed));
  std::string s = "[";
  for (size_t i = 0; i < listed; ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
  if (ids.size() > listed) s += ", ... (" + std::to_string(ids.size()) + " in all)";
  return s + "]";
}

JsonDiff compare_json(const nlohmann::json& golden, const nlohmann::json& candidate,
                      const JsonTolerance& tolerance) {
  JsonDiff out;
  Walker{tolerance, out}.walk(golden, candidate, "", "");
  return out;
}

}  // namespace glint::golden
