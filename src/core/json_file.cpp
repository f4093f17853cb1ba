// The one JSON reader (see json_file.h): a SAX scan that checks every rule and counts what
// the document will take, then nlohmann's own DOM parser on text known to be good.
#include "glint/core/json_file.h"

#include <algorithm>
#include <bit>
#include <set>
#include <vector>

#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "glint/core/memory_budget.h"

namespace glint {

namespace {

using json = nlohmann::json;

std::string mib(std::uint64_t bytes) { return format_bytes(bytes); }

// What a document was over: the caller's words for its limit, or the limit itself.
std::string over(const JsonLimits& limits) {
  return limits.memory_source.empty() ? "the limit of " + mib(limits.max_memory)
                                      : limits.memory_source;
}

// Line number (from 1) of byte `offset` in `text`.
std::size_t line_of(const std::string& text, std::size_t offset) {
  return 1 + std::size_t(std::count(
                 text.begin(), text.begin() + std::ptrdiff_t(std::min(offset, text.size())), '\n'));
}

// libstdc++ on x86-64: what one value of each kind allocates (json.hpp keeps an object as a
// heap std::map, an array as a heap std::vector, a string as a heap std::string; numbers,
// booleans and null live in the 16-byte value itself, inside its parent).
constexpr std::uint64_t kValue = 16;        // sizeof(nlohmann::json)
constexpr std::uint64_t kMap = 48;          // sizeof(std::map<std::string, json>)
constexpr std::uint64_t kMapNode = 80;      // rb-tree node header 32 + key 32 + value 16
constexpr std::uint64_t kVector = 24;       // sizeof(std::vector<json>)
constexpr std::uint64_t kString = 32;       // sizeof(std::string)
constexpr std::uint64_t kShortString = 15;  // held inside the std::string, no heap block

std::uint64_t long_string(std::uint64_t length) {
  return length > kShortString ? heap_block_bytes(length + 1) : 0;
}

// An array of n elements as push_back grows it: capacity the next power of two. Past 256 KiB
// the blocks it outgrew (half its own, together) stay with the process: glibc raises its
// mmap threshold to the size of each large block freed, so that the next smaller ones come
// from, and go back to, the heap (measured: a 4-million-value array read second took 95 MB,
// first 65 MB).
std::uint64_t array_block(std::uint64_t n) {
  if (n == 0) return 0;
  const std::uint64_t block = kValue * std::bit_ceil(n);
  return heap_block_bytes(block) + (block > (std::uint64_t(256) << 10) ? block / 2 : 0);
}

// The SAX pass. Tracks the JSON pointer of the value being read (for messages), the keys of
// every open object, and the bytes the built document will take.
class Scanner {
 public:
  Scanner(const std::string& text, const std::string& name, const JsonLimits& limits)
      : text_(text), name_(name), limits_(limits) {}

  bool null() { return value(0); }
  bool boolean(bool) { return value(0); }
  bool number_integer(json::number_integer_t) { return value(0); }
  bool number_unsigned(json::number_unsigned_t) { return value(0); }
  bool number_float(json::number_float_t, const json::string_t&) { return value(0); }
  bool string(json::string_t& s) {
    return value(heap_block_bytes(kString) + long_string(s.size()));
  }
  bool binary(json::binary_t&) { return value(0); }
  bool start_object(std::size_t) { return open(true); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second)
      throw InputError(name_, pointer(), "duplicate key (given twice in one object)");
    add(heap_block_bytes(kMapNode) + long_string(k.size()));
    return true;
  }
  bool end_object() {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) { return open(false); }
  bool end_array() {
    add(array_block(frames_.back().count));
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    const std::string place = "line " + std::to_string(line_of(text_, position ? position - 1 : 0));
    std::string what = e.what();
    if (e.id == 406) {  // out_of_range: "number overflow parsing '1e999'"
      std::string token;
      if (auto a = what.find('\''), b = what.rfind('\''); a != std::string::npos && b > a)
        token = what.substr(a + 1, b - a - 1);
      throw InputError(name_, place,
                       "number " + quote_for_message(token) + " is beyond double's range");
    }
    if (auto at = what.find("parse error"); at != std::string::npos) what = what.substr(at);
    throw InputError(name_, place, "invalid JSON: " + quote_for_message(what, 200));
  }

  JsonScan result() const { return scan_; }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;          // object: the member being read
    std::uint64_t count = 0;  // array: elements begun
  };

  void add(std::uint64_t bytes) { scan_.document_bytes += bytes; }

