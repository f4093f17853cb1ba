// Reports and JUnit carry the glint that made them (`glint --version`: cli/version.h), and the
// report's FLIP figures where the check computed them.
#include <doctest/doctest.h>

#include <fstream>

#include "glint/golden/golden_report.h"
#include "glint/golden/junit.h"

namespace fs = std::filesystem;
using namespace glint;
using json = nlohmann::json;

TEST_CASE("a report part and its page name the glint that made them") {
  const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "report-identity";
  fs::remove_all(dir);
  golden::SceneCheck c;
  c.name = "scene";
  c.status = golden::SceneCheck::Status::kPass;
  c.image.verdict = diff::DiffResult::Verdict::kFileError;  // no image compared
  golden::ReportContext context;
  context.tool = "glint port check";
  context.glint = {{"version", "9.8"},
                   {"commit", "abcdef123456"},
                   {"build", "Release"},
                   {"compiler", "GCC 12"},
                   {"libraries", {{"OpenEXR", "3.1.5"}}}};
  golden::write_golden_report(dir, {c}, context);
  std::ifstream in(dir / "report.json");
  const json report = json::parse(in);
  CHECK(report["glint"]["version"] == "9.8");
  CHECK(report["glint"]["commit"] == "abcdef123456");
  CHECK(report["scenes"][0]["flip"].is_null());  // no FLIP computed, none reported
  std::ifstream page(dir / "index.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  CHECK(html.find("glint: 9.8 (commit abcdef123456, Release, GCC 12); OpenEXR 3.1.5") !=
        std::string::npos);
}

TEST_CASE("JUnit's testsuite carries the properties it is given, escaped") {
  golden::SceneCheck c;
  c.name = "scene";
  c.status = golden::SceneCheck::Status::kPass;
  const std::string xml = golden::junit_xml("glint port check", "glint.port", {c},
                                            {{"glint.version", "glint 9.8 (commit <x>)"}});
  CHECK(xml.find("<properties>\n    <property name=\"glint.version\" value=\"glint 9.8 (commit "
                 "&lt;x&gt;)\"/>\n  </properties>") != std::string::npos);
  CHECK(golden::junit_xml("s", "c", {c}).find("<properties>") == std::string::npos);
}
