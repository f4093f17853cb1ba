// studies/coverage/scene_coverage.cpp -- which features of the scene format the goldens judge
// (issue 24; docs/porting.md, "What the goldens cover"). build/tools/scene_coverage.
//
//   scene_coverage [--scenes DIR] [--golden DIR] [--check] [--page FILE] [--write FILE]
//
// The golden scenes are every DIR/NAME.json with a GOLDEN/NAME/image.exr. Against the scene
// schema (glint/scene/scene_schema.h, the list the reader reads from) it counts, for every
// key, the golden scenes that give it a value other than its default (a key without a
// default: that give it); for every enumerated value, the golden scenes that use it (as the
// reader read the scene: a default counts where its section is there); and for each
// combination of shading model, camera kind, light kind, highlights, samples and light count
// that takes a code path of its own (below, with the code that branches), the golden scenes
// that take it. Prints the table (markdown, as docs/porting.md holds it).
//   --check       exit 1 when a feature has fewer than two golden scenes (one golden alone
//                 can be re-blessed with a fault in it) and no reason why none can judge it
//   --page FILE   exit 1 when FILE's table (between the coverage markers) is not this one
//   --write FILE  rewrite FILE's table
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/scene/scene.h"
#include "glint/scene/scene_schema.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using glint::scene::Scene;
using glint::scene::SceneKey;

