// glint curvature -- principal curvatures of a mesh (docs/method.md §1), as numbers (summary, CSV,
// PLY), as a picture (PNG: colour by mean curvature, short lines along e_max), and checked
// against CGAL's jet fitting (--compare cgal); --json writes the numbers the error-against-time
// study (studies/error_vs_time/curvature.py) reads: times and errors against the exact surface.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/curvature_picture.h"
#include "cli/memory_budget.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/stopwatch.h"
#include "glint/curvature/curvature_report.h"
#include "glint/curvature/curvature_tensor.h"
#include "glint/curvature/jet_fitting.h"
#include "glint/curvature/orientation.h"
#include "glint/image/write_image.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/load_mesh.h"
#include "glint/mesh/procedural.h"
#include "glint/mesh/vertex_normals.h"
#include "glint/mesh/write_ply.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "curvature",
    "MESH [--radius R] [--ball paper|exact|balanced] [--unsigned] [--compare cgal] [--csv OUT] "
    "[--ply OUT] "
    "[--png OUT] [--json OUT]",
    "principal curvatures per vertex: summary, CSV/PLY fields, a picture, CGAL cross-check",
    1,
    1,
    {{"--radius", "R", "ball radius in mesh units (default: 1.5 mean edge lengths)"},
     {"--ball", "paper|exact|balanced",
      "the balanced ball (whole triangles, each edge by the share of its faces in the ball; the "
      "default), the paper's ball (whole triangles and edges) or the exact ball (edges clipped "
      "by the sphere, partial triangle areas)"},
     {"--exact", "", "the same as --ball exact"},
     {"--unsigned", "", "the paper's unsigned dihedral angle (default: signed)"},
     {"--solver", "direct|iterative",
      "Eigen's 3x3 eigensolver: closed form (default) or iterative QR (the reference)"},
     {"--compare", "cgal", "also estimate with CGAL's jet fitting (degrees 2 and 4) and compare"},
     {"--jet-degree", "2|3|4", "with --compare cgal: only this jet degree"},
     {"--json", "OUT.json",
      "times and errors as JSON (procedural meshes: against the exact surface, per vertex)", false,
      ".json"},
     {"--margin", "D",
      "procedural meshes with a boundary: errors only at vertices farther than D (mesh units) "
      "from every boundary vertex (default 0: all vertices)"},
     {"--param", "NAME=VALUE",
      "a procedural:KIND parameter as in the scene format (radius, radii=X,Y,Z, major_radius, "
      "minor_radius, height, size, saddle_scale, tube_radius, jitter); repeatable",
      true},
     {"--csv", "OUT.csv", "one row per vertex (mesh coordinates)", false, ".csv"},
     {"--ply", "OUT.ply", "the mesh with the fields as vertex properties", false, ".ply"},
     {"--png", "OUT.png", "picture: colour by mean curvature, lines along e_max", false, ".png"},
     {"--resolution", "UxV", "tessellation of a procedural:KIND mesh"},
     {"--threads", "N",
      "worker threads, fixed (default: one a core, and up to 2 more while other processes keep "
      "cores busy); results do not depend on it"}}};

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

struct Input {
  mesh::TriangleMesh mesh;
  std::vector<mesh::SurfaceFrame> truth;  // procedural only
};

// A finite number filling all of `text`, or a UsageError naming the option.
double parse_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x))
    throw UsageError("glint curvature: " + option + " needs a number, got '" + text + "'");
  return x;
}

