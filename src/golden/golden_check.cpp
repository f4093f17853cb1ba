// Golden checks and updates: render, compare (diff module, json_compare), rewrite.
#include "glint/golden/golden_check.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/json_file.h"
#include "glint/core/stopwatch.h"
#include "glint/curvature/curvature_report.h"
#include "glint/diff/flip_report.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/read_image.h"
#include "glint/image/write_image.h"

namespace glint::golden {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr const char* kImageFile = "image.exr";
constexpr const char* kHighlightFile = "highlight.exr";

std::string figure(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A golden's per-stage document, under the limits of every JSON input (core/json_file.h).
json read_golden_document(const fs::path& path) {
  JsonLimits limits;
  limits.max_bytes = kStageJsonBytes;
  return read_json_file(path, limits);
}

// The documents present in a golden scene folder: every *.json in it.
std::vector<std::string> golden_documents(const fs::path& folder) {
  std::vector<std::string> names;
  if (!fs::is_directory(folder)) return names;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Bit-for-bit image comparison, for update's "changed?" (fail = warn = 0).
diff::DiffResult exact_diff(const image::Image& golden, const image::Image& candidate) {
  diff::DiffThresholds exact;
  exact.fail = exact.warn = 0;
  return diff::diff_images(golden, candidate, exact);
}

}  // namespace

std::vector<GoldenScene> list_scenes(const fs::path& scenes_dir) {
  if (!fs::is_directory(scenes_dir))
    throw InputError(scenes_dir.string(), "", "no such scene folder");
  std::vector<GoldenScene> scenes;
  for (const auto& entry : fs::directory_iterator(scenes_dir))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      scenes.push_back({entry.path().stem().string(), entry.path()});
  if (scenes.empty()) throw InputError(scenes_dir.string(), "", "holds no *.json scene");
  std::sort(scenes.begin(), scenes.end(),
            [](const GoldenScene& a, const GoldenScene& b) { return a.name < b.name; });
  return scenes;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("--shard takes K/N with 1 <= K <= N, got '" + text + "'");
    return std::stoi(s);
  };
  if (slash == std::string::npos)
    throw std::invalid_argument("--shard takes K/N with 1 <= K <= N, got '" + text + "'");
  Shard s{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw std::invalid_argument("--shard takes K/N with 1 <= K <= N, got '" + text + "'");
  return s;
}

std::vector<GoldenScene> select_shard(const std::vector<GoldenScene>& scenes, Shard shard) {
  std::vector<GoldenScene> out;
  for (size_t i = 0; i < scenes.size(); ++i)
    if (int(i % size_t(shard.count)) == shard.index - 1) out.push_back(scenes[i]);
  return out;
}

std::map<std::string, json> stage_documents(const render::PreparedScene& prepared,
                                            const render::FrameResult& frame) {
  std::map<std::string, json> documents;
  // Scenes with highlights run the curvature and highlight stages; their data is golden too.
  // A new stage's document is one more line here: check and update pick it up by name.
  if (prepared.highlights) {
    documents["curvature.json"] = curvature::curvature_summary(prepared.highlights->curvature);
    documents["projectors.json"] = highlight::projectors_to_json(frame.projectors);
  }
  return documents;
}

GoldenOutputs render_golden_outputs(const scene::Scene& scene, ThreadPool& pool) {
  GoldenOutputs out;
  const Stopwatch prepare;
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  out.prepare_ms = prepare.ms();
  render::FrameRenderer renderer(scene, prepared, pool);
  {
    const render::FrameResult& frame = renderer.render(render::FrameRequest{});
    out.frame_ms = frame.times.total;
    out.documents = stage_documents(prepared, frame);
    out.image = frame.image;
  }
  if (prepared.highlights) {
    // The coverage comes from a second frame with the AOV: the golden image above stays the
    // plain frame's (tiled) pixels, whatever the AOV path does.
    render::FrameRequest with_coverage;
    with_coverage.aovs = {render::Aov::kHighlight};
    const render::FrameResult& frame = renderer.render(with_coverage);
    const int c = frame.image.channel_index("highlight");
    GLINT_CHECK(c >= 0);
    out.highlight.width = frame.image.width, out.highlight.height = frame.image.height;
    out.highlight.channels = {"highlight"};
    out.highlight.pixels.resize(size_t(frame.image.width) * size_t(frame.image.height));
    for (int y = 0; y < frame.image.height; ++y)
      for (int x = 0; x < frame.image.width; ++x)
        out.highlight.at(x, y, 0) = frame.image.at(x, y, c);
  }
  return out;
}

image::Image position_tolerated(const image::Image& golden, const image::Image& candidate,
                                const std::vector<std::string>& channels, double delta) {
  image::Image out = candidate;
  if (!(delta > 0) || golden.width != candidate.width || golden.height != candidate.height)
    return out;
  const std::vector<std::string>& names = channels.empty() ? golden.channels : channels;
  const int w = golden.width, h = golden.height;
  for (const std::string& name : names) {
    const int gc = golden.channel_index(name), cc = candidate.channel_index(name);
    if (gc < 0 || cc < 0) return candidate;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double g = golden.at(x, y, gc), c = candidate.at(x, y, cc);
        if (!std::isfinite(g) || !std::isfinite(c)) continue;
        double slope = 0;  // G(p): the golden's largest step to a neighbour
        for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, h - 1); ++ny)
          for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, w - 1); ++nx) {
            const double n = golden.at(nx, ny, gc);
            if (std::isfinite(n)) slope = std::max(slope, std::fabs(n - g));
          }
        const double d = c - g, allowed = delta * slope;
        out.at(x, y, cc) =
            std::fabs(d) <= allowed ? float(g) : float(g + (d > 0 ? d - allowed : d + allowed));
      }
  }
  return out;
}

