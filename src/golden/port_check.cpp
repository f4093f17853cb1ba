// A port's outputs against the goldens (see port_check.h).
#include "glint/golden/port_check.h"

#include <sys/stat.h>

#include <algorithm>
#include <map>

#include "glint/core/error.h"
#include "glint/core/json_file.h"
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

// Whether `path` is `dir` or lies inside it; both absolute and canonical.
bool inside(const fs::path& path, const fs::path& dir) {
  auto p = path.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++p)
    if (p == path.end() || *p != *d) return false;
  return true;
}

// SceneCheck::stages from FOLDER/port.json (port_check.h), read as every JSON input is
// (core/json_file.h, at most 16 MiB); its problems into `unreadable`.
void stage_sources(const fs::path& folder, std::vector<std::pair<std::string, std::string>>& stages,
                   std::vector<std::string>& unreadable, JsonLimits limits) {
  json declared = json::object();
  const fs::path file = folder / "port.json";
  if (fs::exists(fs::symlink_status(file))) {
    limits.max_bytes = std::min(limits.max_bytes, kManifestJsonBytes);
    try {
      const json port = read_json_file(file, limits);
      if (port.is_object() && port.contains("stages") && port["stages"].is_object())
        declared = port["stages"];
      else
        unreadable.push_back(file.string() + ": /stages: missing, or not an object");
    } catch (const MemoryBudgetError&) {
      throw;  // the run, not the port, is over its budget
    } catch (const InputError& e) {
      unreadable.push_back(e.what());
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

std::vector<GoldenAlias> golden_aliases(const fs::path& candidate_dir, const fs::path& golden_dir,
                                        const std::vector<GoldenScene>& scenes) {
  std::vector<GoldenAlias> aliases;
  const fs::path golden = fs::canonical(golden_dir);
  const std::string where = ", inside the golden folder " + golden_dir.string();
  if (const fs::path candidate = fs::canonical(candidate_dir); inside(candidate, golden)) {
    aliases.push_back(
        {candidate_dir, (candidate == golden ? "is the golden folder"
                                             : "resolves to " + candidate.string() + where)});
    return aliases;
  }
  // Every golden file by device and inode, for hard links (which have no path to resolve).
  std::map<std::pair<dev_t, ino_t>, fs::path> golden_names;
  for (const auto& folder : fs::directory_iterator(golden_dir)) {
    if (!folder.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(folder.path())) {
      struct stat st {};
      if (f.is_regular_file() && ::stat(f.path().c_str(), &st) == 0)
        golden_names.emplace(std::pair{st.st_dev, st.st_ino}, f.path());
    }
  }
  for (const auto& scene : scenes)
    for (const auto& name : port_files()) {
      const fs::path file = candidate_dir / scene.name / name;
      std::error_code ec;
      if (!fs::exists(file, ec)) continue;
      if (const fs::path real = fs::canonical(file, ec); !ec && inside(real, golden)) {
        aliases.push_back({file, "resolves to " + real.string() + where});
        continue;
      }
      struct stat st {};
      if (::stat(file.c_str(), &st) != 0) continue;
      if (const auto it = golden_names.find({st.st_dev, st.st_ino}); it != golden_names.end())
        aliases.push_back({file, "is the same file as " + it->second.string() + " (a hard link)"});
    }
  return aliases;
}

SceneCheck check_candidate(const std::string& name, const fs::path& candidate_dir,
                           const fs::path& golden_dir, const GoldenManifest& manifest,
                           ThreadPool* pool, const JsonLimits& document_limits) {
  SceneCheck c;
  c.name = name;
  c.image.verdict = diff::DiffResult::Verdict::kFileError;
  const fs::path folder = candidate_dir / name;
  try {
    c.tolerances = manifest.for_scene(name);
    std::vector<std::string> given;
    for (const auto& f : port_files())
      if (fs::exists(folder / f)) given.push_back(f);
    if (given.empty()) {
      c.status = SceneCheck::Status::kMissing;
      c.message = "the candidate has none of " + (folder / "image.exr").string() +
                  ", projectors.json, curvature.json";
      c.reasons = {"missing image.exr"};
      return c;
    }
    // A candidate file that cannot be read is the port's fault: FAIL, naming the file.
    std::vector<std::string> unreadable, unreadable_files;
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
        unreadable_files.push_back("unreadable image.exr");
      }
    }
    for (const auto& f : port_files()) {
      if (f == "image.exr" || !fs::exists(folder / f)) continue;
      try {
        candidate.documents[f] = read_json_file(folder / f, document_limits);
      } catch (const MemoryBudgetError&) {
        throw;  // not the port's fault: the run is over its budget (exit 2)
      } catch (const InputError& e) {
        unreadable.push_back(e.what());
        unreadable_files.push_back("unreadable " + f);
      }
    }
    judge_outputs(c, golden_dir, candidate, true, pool);
    stage_sources(folder, c.stages, unreadable, document_limits);
    if (!fs::exists(image_path)) {
      // The image is the main output: documents alone (a port that wrote its JSON and then
      // refused to write a NaN image) are not a scene checked. The documents given are still
      // judged, and their problems said after this.
      std::string list;
      for (const auto& f : given) list += (list.empty() ? "" : ", ") + f;
      std::string problems;
      for (const auto& u : unreadable) problems += "; " + u;
      if (c.status == SceneCheck::Status::kFail) problems += "; " + c.message;
      if (c.status != SceneCheck::Status::kFail) c.reasons.clear();  // no warnings here
      c.reasons.insert(c.reasons.begin(), unreadable_files.begin(), unreadable_files.end());
      c.reasons.insert(c.reasons.begin(), "missing image.exr");
      c.status = SceneCheck::Status::kMissing;
      c.message = image_path.string() +
                  " not provided (the image is the main output; given: " + list + ")" + problems;
      return c;
    }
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
      if (c.status != SceneCheck::Status::kFail) c.reasons.clear();  // no warnings here
      c.reasons.insert(c.reasons.begin(), unreadable_files.begin(), unreadable_files.end());
      c.status = SceneCheck::Status::kFail;
      c.message = m + (c.message.empty() ? "" : "; " + c.message);
    }
  } catch (const MemoryBudgetError&) {
    throw;
  } catch (const std::exception& e) {
    c.status = SceneCheck::Status::kError;
    c.message = e.what();
    c.reasons = {"error"};
  }
  return c;
}

}  // namespace glint::golden