// --param NAME=VALUE: the scene format's procedural keys (docs/scene-format.md, Mesh) that
// shape a surface; the ranges are mesh::make_procedural's (its InputError names the parameter).
void set_param(const std::string& param, mesh::SurfaceParams* p) {
  const size_t eq = param.find('=');
  const std::string key = param.substr(0, eq),
                    value = eq == std::string::npos ? "" : param.substr(eq + 1);
  const std::string option = "--param " + key;
  if (key == "radii") {
    std::vector<double> r;
    std::stringstream in(value);
    for (std::string item; std::getline(in, item, ',');) r.push_back(parse_number(option, item));
    if (r.size() != 3)
      throw UsageError("glint curvature: --param radii takes X,Y,Z, got '" + value + "'");
    p->radii = glm::dvec3(r[0], r[1], r[2]);
    return;
  }
  double* target = key == "radius"         ? &p->radius
                   : key == "major_radius" ? &p->major_radius
                   : key == "minor_radius" ? &p->minor_radius
                   : key == "height"       ? &p->height
                   : key == "size"         ? &p->size
                   : key == "saddle_scale" ? &p->saddle_scale
                   : key == "tube_radius"  ? &p->tube_radius
                   : key == "jitter"       ? &p->jitter
                                           : nullptr;
  if (!target || eq == std::string::npos)
    throw UsageError(
        "glint curvature: --param takes NAME=VALUE with NAME one of radius, radii, "
        "major_radius, minor_radius, height, size, saddle_scale, tube_radius, jitter; got '" +
        param + "'");
  *target = parse_number(option, value);
}

Input load(const std::string& name, const Args& args, ThreadPool& pool) {
  Input in;
  const std::string prefix = "procedural:";
  if (name.rfind(prefix, 0) == 0) {
    mesh::SurfaceKind kind;
    if (!mesh::parse_surface_kind(name.substr(prefix.size()), &kind))
      throw InputError(name, "",
                       "unknown procedural surface (sphere, icosphere, ellipsoid, "
                       "torus, cylinder, plane, saddle, torus_knot)");
    mesh::SurfaceParams p = mesh::default_surface_params(kind);
    for (const std::string& param : args.all("--param")) set_param(param, &p);
    if (auto r = args.get("--resolution")) {
      const auto [u, v] = parse_size("--resolution", *r);
      p.resolution_u = u;
      p.resolution_v = v;
    }
    mesh::ProceduralMesh pm = mesh::make_procedural(p, pool);
    in.mesh = std::move(pm.mesh);
    in.truth = std::move(pm.truth);
    return in;
  }
  mesh::MeshLoadReport report;
  in.mesh = mesh::load_mesh(name, &report, pool);
  if (!report.warning.empty()) std::cout << "mesh: " << report.warning << "\n";
  return in;
}

void write_csv(OutputTransaction& outputs, const std::string& path, const mesh::TriangleMesh& mesh,
               const curvature::CurvatureField& f) {
  outputs.stage_text(path, curvature::curvature_csv(mesh, f));
}

void write_fields_ply(OutputTransaction& outputs, const std::string& path,
                      const mesh::TriangleMesh& mesh, const curvature::CurvatureField& f) {
  mesh::TriangleMesh m = mesh;
  m.normals = f.normal;
  std::vector<std::pair<std::string, std::vector<double>>> props;
  props.push_back({"kappa_max", f.kappa_max});
  props.push_back({"kappa_min", f.kappa_min});
  const char* names[6] = {"emax_x", "emax_y", "emax_z", "emin_x", "emin_y", "emin_z"};
  for (int i = 0; i < 6; ++i) {
    std::vector<double> c(mesh.positions.size());
    for (size_t v = 0; v < c.size(); ++v) c[v] = (i < 3 ? f.e_max[v] : f.e_min[v])[i % 3];
    props.push_back({names[i], std::move(c)});
  }
  props.push_back({"anisotropy_weight", f.anisotropy_weight});
  outputs.stage(path, [&](const std::filesystem::path& temp) { mesh::write_ply(temp, m, props); });
}

// Median and 95th percentile of |a - b| / s_v, s_v = the vertex's larger |kappa| of `b` (at
// least the flat level 0.05 / r, so flat vertices do not divide by zero).
std::string rel_stats(const std::vector<double>& a, const std::vector<double>& b,
                      const std::vector<double>& bmax, const std::vector<double>& bmin,
                      const std::vector<uint8_t>& use, double flat) {
  std::vector<double> d;
  for (size_t v = 0; v < a.size(); ++v)
    if (use[v])
      d.push_back(std::abs(a[v] - b[v]) / std::max({std::abs(bmax[v]), std::abs(bmin[v]), flat}));
  return "median " + fmt("%.4f", percentile(d, 0.5)) + ", p95 " + fmt("%.4f", percentile(d, 0.95));
}