namespace {

constexpr const char* kBegin =
    "<!-- scene_coverage: begin (build/tools/scene_coverage --write docs/porting.md) -->";
constexpr const char* kEnd = "<!-- scene_coverage: end -->";

struct Golden {
  std::string name;
  json raw;
  Scene scene;
};

// The values a scene gives a key: one per array element for "/lights/*/..." keys.
std::vector<json> given(const json& raw, const std::string& pattern) {
  std::vector<json> out;
  std::function<void(const json&, size_t)> walk = [&](const json& node, size_t at) {
    if (at >= pattern.size()) {
      out.push_back(node);
      return;
    }
    const size_t next = pattern.find('/', at + 1);
    const std::string token =
        pattern.substr(at + 1, (next == std::string::npos ? pattern.size() : next) - at - 1);
    const size_t rest = next == std::string::npos ? pattern.size() : next;
    if (token == "*") {
      if (node.is_array())
        for (const auto& e : node) walk(e, rest);
    } else if (node.is_object() && node.contains(token)) {
      walk(node[token], rest);
    }
  };
  walk(raw, 0);
  return out;
}

// A closed set's value by the reader's own name (scene::format_name, where a new value is a
// compile error); null, a value no scene file names, cannot have been read.
std::string name(const char* format_name) {
  return format_name != nullptr ? format_name : "(unnamed)";
}

// The enumerated values a scene uses, as the reader read it (defaults included where their
// section is there). One function per choice key; a choice key without one is an error.
std::map<std::string, std::function<std::vector<std::string>(const Golden&)>> choice_readers() {
  using glint::scene::format_name;
  auto hl = [](const Golden& g) { return g.scene.highlights.has_value(); };
  std::map<std::string, std::function<std::vector<std::string>(const Golden&)>> r;
  r["/camera/projection"] = [](const Golden& g) -> std::vector<std::string> {
    return {name(format_name(g.scene.camera.projection))};
  };
  r["/lights/*/type"] = [](const Golden& g) {
    std::vector<std::string> v;
    for (const auto& l : g.scene.lights) v.push_back(name(format_name(l.kind)));
    return v;
  };
  r["/lights/*/highlight/up"] = [](const Golden& g) {
    std::vector<std::string> v;
    for (const auto& u : given(g.raw, "/lights/*/highlight/up")) v.push_back(u.get<std::string>());
    return v;
  };
  r["/lights/*/highlight/footprint"] = [](const Golden& g) {
    std::vector<std::string> v;
    for (const auto& f : given(g.raw, "/lights/*/highlight/footprint"))
      v.push_back(f.get<std::string>());
    return v;
  };
  r["/material/shading"] = [](const Golden& g) -> std::vector<std::string> {
    return {name(format_name(g.scene.material.model))};
  };
  r["/mesh/procedural"] = [](const Golden& g) {
    std::vector<std::string> v;
    for (const auto& p : given(g.raw, "/mesh/procedural")) v.push_back(p.get<std::string>());
    return v;
  };
  r["/highlights/texture"] = [hl](const Golden& g) -> std::vector<std::string> {
    if (!hl(g)) return {};
    const auto k = g.scene.highlights->texture.kind;
    using T = glint::scene::HighlightTextureDesc::Kind;
    return {k == T::kCircle ? "circle" : k == T::kExclamation ? "exclamation" : "<file>"};
  };
  r["/highlights/blend"] = [hl](const Golden& g) -> std::vector<std::string> {
    if (!hl(g)) return {};
    return {name(format_name(g.scene.highlights->blend))};
  };
  r["/highlights/radius_bound"] = [hl](const Golden& g) -> std::vector<std::string> {
    if (!hl(g)) return {};
    using B = glint::scene::HighlightDesc::RadiusBound;
    const auto b = g.scene.highlights->radius_bound;
    return {b == B::kMesh ? "mesh" : b == B::kBall ? "ball" : "<number>"};
  };
  r["/highlights/up"] = [hl](const Golden& g) -> std::vector<std::string> {
    if (!hl(g)) return {};
    return {g.scene.highlights->settings.projector.up == glint::highlight::UpAxis::kEMin ? "e_min"
                                                                                         : "e_max"};
  };
  r["/highlights/solve"] = [hl](const Golden& g) -> std::vector<std::string> {
    if (!hl(g)) return {};
    return {g.scene.highlights->settings.points.solve == glint::highlight::SpecularSolve::kLinear
                ? "linear"
                : "exact"};
  };
  r["/highlights/box_test"] = [hl](const Golden& g) -> std::vector<std::string> {
    if (!hl(g)) return {};
    return {g.scene.highlights->settings.restriction.box_test ==
                    glint::highlight::BoxTest::kSeparatingAxis
                ? "sat"
                : "bbox"};
  };
  r["/highlights/footprint"] = [hl](const Golden& g) -> std::vector<std::string> {
    if (!hl(g)) return {};
    return {g.scene.highlights->settings.projector.footprint ==
                    glint::highlight::FootprintKind::kPaper
                ? "paper"
                : "traced"};
  };
  r["/highlights/curvature/ball"] = [hl](const Golden& g) -> std::vector<std::string> {
    if (!hl(g)) return {};
    return {glint::curvature::ball_name(g.scene.highlights->curvature.ball)};
  };
  return r;
}

// Combinations that take code paths of their own, each with the code that branches.
struct Combination {
  std::string name, where;
  std::function<bool(const Golden&)> takes;
};

std::vector<Combination> combinations() {
  using glint::scene::Projection;
  using M = glint::shading::ShadingModel;
  using L = glint::shading::LightKind;
  std::vector<Combination> c;
  const char* model_name[] = {"phong", "gouraud", "cartoon"};
  const M models[] = {M::kPhong, M::kGouraud, M::kCartoon};
  // The view vector V is computed only for a specular term (Blinn-Phong k_s != 0, cartoon's
  // hard-edged highlight), from the eye position or, orthographic, the constant direction.
  const auto specular = [](const Scene& s) {
    return s.material.model == M::kCartoon ? s.material.cartoon_specular : s.material.k_s != 0;
  };
  const char* where_view[] = {"phong_soa_kernel.inc (V: eye - p or to_eye)",
                              "blinn_phong.h view_direction_in, per vertex",
                              "blinn_phong.h cartoon, view_direction"};
  const char* where_light[] = {"phong_soa_kernel.inc (L: light.point)",
                               "blinn_phong.h light_direction, per vertex",
                               "blinn_phong.h cartoon, light_direction"};
  for (int m = 0; m < 3; ++m)
    for (const bool ortho : {false, true})
      c.push_back({std::string(model_name[m]) + " with a specular term, " +
                       (ortho ? "orthographic" : "perspective"),
                   where_view[m], [=](const Golden& g) {
                     return g.scene.material.model == models[m] && specular(g.scene) &&
                            (g.scene.camera.projection == Projection::kOrthographic) == ortho;
                   }});
  for (int m = 0; m < 3; ++m)
    for (const bool point : {false, true})
      c.push_back({std::string(model_name[m]) + ", " + (point ? "point" : "directional") + " light",
                   where_light[m], [=](const Golden& g) {
                     if (g.scene.material.model != models[m]) return false;
                     for (const auto& l : g.scene.lights)
                       if ((l.kind == L::kPoint) == point) return true;
                     return false;
                   }});
  for (const bool ortho : {false, true})
    c.push_back({std::string("highlights, ") + (ortho ? "orthographic" : "perspective"),
                 "specular_points.cpp (the eye: position or direction)", [=](const Golden& g) {
                   return g.scene.highlights &&
                          (g.scene.camera.projection == Projection::kOrthographic) == ortho;
                 }});
  for (const bool point : {false, true})
    c.push_back({std::string("highlights of a ") + (point ? "point" : "directional") + " light",
                 "specular_points.cpp (L: position - x or direction)", [=](const Golden& g) {
                   if (!g.scene.highlights) return false;
                   for (size_t i = 0; i < g.scene.lights.size(); ++i)
                     if ((g.scene.lights[i].kind == L::kPoint) == point &&
                         g.scene.highlights->light_enabled[i])
                       return true;
                   return false;
                 }});
  for (const bool hl : {false, true})
    c.push_back({std::string("samples > 1, ") + (hl ? "with" : "without") + " highlights",
                 "frame.cpp tile groups, aovs.cpp ResolveTileSink", [=](const Golden& g) {
                   return g.scene.image.samples > 1 && g.scene.highlights.has_value() == hl;
                 }});
  for (const bool hl : {false, true})
    c.push_back({std::string("two or more lights, ") + (hl ? "with" : "without") + " highlights",
                 hl ? "frame_projectors (projectors per light), the highlight draws"
                    : "phong_soa_kernel.inc and blinn_phong.h (the sum over lights)",
                 [=](const Golden& g) {
                   return g.scene.lights.size() >= 2 && g.scene.highlights.has_value() == hl;
                 }});
  return c;
}

std::string names(const std::vector<std::string>& v) {
  std::string s;
  const size_t shown = std::min<size_t>(v.size(), 4);
  for (size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + v[i];
  if (v.size() > shown) s += ", +" + std::to_string(v.size() - shown);
  return s;
}

struct Row {
  std::string feature, detail;
  std::vector<std::string> scenes;
  std::string unjudged;
};

std::string table(const std::vector<Row>& rows, const std::string& head) {
  std::ostringstream s;
  s << "| " << head << " | goldens | golden scenes |\n|---|---:|---|\n";
  for (const auto& r : rows) {
    s << "| " << r.feature << (r.detail.empty() ? "" : " (" + r.detail + ")") << " | ";
    if (!r.unjudged.empty())
      s << "- | none can: " << r.unjudged;
    else
      s << r.scenes.size() << (r.scenes.size() < 2 ? " **under 2**" : "") << " | "
        << names(r.scenes);
    s << " |\n";
  }
  return s.str();
}

int run(int argc, char** argv) {
  fs::path scenes_dir = "scenes", golden_dir = "golden";
  bool check = false;
  std::string page, write;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--scenes")
      scenes_dir = value();
    else if (a == "--golden")
      golden_dir = value();
    else if (a == "--check")
      check = true;
    else if (a == "--page")
      page = value();
    else if (a == "--write")
      write = value();
    else
      throw std::invalid_argument("unknown option " + a);
  }
  std::vector<Golden> goldens;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(scenes_dir))
    if (e.path().extension() == ".json" && fs::exists(golden_dir / e.path().stem() / "image.exr"))
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    goldens.push_back({f.stem().string(), json::parse(in), glint::scene::load_scene(f)});
  }
  if (goldens.empty()) throw std::invalid_argument("no golden scene in " + scenes_dir.string());

  const auto readers = choice_readers();
  std::vector<Row> keys, values, combos;
  for (const SceneKey& k : glint::scene::scene_keys()) {
    if (k.kind == SceneKey::Kind::kObject || k.kind == SceneKey::Kind::kArray) continue;
    Row row{"`" + k.pointer + "`", "", {}, k.unjudged};
    for (const auto& g : goldens) {
      const auto v = given(g.raw, k.pointer);
      if (std::any_of(v.begin(), v.end(),
                      [&](const json& x) { return k.fallback.is_null() || x != k.fallback; }))
        row.scenes.push_back(g.name);
    }
    row.detail = k.fallback.is_null() ? "given" : "not " + k.fallback.dump();
    keys.push_back(row);
    if (k.kind != SceneKey::Kind::kChoice) continue;
    const auto it = readers.find(k.pointer);
    if (it == readers.end())
      throw std::logic_error(k.pointer + ": an enumerated key scene_coverage does not read");
    for (const auto& name : k.values) {
      Row vr{"`" + k.pointer + "`: " + (name.front() == '<' ? name : "\"" + name + "\""),
             "",
             {},
             k.unjudged};
      for (const auto& g : goldens) {
        const auto used = it->second(g);
        if (std::find(used.begin(), used.end(), name) != used.end()) vr.scenes.push_back(g.name);
      }
      values.push_back(vr);
    }
  }
  for (const auto& c : combinations()) {
    Row row{c.name, c.where, {}, ""};
    for (const auto& g : goldens)
      if (c.takes(g)) row.scenes.push_back(g.name);
    combos.push_back(row);
  }

  std::ostringstream doc;
  doc << kBegin << "\n\n"
      << goldens.size() << " golden scenes. Keys (a value other than the default, or given at all"
      << " where there is no default):\n\n"
      << table(keys, "key") << "\nEnumerated values (as the reader read each scene, defaults"
      << " included where their section is there):\n\n"
      << table(values, "value") << "\nCombinations that take a code path of their own (where"
      << " the code branches):\n\n"
      << table(combos, "combination") << "\n"
      << kEnd << "\n";
  const std::string text = doc.str();
  std::cout << text;

  int status = 0;
  if (check) {
    for (const auto* rows : {&keys, &values, &combos})
      for (const auto& r : *rows)
        if (r.unjudged.empty() && r.scenes.size() < 2) {
          std::cerr << "scene_coverage: " << r.feature << ": " << r.scenes.size()
                    << " golden scene(s) (" << names(r.scenes) << "), fewer than 2\n";
          status = 1;
        }
  }
  auto block_of = [](const std::string& file, std::string* before, std::string* after) {
    std::ifstream in(file);
    if (!in) throw std::invalid_argument(file + ": cannot read");
    std::stringstream s;
    s << in.rdbuf();
    const std::string all = s.str();
    const size_t a = all.find(kBegin), b = all.find(kEnd);
    if (a == std::string::npos || b == std::string::npos || b < a)
      throw std::invalid_argument(file + ": no coverage markers (" + kBegin + " ... " + kEnd + ")");
    const size_t end = all.find('\n', b);
    if (before) *before = all.substr(0, a);
    if (after) *after = end == std::string::npos ? "" : all.substr(end + 1);
    return all.substr(a, (end == std::string::npos ? all.size() : end + 1) - a);
  };
  if (!page.empty() && block_of(page, nullptr, nullptr) != text) {
    std::cerr << "scene_coverage: " << page << "'s coverage table is not what the goldens give: "
              << "rewrite it with build/tools/scene_coverage --write " << page << "\n";
    status = 1;
  }
  if (!write.empty()) {
    std::string before, after;
    block_of(write, &before, &after);
    glint::write_text_atomically(write, before + text + after);
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "scene_coverage: " << e.what() << "\n";
    return 2;
  }
}