  bool value(std::uint64_t bytes) {
    ++scan_.values;
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().count;
    add(bytes);
    return true;
  }

  bool open(bool object) {
    value(heap_block_bytes(object ? kMap : kVector));
    if (int(frames_.size()) >= limits_.max_depth)
      throw InputError(name_, pointer(),
                       "nested deeper than " + std::to_string(limits_.max_depth) +
                           " arrays and objects (glint's limit for a JSON document)");
    frames_.push_back({object, {}, {}, 0});
    return true;
  }

  std::string pointer() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.object && f.keys.empty()) break;  // the object has no member yet
      p += "/" + (f.object ? quote_for_message(f.key) : std::to_string(f.count - 1));
    }
    return p.empty() ? "/" : p;
  }

  const std::string& text_;
  const std::string& name_;
  const JsonLimits& limits_;
  std::vector<Frame> frames_;
  JsonScan scan_;
};

}  // namespace

std::uint64_t heap_block_bytes(std::uint64_t bytes) {
  if (bytes == 0) return 0;
  // src/core/large_pages: 1 MiB and more in whole 2 MiB pages, 256 KiB to 1 MiB in 64-byte
  // steps of shared regions, smaller from glibc's malloc (8 bytes of header, 16-byte
  // chunks, 32 at least).
  constexpr std::uint64_t kHuge = std::uint64_t(2) << 20;
  if (bytes >= (std::uint64_t(1) << 20)) return (bytes + kHuge - 1) / kHuge * kHuge;
  if (bytes >= (std::uint64_t(256) << 10)) return (bytes + 63) / 64 * 64;
  return std::max<std::uint64_t>(32, (bytes + 8 + 15) / 16 * 16);
}

JsonScan scan_json(const std::string& text, const std::string& name, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError(name, "",
                     "document of " + std::to_string(text.size()) +
                         " bytes is larger than the limit of " + std::to_string(limits.max_bytes) +
                         " bytes");
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw InputError(name, "line " + std::to_string(line_of(text, nul)),
                     "NUL byte at offset " + std::to_string(nul) + ": not a JSON text file");
  Scanner scanner(text, name, limits);
  json::sax_parse(text, &scanner, json::input_format_t::json, true);
  const JsonScan scan = scanner.result();
  // Checked after the whole scan (whose own memory is the open objects' keys), so that the
  // message gives what the document needs; the scan takes time in the text's size only.
  if (text.size() + scan.document_bytes > limits.max_memory)
    throw MemoryBudgetError(name, "",
                            "this document needs about " + mib(text.size() + scan.document_bytes) +
                                " in memory (" + std::to_string(text.size() + scan.document_bytes) +
                                " bytes: " + mib(text.size()) + " of text, " +
                                mib(scan.document_bytes) + " for its " +
                                std::to_string(scan.values) + " values), over " + over(limits));
  return scan;
}

json parse_json(const std::string& text, const std::string& name, const JsonLimits& limits) {
  scan_json(text, name, limits);
  // The scan has checked every rule: the DOM parser meets nothing it would refuse.
  return json::parse(text);
}

json read_json_file(const std::filesystem::path& path, const JsonLimits& limits) {
  // A file whose text alone is over the budget is refused before it is read.
  const std::uintmax_t size = require_regular_file(path);
  if (size <= limits.max_bytes && size > limits.max_memory)
    throw MemoryBudgetError(path.string(), "",
                            "its " + mib(size) + " of text alone are over " + over(limits));
  return parse_json(read_regular_file(path, limits.max_bytes), path.string(), limits);
}

std::uint64_t json_memory_estimate(const json& document) {
  std::uint64_t bytes = 0;
  // Iterative, as the documents it measures may be as deep as the limit allows.
  std::vector<const json*> todo = {&document};
  while (!todo.empty()) {
    const json* j = todo.back();
    todo.pop_back();
    if (j->is_object()) {
      bytes += heap_block_bytes(kMap);
      for (auto it = j->begin(); it != j->end(); ++it) {
        bytes += heap_block_bytes(kMapNode) + long_string(it.key().size());
        todo.push_back(&it.value());
      }
    } else if (j->is_array()) {
      bytes += heap_block_bytes(kVector) + array_block(j->size());
      for (const auto& e : *j) todo.push_back(&e);
    } else if (j->is_string()) {
      bytes += heap_block_bytes(kString) + long_string(j->get_ref<const std::string&>().size());
    }
  }
  return bytes;
}

}  // namespace glint
