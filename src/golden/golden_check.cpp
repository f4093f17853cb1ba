// Golden checks and updates: render, compare (diff module, json_compare), rewrite.
#include "glint/golden/golden_check.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/stopwatch.h"
#include "glint/curvature/curvature_report.h"
#include "glint/highlight/projector_set.h"
#include "glint/image/read_image.h"
#include "glint/image/write_image.h"

namespace glint {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr const char* kImageFile = "image.exr";

std::string figure(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

json read_json_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "cannot open");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path.string(), "", std::string("not valid JSON: ") + e.what());
  }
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
DiffResult exact_diff(const Image& golden, const Image& candidate) {
  DiffThresholds exact;
  exact.fail = exact.warn = 0;
  return diff_images(golden, candidate, exact);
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

std::map<std::string, json> stage_documents(const PreparedScene& prepared,
                                            const FrameResult& frame) {
  std::map<std::string, json> documents;
  // Scenes with highlights run the curvature and highlight stages; their data is golden too.
  // A new stage's document is one more line here: check and update pick it up by name.
  if (prepared.highlights) {
    documents["curvature.json"] = curvature_summary(prepared.highlights->curvature);
    documents["projectors.json"] = highlight::projectors_to_json(frame.projectors);
  }
  return documents;
}

GoldenOutputs render_golden_outputs(const Scene& scene, ThreadPool& pool) {
  GoldenOutputs out;
  const Stopwatch prepare;
  const PreparedScene prepared = prepare_scene(scene, pool);
  out.prepare_ms = prepare.ms();
  FrameResult frame = render_frame(scene, prepared, FrameRequest{}, pool);
  out.frame_ms = frame.times.total;
  out.documents = stage_documents(prepared, frame);
  out.image = std::move(frame.image);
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

SceneCheck check_scene(const GoldenScene& scene, const fs::path& golden_dir,
                       const GoldenManifest& manifest, ThreadPool& pool) {
  SceneCheck c;
  c.name = scene.name;
  c.image.verdict = DiffResult::Verdict::kFileError;
  const std::string create = "create it with `glint golden update --only " + scene.name + "`";
  try {
    c.tolerances = manifest.for_scene(scene.name);
    const GoldenOutputs out = render_golden_outputs(load_scene(scene.scene_file), pool);
    c.prepare_ms = out.prepare_ms, c.frame_ms = out.frame_ms;
    c.rendered = out.image;

    const fs::path folder = golden_dir / scene.name;
    const fs::path image_path = folder / kImageFile;
    if (!fs::exists(image_path)) {
      c.status = SceneCheck::Status::kMissing;
      c.message = "no golden image " + image_path.string() + ": " + create;
      return c;
    }
    c.golden = read_image(image_path);
    c.image = diff_images(c.golden, c.rendered, c.tolerances.image);

    std::vector<std::string> problems;
    using V = DiffResult::Verdict;
    if (c.image.verdict != V::kPass && c.image.verdict != V::kWarn)
      problems.push_back("image: " + c.image.reason);

    std::vector<std::string> names = golden_documents(folder);
    for (const auto& [name, doc] : out.documents) names.push_back(name);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (const auto& name : names) {
      DocumentCheck d;
      d.file = name;
      const auto it = out.documents.find(name);
      const bool in_golden = fs::exists(folder / name);
      if (!in_golden) {
        d.status = DocumentCheck::Status::kMissingGolden;
        problems.push_back(name + ": the renderer provides it, the golden lacks it (" + create +
                           ")");
      } else if (it == out.documents.end()) {
        d.status = DocumentCheck::Status::kMissingNew;
        problems.push_back(name + ": in the golden, but the renderer no longer provides it");
      } else {
        d.diff = compare_json(read_json_file(folder / name), it->second, c.tolerances.json);
        d.status = d.diff.equal ? DocumentCheck::Status::kPass : DocumentCheck::Status::kFail;
        if (!d.diff.equal)
          problems.push_back(name + ": " + std::to_string(d.diff.difference_count) +
                             " difference(s), first " + d.diff.differences.front());
      }
      c.documents.push_back(std::move(d));
    }

    if (!problems.empty()) {
      c.status = SceneCheck::Status::kFail;
      for (size_t i = 0; i < problems.size(); ++i) c.message += (i ? "; " : "") + problems[i];
    } else if (c.image.verdict == V::kWarn) {
      c.status = SceneCheck::Status::kWarn;
      c.message = "image: " + c.image.reason;
    } else {
      c.status = SceneCheck::Status::kPass;
    }
  } catch (const std::exception& e) {
    c.status = SceneCheck::Status::kError;
    c.message = e.what();
  }
  return c;
}

SceneUpdate update_scene(const GoldenScene& scene, const fs::path& golden_dir, ThreadPool& pool) {
  SceneUpdate u;
  u.name = scene.name;
  const GoldenOutputs out = render_golden_outputs(load_scene(scene.scene_file), pool);
  const fs::path folder = golden_dir / scene.name;
  const std::string prefix = scene.name + "/";

  FileChange image{prefix + kImageFile, FileChange::Kind::kUnchanged, ""};
  const fs::path image_path = folder / kImageFile;
  if (!fs::exists(image_path)) {
    image.kind = FileChange::Kind::kCreated;
  } else {
    DiffResult d;
    try {
      d = exact_diff(read_image(image_path), out.image);
    } catch (const InputError&) {
      d.verdict = DiffResult::Verdict::kFileError;  // an unreadable golden is replaced
    }
    if (d.verdict != DiffResult::Verdict::kPass) {
      image.kind = FileChange::Kind::kChanged;
      if (d.verdict == DiffResult::Verdict::kFail)
        image.how_much = "max error " + figure(d.max_error) + " at (" + std::to_string(d.max_x) +
                         ", " + std::to_string(d.max_y) + ") " + d.max_channel + ", mean " +
                         figure(d.mean_error) + ", " + std::to_string(d.pixels_over_fail) + " of " +
                         std::to_string(d.pixels) + " pixels differ";
      else
        image.how_much = d.reason.empty() ? "unreadable golden replaced" : d.reason;
    }
  }
  if (image.kind != FileChange::Kind::kUnchanged) write_exr(image_path, out.image);
  u.files.push_back(image);

  for (const auto& [name, doc] : out.documents) {
    FileChange f{prefix + name, FileChange::Kind::kUnchanged, ""};
    const fs::path path = folder / name;
    if (!fs::exists(path)) {
      f.kind = FileChange::Kind::kCreated;
    } else {
      json old;
      try {
        old = read_json_file(path);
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

}  // namespace glint
