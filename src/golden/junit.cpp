// JUnit XML for golden and port checks (see junit.h).
#include "glint/golden/junit.h"

#include <sstream>

#include "glint/core/input_file.h"
#include "glint/diff/flip_report.h"

namespace glint::golden {
namespace {

// XML text or attribute: valid UTF-8 whatever the input (a scene file name need not be; a
// control character is not allowed in XML 1.0), with core/input_file.h's printable_text on
// each line (newlines kept; backslashes too: a message quotes with them), then the five
// entities. Names are made printable_text before, losslessly, as in every report.
std::string xml(const std::string& raw) {
  std::string text;
  std::size_t start = 0;
  for (std::size_t nl; (nl = raw.find('\n', start)) != std::string::npos; start = nl + 1)
    text += printable_text(raw.substr(start, nl - start), true) + "\n";
  text += printable_text(raw.substr(start), true);
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

const char* document_status(DocumentCheck::Status s) {
  switch (s) {
    case DocumentCheck::Status::kPass:
      return "PASS";
    case DocumentCheck::Status::kFail:
      return "FAIL";
    case DocumentCheck::Status::kMissingGolden:
      return "NO GOLDEN";
    default:
      return "NOT PROVIDED";
  }
}

}  // namespace

std::string stage_list(const SceneCheck& c) {
  std::string s;
  for (const auto& [file, source] : c.stages) s += (s.empty() ? "" : ", ") + file + " " + source;
  return s;
}

std::string scene_figures(const SceneCheck& c) {
  std::ostringstream s;
  s.precision(6);
  using V = diff::DiffResult::Verdict;
  const diff::DiffResult& r = c.image;
  if (r.verdict == V::kPass || r.verdict == V::kWarn || r.verdict == V::kFail) {
    s << "max error " << r.max_error;
    if (r.max_x >= 0) s << " at (" << r.max_x << ", " << r.max_y << ") " << r.max_channel;
    s << "; mean error " << r.mean_error << "; pixels over fail " << c.tolerances.image.fail << ": "
      << r.pixels_over_fail << " of " << r.pixels << " (allowed " << c.tolerances.image.failpercent
      << "%); over warn " << c.tolerances.image.warn << ": " << r.pixels_over_warn << "\n";
    if (r.nonfinite_a + r.nonfinite_b > 0)
      s << "non-finite values: golden " << r.nonfinite_a << ", new " << r.nonfinite_b << "\n";
  }
  if (c.structure_checked) {
    const diff::PixelCluster& b = c.clusters.largest;
    s << "largest failing cluster " << b.pixels << " px";
    if (b.pixels > 0) s << " in (" << b.x0 << ", " << b.y0 << ")-(" << b.x1 << ", " << b.y1 << ")";
    s << " (allowed " << c.tolerances.structure.max_cluster << "), " << c.clusters.components
      << " cluster(s)";
    if (c.tolerances.structure.highlight_fail >= 0)
      s << "; highlight coverage: " << c.highlight_over << " of " << c.highlight_pixels
        << " px over " << c.tolerances.structure.highlight_fail;
    s << "\n";
  }
  if (c.flip_checked) {
    const diff::flip::Figures& f = c.flip.figures;
    if (c.flip.computed)
      s << "FLIP mean " << f.mean << ", weighted median " << f.weighted_median << ", p95 " << f.p95
        << ", p99 " << f.p99 << ", max " << f.max << " (" << diff::flip::describe(c.flip) << ")\n";
    else
      s << "FLIP not computed: " << c.flip.reason << "\n";
  }
  for (const auto& d : c.documents) {
    s << d.file << ": " << document_status(d.status);
    if (d.status == DocumentCheck::Status::kPass || d.status == DocumentCheck::Status::kFail)
      s << ", max abs error " << d.diff.max_abs_error << ", " << d.diff.difference_count
        << " difference(s)";
    s << "\n";
  }
  if (!c.not_provided.empty()) {
    s << "not provided:";
    for (const auto& f : c.not_provided) s << " " << f;
    s << "\n";
  }
  if (!c.stages.empty()) s << "stages: " << stage_list(c) << "\n";
  return s.str();
}

std::string junit_xml(const std::string& suite, const std::string& classname,
                      const std::vector<SceneCheck>& checks,
                      const std::vector<std::pair<std::string, std::string>>& properties) {
  int failures = 0, errors = 0;
  double total = 0;
  for (const auto& c : checks) {
    failures += c.status == SceneCheck::Status::kFail || c.status == SceneCheck::Status::kMissing;
    errors += c.status == SceneCheck::Status::kError;
    total += (c.prepare_ms + c.frame_ms) / 1000.0;
  }
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"" << xml(suite) << "\" tests=\"" << checks.size() << "\" failures=\""
    << failures << "\" errors=\"" << errors << "\">\n"
    << "<testsuite name=\"" << xml(suite) << "\" tests=\"" << checks.size() << "\" failures=\""
    << failures << "\" errors=\"" << errors << "\" skipped=\"0\" time=\"" << total << "\">\n";
  if (!properties.empty()) {
    s << "  <properties>\n";
    for (const auto& [name, value] : properties)
      s << "    <property name=\"" << xml(name) << "\" value=\"" << xml(value) << "\"/>\n";
    s << "  </properties>\n";
  }
  for (const auto& c : checks) {
    s << "  <testcase classname=\"" << xml(classname) << "\" name=\"" << xml(printable_text(c.name))
      << "\" time=\"" << (c.prepare_ms + c.frame_ms) / 1000.0 << "\"";
    const std::string figures = scene_figures(c);
    switch (c.status) {
      case SceneCheck::Status::kPass:
        s << "/>\n";
        break;
      case SceneCheck::Status::kWarn:
        s << ">\n    <system-out>WARN: " << xml(c.message) << "\n"
          << xml(figures) << "</system-out>\n  </testcase>\n";
        break;
      case SceneCheck::Status::kError:
        s << ">\n    <error type=\"ERROR\" message=\"" << xml(c.message) << "\">" << xml(figures)
          << "</error>\n  </testcase>\n";
        break;
      default:
        s << ">\n    <failure type=\"" << status_name(c.status) << "\" message=\"" << xml(c.message)
          << "\">" << xml(figures) << "</failure>\n  </testcase>\n";
    }
  }
  s << "</testsuite>\n</testsuites>\n";
  return s.str();
}

}  // namespace glint::golden
