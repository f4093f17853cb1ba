// A port's outputs against the goldens (see port_check.h).
#include "glint/golden/port_check.h"

#include <algorithm>
#include <fstream>

#include "glint/core/error.h"
#include "glint/image/read_image.h"

namespace glint::golden {
namespace fs = std::filesystem;
using json = nlohmann::json;

std::vector<GoldenScene> list_golden_scenes(const fs::path& golden_dir) {
  if (!fs::is_directory(golden_dir))
    throw InputError(golden_dir.string(), "", "no such golden folder");
  std::vector<GoldenScene> scenes;
  for (const auto& entry : fs::directory_iterator(golden_dir))
    if (entry.is_directory() && fs::exists(entry.path() / "image.exr"))
      scenes.push_back({entry.path().filename().string(), {}});
  if (scenes.empty()) throw InputError(golden_dir.string(), "", "holds no NAME/image.exr");
  std::sort(scenes.begin(), scenes.end(),
            [](const GoldenScene& a, const GoldenScene& b) { return a.name < b.name; });
  return scenes;
}

namespace {

// SceneCheck::stages from FOLDER/port.json (port_check.h); its problems into `unreadable`.
void stage_sources(const fs::path& folder, std::vector<std::pair<std::string, std::string>>& stages,
                   std::vector<std::string>& unreadable) {
  json declared = json::object();
  const fs::path file = folder / "port.json";
  if (fs::exists(file)) {
    try {
      std::ifstream in(file);
      const json port = json::parse(in);
      if (port.contains("stages") && port["stages"].is_object())
        declared = port["stages"];
      else
        unreadable.push_back(file.string() + ": /stages: missing, or not an object");
    } catch (const json::parse_error& e) {
      unreadable.push_back(file.string() + ": not valid JSON: " + e.what());
    }
  }
  for (const auto& f : port_files()) {
    std::string source = "not provided";
    if (fs::exists(folder / f)) {
      const json said = declared.contains(f) ? declared[f] : json("port");
      if (said == "port")
        source = "computed by the port";
      else if (said == "reference")
        source = "taken from the reference";
      else
        unreadable.push_back(file.string() + ": /stages/" + f + ": " + said.dump() +
                             " is neither \"port\" nor \"reference\"");
    }
    stages.emplace_back(f, source);
  }
}

}  // namespace

SceneCheck check_candidate(const std::string& name, const fs::path& candidate_dir,
                           const fs::path& golden_dir, const GoldenManifest& manifest) {
  SceneCheck c;
  c.name = name;
  c.image.verdict = diff::DiffResult::Verdict::kFileError;
  const fs::path folder = candidate_dir / name;
  try {
    c.tolerances = manifest.for_scene(name);
    bool any = false;
    for (const auto& f : port_files()) any = any || fs::exists(folder / f);
    if (!any) {
      c.status = SceneCheck::Status::kMissing;
      c.message = "the candidate has none of " + (folder / "image.exr").string() +
                  ", projectors.json, curvature.json";
      return c;
    }
    // A candidate file that cannot be read is the port's fault: FAIL, naming the file.
    std::vector<std::string> unreadable;
    image::Image image;
    CandidateOutputs candidate;
    const fs::path image_path = folder / "image.exr";
    c.new_file = image_path.string();
    if (fs::exists(image_path)) {
      try {
        image = image::read_image(image_path);
        candidate.image = &image;
      } catch (const InputError& e) {
        unreadable.push_back(e.what());
      }
    }
    for (const auto& f : port_files()) {
      if (f == "image.exr" || !fs::exists(folder / f)) continue;
      std::ifstream in(folder / f);
      try {
        candidate.documents[f] = json::parse(in);
      } catch (const json::parse_error& e) {
        unreadable.push_back((folder / f).string() + ": not valid JSON: " + e.what());
      }
    }
    judge_outputs(c, golden_dir, candidate, true);
    stage_sources(folder, c.stages, unreadable);
    if (!unreadable.empty()) {
      // Unreadable files were not "not provided": take them out of that list.
      for (const auto& f : port_files()) {
        const std::string path = (folder / f).string();
        if (std::any_of(unreadable.begin(), unreadable.end(),
                        [&](const std::string& u) { return u.rfind(path, 0) == 0; }))
          c.not_provided.erase(std::remove(c.not_provided.begin(), c.not_provided.end(), f),
                               c.not_provided.end());
      }
      std::string m;
      for (const auto& u : unreadable) m += (m.empty() ? "" : "; ") + u;
      c.status = SceneCheck::Status::kFail;
      c.message = m + (c.message.empty() ? "" : "; " + c.message);
    }
  } catch (const std::exception& e) {
    c.status = SceneCheck::Status::kError;
    c.message = e.what();
  }
  return c;
}

}  // namespace glint::golden