const char* status_name(SceneCheck::Status status) {
  switch (status) {
    case SceneCheck::Status::kPass:
      return "PASS";
    case SceneCheck::Status::kWarn:
      return "WARN";
    case SceneCheck::Status::kFail:
      return "FAIL";
    case SceneCheck::Status::kMissing:
      return "MISSING";
    default:
      return "ERROR";
  }
}

namespace {

// The projectors per light and their seed triangles, golden against candidate: what a port
// must reproduce exactly, said in the words of the stage rather than as JSON pointers.
std::vector<std::string> projector_structure(const json& golden, const json& candidate) {
  std::vector<std::string> problems;
  auto seeds = [](const json& doc) {
    std::map<int64_t, std::vector<int64_t>> by_light;
    if (!doc.is_object() || !doc.contains("projectors") || !doc["projectors"].is_array())
      return by_light;
    for (const auto& p : doc["projectors"])
      if (p.is_object() && p.contains("light") && p["light"].is_number_integer() &&
          p.contains("triangle") && p["triangle"].is_number_integer())
        by_light[p["light"].get<int64_t>()].push_back(p["triangle"].get<int64_t>());
    return by_light;
  };
  const auto g = seeds(golden), c = seeds(candidate);
  std::set<int64_t> lights;
  for (const auto& [l, v] : g) lights.insert(l);
  for (const auto& [l, v] : c) lights.insert(l);
  for (const int64_t light : lights) {
    const auto gi = g.find(light), ci = c.find(light);
    const std::vector<int64_t> gs = gi == g.end() ? std::vector<int64_t>{} : gi->second;
    const std::vector<int64_t> cs = ci == c.end() ? std::vector<int64_t>{} : ci->second;
    if (gs == cs) continue;
    std::vector<int64_t> a = gs, b = cs, missing, added;
    std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(missing));
    std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(added));
    auto list = [](const std::vector<int64_t>& v) {
      std::string s;
      for (const auto t : v) s += (s.empty() ? "" : ",") + std::to_string(t);
      return "[" + s + "]";
    };
    problems.push_back("projectors.json: light " + std::to_string(light) + ": " +
                       std::to_string(cs.size()) + " projector(s), golden " +
                       std::to_string(gs.size()) + "; seed triangles missing " + list(missing) +
                       ", added " + list(added));
  }
  return problems;
}

