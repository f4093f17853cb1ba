// glint curvature -- principal curvatures of a mesh (docs/method.md §1), as numbers (summary, CSV,
// PLY), as a picture (PNG: colour by mean curvature, short lines along e_max), and checked
// against CGAL's jet fitting (--compare cgal).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "cli/commands.h"
#include "cli/curvature_picture.h"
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
    "MESH [--radius R] [--exact] [--unsigned] [--compare cgal] [--csv OUT] [--ply OUT] [--png OUT]",
    "principal curvatures per vertex: summary, CSV/PLY fields, a picture, CGAL cross-check",
    1,
    1,
    {{"--radius", "R", "ball radius in mesh units (default: 3 mean edge lengths)"},
     {"--exact", "", "exact ball: edges clipped by the sphere, partial triangle areas"},
     {"--unsigned", "", "the paper's unsigned dihedral angle (default: signed)"},
     {"--solver", "direct|iterative",
      "Eigen's 3x3 eigensolver: closed form (default) or iterative QR (the reference)"},
     {"--compare", "cgal", "also estimate with CGAL's jet fitting (degrees 2 and 4) and compare"},
     {"--csv", "OUT.csv", "one row per vertex (mesh coordinates)", false, ".csv"},
     {"--ply", "OUT.ply", "the mesh with the fields as vertex properties", false, ".ply"},
     {"--png", "OUT.png", "picture: colour by mean curvature, lines along e_max", false, ".png"},
     {"--resolution", "UxV", "tessellation of a procedural:KIND mesh"},
     {"--threads", "N", "worker threads (default: all cores); results do not depend on it"}}};

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

struct Input {
  mesh::TriangleMesh mesh;
  std::vector<mesh::SurfaceFrame> truth;  // procedural only
};

Input load(const std::string& name, const Args& args) {
  Input in;
  const std::string prefix = "procedural:";
  if (name.rfind(prefix, 0) == 0) {
    mesh::SurfaceKind kind;
    if (!mesh::parse_surface_kind(name.substr(prefix.size()), &kind))
      throw InputError(name, "",
                       "unknown procedural surface (sphere, icosphere, ellipsoid, "
                       "torus, cylinder, plane, saddle, torus_knot)");
    mesh::SurfaceParams p = mesh::default_surface_params(kind);
    if (auto r = args.get("--resolution")) {
      const auto [u, v] = parse_size("--resolution", *r);
      p.resolution_u = u;
      p.resolution_v = v;
    }
    mesh::ProceduralMesh pm = mesh::make_procedural(p);
    in.mesh = std::move(pm.mesh);
    in.truth = std::move(pm.truth);
    return in;
  }
  mesh::MeshLoadReport report;
  in.mesh = mesh::load_mesh(name, &report);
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

void compare_cgal(const mesh::TriangleMesh& mesh, const mesh::MeshAdjacency& adj,
                  const curvature::CurvatureField& f, double our_seconds, ThreadPool& pool) {
  std::cout << "compare cgal (Monge_via_jet_fitting, neighbourhood: the same ball radius "
            << fmt("%.6g", f.radius_used) << ", grown by rings to the minimum):\n";
  std::cout << "  glint tensor: " << fmt("%.4f", our_seconds) << " s\n";
  for (int degree : {2, 4}) {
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
  }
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
  options.exact_ball = args.has("--exact");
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
  ThreadPool pool(args.get_int("--threads", 0, 0, 1024));

  // An output must not replace the mesh it is computed from (--ply onto the input PLY).
  for (const char* option : {"--csv", "--ply", "--png"}) {
    std::error_code ec;
    if (auto p = args.get(option); p && std::filesystem::equivalent(*p, name, ec))
      throw UsageError(std::string("glint curvature: ") + option + " " + *p +
                       " would overwrite the input mesh");
  }
  Input in = load(name, args);
  mesh::TriangleMesh& mesh = in.mesh;
  mesh::MeshAdjacency adj = mesh::build_adjacency(mesh);
  const curvature::OrientationRepair repair = curvature::orient_consistently(mesh, adj);
  if (!repair.message.empty()) std::cout << "orientation: " << repair.message << "\n";
  if (repair.changed) {
    mesh.normals = mesh::angle_weighted_normals(mesh);
    adj = mesh::build_adjacency(mesh);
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
            << (options.exact_ball ? "exact ball" : "paper ball") << ", "
            << (options.unsigned_dihedral ? "unsigned" : "signed") << " dihedral, " << solver
            << " eigensolver, " << fmt("%.3f", seconds) << " s on " << pool.size() << " threads\n"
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
  if (compare == "cgal") compare_cgal(mesh, adj, f, seconds, pool);
  // The outputs are renamed into place together, after all are written (core/atomic_file.h).
  OutputTransaction outputs;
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
