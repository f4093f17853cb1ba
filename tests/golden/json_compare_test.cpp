// compare_json on hand-made documents shaped like the projectors JSON and a curvature summary.
#include <doctest/doctest.h>

#include "glint/golden/json_compare.h"

using glint::golden::compare_json;
using glint::golden::JsonTolerance;
using json = nlohmann::json;

namespace {

json projectors() {
  return json::parse(R"([
    {"light": 0, "triangle": 12, "position": [0.5, -0.25, 1.0], "kappa_max": 2.0,
     "relative_residual": 1e-12, "triangles": [3, 7, 9, 12], "visited": 40},
    {"light": 1, "triangle": 30, "position": [0.0, 0.0, -1.0], "kappa_max": 0.5,
     "relative_residual": 0.0, "triangles": [30], "visited": 6}
  ])");
}

JsonTolerance tight() {
  JsonTolerance t;
  t.number = {1e-9, 1e-9};
  return t;
}

}  // namespace

TEST_CASE("identical documents are equal and every leaf is counted") {
  const auto d = compare_json(projectors(), projectors(), tight());
  CHECK(d.equal);
  CHECK(d.difference_count == 0);
  CHECK(d.floats_compared == 10);    // per projector: position (3), kappa_max, residual
  CHECK(d.integers_compared == 11);  // light, triangle, triangles, visited
  CHECK(d.max_abs_error == 0);
}

TEST_CASE("a float within the absolute tolerance passes, beyond it fails with its pointer") {
  json b = projectors();
  b[0]["position"][1] = -0.25 + 5e-10;
  auto d = compare_json(projectors(), b, tight());
  CHECK(d.equal);
  CHECK(d.max_abs_error == doctest::Approx(5e-10).epsilon(1e-3));
  CHECK(d.max_abs_pointer == "/0/position/1");
  b[0]["position"][1] = -0.25 + 1e-6;
  d = compare_json(projectors(), b, tight());
  CHECK_FALSE(d.equal);
  REQUIRE(d.differences.size() == 1);
  CHECK(d.differences[0].rfind("/0/position/1: differs by", 0) == 0);
}

TEST_CASE("relative tolerance covers large values, absolute covers values near zero") {
  JsonTolerance t;
  t.number = {1e-12, 1e-6};
  json a = {{"kappa_max", 1e6}, {"tiny", 1e-13}};
  json b = {{"kappa_max", 1e6 + 0.5}, {"tiny", 2e-13}};  // 5e-7 relative; 1e-13 absolute
  CHECK(compare_json(a, b, t).equal);
  b["kappa_max"] = 1e6 + 2;  // 2e-6 relative
  CHECK_FALSE(compare_json(a, b, t).equal);
}

TEST_CASE("a per-field tolerance applies to that key and its array elements only") {
  JsonTolerance t = tight();
  t.fields["relative_residual"] = {1e-6, 0};
  json b = projectors();
  b[0]["relative_residual"] = 5e-7;
  CHECK(compare_json(projectors(), b, t).equal);
  b[0]["kappa_max"] = 2.0 + 5e-7;  // not covered by the field's tolerance
  CHECK_FALSE(compare_json(projectors(), b, t).equal);
}

TEST_CASE("kept-triangle ids must be identical: one id off fails whatever the tolerance") {
  JsonTolerance loose;
  loose.number = {1e9, 1};
  json b = projectors();
  b[0]["triangles"][2] = 10;
  const auto d = compare_json(projectors(), b, loose);
  CHECK_FALSE(d.equal);
  REQUIRE(d.differences.size() == 1);
  CHECK(d.differences[0] ==
        "/0/triangles: integer list differs: golden 4, new 4 entries; missing in new [9], added "
        "in new [10]");
}

TEST_CASE("structure must be identical: length, keys and types") {
  JsonTolerance loose;
  loose.number = {1e9, 1};
  json b = projectors();
  b[1]["triangles"].push_back(31);
  auto d = compare_json(projectors(), b, loose);
  CHECK_FALSE(d.equal);
  CHECK(d.differences[0] ==
        "/1/triangles: integer list differs: golden 1, new 2 entries; missing in new [], added in "
        "new [31]");
  b = projectors();
  b[1]["triangles"] = json::array();  // every kept triangle lost
  d = compare_json(projectors(), b, loose);
  CHECK(d.differences[0].find("missing in new [30]") != std::string::npos);
  b = projectors();
  b.erase(1);  // a lost projector: the list of projectors is shorter
  d = compare_json(projectors(), b, loose);
  CHECK(d.differences[0].find("array length differs: golden 2, new 1") != std::string::npos);

  b = projectors();
  b[0].erase("visited");
  b[0]["extra"] = 1;
  d = compare_json(projectors(), b, loose);
  CHECK(d.difference_count == 2);
  CHECK(d.differences[0] == "/0/visited: missing in new");
  CHECK(d.differences[1] == "/0/extra: only in new");

  b = projectors();
  b[0]["visited"] = 40.0;  // an integer written as a float is a type change
  d = compare_json(projectors(), b, loose);
  CHECK_FALSE(d.equal);
  CHECK(d.differences[0] == "/0/visited: type differs: golden integer, new float");

  b = projectors();
  b.push_back(b[0]);  // an extra projector
  CHECK_FALSE(compare_json(projectors(), b, loose).equal);
}

TEST_CASE("strings, booleans and null compare exactly, a curvature-summary shape") {
  const json a = {
      {"mesh", "torus"}, {"closed", true}, {"kappa_max", {{"median", 2.5}}}, {"note", nullptr}};
  json b = a;
  CHECK(compare_json(a, b, tight()).equal);
  b["closed"] = false;
  CHECK_FALSE(compare_json(a, b, tight()).equal);
  b = a;
  b["mesh"] = "torus2";
  CHECK_FALSE(compare_json(a, b, tight()).equal);
}

TEST_CASE("many differences are all counted, only the first ones listed") {
  json a = json::array(), b = json::array();
  for (int i = 0; i < 100; ++i) a.push_back({{"id", i}}), b.push_back({{"id", i + 1}});
  const auto d = compare_json(a, b, tight());
  CHECK(d.difference_count == 100);
  CHECK(d.differences.size() == size_t(glint::golden::JsonDiff::kMaxListed));
  CHECK(d.differences[0] == "/0/id: integer differs: golden 0, new 1");
}

TEST_CASE("ignored keys are not compared, at any depth, on either side") {
  JsonTolerance t = tight();
  t.ignore = {"visited"};
  json b = projectors();
  b[0]["visited"] = 41;  // glint's walk counter: a port need not match it
  b[1].erase("visited");
  CHECK(compare_json(projectors(), b, t).equal);
  CHECK_FALSE(compare_json(projectors(), b, tight()).equal);
  b[0]["triangles"][0] = 4;  // everything else still is
  CHECK_FALSE(compare_json(projectors(), b, t).equal);
}
