// glint/golden/junit.h -- `--junit FILE` of `glint golden check` and `glint port check`:
// the JUnit XML that CI systems (GitLab, Jenkins, GitHub test reporters) read.
//
// One <testsuite> named after the command ("glint golden check", "glint port check"), one
// <testcase classname="glint.golden|glint.port" name="NAME"> per scene in the order given,
// with time = the scene's render time in seconds (0 for a port: nothing is rendered):
//   PASS     an empty testcase
//   WARN     passes; <system-out> holds "WARN: " and the figures
//   FAIL     <failure type="FAIL" message="the one-line message">the figures</failure>
//   MISSING  <failure type="MISSING" ...>
//   ERROR    <error type="ERROR" ...>
// The figures: max error and where, mean error, pixels over fail and warn, the largest
// failing cluster and the highlight-coverage counts when checked, the documents' status and
// max error. The suite's tests/failures/errors/skipped attributes count the cases (skipped is
// always 0: a scene is never skipped). Text is valid UTF-8 and XML-escaped: control characters
// and bytes outside UTF-8 are written as \xNN (core/input_file.h, printable_text).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "glint/golden/golden_check.h"

namespace glint::golden {

// The figures of one scene as plain text, one per line (also the console's WARN lines).
std::string scene_figures(const SceneCheck& check);

// "image.exr computed by the port, projectors.json ..., curvature.json not provided" (port
// checks; empty otherwise).
std::string stage_list(const SceneCheck& check);

// `properties` (name, value) go into the testsuite's <properties> (the glint that ran:
// glint.version, glint.commit, glint.libraries), in the order given; none: no element.
std::string junit_xml(const std::string& suite, const std::string& classname,
                      const std::vector<SceneCheck>& checks,
                      const std::vector<std::pair<std::string, std::string>>& properties = {});

}  // namespace glint::golden