// Errors of one estimate against the exact surface, per vertex (the definitions of
// docs/error-vs-time.md, Curvature). s_v = max(|kappa_max|, |kappa_min|) of the truth at v;
// kappa errors are |estimate - truth| / max(|truth|, s_v / 10): relative, except where that
// curvature is below a tenth of the larger one (the torus's kappa_min crosses 0), where they
// are scaled by s_v / 10 instead (absolute where the surface is flat, s_v = 0). The e_max
// angle (degrees, modulo 180) counts only anisotropic vertices: kappa_max - kappa_min >= s_v / 2
// and not an umbilic of the truth.
struct TruthErrors {
  int64_t vertices = 0, anisotropic = 0;
  double kmax_median = 0, kmax_p95 = 0, kmin_median = 0, kmin_p95 = 0;
  double angle_median = 0, angle_p95 = 0;
};

TruthErrors truth_errors(const std::vector<double>& kmax, const std::vector<double>& kmin,
                         const std::vector<glm::dvec3>& emax, const std::vector<uint8_t>& use,
                         const std::vector<mesh::SurfaceFrame>& truth) {
  std::vector<double> dmax, dmin, angle;
  for (size_t v = 0; v < truth.size(); ++v) {
    if (!use[v]) continue;
    const mesh::SurfaceFrame& t = truth[v];
    const double sv = std::max(std::abs(t.kappa_max), std::abs(t.kappa_min));
    const double floor = sv > 0 ? sv / 10 : 1;
    dmax.push_back(std::abs(kmax[v] - t.kappa_max) / std::max(std::abs(t.kappa_max), floor));
    dmin.push_back(std::abs(kmin[v] - t.kappa_min) / std::max(std::abs(t.kappa_min), floor));
    if (!t.umbilic && sv > 0 && t.kappa_max - t.kappa_min >= sv / 2) {
      const double c = std::min(1.0, std::abs(glm::dot(glm::normalize(emax[v]), t.e_max)));
      angle.push_back(std::acos(c) * 180 / M_PI);
    }
  }
  TruthErrors e;
  e.vertices = int64_t(dmax.size());
  e.anisotropic = int64_t(angle.size());
  e.kmax_median = percentile(dmax, 0.5);
  e.kmax_p95 = percentile(dmax, 0.95);
  e.kmin_median = percentile(dmin, 0.5);
  e.kmin_p95 = percentile(dmin, 0.95);
  e.angle_median = percentile(angle, 0.5);
  e.angle_p95 = percentile(angle, 0.95);
  return e;
}

nlohmann::ordered_json to_json(const TruthErrors& e) {
  return {{"vertices", e.vertices},
          {"kappa_max_median", e.kmax_median},
          {"kappa_max_p95", e.kmax_p95},
          {"kappa_min_median", e.kmin_median},
          {"kappa_min_p95", e.kmin_p95},
          {"anisotropic_vertices", e.anisotropic},
          {"e_max_angle_median_deg", e.angle_median},
          {"e_max_angle_p95_deg", e.angle_p95}};
}

// Vertices whose errors count: computed, and (--margin D) farther than D from every boundary
// vertex, so that balls cut by a boundary do not weigh on a boundary-free comparison.
std::vector<uint8_t> counted_vertices(const mesh::TriangleMesh& mesh,
                                      const mesh::MeshAdjacency& adj,
                                      const curvature::CurvatureField& f, double margin) {
  std::vector<uint8_t> use(mesh.positions.size(), 1);
  for (int32_t v : f.skipped) use[v] = 0;
  if (margin <= 0) return use;
  std::vector<glm::dvec3> boundary;
  std::vector<uint8_t> seen(mesh.positions.size(), 0);
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (adj.triangle_neighbors[t][k] < 0)
        for (int32_t v : {mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]})
          if (!seen[v]) {
            seen[v] = 1;
            boundary.push_back(glm::dvec3(mesh.positions[v]));
          }
  for (size_t v = 0; v < use.size(); ++v)
    for (const glm::dvec3& b : boundary)
      if (glm::length(glm::dvec3(mesh.positions[v]) - b) <= margin) {
        use[v] = 0;
        break;
      }
  return use;
}

