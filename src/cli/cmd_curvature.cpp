// glint curvature -- principal curvatures of a mesh (method.md §1), as numbers (summary, CSV,
// PLY), as a picture (PNG: colour by mean curvature, short lines along e_max), and checked
// against CGAL's jet fitting (--compare cgal).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "cli/commands.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/curvature/curvature_report.h"
#include "glint/curvature/curvature_tensor.h"
#include "glint/curvature/jet_fitting.h"
#include "glint/curvature/orientation.h"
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

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

struct Input {
  TriangleMesh mesh;
  std::vector<SurfaceFrame> truth;  // procedural only
};

Input load(const std::string& name, const Args& args) {
  Input in;
  const std::string prefix = "procedural:";
  if (name.rfind(prefix, 0) == 0) {
    SurfaceKind kind;
    if (!parse_surface_kind(name.substr(prefix.size()), &kind))
      throw InputError(name, "",
                       "unknown procedural surface (sphere, icosphere, ellipsoid, "
                       "torus, cylinder, plane, saddle, torus_knot)");
    SurfaceParams p = default_surface_params(kind);
    if (auto r = args.get("--resolution")) {
      const auto [u, v] = parse_size("--resolution", *r);
      p.resolution_u = u;
      p.resolution_v = v;
    }
    ProceduralMesh pm = make_procedural(p);
    in.mesh = std::move(pm.mesh);
    in.truth = std::move(pm.truth);
    return in;
  }
  MeshLoadReport report;
  in.mesh = load_mesh(name, &report);
  if (!report.warning.empty()) std::cout << "mesh: " << report.warning << "\n";
  return in;
}

void write_csv(OutputTransaction& outputs, const std::string& path, const TriangleMesh& mesh,
               const CurvatureField& f) {
  outputs.stage_text(path, curvature_csv(mesh, f));
}

void write_fields_ply(OutputTransaction& outputs, const std::string& path, const TriangleMesh& mesh,
                      const CurvatureField& f) {
  TriangleMesh m = mesh;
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
  outputs.stage(path, [&](const std::filesystem::path& temp) { write_ply(temp, m, props); });
}

