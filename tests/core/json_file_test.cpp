// The one JSON reader (glint/core/json_file.h): every rule it checks, the places its errors
// name, and its memory model against the documents it builds.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/core/error.h"
#include "glint/core/json_file.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& text, const JsonLimits& limits = {}) {
  try {
    parse_json(text, "doc.json", limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string nested(int depth) {
  return std::string(size_t(depth), '[') + std::string(size_t(depth), ']');
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "json_file";
  fs::create_directories(dir);
  return dir / name;
}

TEST_CASE("json_file: nesting deeper than the limit is refused at its place, never recursed") {
  CHECK(error_of(nested(64)).empty());
  CHECK(error_of(nested(65)) ==
        "doc.json: /0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/"
        "0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0: nested deeper than 64 arrays and "
        "objects (glint's limit for a JSON document)");
  // The issue's document: 10,000 deep crashed compare_json's walk; 100,000 the merge.
  CHECK(error_of(nested(100000)).find("nested deeper than 64") != std::string::npos);
  CHECK(error_of(R"({"a": {"b": [1, {"c": )" + nested(70) + "}]}}")
            .rfind("doc.json: /a/b/1/c/0/0/0/", 0) == 0);
  JsonLimits shallow;
  shallow.max_depth = 2;
  CHECK(error_of(R"({"a": {"b": 1}})", shallow).empty());
  CHECK(error_of(R"({"a": {"b": []}})", shallow) ==
        "doc.json: /a/b: nested deeper than 2 arrays and objects (glint's limit for a JSON "
        "document)");
}

TEST_CASE("json_file: a key given twice in one object is refused, naming where") {
  CHECK(error_of(R"({"a": 1, "a": 2})") ==
        "doc.json: /a: duplicate key (given twice in one object)");
  CHECK(error_of(R"({"x": [{"k": 1}, {"k": 1, "k": 1}]})") ==
        "doc.json: /x/1/k: duplicate key (given twice in one object)");
  CHECK(error_of(R"([{"k": 1}, {"k": 2}])").empty());  // one per object is fine
}

TEST_CASE("json_file: NUL bytes, numbers beyond double and bad syntax name their line") {
  CHECK(error_of(std::string("{\"a\": 2}\0garbage", 16)) ==
        "doc.json: line 1: NUL byte at offset 8: not a JSON text file");
  CHECK(error_of("{\n\"a\": 1e999}") == "doc.json: line 2: number 1e999 is beyond double's range");
  const std::string digits(400, '7');
  CHECK(error_of("[\n\n" + digits + "]").rfind("doc.json: line 3: number 777", 0) == 0);
  CHECK(error_of("{\"a\": 1,\n}").rfind("doc.json: line 2: invalid JSON: parse error", 0) == 0);
  CHECK(error_of("[1] [2]").rfind("doc.json: line 1: invalid JSON: parse error", 0) == 0);
  CHECK(error_of("[\"\xff\"]").find("invalid JSON") != std::string::npos);  // not UTF-8
  CHECK(error_of("").find("invalid JSON") != std::string::npos);
}

TEST_CASE("json_file: the size cap and the memory budget are checked before building") {
  JsonLimits small;
  small.max_bytes = 10;
  CHECK(error_of("[1, 2, 3, 4, 5]", small) ==
        "doc.json: document of 15 bytes is larger than the limit of 10 bytes");
  JsonLimits budget;
  budget.max_memory = 1 << 20;
  budget.memory_source = "--max-memory 1M";  // the caller's words
  std::string flat = "[";
  for (int i = 0; i < 100000; ++i) flat += "[],";
  flat += "0]";
  try {
    parse_json(flat, "flat.json", budget);
    FAIL("a document over the budget was built");
  } catch (const MemoryBudgetError& e) {
    // The whole need, not the first value over it.
    CHECK(std::string(e.what()).rfind("flat.json: this document needs about ", 0) == 0);
    CHECK(std::string(e.what()).find(" for its 100002 values), over --max-memory 1M") !=
          std::string::npos);
  }
}

TEST_CASE("json_file: the scan's estimate is the model's figure for the built document") {
  for (
      const std::string& text :
      {std::string("{}"), std::string("[]"), std::string("[1, 2.5, true, null, \"s\"]"),
       std::string(
           R"({"a long key of more than fifteen bytes": "and a long value of more than fifteen", "b": [[], [[]], {}]})"),
       std::string("[\"") + std::string(999, 'x') + "\"]",
       std::string(R"({"projectors": [{"light": 0, "triangle": 17, "kept": [1, 2, 3, 4, 5]}]})")}) {
    CAPTURE(text);
    const JsonScan scan = scan_json(text, "doc.json", {});
    CHECK(scan.document_bytes == json_memory_estimate(parse_json(text, "doc.json", {})));
  }
  // 2^20 elements of 16 bytes: a 16 MiB block, in whole 2 MiB pages, and the 8 MiB of the
  // blocks it outgrew, which the allocator keeps.
  std::string big = "[0";
  for (int i = 1; i < (1 << 20); ++i) big += ",0";
  big += "]";
  CHECK(scan_json(big, "big.json", {}).document_bytes == 32 + (std::uint64_t(24) << 20));
  CHECK(scan_json(big, "big.json", {}).values == (1u << 20) + 1);
}

TEST_CASE("json_file: only regular files are read, a FIFO is refused without waiting") {
  const fs::path fifo = scratch("fifo.json");
  fs::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH_AS(read_json_file(fifo, {}),
                       (fifo.string() + ": not a regular file (a FIFO)").c_str(), InputError);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
  const fs::path dir = scratch("folder.json");
  fs::create_directories(dir);
  CHECK_THROWS_WITH_AS(read_json_file(dir, {}),
                       (dir.string() + ": is a directory, not a regular file").c_str(), InputError);
  CHECK_THROWS_WITH_AS(read_json_file(scratch("none.json"), {}),
                       (scratch("none.json").string() + ": no such file").c_str(), InputError);
  const fs::path good = scratch("good.json");
  std::ofstream(good) << R"({"a": [1, 2]})";
  CHECK(read_json_file(good, {})["a"][1] == 2);
  JsonLimits cap;
  cap.max_bytes = 4;
  CHECK_THROWS_WITH_AS(
      read_json_file(good, cap),
      (good.string() + ": file of 13 bytes is larger than the limit of 4 bytes").c_str(),
      InputError);
}

}  // namespace
}  // namespace glint