nlohmann::ordered_json compare_cgal(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                                    const curvature::CurvatureField& f, double our_seconds,
                                    const std::vector<int>& degrees,
                                    const std::vector<mesh::SurfaceFrame>& truth,
                                    const std::vector<uint8_t>& counted, ThreadPool& pool) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  std::cout << "compare cgal (Monge_via_jet_fitting, neighbourhood: the same ball radius "
            << fmt("%.6g", f.radius_used) << ", grown by rings to the minimum):\n";
  std::cout << "  glint tensor: " << fmt("%.4f", our_seconds) << " s\n";
  for (int degree : degrees) {
    curvature::JetFittingOptions o;
    o.degree = degree;
    o.radius = f.radius_used;
    const Stopwatch jet;
    const curvature::JetFittingField j =
        curvature::jet_fitting_curvature(mesh, adj, f.normal, o, pool);
    const double s = jet.seconds();
    std::vector<uint8_t> use(mesh.positions.size(), 1), aniso(mesh.positions.size(), 0);
    for (int32_t v : f.skipped) use[v] = 0;
    for (int32_t v : j.skipped) use[v] = 0;
    const double flat = 0.05 / f.radius_used;
    std::vector<double> angles;
    for (size_t v = 0; v < use.size(); ++v) {
      if (!use[v] || f.anisotropy_weight[v] < 1) continue;
      const double q = (j.kappa_max[v] - j.kappa_min[v]) /
                       (0.5 * (std::abs(j.kappa_max[v]) + std::abs(j.kappa_min[v])) + flat);
      if (q < 0.5) continue;  // clearly anisotropic by both estimates
      const double c = std::min(1.0, std::abs(glm::dot(f.e_max[v], j.e_max[v])));
      angles.push_back(std::acos(c) * 180 / M_PI);
    }
    int64_t few = 0, ill = 0;
    for (curvature::JetSkipReason r : j.skip_reasons)
      (r == curvature::JetSkipReason::kTooFewPoints ? few : ill)++;
    std::cout << "  degree " << degree << ": " << fmt("%.4f", s) << " s ("
              << fmt("%.1f", s / std::max(our_seconds, 1e-9)) << "x the tensor's time)\n"
              << "    kappa_max rel. difference "
              << rel_stats(f.kappa_max, j.kappa_max, j.kappa_max, j.kappa_min, use, flat) << "\n"
              << "    kappa_min rel. difference "
              << rel_stats(f.kappa_min, j.kappa_min, j.kappa_max, j.kappa_min, use, flat) << "\n"
              << "    e_max angle (deg, mod 180, " << angles.size()
              << " anisotropic vertices): median " << fmt("%.2f", percentile(angles, 0.5))
              << ", p95 " << fmt("%.2f", percentile(angles, 0.95))
              << "\n    skipped by CGAL: " << j.skipped.size() << " (" << few << " too few points, "
              << ill << " ill-conditioned); neighbourhoods grown by rings: " << j.enlarged << "\n";
    nlohmann::ordered_json d = {
        {"degree", degree}, {"seconds", s}, {"skipped", int64_t(j.skipped.size())}};
    if (!truth.empty()) {
      std::vector<uint8_t> use = counted;
      for (int32_t v : j.skipped) use[v] = 0;
      d["truth"] = to_json(truth_errors(j.kappa_max, j.kappa_min, j.e_max, use, truth));
    }
    out.push_back(std::move(d));
  }
  return out;
}