// The picture: orthographic view from above-front-right, z-buffered triangles with colours
// interpolated from the vertices (mean curvature on a blue-white-red scale, shaded by the
// normal), then short black lines along e_max where the frame is the curvature frame, and a
// colour bar on the right (its range goes to stdout).
void write_png(OutputTransaction& outputs, const std::string& path, const TriangleMesh& mesh,
               const CurvatureField& f, double* colour_range) {
  const int W = 900, H = 700, bar = 70;
  const double yaw = 0.6, pitch = 0.45;
  const glm::dvec3 right(std::cos(yaw), 0, -std::sin(yaw));
  const glm::dvec3 fwd0(std::sin(yaw), 0, std::cos(yaw));
  const glm::dvec3 up = std::cos(pitch) * glm::dvec3(0, 1, 0) - std::sin(pitch) * fwd0;
  const glm::dvec3 toward = glm::cross(right, up);  // towards the viewer
  glm::dvec3 lo(1e300), hi(-1e300);
  std::vector<glm::dvec3> view(mesh.positions.size());
  for (size_t v = 0; v < view.size(); ++v) {
    const glm::dvec3& p = mesh.positions[v];
    view[v] = glm::dvec3(glm::dot(p, right), glm::dot(p, up), glm::dot(p, toward));
    lo = glm::min(lo, view[v]);
    hi = glm::max(hi, view[v]);
  }
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, 1e-300});
  const double scale = 0.9 * std::min(W - bar, H) / span;
  const glm::dvec2 mid(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y));
  auto screen = [&](const glm::dvec3& q) {
    return glm::dvec3(0.5 * (W - bar) + (q.x - mid.x) * scale, 0.5 * H - (q.y - mid.y) * scale,
                      q.z);
  };
  std::vector<double> mean(f.kappa_max.size()), absmean;
  for (size_t v = 0; v < mean.size(); ++v) {
    mean[v] = 0.5 * (f.kappa_max[v] + f.kappa_min[v]);
    absmean.push_back(std::abs(mean[v]));
  }
  const double range = std::max(percentile(absmean, 0.95), 1e-300);
  *colour_range = range;
  auto colour = [&](double h) {
    const double t = std::clamp(h / range, -1.0, 1.0);
    return t >= 0 ? glm::dvec3(1, 1 - t, 1 - t) : glm::dvec3(1 + t, 1 + t, 1);
  };
  std::vector<glm::dvec3> img(W * H, glm::dvec3(0.18));
  std::vector<double> depth(W * H, -1e300);
  for (const auto& tri : mesh.triangles) {
    const glm::dvec3 a = screen(view[tri[0]]), b = screen(view[tri[1]]), c = screen(view[tri[2]]);
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (!(std::abs(area) > 0)) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(W - bar - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(H - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
        const double w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
        const double w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * a.z + w1 * b.z + w2 * c.z;
        if (z <= depth[y * W + x]) continue;
        depth[y * W + x] = z;
        const glm::dvec3 n = w0 * f.normal[tri[0]] + w1 * f.normal[tri[1]] + w2 * f.normal[tri[2]];
        const double shade = 0.35 + 0.65 * std::abs(glm::dot(glm::normalize(n), toward));
        img[y * W + x] = shade * colour(w0 * mean[tri[0]] + w1 * mean[tri[1]] + w2 * mean[tri[2]]);
      }
  }
  // e_max lines: about 2500 of them, visible ones only (depth test with a tolerance).
  const int32_t nv = mesh.vertex_count();
  const int32_t step = std::max<int32_t>(1, nv / 2500);
  const double half = 0.6 * std::max(f.mean_edge_length, 0.01 * span) * scale *
                      std::max(1.0, std::sqrt(static_cast<double>(step)));
  for (int32_t v = 0; v < nv; v += step) {
    if (f.anisotropy_weight[v] < 0.5) continue;
    const glm::dvec3 c = screen(view[v]);
    const glm::dvec3 d(glm::dot(f.e_max[v], right), -glm::dot(f.e_max[v], up), 0);
    const int steps = static_cast<int>(2 * half) + 1;
    for (int i = -steps; i <= steps; ++i) {
      const double t = half * i / steps;
      const int x = static_cast<int>(c.x + t * d.x), y = static_cast<int>(c.y + t * d.y);
      if (x < 0 || y < 0 || x >= W - bar || y >= H) continue;
      if (depth[y * W + x] > c.z + 2 * f.mean_edge_length) continue;
      img[y * W + x] = glm::dvec3(0.05);
    }
  }
  // The colour bar: -range (bottom, blue) .. +range (top, red), a tick at 0.
  for (int y = 30; y < H - 30; ++y) {
    const double h = range * (1 - 2.0 * (y - 30) / (H - 61));
    for (int x = W - bar + 20; x < W - 20; ++x) img[y * W + x] = colour(h);
    if (std::abs(h) < range / (H - 61)) {
      for (int x = W - bar + 10; x < W - 10; ++x) img[y * W + x] = glm::dvec3(0);
    }
  }
  std::vector<unsigned char> bytes(W * H * 3);
  for (int i = 0; i < W * H; ++i)
    for (int k = 0; k < 3; ++k) {
      const double lin = std::clamp(img[i][k], 0.0, 1.0);
      const double srgb = lin <= 0.0031308 ? 12.92 * lin : 1.055 * std::pow(lin, 1 / 2.4) - 0.055;
      bytes[3 * i + k] = static_cast<unsigned char>(std::lround(255 * srgb));
    }
  outputs.stage(path, [&](const std::filesystem::path& temp) {
    auto out = OIIO::ImageOutput::create("png");
    if (!out) throw std::runtime_error("OpenImageIO cannot write PNG");
    OIIO::ImageSpec spec(W, H, 3, OIIO::TypeDesc::UINT8);
    if (!out->open(temp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, bytes.data()) ||
        !out->close())
      throw std::runtime_error("writing " + path + ": " + out->geterror());
  });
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

void compare_cgal(const TriangleMesh& mesh, const MeshAdjacency& adj, const CurvatureField& f,
                  double our_seconds, ThreadPool& pool) {
  std::cout << "compare cgal (Monge_via_jet_fitting, neighbourhood: the same ball radius "
            << fmt("%.6g", f.radius_used) << ", grown by rings to the minimum):\n";
  std::cout << "  glint tensor: " << fmt("%.4f", our_seconds) << " s\n";
  for (int degree : {2, 4}) {
    JetFittingOptions o;
    o.degree = degree;
    o.radius = f.radius_used;
    const auto t0 = std::chrono::steady_clock::now();
    const JetFittingField j = jet_fitting_curvature(mesh, adj, f.normal, o, pool);
    const double s = seconds_since(t0);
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
    for (JetSkipReason r : j.skip_reasons) (r == JetSkipReason::kTooFewPoints ? few : ill)++;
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
  CurvatureOptions options;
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
  options.solver = solver == "direct" ? EigenSolver::kDirect : EigenSolver::kIterative;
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
  TriangleMesh& mesh = in.mesh;
  MeshAdjacency adj = build_adjacency(mesh);
  const OrientationRepair repair = orient_consistently(mesh, adj);
  if (!repair.message.empty()) std::cout << "orientation: " << repair.message << "\n";
  if (repair.changed) {
    mesh.normals = angle_weighted_normals(mesh);
    adj = build_adjacency(mesh);
  }

  const auto t0 = std::chrono::steady_clock::now();
  const CurvatureField f = compute_curvature(mesh, adj, options, pool);
  const double seconds = seconds_since(t0);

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
  for (SkipReason r : {SkipReason::kIsolated, SkipReason::kSmallBall, SkipReason::kZeroArea,
                       SkipReason::kNonFinite}) {
    const auto n = std::count(f.skip_reasons.begin(), f.skip_reasons.end(), r);
    if (n) std::cout << "; " << n << " " << skip_reason_name(r);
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
    double range = 0;
    write_png(outputs, *p, mesh, f, &range);
    std::cout << "picture: " << *p << ": mean curvature from -" << fmt("%.4g", range)
              << " (blue) to +" << fmt("%.4g", range) << " (red), lines along e_max\n";
  }
  outputs.commit();
  return 0;
}

}  // namespace
const Command kCurvatureCommand{&kSpec, run};
}  // namespace glint::cli