// A port's principal frames turned to the golden's sign (turned_frames, frames_turned_to_golden).
// The sign of e_max is the line field's arbitrary choice (highlight/specular_points.cpp,
// interpolate_frame: the average of the vertices' directions measured from vertex 0's), so
// where that average lies near 90 degrees from vertex 0's direction, 1e-8 of float
// barycentrics flips it: the same frame turned by pi about the normal (e_max, e_min, right
// and up all negated, the traced footprint's rays renumbered by half a turn). That turn is
// accepted, as one sign per projector; a reflection (one of e_max, e_min negated) is not,
// and what the turn does to an asymmetric texture is the image's to judge.
// The projectors (by index) whose candidate frame is the golden's turned by pi: e_max and
// e_min both point against the golden's. Read only, so that a document needing no turn is
// not copied (a port's projectors.json may be tens of megabytes).
std::vector<size_t> turned_frames(const json& golden, const json& candidate) {
  auto vec = [](const json& p, const char* key) -> const json* {
    if (!p.is_object() || !p.contains(key)) return nullptr;
    const json& v = p[key];
    if (!v.is_array() || v.size() != 3) return nullptr;
    for (const auto& x : v)
      if (!x.is_number()) return nullptr;
    return &v;
  };
  auto dot = [](const json& a, const json& b) {
    double s = 0;
    for (size_t i = 0; i < 3; ++i) s += a[i].get<double>() * b[i].get<double>();
    return s;
  };
  std::vector<size_t> turned;
  if (!golden.is_object() || !golden.contains("projectors") || !golden["projectors"].is_array() ||
      !candidate.is_object() || !candidate.contains("projectors") ||
      !candidate["projectors"].is_array())
    return turned;
  const json &gp = golden["projectors"], &cp = candidate["projectors"];
  for (size_t i = 0; i < std::min(gp.size(), cp.size()); ++i) {
    const json *ge = vec(gp[i], "e_max"), *gn = vec(gp[i], "e_min");
    const json *ce = vec(cp[i], "e_max"), *cn = vec(cp[i], "e_min");
    if (ge && gn && ce && cn && dot(*ge, *ce) < 0 && dot(*gn, *cn) < 0) turned.push_back(i);
  }
  return turned;
}

// `candidate` with the frames of projectors `turned` (turned_frames) turned back by pi.
json frames_turned_to_golden(json candidate, const std::vector<size_t>& turned) {
  for (const size_t i : turned) {
    json& p = candidate["projectors"][i];
    for (const char* key : {"e_max", "e_min", "right", "up"})
      if (p.contains(key) && p[key].is_array())
        for (auto& x : p[key])
          if (x.is_number()) x = -x.get<double>();
    // The traced footprint's rays are numbered from e_max (docs/porting.md, "The traced
    // footprint"): turned by pi, ray k is the golden's ray k + rays/2.
    if (!p.contains("traced")) continue;
    json& traced = p["traced"];
    if (!traced.is_object() || !traced.contains("rays") || !traced["rays"].is_number_integer())
      continue;
    const int64_t n = traced["rays"].get<int64_t>();
    for (auto& [key, v] : traced.items())
      if (n > 0 && n % 2 == 0 && v.is_array() && int64_t(v.size()) == n) {
        json renumbered = json::array();
        for (int64_t k = 0; k < n; ++k) renumbered.push_back(v[size_t((k + n / 2) % n)]);
        v = std::move(renumbered);
      }
  }
  return candidate;
}

// What made an image comparison fail or warn, in a word (SceneCheck::reasons).
std::string image_reason(const diff::DiffResult& r) {
  using V = diff::DiffResult::Verdict;
  if (r.verdict == V::kMismatch) return "size or channels";
  if (r.nonfinite_unmatched > 0) return "non-finite";
  if (r.pixels_over_hardfail > 0 || r.pixels_over_hardwarn > 0) return "hardfail";
  return "count";
}

image::Image read_coverage(const fs::path& path) {
  image::Image m = image::read_image(path);
  if (m.channel_index("highlight") < 0)
    throw InputError(path.string(), "", "no channel \"highlight\"");
  return m;
}

}  // namespace