int run(const Args& args) {
  const std::string name = args.positional()[0];
  curvature::CurvatureOptions options;
  if (auto r = args.get("--radius")) {
    char* end = nullptr;
    options.radius = std::strtod(r->c_str(), &end);
    if (end == r->c_str() || *end != '\0' || !(options.radius > 0) ||
        !std::isfinite(options.radius))
      throw UsageError("glint curvature: --radius must be a positive length, got '" + *r + "'");
  }
  const std::string ball =
      args.get_or("--ball", args.has("--exact") ? "exact" : curvature::ball_name(options.ball));
  if (!curvature::parse_ball(ball, &options.ball))
    throw UsageError("glint curvature: --ball takes 'paper', 'exact' or 'balanced', got '" + ball +
                     "'");
  if (args.has("--exact") && ball != "exact")
    throw UsageError("glint curvature: --exact contradicts --ball " + ball);
  options.unsigned_dihedral = args.has("--unsigned");
  const std::string solver = args.get_or("--solver", "direct");
  if (solver != "direct" && solver != "iterative")
    throw UsageError("glint curvature: --solver takes 'direct' or 'iterative', got '" + solver +
                     "'");
  options.solver =
      solver == "direct" ? curvature::EigenSolver::kDirect : curvature::EigenSolver::kIterative;
  const std::string compare = args.get_or("--compare", "");
  if (!compare.empty() && compare != "cgal")
    throw UsageError("glint curvature: --compare takes 'cgal', got '" + compare + "'");
  std::vector<int> degrees = {2, 4};
  if (auto d = args.get("--jet-degree")) {
    if (*d != "2" && *d != "3" && *d != "4")
      throw UsageError("glint curvature: --jet-degree takes 2, 3 or 4, got '" + *d + "'");
    if (compare.empty()) throw UsageError("glint curvature: --jet-degree needs --compare cgal");
    degrees = {std::stoi(*d)};
  }
  double margin = 0;
  if (auto m = args.get("--margin")) {
    margin = parse_number("--margin", *m);
    if (margin < 0) throw UsageError("glint curvature: --margin must be >= 0, got '" + *m + "'");
  }
  if (args.has("--param") && name.rfind("procedural:", 0) != 0)
    throw UsageError("glint curvature: --param applies to procedural:KIND meshes only");
  ThreadPool pool(args.get_int("--threads", 0, 0, 1024));
  warn_thread_shortfall(pool, "curvature");

  // An output must not replace the mesh it is computed from (--ply onto the input PLY).
  for (const char* option : {"--csv", "--ply", "--png", "--json"}) {
    std::error_code ec;
    if (auto p = args.get(option); p && std::filesystem::equivalent(*p, name, ec))
      throw UsageError(std::string("glint curvature: ") + option + " " + *p +
                       " would overwrite the input mesh");
  }
  Input in = load(name, args, pool);
  mesh::TriangleMesh& mesh = in.mesh;
  mesh::MeshAdjacency adj = mesh::build_adjacency(mesh, pool);
  const curvature::OrientationRepair repair = curvature::orient_consistently(mesh, adj);
  if (!repair.message.empty()) std::cout << "orientation: " << repair.message << "\n";
  if (repair.changed) {
    mesh.normals = mesh::angle_weighted_normals(mesh);
    adj = mesh::build_adjacency(mesh, pool);
  }

  const Stopwatch tensor;
  const curvature::CurvatureField f = curvature::compute_curvature(mesh, adj, options, pool);
  const double seconds = tensor.seconds();

  std::vector<double> kmax = f.kappa_max, kmin = f.kappa_min;
  std::cout << "mesh: " << name << ": " << mesh.vertex_count() << " vertices, "
            << mesh.triangle_count() << " triangles, mean edge " << fmt("%.6g", f.mean_edge_length)
            << "\n"
            << "curvature: radius " << fmt("%.6g", f.radius_used) << " ("
            << fmt("%.3g", f.radius_used / std::max(f.mean_edge_length, 1e-300)) << " mean edges), "
            << ball << " ball, " << (options.unsigned_dihedral ? "unsigned" : "signed")
            << " dihedral, " << solver << " eigensolver, " << fmt("%.3f", seconds) << " s on "
            << pool.size() << " threads\n"
            << "  kappa_max: min " << fmt("%.6g", percentile(kmax, 0)) << ", median "
            << fmt("%.6g", percentile(kmax, 0.5)) << ", max " << fmt("%.6g", percentile(kmax, 1))
            << "\n  kappa_min: min " << fmt("%.6g", percentile(kmin, 0)) << ", median "
            << fmt("%.6g", percentile(kmin, 0.5)) << ", max " << fmt("%.6g", percentile(kmin, 1))
            << "\n";
  int64_t umbilic = 0;
  for (double w : f.anisotropy_weight) umbilic += w < 1;
  std::cout << "  fallback frame (umbilic/flat, weight < 1): " << umbilic << " vertices; boundary "
            << "balls: " << f.boundary_vertices
            << "; degenerate faces skipped: " << f.degenerate_faces
            << "; inconsistent edges: " << f.inconsistent_edges << "\n";
  std::cout << "  skipped vertices: " << f.skipped.size();
  for (curvature::SkipReason r :
       {curvature::SkipReason::kIsolated, curvature::SkipReason::kSmallBall,
        curvature::SkipReason::kZeroArea, curvature::SkipReason::kNonFinite}) {
    const auto n = std::count(f.skip_reasons.begin(), f.skip_reasons.end(), r);
    if (n) std::cout << "; " << n << " " << curvature::skip_reason_name(r);
  }
  std::cout << "\n";
  if (!in.truth.empty()) {
    std::vector<double> dmax, dmin;
    double s = 0;
    for (const auto& t : in.truth) s = std::max({s, std::abs(t.kappa_max), std::abs(t.kappa_min)});
    s = s > 0 ? s : 1;
    for (size_t v = 0; v < in.truth.size(); ++v) {
      dmax.push_back(std::abs(f.kappa_max[v] - in.truth[v].kappa_max) / s);
      dmin.push_back(std::abs(f.kappa_min[v] - in.truth[v].kappa_min) / s);
    }
    std::cout << "  against the exact surface (|error| / max |kappa|, all vertices): kappa_max "
              << "median " << fmt("%.4f", percentile(dmax, 0.5)) << ", p95 "
              << fmt("%.4f", percentile(dmax, 0.95)) << "; kappa_min median "
              << fmt("%.4f", percentile(dmin, 0.5)) << ", p95 "
              << fmt("%.4f", percentile(dmin, 0.95)) << "\n";
  }
  const std::vector<uint8_t> counted = counted_vertices(mesh, adj, f, margin);
  nlohmann::ordered_json cgal = nlohmann::ordered_json::array();
  if (compare == "cgal")
    cgal = compare_cgal(mesh, adj, f, seconds, degrees, in.truth, counted, pool);
  // The outputs are renamed into place together, after all are written (core/atomic_file.h).
  OutputTransaction outputs;
  if (auto p = args.get("--json")) {
    // The study's input (studies/error_vs_time/curvature.py); "truth" only for procedural meshes.
    nlohmann::ordered_json j;
    j["version"] = 1;
    j["mesh"] = name;
    j["vertices"] = mesh.vertex_count();
    j["triangles"] = mesh.triangle_count();
    j["mean_edge"] = f.mean_edge_length;
    j["radius"] = f.radius_used;
    j["radius_factor"] = f.radius_used / std::max(f.mean_edge_length, 1e-300);
    j["ball"] = ball;
    j["threads"] = pool.size();
    j["seconds"] = seconds;  // curvature::compute_curvature alone (the tensor, the frames)
    j["skipped"] = int64_t(f.skipped.size());
    j["margin"] = margin;
    if (!in.truth.empty())
      j["truth"] = to_json(truth_errors(f.kappa_max, f.kappa_min, f.e_max, counted, in.truth));
    j["cgal"] = cgal;
    outputs.stage_text(*p, j.dump(1) + "\n");
  }
  if (auto p = args.get("--csv")) write_csv(outputs, *p, mesh, f);
  if (auto p = args.get("--ply")) write_fields_ply(outputs, *p, mesh, f);
  if (auto p = args.get("--png")) {
    const CurvaturePicture picture = draw_curvature_picture(mesh, f, pool);
    const double range = picture.range;
    outputs.stage(*p, [&](const std::filesystem::path& temp) {
      image::write_png(temp, picture.image, image::PngEncoding::kLinearToSrgb);
    });
    std::cout << "picture: " << *p << ": mean curvature from -" << fmt("%.4g", range)
              << " (blue) to +" << fmt("%.4g", range) << " (red), lines along e_max\n";
  }
  outputs.commit();
  return 0;
}

}  // namespace
const Command kCurvatureCommand{&kSpec, run};
}  // namespace glint::cli
