// glint/core/json_file.h -- the one way glint reads a JSON document, under hard limits.
//
// Every JSON input of every command goes through here: scenes, manifests, golden and
// candidate documents, report parts, the documents `glint diff` compares. One reader, one
// set of rules, each checked while the text is scanned and before the document is built:
//  - a regular file only, opened without blocking (input_file.h: a FIFO or a directory is
//    refused at the open), of at most JsonLimits::max_bytes;
//  - no NUL byte (no JSON text holds one raw; it would cut every message that quotes it);
//  - nesting of at most JsonLimits::max_depth arrays and objects (the root is depth 1):
//    the comparison walk, the writer and the reports recurse, and a document 10,000 deep
//    would overflow their stacks;
//  - no key twice in one object (nlohmann::json would keep the last without a word);
//  - every number within double's range (1e999, a 400-digit integer);
//  - the built document's heap, estimated from the scan's counts before it is built
//    (json_memory_estimate: the allocations libstdc++'s map, vector and string make for it,
//    with glibc's chunk sizes and the large-block rounding of src/core/large_pages, and for
//    an array past 256 KiB the blocks it outgrew, which glibc keeps), plus
//    the text itself, within JsonLimits::max_memory (a file whose size alone is over it is
//    refused before it is read; otherwise the message says what the whole document needs).
// Errors: InputError(file, place, reason) with place "line L" for syntax and numbers, the
// JSON pointer for depth and duplicate keys; MemoryBudgetError (an InputError: exit 2) over
// max_memory, naming the file and what it would take. Sizes are in bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

namespace glint {

struct JsonLimits {
  std::uintmax_t max_bytes = std::uintmax_t(64) << 20;
  int max_depth = 64;
  // Text plus built document; the caller subtracts what the rest of its run holds.
  std::uint64_t max_memory = std::numeric_limits<std::uint64_t>::max();
  // What max_memory is, for the message ("the memory budget of 512 MiB (--max-memory)");
  // empty: "the limit of N".
  std::string memory_source;
};

// The documented caps of each kind of document (bytes). Depth 64 is more than ten times the
// deepest document glint writes (5: a report part's tolerances).
constexpr std::uintmax_t kSceneJsonBytes = std::uintmax_t(64) << 20;
constexpr std::uintmax_t kManifestJsonBytes = std::uintmax_t(16) << 20;
constexpr std::uintmax_t kReportPartJsonBytes = std::uintmax_t(256) << 20;
constexpr std::uintmax_t kStageJsonBytes = std::uintmax_t(1) << 30;  // projectors, curvature, diff

// What a scan found: the heap the built document will take (json_memory_estimate's model)
// and how many values it holds.
struct JsonScan {
  std::uint64_t document_bytes = 0;
  std::uint64_t values = 0;
};

// Checks `text` against every rule above (name: the file, for messages) without building
// anything; throws on the first violation.
JsonScan scan_json(const std::string& text, const std::string& name, const JsonLimits& limits);

// scan_json, then the document.
nlohmann::json parse_json(const std::string& text, const std::string& name,
                          const JsonLimits& limits);

// Reads the regular file `path` (the size checked before anything is allocated) and
// parse_json's its text.
nlohmann::json read_json_file(const std::filesystem::path& path, const JsonLimits& limits);

// The heap bytes `document` occupies under the same model scan_json uses (tests hold the
// two to each other, and the model to the process's resident set).
std::uint64_t json_memory_estimate(const nlohmann::json& document);

// A heap block of `bytes` as this process's allocator rounds it (glibc's chunks below
// 256 KiB, src/core/large_pages above): what memory estimates count an allocation as.
std::uint64_t heap_block_bytes(std::uint64_t bytes);

}  // namespace glint