void judge_outputs(SceneCheck& c, const fs::path& golden_dir, const CandidateOutputs& candidate,
                   bool port, ThreadPool* pool) {
  using V = diff::DiffResult::Verdict;
  const fs::path folder = golden_dir / c.name;
  const std::string create = "create it with `glint golden update --only " + c.name + "`";
  std::vector<std::string> problems, warnings;
  c.reasons.clear();
  std::vector<std::string> warn_reasons;
  const fs::path image_path = folder / kImageFile;
  c.golden_file = image_path.string();
  // What the figures are of: the candidate itself, or less a sub-pixel position error where
  // the tolerances forgive one (the port tier); the report and FLIP keep the candidate.
  image::Image judged;
  if (candidate.image) {
    c.rendered = *candidate.image;
    c.golden = image::read_image(image_path);
    judged = position_tolerated(c.golden, c.rendered, c.tolerances.image.channels,
                                c.tolerances.structure.position);
    c.image = diff::diff_images(c.golden, judged, c.tolerances.image);
    if (c.image.verdict != V::kPass && c.image.verdict != V::kWarn) {
      problems.push_back("image: " + c.image.reason);
      c.reasons.push_back(image_reason(c.image));
    } else if (c.image.verdict == V::kWarn) {
      const diff::DiffThresholds& t = c.tolerances.image;
      if (port && t.warn == t.fail && t.warnpercent < t.failpercent) {
        // The port tier's count level: the same pixels as fail counts, a lower share.
        std::ostringstream m;
        m.precision(4);
        m << "image: " << c.image.pixels_over_warn << " pixels ("
          << 100.0 * double(c.image.pixels_over_warn) / double(std::max<int64_t>(c.image.pixels, 1))
          << "%) over " << t.warn << ", over the warn level " << t.warnpercent << "% (fails over "
          << t.failpercent << "%)";
        warnings.push_back(m.str());
      } else {
        warnings.push_back("image: " + c.image.reason);
      }
      warn_reasons.push_back(image_reason(c.image));
    }
  } else {
    c.not_provided.push_back(kImageFile);
  }

  const StructureTolerances& st = c.tolerances.structure;
  const fs::path coverage_path = folder / kHighlightFile;
  const bool compared =
      c.image.verdict == V::kPass || c.image.verdict == V::kWarn || c.image.verdict == V::kFail;
  if (candidate.image && compared && st.enabled()) {
    c.structure_checked = true;
    const diff::DiffThresholds& t = c.tolerances.image;
    const std::vector<uint8_t> over =
        diff::over_mask(c.golden, judged, c.image.channels, t.fail, t.failrel);
    c.clusters = diff::find_clusters(over, c.golden.width, c.golden.height);
    const diff::PixelCluster& big = c.clusters.largest;
    const std::string where = " in (" + std::to_string(big.x0) + ", " + std::to_string(big.y0) +
                              ")-(" + std::to_string(big.x1) + ", " + std::to_string(big.y1) + ")";
    if (st.max_cluster > 0 && big.pixels > st.max_cluster) {
      problems.push_back("image: " + std::to_string(big.pixels) +
                         " failing pixels touch each other" + where + ", more than the " +
                         std::to_string(st.max_cluster) + " allowed in one cluster");
      c.reasons.push_back("cluster");
    } else if (st.warn_cluster > 0 && big.pixels > st.warn_cluster) {
      warnings.push_back("image: largest failing cluster " + std::to_string(big.pixels) + " px" +
                         where + ", over the warn level " + std::to_string(st.warn_cluster) +
                         " (fails over " + std::to_string(st.max_cluster) + ")");
      warn_reasons.push_back("cluster");
    }
    if (st.highlight_fail >= 0 && fs::exists(coverage_path)) {
      const image::Image coverage = read_coverage(coverage_path);
      if (coverage.width != c.golden.width || coverage.height != c.golden.height)
        throw InputError(coverage_path.string(), "", "size differs from image.exr");
      const int h = coverage.channel_index("highlight");
      const std::vector<uint8_t> tight =
          diff::over_mask(c.golden, judged, c.image.channels, st.highlight_fail, t.failrel);
      for (int y = 0; y < coverage.height; ++y)
        for (int x = 0; x < coverage.width; ++x) {
          if (!(coverage.at(x, y, h) > 0)) continue;
          ++c.highlight_pixels;
          c.highlight_over += tight[size_t(y) * size_t(coverage.width) + size_t(x)];
        }
      std::ostringstream s;
      s.precision(4);
      s << "image: " << c.highlight_over << " of the " << c.highlight_pixels
        << " pixels of the golden's highlight coverage over " << st.highlight_fail << " ("
        << 100.0 * double(c.highlight_over) / double(std::max<int64_t>(c.highlight_pixels, 1))
        << "%)";
      if (100.0 * double(c.highlight_over) >
          st.highlight_failpercent * double(c.highlight_pixels)) {
        s << ", more than the " << st.highlight_failpercent << "% allowed";
        problems.push_back(s.str());
        c.reasons.push_back("coverage");
      } else if (st.highlight_warnpercent >= 0 &&
                 100.0 * double(c.highlight_over) >
                     st.highlight_warnpercent * double(c.highlight_pixels)) {
        s << ", over the warn level " << st.highlight_warnpercent << "% (fails over "
          << st.highlight_failpercent << "%)";
        warnings.push_back(s.str());
        warn_reasons.push_back("coverage");
      }
    }
  }

  const FlipTolerances& ft = c.tolerances.flip;
  if (candidate.image && compared && ft.enabled) {
    diff::flip::Options options;  // the goldens are linear EXRs: HDR-FLIP
    options.ppd = ft.ppd;
    options.exposure = ft.exposure;
    ThreadPool one(1);
    c.flip = diff::flip::compare(c.golden, c.rendered, options, pool ? *pool : one);
    c.flip_checked = true;
    // Only the manifest's gates fail a scene; a NaN FLIP cannot judge has failed above.
    if (c.flip.computed) {
      const diff::flip::Judgement j = diff::flip::judge(c.flip, {ft.fail_mean, ft.fail_p95});
      if (j.verdict != diff::DiffResult::Verdict::kPass) {
        problems.push_back("image: " + j.reason);
        c.reasons.push_back("FLIP");
      }
    }
  }

  if (!port) {  // glint's own coverage is golden data like the image, bit for bit
    if (candidate.highlight && !fs::exists(coverage_path)) {
      problems.push_back(std::string(kHighlightFile) +
                         ": the renderer provides it, the golden lacks it (" + create + ")");
      c.reasons.push_back("missing golden " + std::string(kHighlightFile));
    } else if (!candidate.highlight && fs::exists(coverage_path)) {
      problems.push_back(std::string(kHighlightFile) +
                         ": in the golden, but the renderer no longer provides it");
      c.reasons.push_back("missing " + std::string(kHighlightFile));
    } else if (candidate.highlight) {
      const diff::DiffResult d =
          diff::diff_images(read_coverage(coverage_path), *candidate.highlight, c.tolerances.image);
      if (d.verdict != V::kPass && d.verdict != V::kWarn) {
        problems.push_back(std::string(kHighlightFile) + ": " + d.reason);
        c.reasons.push_back(kHighlightFile);
      }
    }
  }

  std::vector<std::string> names = golden_documents(folder);
  for (const auto& [name, doc] : candidate.documents) names.push_back(name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  for (const auto& name : names) {
    DocumentCheck d;
    d.file = name;
    const auto it = candidate.documents.find(name);
    const bool in_golden = fs::exists(folder / name);
    if (!in_golden) {
      d.status = DocumentCheck::Status::kMissingGolden;
      problems.push_back(
          name + (port ? ": the port provides it, the golden has none"
                       : ": the renderer provides it, the golden lacks it (" + create + ")"));
      c.reasons.push_back("missing golden " + name);
    } else if (it == candidate.documents.end()) {
      d.status = DocumentCheck::Status::kMissingNew;
      if (port) {
        c.not_provided.push_back(name);
      } else {
        problems.push_back(name + ": in the golden, but the renderer no longer provides it");
        c.reasons.push_back("missing " + name);
      }
    } else {
      const json golden_doc = read_golden_document(folder / name);
      const std::vector<size_t> turned = port && name == "projectors.json"
                                             ? turned_frames(golden_doc, it->second)
                                             : std::vector<size_t>{};
      d.diff = turned.empty()
                   ? compare_json(golden_doc, it->second, c.tolerances.json)
                   : compare_json(golden_doc, frames_turned_to_golden(it->second, turned),
                                  c.tolerances.json);
      d.status = d.diff.equal ? DocumentCheck::Status::kPass : DocumentCheck::Status::kFail;
      if (name == "projectors.json")
        for (auto& p : projector_structure(golden_doc, it->second)) {
          problems.push_back(p);
          c.reasons.push_back(name + " seeds");
        }
      if (!d.diff.equal) {
        const std::string& first = d.diff.differences.front();
        problems.push_back(name + ": " + std::to_string(d.diff.difference_count) +
                           " difference(s), first " + first);
        c.reasons.push_back(name + " " + first.substr(0, first.find(':')));
      } else if (c.tolerances.json.warn > 0 && d.diff.max_tolerance_used > c.tolerances.json.warn) {
        std::ostringstream m;
        m.precision(3);
        m << name << ": " << d.diff.max_tolerance_pointer << " uses "
          << 100 * d.diff.max_tolerance_used << "% of its tolerance, over the warn level "
          << 100 * c.tolerances.json.warn << "%";
        warnings.push_back(m.str());
        warn_reasons.push_back(name + " " + d.diff.max_tolerance_pointer);
      }
    }
    c.documents.push_back(std::move(d));
  }

  c.message.clear();
  if (!problems.empty()) {
    c.status = SceneCheck::Status::kFail;
    for (size_t i = 0; i < problems.size(); ++i) c.message += (i ? "; " : "") + problems[i];
  } else if (!warnings.empty()) {
    c.status = SceneCheck::Status::kWarn;
    for (size_t i = 0; i < warnings.size(); ++i) c.message += (i ? "; " : "") + warnings[i];
    c.reasons = warn_reasons;
  } else if (const auto stale =
                 std::find_if(c.documents.begin(), c.documents.end(),
                              [](const DocumentCheck& d) { return d.diff.max_abs_error > 0; });
             !port && stale != c.documents.end()) {
    // Within tolerance but not the same bits: the same build must reproduce its goldens
    // exactly, so this is a stale golden or another build's (the 1e-9 tolerance is tier 2's).
    c.status = SceneCheck::Status::kWarn;
    std::ostringstream m;
    m.precision(3);
    m << stale->file << ": within tolerance but not bit-identical (max abs error "
      << stale->diff.max_abs_error << " at " << stale->diff.max_abs_pointer << ")";
    c.message = m.str();
    c.reasons = {stale->file + " " + stale->diff.max_abs_pointer};
  } else {
    c.status = SceneCheck::Status::kPass;
  }
}

SceneCheck check_scene(const GoldenScene& scene, const fs::path& golden_dir,
                       const GoldenManifest& manifest, ThreadPool& pool) {
  SceneCheck c;
  c.name = scene.name;
  c.image.verdict = diff::DiffResult::Verdict::kFileError;
  const std::string create = "create it with `glint golden update --only " + scene.name + "`";
  try {
    c.tolerances = manifest.for_scene(scene.name);
    const GoldenOutputs out = render_golden_outputs(scene::load_scene(scene.scene_file), pool);
    c.prepare_ms = out.prepare_ms, c.frame_ms = out.frame_ms;
    c.rendered = out.image;
    const fs::path image_path = golden_dir / scene.name / kImageFile;
    if (!fs::exists(image_path)) {
      c.status = SceneCheck::Status::kMissing;
      c.message = "no golden image " + image_path.string() + ": " + create;
      c.reasons = {"missing golden image.exr"};
      return c;
    }
    CandidateOutputs candidate;
    candidate.image = &out.image;
    candidate.documents = out.documents;
    candidate.highlight = out.highlight.width > 0 ? &out.highlight : nullptr;
    judge_outputs(c, golden_dir, candidate, false, &pool);
  } catch (const std::exception& e) {
    c.status = SceneCheck::Status::kError;
    c.message = e.what();
    c.reasons = {"error"};
  }
  return c;
}

SceneUpdate update_scene(const GoldenScene& scene, const fs::path& golden_dir, ThreadPool& pool) {
  SceneUpdate u;
  u.name = scene.name;
  const GoldenOutputs out = render_golden_outputs(scene::load_scene(scene.scene_file), pool);
  const fs::path folder = golden_dir / scene.name;
  const std::string prefix = scene.name + "/";

  FileChange image{prefix + kImageFile, FileChange::Kind::kUnchanged, ""};
  const fs::path image_path = folder / kImageFile;
  if (!fs::exists(image_path)) {
    image.kind = FileChange::Kind::kCreated;
  } else {
    diff::DiffResult d;
    try {
      d = exact_diff(image::read_image(image_path), out.image);
    } catch (const InputError&) {
      d.verdict = diff::DiffResult::Verdict::kFileError;  // an unreadable golden is replaced
    }
    if (d.verdict != diff::DiffResult::Verdict::kPass) {
      image.kind = FileChange::Kind::kChanged;
      if (d.verdict == diff::DiffResult::Verdict::kFail)
        image.how_much = "max error " + figure(d.max_error) + " at (" + std::to_string(d.max_x) +
                         ", " + std::to_string(d.max_y) + ") " + d.max_channel + ", mean " +
                         figure(d.mean_error) + ", " + std::to_string(d.pixels_over_fail) + " of " +
                         std::to_string(d.pixels) + " pixels differ";
      else
        image.how_much = d.reason.empty() ? "unreadable golden replaced" : d.reason;
    }
  }
  if (image.kind != FileChange::Kind::kUnchanged) image::write_exr(image_path, out.image);
  u.files.push_back(image);

  const fs::path coverage_path = folder / kHighlightFile;
  if (out.highlight.width > 0) {
    FileChange f{prefix + kHighlightFile, FileChange::Kind::kUnchanged, ""};
    if (!fs::exists(coverage_path)) {
      f.kind = FileChange::Kind::kCreated;
    } else {
      diff::DiffResult d;
      try {
        d = exact_diff(image::read_image(coverage_path), out.highlight);
      } catch (const InputError&) {
        d.verdict = diff::DiffResult::Verdict::kFileError;
      }
      if (d.verdict != diff::DiffResult::Verdict::kPass)
        f.kind = FileChange::Kind::kChanged,
        f.how_much = d.reason.empty() ? "unreadable golden replaced" : d.reason;
    }
    if (f.kind != FileChange::Kind::kUnchanged) image::write_exr(coverage_path, out.highlight);
    u.files.push_back(f);
  } else if (fs::exists(coverage_path)) {
    fs::remove(coverage_path);
    u.files.push_back({prefix + kHighlightFile, FileChange::Kind::kRemoved, "no longer provided"});
  }

  for (const auto& [name, doc] : out.documents) {
    FileChange f{prefix + name, FileChange::Kind::kUnchanged, ""};
    const fs::path path = folder / name;
    if (!fs::exists(path)) {
      f.kind = FileChange::Kind::kCreated;
    } else {
      json old;
      try {
        old = read_golden_document(path);
      } catch (const InputError&) {
        old = nullptr;
      }
      if (old != doc) {
        f.kind = FileChange::Kind::kChanged;
        JsonTolerance exact;  // abs = rel = 0: every float difference is listed
        const JsonDiff d = compare_json(old, doc, exact);
        f.how_much = std::to_string(d.difference_count) + " difference(s), max abs " +
                     figure(d.max_abs_error) +
                     (d.differences.empty() ? "" : ", first " + d.differences.front());
      }
    }
    if (f.kind != FileChange::Kind::kUnchanged) write_text_atomically(path, doc.dump(2) + "\n");
    u.files.push_back(f);
  }
  for (const auto& name : golden_documents(folder)) {
    if (out.documents.count(name)) continue;
    fs::remove(folder / name);
    u.files.push_back({prefix + name, FileChange::Kind::kRemoved, "no longer provided"});
  }
  return u;
}

}  // namespace glint::golden
